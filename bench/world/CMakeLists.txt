# Synthetic world speed: scenes per second at 448x448 on one core (target: 50), split into
# arrangement, rendering and a whole dataset example (arrange, render, label, write PNGs).
# Run: build/bin/bench_world (Release).
add_executable(bench_world world_bench.cpp)
target_link_libraries(bench_world PRIVATE fewgrasp benchmark::benchmark fewgrasp_warnings)
