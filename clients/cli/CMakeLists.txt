# `m3plan`: the command line — offline tools on problem files, and the planning server's client
# (or the same service in process with --local). The client side (PlannerClient, scene upload,
# reports) is a library the benchmark harness uses too.
add_library(m3plan_client STATIC
  planner_client.cpp
  plan_report.cpp
  scene_upload.cpp)
add_library(m3plan::client ALIAS m3plan_client)
target_include_directories(m3plan_client PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(m3plan_client PUBLIC m3plan::service m3plan::core PRIVATE m3plan::build_options yaml-cpp)

add_executable(m3plan
  m3plan.cpp
  offline_commands.cpp
  robot_check.cpp)
target_link_libraries(m3plan PRIVATE m3plan::client m3plan::build_options CLI11::CLI11)
install(TARGETS m3plan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
