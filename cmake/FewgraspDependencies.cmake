# Everything fewgrasp builds against: the core's packages, then the learning stack.
include(FewgraspCoreDependencies)

# Learning stack. Torch's config adds flags to CMAKE_CXX_FLAGS; keep them off non-torch targets.
set(_saved_cxx_flags "${CMAKE_CXX_FLAGS}")
find_package(Torch REQUIRED)
set(CMAKE_CXX_FLAGS "${_saved_cxx_flags}")

# jemalloc, linked into the `fewgrasp` program only, not into the exported package (see framework/src/cli/malloc_conf.cpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(jemalloc REQUIRED IMPORTED_TARGET jemalloc)

# Physics stack: MuJoCo 2.2.2 (Debian's libmujoco-dev), linked privately into libfewgrasp by the
# physics area (framework/src/physics/). Its shipped CMake config lists a non-existent
# /usr/include/libqhull_r/ include path and fails at configure time, and there is no pkg-config
# file, so the library is imported by hand.
find_path(FEWGRASP_MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(FEWGRASP_MUJOCO_LIBRARY mujoco)
if(NOT FEWGRASP_MUJOCO_INCLUDE_DIR OR NOT FEWGRASP_MUJOCO_LIBRARY)
  message(FATAL_ERROR "fewgrasp: MuJoCo not found (mujoco/mujoco.h: ${FEWGRASP_MUJOCO_INCLUDE_DIR}, "
                      "libmujoco: ${FEWGRASP_MUJOCO_LIBRARY}); install the Debian package libmujoco-dev "
                      "(scripts/setup.sh --deps) or set FEWGRASP_MUJOCO_INCLUDE_DIR and FEWGRASP_MUJOCO_LIBRARY")
endif()
if(NOT TARGET mujoco::mujoco)
  add_library(mujoco::mujoco SHARED IMPORTED)
  set_target_properties(mujoco::mujoco PROPERTIES
    IMPORTED_LOCATION ${FEWGRASP_MUJOCO_LIBRARY}
    INTERFACE_INCLUDE_DIRECTORIES ${FEWGRASP_MUJOCO_INCLUDE_DIR})
endif()
