# libfewgrasp: every framework area except the CLI and the torch-based learning module.
# Sources are globbed per area, so adding a file to framework/src/<area>/ needs no edit here
# (re-run cmake). Areas are listed explicitly so a reader sees what the library holds.
set(FEWGRASP_CORE_AREAS
  core plugin pipeline policy decoder executor scene planning
  world dataset evaluation robot collision execution physics)
set(_core_sources)
foreach(area IN LISTS FEWGRASP_CORE_AREAS)
  file(GLOB _s CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${area}/*.cpp)
  list(APPEND _core_sources ${_s})
endforeach()

add_library(fewgrasp SHARED ${_core_sources})
add_library(fewgrasp::fewgrasp ALIAS fewgrasp)
target_include_directories(fewgrasp PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# tinyxml (urdfdom's own XML parser): robot_model.cpp checks a URDF's joints for cycles first.
target_link_libraries(fewgrasp
  PUBLIC Eigen3::Eigen opencv::core opencv::imgproc yaml-cpp spdlog::spdlog fmt::fmt
         fcl ompl::ompl urdfdom::urdfdom_all Boost::filesystem Boost::serialization Boost::system
  PRIVATE opencv::imgcodecs opencv::features2d mujoco::mujoco tinyxml ${CMAKE_DL_LIBS} Threads::Threads fewgrasp_warnings)
target_compile_definitions(fewgrasp PRIVATE
  FEWGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(fewgrasp PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

# libfewgrasp_learning: tensors, networks and training shared by the learned policies.
file(GLOB _learning_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/learning/*.cpp)
if(_learning_sources)
  add_library(fewgrasp_learning SHARED ${_learning_sources})
  add_library(fewgrasp::learning ALIAS fewgrasp_learning)
  target_link_libraries(fewgrasp_learning PUBLIC fewgrasp ${TORCH_LIBRARIES} PRIVATE fewgrasp_warnings)
  target_compile_options(fewgrasp_learning PUBLIC -Wno-unused-parameter)
  # Multi-process training (learning/distributed.h) uses c10d's Gloo backend, which libtorch
  # carries, but its header needs Gloo's own headers: Debian's libgloo-dev, or for an upstream
  # libtorch the gloo/ folder of the PyTorch source it was built from (FEWGRASP_GLOO_INCLUDE_DIR).
  # Without them fewgrasp still builds and trains in one process.
  find_path(FEWGRASP_GLOO_INCLUDE_DIR gloo/context.h HINTS ${TORCH_INCLUDE_DIRS})
  find_file(_c10d_gloo_header torch/csrc/distributed/c10d/ProcessGroupGloo.hpp HINTS ${TORCH_INCLUDE_DIRS})
  if(FEWGRASP_GLOO_INCLUDE_DIR AND _c10d_gloo_header)
    target_compile_definitions(fewgrasp_learning PRIVATE FEWGRASP_HAVE_GLOO USE_C10D_GLOO)
    target_include_directories(fewgrasp_learning PRIVATE ${FEWGRASP_GLOO_INCLUDE_DIR})
    message(STATUS "fewgrasp: multi-process training with c10d Gloo (${FEWGRASP_GLOO_INCLUDE_DIR}/gloo)")
  else()
    message(STATUS "fewgrasp: no Gloo headers found: training runs in one process only (install libgloo-dev)")
  endif()
  # NCCL (GPU to GPU sums) only against a CUDA libtorch whose c10d has it: libtorch's config then
  # sets TORCH_CUDA_LIBRARIES, and ProcessGroupNCCL.hpp needs nccl.h (CUDA libtorch or libnccl-dev).
  # Debian's CPU libtorch ships the header without the code, so it is not used there.
  find_file(_c10d_nccl_header torch/csrc/distributed/c10d/ProcessGroupNCCL.hpp HINTS ${TORCH_INCLUDE_DIRS})
  find_path(FEWGRASP_NCCL_INCLUDE_DIR nccl.h HINTS ${TORCH_INCLUDE_DIRS} ${CUDAToolkit_INCLUDE_DIRS} ${CUDA_INCLUDE_DIRS})
  if(TORCH_CUDA_LIBRARIES AND _c10d_nccl_header AND FEWGRASP_NCCL_INCLUDE_DIR AND FEWGRASP_GLOO_INCLUDE_DIR)
    target_compile_definitions(fewgrasp_learning PRIVATE FEWGRASP_HAVE_NCCL USE_C10D_NCCL)
    target_include_directories(fewgrasp_learning PRIVATE ${FEWGRASP_NCCL_INCLUDE_DIR})
    message(STATUS "fewgrasp: multi-process training on GPUs with c10d NCCL (${FEWGRASP_NCCL_INCLUDE_DIR}/nccl.h)")
  elseif(TORCH_CUDA_LIBRARIES)
    message(STATUS "fewgrasp: CUDA libtorch without NCCL headers (nccl.h) or Gloo's: several GPU workers sum through Gloo")
  endif()
endif()

# The `fewgrasp` program. Each subcommand is one file in src/cli/ that registers itself.
file(GLOB _cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(fewgrasp_cli ${_cli_sources})
set_target_properties(fewgrasp_cli PROPERTIES OUTPUT_NAME fewgrasp)
# jemalloc replaces glibc's malloc in the program (why and its settings: src/cli/malloc_conf.cpp).
target_link_libraries(fewgrasp_cli PRIVATE fewgrasp CLI11::CLI11 opencv::imgcodecs PkgConfig::jemalloc fewgrasp_warnings)
target_compile_definitions(fewgrasp_cli PRIVATE FEWGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(fewgrasp_cli PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# Installation and the CMake package for out-of-tree plugins: find_package(fewgrasp).
set_target_properties(fewgrasp PROPERTIES EXPORT_NAME fewgrasp)
install(TARGETS fewgrasp fewgrasp_warnings EXPORT fewgraspTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS fewgrasp_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The torch-based learning library is needed by the installed policy plugins; it is not part
# of the exported package (an out-of-tree plugin that trains links Torch itself). It needs no
# RPATH: the libfewgrasp it links is the one already loaded by the program.
# Built with its install RPATH ($ORIGIN: libfewgrasp lies beside it in both trees), so the
# install step copies it unchanged (CMake's RPATH rewrite stumbles on Torch's link line).
set_target_properties(fewgrasp_learning PROPERTIES BUILD_WITH_INSTALL_RPATH ON INSTALL_RPATH "$ORIGIN")
install(TARGETS fewgrasp_learning LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/fewgrasp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT fewgraspTargets NAMESPACE fewgrasp:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fewgrasp)
include(CMakePackageConfigHelpers)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/fewgraspConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/fewgraspConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fewgrasp)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/fewgraspConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/fewgraspConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/fewgraspConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/FewgraspCoreDependencies.cmake ${PROJECT_SOURCE_DIR}/cmake/FewgraspPlugin.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fewgrasp)

# fewgrasp-export-weights: a checkpoint's weights as a torch.save file (learning/weight_export.h).
add_executable(fewgrasp_export_weights tools/export_weights.cpp)
# Built with its install RPATH, as fewgrasp_learning is (bin/ and lib/ lie alike in both trees).
set_target_properties(fewgrasp_export_weights PROPERTIES OUTPUT_NAME fewgrasp-export-weights
  BUILD_WITH_INSTALL_RPATH ON INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
target_link_libraries(fewgrasp_export_weights PRIVATE fewgrasp_learning fewgrasp_warnings)
install(TARGETS fewgrasp_export_weights RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# libfewgrasp_serve and `fewgrasp serve`: the local web app (docs/serve.md) over Debian's
# cpp-httplib and nlohmann-json. Without them the program is built without the command.
pkg_check_modules(cpp_httplib QUIET IMPORTED_TARGET cpp-httplib)
find_package(nlohmann_json 3 QUIET)
if(cpp_httplib_FOUND AND nlohmann_json_FOUND)
  file(GLOB _serve_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/serve/*.cpp)
  add_library(fewgrasp_serve STATIC ${_serve_sources})
  target_link_libraries(fewgrasp_serve PUBLIC fewgrasp
    PRIVATE PkgConfig::cpp_httplib nlohmann_json::nlohmann_json opencv::imgcodecs Threads::Threads fewgrasp_warnings)
  target_link_libraries(fewgrasp_cli PRIVATE fewgrasp_serve)
  target_compile_definitions(fewgrasp_cli PRIVATE FEWGRASP_HAVE_SERVE)
  # The pages are copied beside the program's tree (share/fewgrasp/web), as they are installed,
  # so `fewgrasp serve` finds them the same way in both.
  add_custom_target(fewgrasp_web ALL
    COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/web ${CMAKE_BINARY_DIR}/share/fewgrasp/web
    COMMENT "Copying web/ to share/fewgrasp/web")
  add_dependencies(fewgrasp_cli fewgrasp_web)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/web/ DESTINATION ${CMAKE_INSTALL_DATADIR}/fewgrasp/web)
  message(STATUS "fewgrasp: `fewgrasp serve` built (cpp-httplib ${cpp_httplib_VERSION})")
else()
  message(STATUS "fewgrasp: no cpp-httplib or nlohmann-json: `fewgrasp serve` is left out (apt-get install libcpp-httplib-dev nlohmann-json3-dev)")
endif()
