# Internals of the IGML plugin, compiled in directly: network, labels, losses, MAML.
set(_igml ${PROJECT_SOURCE_DIR}/plugins/policy/igml)
fewgrasp_add_test(test_igml_core
  SOURCES igml_core_test.cpp ${_igml}/network.cpp ${_igml}/labels.cpp ${_igml}/loss.cpp ${_igml}/maml.cpp
  LIBRARIES fewgrasp_learning)
target_include_directories(test_igml_core PRIVATE ${_igml})

fewgrasp_add_test(test_igml_dihedral
  SOURCES dihedral_average_test.cpp ${_igml}/dihedral_average.cpp
  LIBRARIES fewgrasp_learning)
target_include_directories(test_igml_dihedral PRIVATE ${_igml})

# The whole plugin compiled once for the tests that drive IgmlPolicy itself.
add_library(test_igml_plugin OBJECT
  ${_igml}/network.cpp ${_igml}/labels.cpp ${_igml}/loss.cpp ${_igml}/maml.cpp ${_igml}/igml_policy.cpp
  ${_igml}/trainer.cpp ${_igml}/dihedral_average.cpp ${_igml}/appearance_match.cpp)
target_link_libraries(test_igml_plugin PUBLIC fewgrasp fewgrasp_learning PRIVATE fewgrasp_warnings)
target_include_directories(test_igml_plugin PUBLIC ${_igml})

# Appearance matching, and the policy using it.
fewgrasp_add_test(test_igml_appearance SOURCES appearance_match_test.cpp LIBRARIES test_igml_plugin)

# train() end to end on the tiny dataset.
fewgrasp_add_test(test_igml_training SOURCES igml_training_test.cpp LIBRARIES test_igml_plugin)
