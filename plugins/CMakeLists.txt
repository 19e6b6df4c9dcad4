# The built-in plugins, each its own library in <build>/lib/m3plan/plugins (installed to
# <libdir>/m3plan/plugins), and the plugin ABI headers. The template builds here too (into its
# own directory, not loaded by default) so that the conformance suite checks it.
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

set(m3plan_builtin_plugins
  metric:dexterity_formation_obstacle
  metric:manipulability
  metric:dexterity_clearance
  sampler:semi_coupled
  sampler:decoupled
  sampler:centralized
  sampler:virtual_structure)
add_custom_target(m3plan_plugins)
foreach(entry IN LISTS m3plan_builtin_plugins)
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 kind)
  list(GET parts 1 name)
  set(target m3plan_${kind}_${name})
  m3plan_add_plugin(${target}
    SOURCES ${kind}s/${name}/${name}_${kind}.cpp
    OUTPUT_DIRECTORY ${M3PLAN_BUILD_PLUGINDIR})
  target_link_libraries(${target} PRIVATE m3plan::build_options)
  # Installed in <libdir>/m3plan/plugins: libm3plan_core is two levels up.
  set_target_properties(${target} PROPERTIES INSTALL_RPATH "$ORIGIN/../..")
  install(TARGETS ${target} LIBRARY DESTINATION ${M3PLAN_INSTALL_PLUGINDIR})
  add_dependencies(m3plan_plugins ${target})
endforeach()

add_subdirectory(template ${PROJECT_BINARY_DIR}/plugins/template)
target_link_libraries(m3plan_metric_joint_limit_margin PRIVATE m3plan::build_options)
install(DIRECTORY template/ DESTINATION ${CMAKE_INSTALL_DATADIR}/m3plan/plugin-template)
