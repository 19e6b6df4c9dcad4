# Plugin tests: the loader against deliberately faulty libraries, the conformance suites on every
# built-in and the template, metric swapping, and the template built out of tree against an
# install of this build.
include(GoogleTest)

set(faulty_dir ${CMAKE_CURRENT_BINARY_DIR}/faulty)
add_custom_target(m3plan_test_plugins)
foreach(name wrong_abi no_entry failing_factory misbehaving_metric duplicate_name)
  m3plan_add_plugin(m3plan_test_${name} SOURCES faulty/${name}_plugin.cpp OUTPUT_DIRECTORY ${faulty_dir})
  target_link_libraries(m3plan_test_${name} PRIVATE m3plan::build_options)
  add_dependencies(m3plan_test_plugins m3plan_test_${name})
endforeach()
# File names the loader test refers to.
set_target_properties(m3plan_test_misbehaving_metric PROPERTIES OUTPUT_NAME m3plan_test_misbehaving)

add_executable(m3plan_plugin_tests plugin_loader_test.cpp conformance_test.cpp metric_swap_test.cpp)
target_link_libraries(m3plan_plugin_tests PRIVATE m3plan::core m3plan::build_options GTest::gmock GTest::gtest
                                                  GTest::gtest_main)
target_include_directories(m3plan_plugin_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit)
target_compile_definitions(m3plan_plugin_tests PRIVATE
  M3PLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  M3PLAN_FAULTY_PLUGIN_DIR="${faulty_dir}"
  M3PLAN_TEMPLATE_PLUGIN_DIR="$<TARGET_FILE_DIR:m3plan_metric_joint_limit_margin>")
add_dependencies(m3plan_plugin_tests m3plan_plugins m3plan_test_plugins m3plan_metric_joint_limit_margin)
gtest_discover_tests(m3plan_plugin_tests DISCOVERY_TIMEOUT 60)

# cmake --install, then the template configured and built on its own with find_package(m3plan),
# then loaded by the installed m3plan.
if(M3PLAN_BUILD_TOOLS)
  add_test(NAME PluginTemplate.BuildsOutOfTreeAgainstTheInstall
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/template_out_of_tree.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR}/plugins/template ${CMAKE_CURRENT_BINARY_DIR}/template-check)
  set_tests_properties(PluginTemplate.BuildsOutOfTreeAgainstTheInstall PROPERTIES TIMEOUT 600)
endif()
