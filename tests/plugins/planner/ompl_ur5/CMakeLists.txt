set(_src ${PROJECT_SOURCE_DIR}/plugins/planner/ompl_ur5)
fewgrasp_add_test(test_ompl_ur5 SOURCES ompl_ur5_test.cpp ${_src}/ompl_ur5_planner.cpp)
target_include_directories(test_ompl_ur5 PRIVATE ${_src})
# The registry test loads the built plugin library.
add_dependencies(test_ompl_ur5 ompl_ur5)
