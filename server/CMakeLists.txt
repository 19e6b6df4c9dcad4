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
# Only the file that reports it: a new commit then recompiles one file, not the library.
set_source_files_properties(planner_service.cpp PROPERTIES COMPILE_DEFINITIONS M3PLAN_GIT_COMMIT="${M3PLAN_GIT_COMMIT}")
target_link_libraries(m3plan_service
  PUBLIC m3plan::core m3plan::proto
  PRIVATE m3plan::build_options m3plan::ompl yaml-cpp OpenSSL::Crypto spdlog::spdlog)

add_executable(m3plan-server m3plan_server.cpp)
target_link_libraries(m3plan-server PRIVATE m3plan::service m3plan::build_options CLI11::CLI11
  gRPC::grpc++_reflection)
install(TARGETS m3plan-server RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
