# varplan_add_plugin(NAME SOURCES... [LIBRARIES ...])
# Builds a varplan plugin: a shared library named varplan_plugin_<NAME>.so with
# hidden symbols (only the entry points marked VARPLAN_PLUGIN_EXPORT are
# visible), placed where the plugin loader looks for it.
function(varplan_add_plugin name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  set(target varplan_plugin_${name})
  add_library(${target} MODULE ${ARG_SOURCES})
  if(TARGET varplan::core)
    target_link_libraries(${target} PRIVATE varplan::core ${ARG_LIBRARIES})
  else()
    target_link_libraries(${target} PRIVATE varplan_core ${ARG_LIBRARIES})
  endif()
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  if(DEFINED VARPLAN_PLUGIN_OUTPUT_DIR)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${VARPLAN_PLUGIN_OUTPUT_DIR})
  endif()
  if(DEFINED VARPLAN_PLUGIN_SUBDIR)
    install(TARGETS ${target} LIBRARY DESTINATION ${VARPLAN_PLUGIN_SUBDIR})
  endif()
  # In varplan's own build: a manifest beside the library, so the registry loads the library
  # only when a problem selects one of its plugins. Without one it is loaded at start.
  if(DEFINED VARPLAN_PLUGIN_MANIFEST_TOOL)
    add_dependencies(${target} ${VARPLAN_PLUGIN_MANIFEST_TOOL})
    add_custom_command(TARGET ${target} POST_BUILD
      COMMAND $<TARGET_FILE:${VARPLAN_PLUGIN_MANIFEST_TOOL}> $<TARGET_FILE:${target}>
      COMMENT "Writing the manifest of ${target}" VERBATIM)
    if(DEFINED VARPLAN_PLUGIN_SUBDIR)
      install(FILES $<TARGET_FILE_DIR:${target}>/${target}.manifest DESTINATION ${VARPLAN_PLUGIN_SUBDIR})
    endif()
  endif()
endfunction()
