add_executable(m3plan-scene m3plan_scene.cpp)
target_link_libraries(m3plan-scene PRIVATE m3plan::core m3plan::build_options CLI11::CLI11)
install(TARGETS m3plan-scene RUNTIME DESTINATION bin)
