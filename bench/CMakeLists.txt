# Benchmarks mirror the source tree: bench/<area>/ with a CMakeLists.txt each, all added here.
# Speed targets are checked here (Google Benchmark), never in timed unit tests.
find_package(benchmark REQUIRED)
file(GLOB _bench_lists LIST_DIRECTORIES false ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
list(SORT _bench_lists)
foreach(_list IN LISTS _bench_lists)
  get_filename_component(_dir ${_list} DIRECTORY)
  add_subdirectory(${_dir})
endforeach()
