add_library(varplan_core SHARED
  src/backend_comparison.cpp
  src/boundary_value_problem.cpp
  src/bounding_box.cpp
  src/closest_pair_search.cpp
  src/collision_backend.cpp
  src/errors.cpp
  src/finite_difference_equations.cpp
  src/geometry.cpp
  src/path_checker.cpp
  src/path_utils.cpp
  src/moveit_import.cpp
  src/multi_start.cpp
  src/parameters.cpp
  src/part_backend.cpp
  src/planar_extrusion.cpp
  src/planar_geometry.cpp
  src/planner.cpp
  src/plugin_parameters.cpp
  src/plugin_registry.cpp
  src/problem_loader.cpp
  src/relaxation.cpp
  src/robot_model.cpp
  src/seed_planner.cpp
  src/source_locator.cpp
  src/termination.cpp
  src/variational.cpp
  src/world_loader.cpp
  src/yaml_fields.cpp
)
add_library(varplan::core ALIAS varplan_core)
target_include_directories(varplan_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
find_package(Threads REQUIRED)
target_link_libraries(varplan_core PUBLIC Eigen3::Eigen yaml-cpp PRIVATE ${CMAKE_DL_LIBS} Threads::Threads)
set_target_properties(varplan_core PROPERTIES
  OUTPUT_NAME varplan_core
  EXPORT_NAME core
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})

install(TARGETS varplan_core EXPORT varplanTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/varplan DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
