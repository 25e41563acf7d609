find_package(urdfdom REQUIRED)

# The model is also a static library so that tests can build and inspect it directly.
add_library(varplan_urdf_model STATIC urdf_model.cpp urdf_loader.cpp urdf_numbers.cpp srdf_reader.cpp)
target_include_directories(varplan_urdf_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(varplan_urdf_model PUBLIC varplan_core varplan_xml_document
                      PRIVATE urdfdom::urdfdom_model varplan_mesh_loader)
set_target_properties(varplan_urdf_model PROPERTIES CXX_VISIBILITY_PRESET hidden)
varplan_add_plugin(urdf SOURCES urdf_plugin.cpp LIBRARIES varplan_urdf_model)
