# `m3plan`: the command line — offline tools on problem files, and the planning server's client
# (or the same service in process with --local).
add_executable(m3plan
  m3plan.cpp
  offline_commands.cpp
  planner_client.cpp
  plan_report.cpp
  scene_upload.cpp)
target_link_libraries(m3plan PRIVATE m3plan::service m3plan::core m3plan::build_options CLI11::CLI11 yaml-cpp)
install(TARGETS m3plan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
