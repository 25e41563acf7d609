# OMPL's exported library list names Boost .so files that exist only with their -dev
# packages (../shared/notes/dependencies.md): link libompl.so alone, Boost headers only.
find_package(ompl 1.5 REQUIRED)
find_package(Boost REQUIRED)
find_library(OMPL_SO ompl PATHS ${OMPL_LIBRARY_DIR} NO_DEFAULT_PATH REQUIRED)

add_library(varplan_ompl_planner STATIC ompl_planner.cpp run_seeds.cpp)
target_include_directories(varplan_ompl_planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(varplan_ompl_planner SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS} ${Boost_INCLUDE_DIRS})
target_link_libraries(varplan_ompl_planner PUBLIC varplan_core PRIVATE ${OMPL_SO})
set_target_properties(varplan_ompl_planner PROPERTIES CXX_VISIBILITY_PRESET hidden)
varplan_add_plugin(ompl SOURCES ompl_plugin.cpp LIBRARIES varplan_ompl_planner)
