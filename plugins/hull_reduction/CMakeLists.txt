# Coarse hulls for the 3D plugins: a static helper library, not a plugin.
add_library(varplan_hull_reduction STATIC hull_reduction.cpp)
target_include_directories(varplan_hull_reduction PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(varplan_hull_reduction PUBLIC Eigen3::Eigen)
set_target_properties(varplan_hull_reduction PROPERTIES CXX_VISIBILITY_PRESET hidden)
