find_package(fcl 0.7 REQUIRED)
find_package(Qhull REQUIRED)

add_library(varplan_fcl_backend STATIC fcl_backend.cpp convex_hull.cpp fcl_kept_hull.cpp)
target_include_directories(varplan_fcl_backend PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(varplan_fcl_backend PUBLIC varplan_core varplan_hull_reduction PRIVATE fcl Qhull::qhull_r varplan_mesh_loader)
set_target_properties(varplan_fcl_backend PROPERTIES CXX_VISIBILITY_PRESET hidden)
varplan_add_plugin(fcl SOURCES fcl_plugin.cpp LIBRARIES varplan_fcl_backend)
