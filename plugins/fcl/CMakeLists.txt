find_package(fcl 0.7 REQUIRED)
find_package(Qhull REQUIRED)

add_library(varplan_fcl_backend STATIC fcl_backend.cpp convex_hull.cpp fcl_kept_hull.cpp)
target_include_directories(varplan_fcl_backend PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(varplan_fcl_backend PUBLIC varplan_core varplan_hull_reduction PRIVATE fcl Qhull::qhull_r varplan_mesh_loader varplan_mesh_slabs)
set_target_properties(varplan_fcl_backend PROPERTIES CXX_VISIBILITY_PRESET hidden)
# Debian's libfcl frees a BVHModel's arrays with free(), as Eigen's class operator delete does
# before C++17 (fcl 0.7 is not built as C++17); from C++17 on Eigen defines none and the global
# operator new[] allocates. fcl's inline
# template code compiled here (BVHModel::endModel reallocates its vertices) would then allocate
# with operator new[] what libfcl's ~BVHModel frees with free(): AddressSanitizer's
# alloc-dealloc-mismatch. Compile fcl's headers here as libfcl was compiled.
target_compile_definitions(varplan_fcl_backend PRIVATE EIGEN_HAS_CXX17_OVERALIGN=0)
varplan_add_plugin(fcl SOURCES fcl_plugin.cpp LIBRARIES varplan_fcl_backend)
