file(GLOB MRMESH_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(mrmesh ${MRMESH_CLI_SOURCES})
target_link_libraries(mrmesh PRIVATE mrmesh_frontend mrmesh_encoder mrmesh_encode mrmesh_convert mrmesh_measure mrmesh_render mrmesh_mesh CLI11::CLI11 nlohmann_json::nlohmann_json)
target_include_directories(mrmesh PRIVATE ${MRMESH_GENERATED_INCLUDE_DIR}) # <mrmesh/version.h>
set_target_properties(mrmesh PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
