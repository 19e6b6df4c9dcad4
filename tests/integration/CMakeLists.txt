# Integration tests: a real m3plan-server process on a free loopback port, called over gRPC, and
include(GoogleTest)
# the m3plan CLI against it.
add_executable(m3plan_server_tests server_test.cpp)
target_link_libraries(m3plan_server_tests PRIVATE m3plan::proto m3plan::build_options Eigen3::Eigen GTest::gmock GTest::gtest
  GTest::gtest_main)
target_compile_definitions(m3plan_server_tests PRIVATE
  M3PLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" M3PLAN_SERVER_BIN="$<TARGET_FILE:m3plan-server>")
add_dependencies(m3plan_server_tests m3plan-server m3plan_plugins)
gtest_discover_tests(m3plan_server_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# Deployment through the CLI's client: replicas behind its round_robin + retry channel (one
# killed mid-run, one lacking an upload); TLS, mutual TLS and bearer tokens; dropped connections.
add_executable(m3plan_deployment_tests replicas_test.cpp security_test.cpp fault_test.cpp)
target_link_libraries(m3plan_deployment_tests PRIVATE m3plan::client m3plan::build_options GTest::gmock GTest::gtest
  GTest::gtest_main)
target_compile_definitions(m3plan_deployment_tests PRIVATE
  M3PLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" M3PLAN_SERVER_BIN="$<TARGET_FILE:m3plan-server>")
add_dependencies(m3plan_deployment_tests m3plan-server m3plan_plugins)
gtest_discover_tests(m3plan_deployment_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The CLI's exit codes and the plan file it writes, against a running server.
add_test(NAME cli_against_server
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:m3plan-server> $<TARGET_FILE:m3plan>
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_test)
set_tests_properties(cli_against_server PROPERTIES TIMEOUT 300)
