add_library(varplan_core SHARED
  src/kit/broad_phase/self_pair_tree.cpp
  src/kit/loading/input_file.cpp
  src/kit/loading/mesh_uri.cpp
  src/kit/loading/source_locator.cpp
  src/kit/loading/yaml_fields.cpp
  src/kit/parallel/worker_pool.cpp
  src/kit/planar/planar_geometry.cpp
  src/kit/solver/finite_difference_equations.cpp
  src/kit/solver/relaxation.cpp
  src/kit/spatial/bounding_box.cpp
  src/kit/spatial/closest_pair_search.cpp
  src/kit/spatial/penetration_depth.cpp
  src/kit/spatial/part_backend.cpp
  src/kit/spatial/planar_extrusion.cpp
  src/kit/trajectory/blended_path.cpp
  src/kit/trajectory/time_parametrization.cpp
  src/kit/trajectory/trajectory_sampling.cpp
  src/pipeline/mesh_refinement.cpp
  src/pipeline/method.cpp
  src/pipeline/multi_start.cpp
  src/pipeline/derived_settings.cpp
  src/pipeline/goal_slide.cpp
  src/pipeline/inverse_kinematics.cpp
  src/pipeline/motion_sections.cpp
  src/pipeline/optimize_stage.cpp
  src/pipeline/pipeline_internal.cpp
  src/pipeline/pose_goal_stage.cpp
  src/pipeline/plan_status.cpp
  src/pipeline/planner.cpp
  src/pipeline/plugin_parameters.cpp
  src/pipeline/problem_loader.cpp
  src/pipeline/scene.cpp
  src/pipeline/trajectory_stage.cpp
  src/pipeline/units.cpp
  src/pipeline/variational.cpp
  src/pipeline/world_loader.cpp
  src/plugin/boundary_value_problem.cpp
  src/plugin/collision_backend.cpp
  src/plugin/query_context.cpp
  src/plugin/errors.cpp
  src/plugin/geometry.cpp
  src/plugin/parameters.cpp
  src/plugin/path_checker.cpp
  src/plugin/path_shortener.cpp
  src/plugin/path_utils.cpp
  src/plugin/plugin_catalogue.cpp
  src/plugin/plugin_manifest.cpp
  src/plugin/plugin_registry.cpp
  src/plugin/robot_model.cpp
  src/plugin/seed_planner.cpp
  src/plugin/termination.cpp
)
add_library(varplan::core ALIAS varplan_core)
target_include_directories(varplan_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
find_package(Threads REQUIRED)
target_link_libraries(varplan_core PUBLIC Eigen3::Eigen yaml-cpp PRIVATE ${CMAKE_DL_LIBS} Threads::Threads)
if(VARPLAN_SANITIZE)
  # Whatever links this sanitized core (an out-of-tree plugin too) must allocate Eigen storage
  # as it does: see the top-level CMakeLists.txt.
  target_compile_definitions(varplan_core PUBLIC EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()
set_target_properties(varplan_core PROPERTIES
  OUTPUT_NAME varplan_core
  EXPORT_NAME core
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})

install(TARGETS varplan_core EXPORT varplanTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/varplan DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
