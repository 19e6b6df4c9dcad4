# m3plan-bench: in-process benchmark harness (links core; prints one JSON object per run).
add_executable(m3plan-bench
  m3plan_bench.cpp
  ik_benchmark.cpp
  collision_benchmark.cpp
  plan_benchmark.cpp
  timing_statistics.cpp
)
target_link_libraries(m3plan-bench PRIVATE m3plan::core m3plan::build_options CLI11::CLI11 nlohmann_json::nlohmann_json)
