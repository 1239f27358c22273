# Everything fewgrasp builds against: the core's packages, then the learning stack.
include(FewgraspCoreDependencies)

# Learning stack. Torch's config adds flags to CMAKE_CXX_FLAGS; keep them off non-torch targets.
set(_saved_cxx_flags "${CMAKE_CXX_FLAGS}")
find_package(Torch REQUIRED)
set(CMAKE_CXX_FLAGS "${_saved_cxx_flags}")

# jemalloc, linked into the `fewgrasp` program only, not into the exported package (see framework/src/cli/malloc_conf.cpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(jemalloc REQUIRED IMPORTED_TARGET jemalloc)
