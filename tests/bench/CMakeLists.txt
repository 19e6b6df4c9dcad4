# The benchmark harness's own checks (the benchmarks themselves are run by hand: docs/benchmarks.md).
add_test(NAME bench_tables_smoke
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tables_smoke_test.sh $<TARGET_FILE:m3plan-bench> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/tables_smoke $<$<TARGET_EXISTS:m3plan-server>:$<TARGET_FILE:m3plan-server>>)
