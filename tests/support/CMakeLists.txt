# Mesh files and mesh robots made from primitives: the tests' meshes, the benchmark's large mesh
# robot and the generator of the shipped configs/robots/ur5_omni_mesh package.
add_library(m3plan_test_meshes STATIC mesh_files.cpp mesh_robot.cpp)
target_include_directories(m3plan_test_meshes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(m3plan_test_meshes PUBLIC m3plan::core PRIVATE m3plan::build_options tinyxml2::tinyxml2)

add_executable(m3plan-make-mesh-robot make_mesh_robot.cpp)
target_link_libraries(m3plan-make-mesh-robot PRIVATE m3plan_test_meshes m3plan::build_options)
