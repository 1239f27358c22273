fewgrasp_add_test(test_core SOURCES
  camera_test.cpp random_test.cpp grasp_test.cpp atomic_file_test.cpp csv_test.cpp staged_folder_test.cpp
  input_file_test.cpp
  LIBRARIES opencv::imgcodecs)
