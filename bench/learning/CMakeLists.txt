# IGML speed: 5-shot adaptation and prediction of the compact model, ResNet-50-40 forward and
# adaptation step, one meta-training step. Run: build/bin/bench_igml (Release).
# The plugin's code comes from its objects (plugins/policy/igml/CMakeLists.txt).
add_executable(bench_igml igml_bench.cpp
               # The allocator the fewgrasp program runs with (why: that file): without it a
               # fresh input costs a forward pass several times more here, the program's does not.
               ${PROJECT_SOURCE_DIR}/framework/src/cli/malloc_conf.cpp)
target_link_libraries(bench_igml PRIVATE igml_policy_objects benchmark::benchmark PkgConfig::jemalloc fewgrasp_warnings)
