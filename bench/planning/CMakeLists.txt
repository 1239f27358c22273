# UR5 kinematics and collision speed (targets: IK >= 200k solves/s, full-robot collision
# checks >= 50k/s on one core). Planning times come from `fewgrasp plan --benchmark N`.
# Run: build/bin/bench_planning (Release).
add_executable(bench_planning planning_bench.cpp)
target_link_libraries(bench_planning PRIVATE fewgrasp benchmark::benchmark fewgrasp_warnings)
