# Tests mirror the source tree: tests/<area>/ for framework areas, tests/plugins/<kind>/<name>/
# for plugins. Every folder below with a CMakeLists.txt is added.
find_package(GTest REQUIRED)
include(GoogleTest)

# fewgrasp_add_test(NAME SOURCES ... [LIBRARIES ...] [PROPERTIES ...])
# One GoogleTest executable; its tests are discovered when ctest runs (not at build time,
# which would load torch for every build).
function(fewgrasp_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBRARIES;ENVIRONMENT" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE fewgrasp GTest::gtest GTest::gtest_main GTest::gmock
                        fewgrasp_warnings ${T_LIBRARIES})
  # tests/support: helpers shared by tests of several areas (flat_image.h, child_process.h,
  # tiny_dataset.h, training_workers.h).
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/support)
  target_compile_definitions(${name} PRIVATE
    FEWGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FEWGRASP_BINARY_DIR="${PROJECT_BINARY_DIR}"
    FEWGRASP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 120
                       PROPERTIES ENVIRONMENT "${T_ENVIRONMENT}")
endfunction()

# Test-double plugins (tests/plugin/fixtures) land here; any test may point a registry at them.
set(FEWGRASP_FIXTURE_DIR ${CMAKE_BINARY_DIR}/test-plugins)

file(GLOB_RECURSE _test_lists LIST_DIRECTORIES false ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
# npm packages of the browser tests (tests/serve/browser/node_modules) may carry CMake files of their own.
list(FILTER _test_lists EXCLUDE REGEX "/node_modules/")
list(SORT _test_lists)
foreach(_list IN LISTS _test_lists)
  get_filename_component(_dir ${_list} DIRECTORY)
  # Nested folders (fixtures) are added by their parent's CMakeLists.txt.
  get_filename_component(_parent ${_dir} DIRECTORY)
  if(NOT EXISTS ${_parent}/CMakeLists.txt OR _parent STREQUAL CMAKE_CURRENT_SOURCE_DIR)
    add_subdirectory(${_dir})
  endif()
endforeach()
