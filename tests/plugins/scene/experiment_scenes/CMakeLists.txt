fewgrasp_add_test(test_experiment_scenes
  SOURCES experiment_scenes_test.cpp ${PROJECT_SOURCE_DIR}/plugins/scene/experiment_scenes/experiment_scenes.cpp)
target_include_directories(test_experiment_scenes PRIVATE ${PROJECT_SOURCE_DIR}/plugins/scene/experiment_scenes)
