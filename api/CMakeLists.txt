# The public encoder API (<mrmesh/encoder.h>, api/include/) and what the CLI and the Python
# module share with it: the cleaning of the input, the options as text, the pipeline and its
# statistics. Installed as libmrmesh_encoder.a, target mrmesh::encoder.
file(GLOB MRMESH_ENCODER_API_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mrmesh_encoder STATIC ${MRMESH_ENCODER_API_SOURCES})
target_include_directories(mrmesh_encoder
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${MRMESH_GENERATED_INCLUDE_DIR}>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(mrmesh_encoder PUBLIC mrmesh_decode PRIVATE mrmesh_encode mrmesh_mesh)
set_target_properties(mrmesh_encoder PROPERTIES EXPORT_NAME encoder)
add_library(mrmesh::encoder ALIAS mrmesh_encoder)
