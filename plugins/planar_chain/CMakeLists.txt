# The model is also a static library so that tests can build chains in code.
add_library(varplan_planar_chain_model STATIC planar_chain_model.cpp)
target_include_directories(varplan_planar_chain_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(varplan_planar_chain_model PUBLIC varplan_core)
set_target_properties(varplan_planar_chain_model PROPERTIES CXX_VISIBILITY_PRESET hidden)
varplan_add_plugin(planar_chain SOURCES planar_chain_plugin.cpp LIBRARIES varplan_planar_chain_model)
