fewgrasp_add_test(test_learning SOURCES learning_test.cpp device_test.cpp weight_export_test.cpp provenance_test.cpp distributed_test.cpp
  LIBRARIES fewgrasp_learning opencv::imgcodecs)
