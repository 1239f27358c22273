# Finds what the Python bindings (python/) need: a Python 3 interpreter that has numpy, its
# development files, and pybind11. Sets FEWGRASP_PYTHON_FOUND and, when found, Python3_* and
# the pybind11 targets; otherwise says what is missing.
#
# The python3 first on PATH is often not the one with numpy: a pyenv shim or a virtualenv
# shadows Debian's /usr/bin/python3 (which python3-numpy serves). So, unless the user chose one
# with -DPython3_EXECUTABLE=..., every python3 on PATH is tried, then /usr/bin/python3, and
# the first that imports numpy is used.
set(FEWGRASP_PYTHON_FOUND OFF)
if(NOT Python3_EXECUTABLE)
  set(_candidates)
  string(REPLACE ":" ";" _path_dirs "$ENV{PATH}")
  foreach(_dir IN LISTS _path_dirs)
    if(EXISTS "${_dir}/python3")
      list(APPEND _candidates "${_dir}/python3")
    endif()
  endforeach()
  list(APPEND _candidates /usr/bin/python3)
  list(REMOVE_DUPLICATES _candidates)
  foreach(_py IN LISTS _candidates)
    execute_process(COMMAND "${_py}" -c "import numpy" RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
    if(_rc EQUAL 0)
      set(Python3_EXECUTABLE "${_py}" CACHE FILEPATH "Python 3 interpreter of the bindings (needs numpy)")
      break()
    endif()
  endforeach()
endif()
if(NOT Python3_EXECUTABLE)
  message(STATUS "fewgrasp: Python bindings off: no python3 that imports numpy (install python3-numpy python3-dev "
                 "pybind11-dev, or pass -DPython3_EXECUTABLE=...)")
  return()
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT Python3_Development.Module_FOUND)
  message(STATUS "fewgrasp: Python bindings off: no development files for ${Python3_EXECUTABLE} (install python3-dev)")
  return()
endif()
if(NOT pybind11_FOUND)
  message(STATUS "fewgrasp: Python bindings off: pybind11 not found (install pybind11-dev)")
  return()
endif()
set(FEWGRASP_PYTHON_FOUND ON)
message(STATUS "fewgrasp: Python bindings for ${Python3_EXECUTABLE} (Python ${Python3_VERSION}, pybind11 ${pybind11_VERSION})")
