# The Debian packages libfewgrasp needs (installed by scripts/setup.sh); also used by the
# installed fewgraspConfig.cmake. Each find is REQUIRED: a missing one
# should stop configuration with CMake's message naming the package, not fail later.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# OpenCV: only the component packages are installed (libopencv-dev would pull VTK and Qt),
# and those ship no CMake config, so the libraries are imported by hand.
find_path(FEWGRASP_OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(_cv core imgproc imgcodecs features2d)
  find_library(FEWGRASP_OPENCV_${_cv}_LIBRARY opencv_${_cv} REQUIRED)
  if(NOT TARGET opencv::${_cv})
    add_library(opencv::${_cv} SHARED IMPORTED)
    set_target_properties(opencv::${_cv} PROPERTIES
      IMPORTED_LOCATION ${FEWGRASP_OPENCV_${_cv}_LIBRARY}
      INTERFACE_INCLUDE_DIRECTORIES ${FEWGRASP_OPENCV_INCLUDE_DIR})
  endif()
endforeach()

# Planning stack.
find_package(fcl REQUIRED)
find_package(ompl REQUIRED)
find_package(urdfdom REQUIRED)
find_package(Boost REQUIRED COMPONENTS serialization filesystem system)


# OMPL and urdfdom export variables, not targets; wrap them so targets can link by name.
if(NOT TARGET ompl::ompl)
  add_library(ompl::ompl INTERFACE IMPORTED)
  set_target_properties(ompl::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES}")
endif()
if(NOT TARGET urdfdom::urdfdom_all)
  add_library(urdfdom::urdfdom_all INTERFACE IMPORTED)
  set_target_properties(urdfdom::urdfdom_all PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${urdfdom_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${urdfdom_LIBRARIES}")
endif()
