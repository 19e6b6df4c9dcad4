# libm3plan_core: the planning library. One source folder per module, headers under
# include/m3plan/<module>/. Nothing here knows about gRPC or plugins.
add_library(m3plan_core
  src/math/pose.cpp
  src/model/robot_description.cpp
  src/model/robot_model.cpp
  src/model/urdf_model_builder.cpp
  src/kinematics/kinematics_workspace.cpp
  src/kinematics/forward_kinematics.cpp
  src/kinematics/jacobian.cpp
  src/kinematics/inverse_kinematics.cpp
  src/world/obstacle_primitive.cpp
  src/world/octree_file_check.cpp
  src/world/environment.cpp
  src/world/problem.cpp
  src/collision/distance_grid.cpp
  src/collision/fcl_geometry.cpp
  src/collision/collision_world.cpp
  src/collision/scene_collision_checker.cpp
  src/collision/state_check.cpp
  src/render/image.cpp
  src/render/top_view.cpp
  src/redundancy/nominal_formation.cpp
  src/redundancy/dexterity_formation_obstacle_metric.cpp
  src/redundancy/grasp_tracking.cpp
  src/redundancy/redundancy_resolver.cpp
  src/planning/planning_scene.cpp
  src/planning/base_candidate.cpp
  src/planning/mobile_base_region.cpp
  src/planning/asr_samplers.cpp
  src/planning/path_validation.cpp
  src/planning/plan_types.cpp
  src/planning/ompl_object_space.cpp
  src/planning/object_motion_planner.cpp
  src/planning/builtin_samplers.cpp
)
add_library(m3plan::core ALIAS m3plan_core)
target_include_directories(m3plan_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(m3plan_core
  PUBLIC Eigen3::Eigen
  PRIVATE m3plan::build_options yaml-cpp urdfdom::urdfdom_model console_bridge::console_bridge fcl octomap ZLIB::ZLIB m3plan::ompl NLopt::nlopt)
set_target_properties(m3plan_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
