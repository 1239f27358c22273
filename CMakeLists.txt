cmake_minimum_required(VERSION 3.22)
project(fewgrasp VERSION 0.1.0 LANGUAGES CXX)

# Release unless told otherwise: training and benchmarks are meaningless in Debug.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FEWGRASP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FEWGRASP_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang; scripts/fuzz.sh)" OFF)
option(FEWGRASP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FEWGRASP_BUILD_BENCH "Build the Google Benchmark targets" ON)
option(FEWGRASP_BUILD_PYTHON "Build the Python bindings (python/) when pybind11 and a Python 3 with numpy are found" ON)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(FewgraspCompileOptions)

# Plugins land in one folder of the build tree; the registry searches it first.
set(FEWGRASP_BUILD_PLUGIN_DIR ${CMAKE_BINARY_DIR}/lib/fewgrasp/plugins)
set(FEWGRASP_INSTALL_PLUGIN_DIR ${CMAKE_INSTALL_LIBDIR}/fewgrasp/plugins)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

include(FewgraspDependencies)
include(FewgraspPlugin)

add_subdirectory(framework)

# Every plugin folder with a CMakeLists.txt is built; adding one needs no edit here.
file(GLOB _plugin_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/plugins/*/*)
list(SORT _plugin_dirs)
foreach(_dir IN LISTS _plugin_dirs)
  if(EXISTS ${_dir}/CMakeLists.txt)
    add_subdirectory(${_dir})
  endif()
endforeach()

# The Python bindings (docs/python.md); before the tests, which run them with pytest.
if(FEWGRASP_BUILD_PYTHON)
  include(FewgraspPython)
  if(FEWGRASP_PYTHON_FOUND)
    add_subdirectory(python)
  endif()
endif()

if(FEWGRASP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FEWGRASP_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

install(DIRECTORY robots/ DESTINATION ${CMAKE_INSTALL_DATADIR}/fewgrasp/robots)
