# The mesh model shared by the encoder and the converters (never by the decoder core).
file(GLOB MRMESH_MESH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mrmesh_mesh STATIC ${MRMESH_MESH_SOURCES})
target_include_directories(mrmesh_mesh PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(mrmesh_mesh PUBLIC CGAL::CGAL)
