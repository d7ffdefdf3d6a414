# The tidy-up team's plugin, a project of its own built against KnowTeam:
#   cmake -S plugin -B plugin/build -DKnowTeam_DIR=<KnowTeam's build folder>
#   cmake --build plugin/build
# KnowTeam's own build also builds it (into its lib/ folder), for its tests.
cmake_minimum_required(VERSION 3.22)
project(tidyup LANGUAGES CXX)
if(NOT COMMAND knowteam_add_plugin)
  find_package(KnowTeam REQUIRED)
endif()
knowteam_add_plugin(tidyup SOURCES TidyPlugin.cpp)
