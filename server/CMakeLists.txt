# The planning server: service logic (libm3plan_service, shared by the CLI's --local mode and the
# tests) and the m3plan-server program.
add_library(m3plan_service STATIC
  access_control.cpp
  call_log.cpp
  content_id.cpp
  grpc_planner_service.cpp
  message_conversion.cpp
  model_store.cpp
  planner_service.cpp
  server_config.cpp)
add_library(m3plan::service ALIAS m3plan_service)
target_include_directories(m3plan_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The build's commit (m3plan_build_commit.hpp; only planner_service.cpp includes it).
target_include_directories(m3plan_service PRIVATE ${M3PLAN_BUILD_COMMIT_DIR})
add_dependencies(m3plan_service m3plan_build_commit)
target_link_libraries(m3plan_service
  PUBLIC m3plan::core m3plan::proto
  PRIVATE m3plan::build_options m3plan::ompl yaml-cpp OpenSSL::Crypto spdlog::spdlog)

add_executable(m3plan-server m3plan_server.cpp)
target_link_libraries(m3plan-server PRIVATE m3plan::service m3plan::build_options CLI11::CLI11
  gRPC::grpc++_reflection)
install(TARGETS m3plan-server RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
