# XML reading with line numbers for the plugins that read XML files (URDF, SRDF, sphere
# files): a static helper library, not a plugin.
find_path(TINYXML_INCLUDE_DIR tinyxml.h REQUIRED)
find_library(TINYXML_LIBRARY tinyxml REQUIRED)
add_library(varplan_xml_document STATIC xml_document.cpp)
target_include_directories(varplan_xml_document PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${TINYXML_INCLUDE_DIR})
target_link_libraries(varplan_xml_document PUBLIC ${TINYXML_LIBRARY} PRIVATE varplan_core)
set_target_properties(varplan_xml_document PROPERTIES CXX_VISIBILITY_PRESET hidden)
