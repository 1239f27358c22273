# One library registering igml_p and igml_pn (one implementation, two configurations).
# Its code is compiled once, as objects that the plugin, its tests (tests/plugins/policy/igml)
# and bench_igml all link, instead of each compiling the sources again.
add_library(igml_policy_objects OBJECT
  network.cpp labels.cpp loss.cpp maml.cpp igml_policy.cpp trainer.cpp step_prefetcher.cpp dihedral_average.cpp
  appearance_match.cpp)
target_link_libraries(igml_policy_objects PUBLIC fewgrasp::fewgrasp fewgrasp_learning PRIVATE fewgrasp_warnings)
target_include_directories(igml_policy_objects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# As the plugin module itself is built (fewgrasp_add_plugin); the entry point is exported explicitly.
set_target_properties(igml_policy_objects PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

fewgrasp_add_plugin(igml_policy
  SOURCES $<TARGET_OBJECTS:igml_policy_objects>
  LIBRARIES fewgrasp_learning)
