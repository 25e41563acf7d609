find_package(nlohmann_json 3.2 REQUIRED)
find_package(CLI11 REQUIRED)

# The CLI's pieces as a library, so tests can exercise them without a process.
add_library(varplan_cli STATIC
  varplan/backend_comparison.cpp
  varplan/bench_command.cpp
  varplan/bench_pipelines.cpp
  varplan/bench_run.cpp
  varplan/bench_summary.cpp
  varplan/check_command.cpp
  varplan/cli_support.cpp
  varplan/commands.cpp
  varplan/compare_command.cpp
  varplan/goal_pose_command.cpp
  varplan/import_command.cpp
  varplan/moveit_import.cpp
  varplan/path_audit.cpp
  varplan/plan_document.cpp
  varplan/plan_command.cpp
  varplan/plugins_command.cpp
  varplan/progress_line.cpp
  varplan/result_json.cpp
  varplan/svg_writer.cpp
  varplan/view_command.cpp
  varplan/view_data.cpp
  varplan/view_page.cpp)
target_include_directories(varplan_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The viewer's files, share/varplan/viewer, as seen from the core library's folder (the same
# in the build tree, whose layout mirrors the prefix's).
file(RELATIVE_PATH viewer_from_libdir ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}
     ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/varplan/viewer)
target_compile_definitions(varplan_cli PRIVATE VARPLAN_VIEWER_FROM_LIBDIR="${viewer_from_libdir}")
target_link_libraries(varplan_cli PUBLIC varplan_core nlohmann_json::nlohmann_json CLI11::CLI11)

add_executable(varplan varplan/main.cpp)
target_link_libraries(varplan PRIVATE varplan_cli)
install(TARGETS varplan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Writes each plugin's manifest at build time (cmake/VarplanPlugin.cmake), so that the
# registry loads only the libraries a problem selects.
add_executable(varplan_plugin_manifest plugin_manifest/main.cpp)
target_link_libraries(varplan_plugin_manifest PRIVATE varplan_core)
