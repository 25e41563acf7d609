# Mesh reading for the 3D plugins: a static helper library, not a plugin.
add_library(varplan_mesh_loader STATIC mesh_loader.cpp mesh_cache.cpp cache_file.cpp)
target_include_directories(varplan_mesh_loader PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(varplan_mesh_loader PUBLIC Eigen3::Eigen PRIVATE varplan_core assimp::assimp)
set_target_properties(varplan_mesh_loader PROPERTIES CXX_VISIBILITY_PRESET hidden)
