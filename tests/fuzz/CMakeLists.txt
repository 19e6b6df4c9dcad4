# Fuzz targets (libFuzzer's LLVMFuzzerTestOneInput). With M3PLAN_FUZZ (clang) they are libFuzzer
# programs (scripts/fuzz.sh); otherwise each gets a main that replays its committed corpus, run by
# CTest, so every seed and every past finding stays a regression test in every build.
set(M3PLAN_FUZZ_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

function(m3plan_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE m3plan::build_options ${ARGN})
  target_compile_definitions(${name} PRIVATE M3PLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_dependencies(${name} m3plan_plugins)
  if(M3PLAN_FUZZ)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(${name} PRIVATE fuzz_replay_main.cpp)
    add_test(NAME FuzzCorpus.${name} COMMAND ${name} ${M3PLAN_FUZZ_CORPUS}/${name})
  endif()
endfunction()

m3plan_fuzz_target(robot_description_fuzzer m3plan::core)
m3plan_fuzz_target(octree_fuzzer m3plan::core)
m3plan_fuzz_target(problem_fuzzer m3plan::core)
m3plan_fuzz_target(plan_request_fuzzer m3plan::service octomap)
m3plan_fuzz_target(resolve_request_fuzzer m3plan::service octomap)

# The seed corpora's generator (run by hand after a format change: see tests/fuzz/README.md).
if(NOT M3PLAN_FUZZ AND M3PLAN_BUILD_TOOLS)
  add_executable(m3plan-make-fuzz-seeds make_fuzz_seeds.cpp)
  target_link_libraries(m3plan-make-fuzz-seeds PRIVATE m3plan::client m3plan::build_options octomap yaml-cpp)
  target_compile_definitions(m3plan-make-fuzz-seeds PRIVATE M3PLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
