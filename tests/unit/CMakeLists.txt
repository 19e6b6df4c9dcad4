include(GoogleTest)

# One test executable per core module; test data comes from the source tree's configs/.
function(m3plan_unit_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE m3plan::core m3plan::build_options GTest::gmock GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE M3PLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_dependencies(${name} m3plan_plugins)  # the planning tests load the built-in plugins
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

m3plan_unit_test(m3plan_model_tests
  model/robot_model_loader_test.cpp
  model/robot_description_test.cpp
  model/robot_mesh_test.cpp
)
target_link_libraries(m3plan_model_tests PRIVATE m3plan_test_meshes)
m3plan_unit_test(m3plan_kinematics_tests
  kinematics/pose_test.cpp
  kinematics/forward_kinematics_test.cpp
  kinematics/jacobian_test.cpp
  kinematics/inverse_kinematics_test.cpp
  kinematics/arm_reach_test.cpp
  kinematics/closed_form_ik_test.cpp
  kinematics/concurrency_test.cpp
)
# Replaces the global operator new to count allocations: its own executable so no other test
# runs under the counting allocator.
m3plan_unit_test(m3plan_kinematics_allocation_tests kinematics/no_allocation_test.cpp)

m3plan_unit_test(m3plan_world_tests
  world/environment_test.cpp
  world/problem_test.cpp
)
target_link_libraries(m3plan_world_tests PRIVATE octomap)

m3plan_unit_test(m3plan_collision_tests collision/collision_test.cpp collision/mesh_collision_test.cpp)
target_link_libraries(m3plan_collision_tests PRIVATE fcl octomap m3plan_test_meshes)
target_include_directories(m3plan_collision_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src)  # fcl_geometry.hpp

m3plan_unit_test(m3plan_redundancy_tests
  redundancy/metric_test.cpp
  redundancy/resolver_test.cpp
  redundancy/dynamic_obstacle_test.cpp
  redundancy/path_postprocessing_test.cpp
  redundancy/wavefront_test.cpp
)
target_include_directories(m3plan_redundancy_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src)  # redundancy/wavefront.hpp
m3plan_unit_test(m3plan_planning_tests
  planning/asr_sampler_test.cpp
  planning/object_motion_planner_test.cpp
  planning/object_state_sampler_test.cpp
  planning/corridor_guide_test.cpp
  planning/finishing_gate_test.cpp
  planning/team_following_test.cpp
  planning/plan_quality_test.cpp
  planning/partial_shortcuts_test.cpp
  planning/virtual_structure_test.cpp
  planning/deferred_release_test.cpp
  planning/ground_reachability_test.cpp
)
# The object state space is internal to core (OMPL stays out of its public headers).
target_include_directories(m3plan_planning_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
target_link_libraries(m3plan_planning_tests PRIVATE m3plan::ompl)
m3plan_unit_test(m3plan_trajectory_tests
  trajectory/time_optimal_parameterization_test.cpp
  trajectory/team_trajectory_test.cpp
)
m3plan_unit_test(m3plan_baseline_tests
  baselines/closed_chain_constraint_test.cpp
  baselines/constrained_composite_planner_test.cpp
)
target_link_libraries(m3plan_baseline_tests PRIVATE m3plan::ompl)
