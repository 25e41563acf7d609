# Concave meshes as the hulls of slabs, for the 3D plugins' hull models: a static helper
# library, not a plugin. Each backend measures hull volumes with its own hull algorithm.
add_library(varplan_mesh_slabs STATIC mesh_slabs.cpp slab_cache.cpp)
target_include_directories(varplan_mesh_slabs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(varplan_mesh_slabs PUBLIC Eigen3::Eigen varplan_mesh_loader)
set_target_properties(varplan_mesh_slabs PROPERTIES CXX_VISIBILITY_PRESET hidden)
