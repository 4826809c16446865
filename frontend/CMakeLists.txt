# What the front ends (cli/ and python/) share beyond the encoder API of api/: reading .mrm
# files and decoding a level of detail with one set of messages, and the JSON of `info --json`
# and `encode --stats`. Not installed.
file(GLOB MRMESH_FRONTEND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mrmesh_frontend STATIC ${MRMESH_FRONTEND_SOURCES})
target_include_directories(mrmesh_frontend PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mrmesh_frontend PUBLIC mrmesh_encoder mrmesh_encode mrmesh_convert mrmesh_decode mrmesh_mesh
                                             nlohmann_json::nlohmann_json)
