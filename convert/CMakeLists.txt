# Importers and exporters of mesh files. Owns tinygltf and Draco.
file(GLOB MRMESH_CONVERT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mrmesh_convert STATIC ${MRMESH_CONVERT_SOURCES})
target_include_directories(mrmesh_convert PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mrmesh_convert PUBLIC mrmesh_mesh
  PRIVATE draco::draco_static nlohmann_json::nlohmann_json)
