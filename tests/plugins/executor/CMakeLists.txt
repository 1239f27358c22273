# The executor plugins' classes are compiled into the test so it can drive them directly with
# test-double policies, decoders and planners over a hand-built synthetic world.
set(_ex ${PROJECT_SOURCE_DIR}/plugins/executor)
fewgrasp_add_test(test_executors
  SOURCES pick_test.cpp reorient_test.cpp ${_ex}/pick/pick_executor.cpp
          ${_ex}/upright_place/upright_place_executor.cpp ${_ex}/insertion/insertion_executor.cpp)
target_include_directories(test_executors PRIVATE ${_ex} ${PROJECT_SOURCE_DIR}/tests/execution)
