fewgrasp_add_test(test_learning SOURCES learning_test.cpp LIBRARIES fewgrasp_learning opencv::imgcodecs)
