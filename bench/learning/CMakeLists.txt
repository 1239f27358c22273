# IGML speed: 5-shot adaptation and prediction of the compact model, ResNet-50-40 forward and
# adaptation step, one meta-training step. Run: build/bin/bench_igml (Release).
set(_igml ${PROJECT_SOURCE_DIR}/plugins/policy/igml)
add_executable(bench_igml igml_bench.cpp ${_igml}/network.cpp ${_igml}/labels.cpp ${_igml}/loss.cpp ${_igml}/maml.cpp
               ${_igml}/dihedral_average.cpp ${_igml}/appearance_match.cpp ${_igml}/igml_policy.cpp ${_igml}/trainer.cpp
               # The allocator the fewgrasp program runs with (why: that file): without it a
               # fresh input costs a forward pass several times more here, the program's does not.
               ${PROJECT_SOURCE_DIR}/framework/src/cli/malloc_conf.cpp)
target_include_directories(bench_igml PRIVATE ${_igml})
target_link_libraries(bench_igml PRIVATE fewgrasp fewgrasp_learning benchmark::benchmark PkgConfig::jemalloc fewgrasp_warnings)
