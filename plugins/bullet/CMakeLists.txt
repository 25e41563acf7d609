# Double precision through pkg-config (BulletConfig.cmake names libraries Debian lacks).
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET64 REQUIRED IMPORTED_TARGET bullet-float64)

add_library(varplan_bullet_backend STATIC bullet_backend.cpp bullet_kept_hull.cpp hull_shape.cpp)
target_include_directories(varplan_bullet_backend PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(varplan_bullet_backend PUBLIC varplan_core varplan_hull_reduction PRIVATE PkgConfig::BULLET64 varplan_mesh_loader varplan_mesh_slabs)
set_target_properties(varplan_bullet_backend PROPERTIES CXX_VISIBILITY_PRESET hidden)
varplan_add_plugin(bullet SOURCES bullet_plugin.cpp LIBRARIES varplan_bullet_backend)
