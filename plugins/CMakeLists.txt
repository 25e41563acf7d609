find_package(assimp REQUIRED)
add_subdirectory(mesh_loader)
add_subdirectory(hull_reduction)
add_subdirectory(mesh_slabs)
add_subdirectory(xml_document)
if(VARPLAN_BUILD_FUZZERS)  # the fuzz build needs only the readers the fuzz targets call
  add_subdirectory(planar_chain)
  add_subdirectory(urdf)
  return()
endif()
add_subdirectory(bullet)
add_subdirectory(fcl)
add_subdirectory(kinsol)
add_subdirectory(newton)
add_subdirectory(ompl)
add_subdirectory(planar_chain)
add_subdirectory(planar_polygon)
add_subdirectory(sbl)
add_subdirectory(shortcut)
add_subdirectory(spheres)
add_subdirectory(straight_line)
add_subdirectory(urdf)

# Every in-tree plugin, for targets that need them all built.
add_custom_target(varplan_plugins DEPENDS
  varplan_plugin_kinsol varplan_plugin_newton varplan_plugin_planar_chain varplan_plugin_planar_polygon
  varplan_plugin_sbl varplan_plugin_shortcut varplan_plugin_straight_line varplan_plugin_urdf
  varplan_plugin_fcl varplan_plugin_bullet varplan_plugin_ompl varplan_plugin_spheres)
