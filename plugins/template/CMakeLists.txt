# A minimal m3plan metric plugin, built out of tree against an installed m3plan:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<m3plan prefix> && cmake --build build
#   M3PLAN_PLUGIN_PATH=$PWD/build m3plan plugins
cmake_minimum_required(VERSION 3.25)
project(m3plan_joint_limit_margin_plugin VERSION 0.1.0 LANGUAGES CXX)

if(NOT TARGET m3plan::core)  # inside m3plan's own build the target already exists
  find_package(m3plan 0.1 REQUIRED)
endif()

m3plan_add_plugin(m3plan_metric_joint_limit_margin SOURCES joint_limit_margin_metric.cpp)
