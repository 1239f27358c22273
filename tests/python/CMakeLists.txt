# The Python bindings' tests: pytest over tests/python, run by ctest (and so by scripts/test.sh
# and CI). python_maps_reference is the C++ side of the agreement test.
if(NOT TARGET fewgrasp_python)
  return()
endif()
add_executable(python_maps_reference maps_reference.cpp)
target_link_libraries(python_maps_reference PRIVATE fewgrasp fewgrasp_warnings)

execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE _no_pytest OUTPUT_QUIET ERROR_QUIET)
if(_no_pytest)
  message(WARNING "fewgrasp: ${Python3_EXECUTABLE} has no pytest: the Python binding tests are not registered "
                  "(install python3-pytest)")
  return()
endif()
add_test(NAME PythonBindings
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(PythonBindings PROPERTIES
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;FEWGRASP_SOURCE_DIR=${PROJECT_SOURCE_DIR};FEWGRASP_CLI=$<TARGET_FILE:fewgrasp_cli>;FEWGRASP_MAPS_REFERENCE=$<TARGET_FILE:python_maps_reference>"
  TIMEOUT 600)
