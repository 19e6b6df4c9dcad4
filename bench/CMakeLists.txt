# m3plan-bench: in-process benchmark harness (links core; prints one JSON object per run).
add_executable(m3plan-bench
  m3plan_bench.cpp
  ik_benchmark.cpp
  collision_benchmark.cpp
  plan_benchmark.cpp
  robot_load_benchmark.cpp
  tables_benchmark.cpp
  scaling_benchmark.cpp
  timing_statistics.cpp
)
# The tables record the commit with every run (m3plan_build_commit.hpp, see the top-level
# CMakeLists; only tables_benchmark.cpp includes it).
target_include_directories(m3plan-bench PRIVATE ${M3PLAN_BUILD_COMMIT_DIR})
add_dependencies(m3plan-bench m3plan_build_commit)
target_link_libraries(m3plan-bench PRIVATE m3plan::core m3plan_test_meshes m3plan::build_options CLI11::CLI11 nlohmann_json::nlohmann_json)
if(M3PLAN_BUILD_SERVER)
  # resolve and serve: the planning service in process and over gRPC.
  target_sources(m3plan-bench PRIVATE service_benchmark.cpp tables_remote.cpp)
  target_link_libraries(m3plan-bench PRIVATE m3plan::client)
  target_compile_definitions(m3plan-bench PRIVATE M3PLAN_BENCH_SERVICE)
endif()
