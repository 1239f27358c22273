fewgrasp_add_test(test_dataset SOURCES
  dataset_test.cpp check_test.cpp augmentation_test.cpp camera_jitter_test.cpp import_test.cpp test_dataset_fixture.cpp
  LIBRARIES opencv::imgcodecs)
