add_library(varplan_spheres_backend STATIC
  obstacle_shape.cpp sphere_cache.cpp sphere_cover.cpp sphere_distance.cpp sphere_file.cpp
  sphere_tree.cpp spheres_backend.cpp triangle_geometry.cpp voxel_grid.cpp)
target_include_directories(varplan_spheres_backend PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(varplan_spheres_backend PUBLIC varplan_core PRIVATE varplan_mesh_loader varplan_xml_document)
set_target_properties(varplan_spheres_backend PROPERTIES CXX_VISIBILITY_PRESET hidden)
varplan_add_plugin(spheres SOURCES spheres_plugin.cpp LIBRARIES varplan_spheres_backend)
# GCC 12 at -O1 with ThreadSanitizer calls the moves of this file's nested std::variant (a
# Polytope's vectors) maybe uninitialized: a false positive, absent from the release and ASan
# builds of the same code.
if(VARPLAN_SANITIZE_THREAD AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(spheres_backend.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
