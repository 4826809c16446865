# examples/decode.c from a project that enables C alone and asks for the decoder alone: the
# embedder's case (zstd is the only dependency looked for; the C++ runtime comes with the target).
cmake_minimum_required(VERSION 3.20)
project(mrmesh_c_only LANGUAGES C)
find_package(mrmesh CONFIG REQUIRED COMPONENTS decoder)
if(TARGET mrmesh::encoder)
  message(FATAL_ERROR "COMPONENTS decoder defined mrmesh::encoder too")
endif()
add_executable(decode ${CMAKE_CURRENT_SOURCE_DIR}/../../../examples/decode.c)
target_link_libraries(decode PRIVATE mrmesh::decoder)
