# One library registering igml_p and igml_pn (one implementation, two configurations).
fewgrasp_add_plugin(igml_policy
  SOURCES network.cpp labels.cpp loss.cpp maml.cpp igml_policy.cpp trainer.cpp dihedral_average.cpp appearance_match.cpp
  LIBRARIES fewgrasp_learning)
