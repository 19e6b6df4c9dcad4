# libm3plan_core: the planning library. One source folder per module, headers under
# include/m3plan/<module>/. Nothing here knows about gRPC. Shared, so that the host and every
# plugin (plugins/) use one copy of it: one vtable per interface, one implementation per part.
add_library(m3plan_core SHARED
  src/config/parameter_map.cpp
  src/math/pose.cpp
  src/model/robot_description.cpp
  src/model/robot_resources.cpp
  src/model/mesh_import.cpp
  src/model/srdf.cpp
  src/model/robot_model.cpp
  src/model/urdf_model_builder.cpp
  src/kinematics/kinematics_workspace.cpp
  src/kinematics/forward_kinematics.cpp
  src/kinematics/jacobian.cpp
  src/kinematics/inverse_kinematics.cpp
  src/kinematics/arm_reach.cpp
  src/kinematics/closed_form_ik.cpp
  src/world/obstacle_primitive.cpp
  src/world/octree_file_check.cpp
  src/world/environment.cpp
  src/world/problem.cpp
  src/collision/box_in_grid.cpp
  src/collision/distance_grid.cpp
  src/collision/dynamic_obstacle.cpp
  src/collision/fcl_geometry.cpp
  src/collision/collision_world.cpp
  src/collision/scene_collision_checker.cpp
  src/collision/state_check.cpp
  src/render/canvas.cpp
  src/render/metric_plot.cpp
  src/render/top_view.cpp
  src/redundancy/redundancy_metric.cpp
  src/redundancy/metric_factors.cpp
  src/redundancy/nominal_formation.cpp
  src/redundancy/grasp_tracking.cpp
  src/redundancy/redundancy_resolver.cpp
  src/redundancy/path_smoothing.cpp
  src/redundancy/path_refinement.cpp
  src/planning/planning_scene.cpp
  src/planning/deferred_release.cpp
  src/planning/base_candidate.cpp
  src/planning/mobile_base_region.cpp
  src/planning/asr_search.cpp
  src/planning/path_validation.cpp
  src/planning/plan_types.cpp
  src/planning/plan_quality.cpp
  src/trajectory/time_optimal_parameterization.cpp
  src/trajectory/team_trajectory.cpp
  src/planning/ompl_object_space.cpp
  src/planning/planner_registry.cpp
  src/planning/start_check.cpp
  src/planning/ground_reachability.cpp
  src/planning/partial_shortcuts.cpp
  src/planning/helper_crew.cpp
  src/planning/team_following.cpp
  src/planning/corridor_guide.cpp
  src/planning/object_motion_planner.cpp
  src/baselines/composite_layout.cpp
  src/baselines/closed_chain_constraint.cpp
  src/baselines/constrained_composite_planner.cpp
  src/baselines/seeded_atlas.cpp
  src/plugin_host/plugin_registry.cpp
  src/plugin_host/planning_setup.cpp
)
configure_file(version.hpp.in ${PROJECT_BINARY_DIR}/generated/m3plan/version.hpp @ONLY)
add_library(m3plan::core ALIAS m3plan_core)
target_include_directories(m3plan_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/plugins/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(m3plan_core
  PUBLIC Eigen3::Eigen
  PRIVATE m3plan::build_options yaml-cpp urdfdom::urdfdom_model console_bridge::console_bridge fcl octomap PkgConfig::CAIRO
          assimp::assimp tinyobjloader::tinyobjloader_double Qhull::qhull_r tinyxml2::tinyxml2
          m3plan::ompl NLopt::nlopt ${CMAKE_DL_LIBS})
# -fno-semantic-interposition: calls inside the library may be inlined as in a static build.
target_compile_options(m3plan_core PRIVATE -fno-semantic-interposition)
# A shared library links even with a missing definition; make that a link error instead (not in
# the fuzz build: clang links the sanitizer runtimes into executables only).
if(NOT M3PLAN_FUZZ)
  target_link_options(m3plan_core PRIVATE -Wl,--no-undefined)
endif()
# The library sits in <build>/lib, the built-in plugins in <build>/lib/m3plan/plugins: the same
# layout as an install, which is how builtinPluginDirectory() finds them in both.
set_target_properties(m3plan_core PROPERTIES
  EXPORT_NAME core
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

install(TARGETS m3plan_core EXPORT m3planTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_BINARY_DIR}/generated/m3plan/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/m3plan)
