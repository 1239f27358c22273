# The `fewgrasp` Python package: the extension module _fewgrasp (pybind11) and fewgrasp/*.py.
# In the build tree it lands in build/python/fewgrasp (PYTHONPATH=build/python); installed, in
# FEWGRASP_PYTHON_INSTALL_DIR. Guide: docs/python.md.
file(GLOB _python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no link-time optimisation (minutes of serial LTRANS jobs on every change) and no strip.
pybind11_add_module(fewgrasp_python MODULE NO_EXTRAS ${_python_sources})
target_link_libraries(fewgrasp_python PRIVATE fewgrasp::fewgrasp opencv::imgcodecs fewgrasp_warnings)
# pybind11's casts trip -Wshadow and friends in its own headers; they are included as system headers.
target_compile_options(fewgrasp_python PRIVATE -Wno-shadow)

set(FEWGRASP_PYTHON_BUILD_DIR ${CMAKE_BINARY_DIR}/python/fewgrasp)
set(FEWGRASP_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where `fewgrasp` is installed, relative to the prefix (Debian's python3 reads lib/python3/dist-packages)")
# Installed beside the other packages, the module finds libfewgrasp in the prefix's libdir.
file(RELATIVE_PATH _to_libdir ${CMAKE_INSTALL_PREFIX}/${FEWGRASP_PYTHON_INSTALL_DIR}/fewgrasp
     ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR})
set_target_properties(fewgrasp_python PROPERTIES
  OUTPUT_NAME _fewgrasp
  LIBRARY_OUTPUT_DIRECTORY ${FEWGRASP_PYTHON_BUILD_DIR}
  INSTALL_RPATH "$ORIGIN/${_to_libdir}")

# The pure-Python part is copied next to the module at build time, so build/python is a
# complete package.
file(GLOB _python_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fewgrasp/*.py)
foreach(_f IN LISTS _python_files)
  get_filename_component(_name ${_f} NAME)
  add_custom_command(TARGET fewgrasp_python POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${_f} ${FEWGRASP_PYTHON_BUILD_DIR}/${_name})
endforeach()

install(TARGETS fewgrasp_python LIBRARY DESTINATION ${FEWGRASP_PYTHON_INSTALL_DIR}/fewgrasp)
install(FILES ${_python_files} DESTINATION ${FEWGRASP_PYTHON_INSTALL_DIR}/fewgrasp)
