# A seed-planner plugin built outside the varplan tree, against the installed package:
#   cmake -S . -B build -Dvarplan_DIR=<prefix>/lib/cmake/varplan && cmake --build build
#   VARPLAN_PLUGIN_PATH=$PWD/build varplan plugins
cmake_minimum_required(VERSION 3.22)
project(varplan_via_point_plugin LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(varplan REQUIRED)
varplan_add_plugin(via_point SOURCES via_point_planner.cpp)
