# MuJoCo grasp trials per second on one core (target: 50): a cached scene model, and arranged
# N / C / D scenes with the model compiled for each scene as an executor's next grasp needs.
# Run: build/bin/bench_physics (Release).
add_executable(bench_physics physics_bench.cpp)
target_link_libraries(bench_physics PRIVATE fewgrasp benchmark::benchmark fewgrasp_warnings)
