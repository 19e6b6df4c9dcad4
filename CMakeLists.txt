cmake_minimum_required(VERSION 3.25)
project(m3plan VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Semi-coupled hierarchical motion planning for cooperative transportation by mobile manipulators")

option(M3PLAN_BUILD_TESTS "Build the GoogleTest suites" ON)
option(M3PLAN_BUILD_BENCH "Build the m3plan-bench harness" ON)
option(M3PLAN_BUILD_TOOLS "Build the command-line tools (m3plan, m3plan-mkenv)" ON)
option(M3PLAN_BUILD_SERVER "Build the gRPC planning server and its clients" ON)
option(M3PLAN_SANITIZE "Build m3plan's own targets with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(M3PLAN_TSAN "Build m3plan's own targets with ThreadSanitizer (scripts/tsan.sh)" OFF)
option(M3PLAN_FUZZ "Build the libFuzzer targets (tests/fuzz) with clang, m3plan's own code instrumented for coverage, ASan and UBSan (scripts/fuzz.sh)" OFF)
if(M3PLAN_SANITIZE AND M3PLAN_TSAN)
  message(FATAL_ERROR "M3PLAN_SANITIZE and M3PLAN_TSAN cannot be combined: ASan and TSan exclude each other")
endif()
if(M3PLAN_FUZZ AND (M3PLAN_SANITIZE OR M3PLAN_TSAN))
  message(FATAL_ERROR "M3PLAN_FUZZ brings its own sanitizers: do not combine it with M3PLAN_SANITIZE or M3PLAN_TSAN")
endif()
option(M3PLAN_WARNINGS_AS_ERRORS "Treat warnings in m3plan's own code as errors" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Before any add_subdirectory: clients/ registers tests too.
if(M3PLAN_BUILD_TESTS)
  enable_testing()
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(M3planBuildOptions)
include(M3planPlugin)

# The commit this tree builds, reported by the server and recorded by the bench's tables with
# every run: a header written at build time (a value taken at configure time went stale with
# every commit built without reconfiguring), rewritten only when the commit changed.
set(M3PLAN_BUILD_COMMIT_DIR ${PROJECT_BINARY_DIR}/generated)
add_custom_target(m3plan_build_commit ALL
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${M3PLAN_BUILD_COMMIT_DIR}/m3plan_build_commit.hpp
          -P ${PROJECT_SOURCE_DIR}/cmake/M3planBuildCommit.cmake
  BYPRODUCTS ${M3PLAN_BUILD_COMMIT_DIR}/m3plan_build_commit.hpp
  VERBATIM)
# Where the built-in plugins go, relative to the library directory (builtinPluginDirectory()).
set(M3PLAN_PLUGIN_SUBDIR m3plan/plugins)
set(M3PLAN_INSTALL_PLUGINDIR ${CMAKE_INSTALL_LIBDIR}/${M3PLAN_PLUGIN_SUBDIR})
set(M3PLAN_BUILD_PLUGINDIR ${PROJECT_BINARY_DIR}/lib/${M3PLAN_PLUGIN_SUBDIR})
# Executables find libm3plan_core when installed as well as in the build tree.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(console_bridge REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(octomap REQUIRED)
find_package(fcl REQUIRED)
# Robot meshes: assimp reads them (tinyobjloader OBJ files: assimp's OBJ reader clears a 16 MiB
# buffer per file), qhull (reentrant C API) makes their convex hulls, tinyxml2 reads SRDFs.
find_package(assimp CONFIG REQUIRED)
find_package(tinyobjloader CONFIG REQUIRED)
find_package(Qhull CONFIG REQUIRED)
find_package(tinyxml2 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
# Pictures (render/): Cairo, found through pkg-config (Debian ships no CMake config for it).
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(ompl REQUIRED)
find_package(NLopt REQUIRED)
# OMPL's CMake config sets variables but no imported target: wrap them once here.
add_library(m3plan_ompl INTERFACE)
add_library(m3plan::ompl ALIAS m3plan_ompl)
target_include_directories(m3plan_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(m3plan_ompl INTERFACE ${OMPL_LIBRARIES})

add_subdirectory(core)
add_subdirectory(plugins)

# find_package(m3plan) for out-of-tree plugins (plugins/template, docs/plugins.md).
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/m3planConfig.cmake.in ${PROJECT_BINARY_DIR}/m3planConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/m3plan
  PATH_VARS M3PLAN_INSTALL_PLUGINDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/m3planConfigVersion.cmake COMPATIBILITY SameMinorVersion)
# The shipped robots, scenes and configurations; the Docker image's config beside them
# (docker/Dockerfile, docs/deploy.md).
install(DIRECTORY configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/m3plan/configs)
install(FILES docker/server.yaml DESTINATION ${CMAKE_INSTALL_DATADIR}/m3plan/configs RENAME server-docker.yaml)
install(EXPORT m3planTargets NAMESPACE m3plan:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/m3plan)
install(FILES ${PROJECT_BINARY_DIR}/m3planConfig.cmake ${PROJECT_BINARY_DIR}/m3planConfigVersion.cmake
              cmake/M3planPlugin.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/m3plan)

if(M3PLAN_BUILD_BENCH OR M3PLAN_BUILD_TOOLS)
  find_package(CLI11 REQUIRED)
endif()
if(M3PLAN_BUILD_SERVER)
  # Debian's protobuf has no CMake config: CMake's FindProtobuf; gRPC has one.
  find_package(Protobuf REQUIRED)
  find_package(gRPC CONFIG REQUIRED)
  find_package(OpenSSL REQUIRED)
  find_package(spdlog REQUIRED)
  add_subdirectory(proto)
  add_subdirectory(server)
endif()
if(M3PLAN_BUILD_TOOLS)
  add_subdirectory(clients)
endif()

if(M3PLAN_BUILD_BENCH OR M3PLAN_BUILD_TESTS)
  add_subdirectory(tests/support)
endif()
if(M3PLAN_BUILD_BENCH)
  find_package(nlohmann_json 3 REQUIRED)
  add_subdirectory(bench)
endif()

if(M3PLAN_BUILD_TESTS)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
elseif(M3PLAN_FUZZ AND M3PLAN_BUILD_SERVER)
  add_subdirectory(tests/fuzz)
endif()
