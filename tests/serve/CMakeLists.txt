# `fewgrasp serve`: server-side unit tests, then the headless-Chromium tests (browser/).
if(NOT TARGET fewgrasp_serve)
  return()
endif()
# Imported targets are per folder: find the two again here.
pkg_check_modules(cpp_httplib REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(nlohmann_json 3 REQUIRED)
fewgrasp_add_test(test_serve SOURCES
  confined_paths_test.cpp image_upload_test.cpp web_server_test.cpp serve_command_test.cpp serve_fixture.cpp
  LIBRARIES fewgrasp_serve PkgConfig::cpp_httplib nlohmann_json::nlohmann_json opencv::imgcodecs)
add_dependencies(test_serve fewgrasp_cli)

# The browser tests drive the web app in Debian's chromium through puppeteer-core (npm ci in
# browser/, done by scripts/setup.sh). run_browser_test.sh exits 77 (skipped, with the reason)
# where node, chromium or puppeteer-core is absent. They share a tiny generated dataset.
set(_serve_dir ${CMAKE_BINARY_DIR}/test-serve)
add_test(NAME serve_browser_dataset
  COMMAND sh -c "rm -rf '${_serve_dir}/tiny' && '$<TARGET_FILE:fewgrasp_cli>' -q dataset generate '${PROJECT_SOURCE_DIR}/examples/datasets/tiny.yaml' --out '${_serve_dir}/tiny'")
set_tests_properties(serve_browser_dataset PROPERTIES FIXTURES_SETUP serve_tiny)
foreach(_t demonstrate inspect)
  add_test(NAME serve_browser_${_t}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/browser/run_browser_test.sh ${_t}
      $<TARGET_FILE:fewgrasp_cli> ${_serve_dir}/tiny ${_serve_dir}/${_t})
  set_tests_properties(serve_browser_${_t} PROPERTIES FIXTURES_REQUIRED serve_tiny SKIP_RETURN_CODE 77 TIMEOUT 600)
endforeach()
