# Internals of the IGML plugin, linked in from its objects (plugins/policy/igml/CMakeLists.txt):
# network, labels, losses, MAML; the dihedral views; appearance matching and the policy using
# it; train() end to end on the tiny dataset.
fewgrasp_add_test(test_igml_core SOURCES igml_core_test.cpp LIBRARIES igml_policy_objects)
fewgrasp_add_test(test_igml_dihedral SOURCES dihedral_average_test.cpp LIBRARIES igml_policy_objects)
fewgrasp_add_test(test_igml_appearance SOURCES appearance_match_test.cpp LIBRARIES igml_policy_objects)
fewgrasp_add_test(test_igml_training SOURCES igml_training_test.cpp LIBRARIES igml_policy_objects)
# Several worker processes of `fewgrasp train` on localhost (c10d Gloo): the program and the
# plugin must be built.
fewgrasp_add_test(test_igml_distributed SOURCES igml_distributed_test.cpp LIBRARIES igml_policy_objects)
add_dependencies(test_igml_distributed fewgrasp_cli igml_policy)
