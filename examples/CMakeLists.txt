# The examples as an outside project builds them against an installed mrmesh:
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=/path/to/prefix && cmake --build build-examples
# tests/install/ does exactly this on a scratch install (ctest label "install").
cmake_minimum_required(VERSION 3.20)
project(mrmesh_examples LANGUAGES C CXX)

find_package(mrmesh 0.1 CONFIG REQUIRED)

add_executable(decode decode.c) # C, the decoder alone
target_link_libraries(decode PRIVATE mrmesh::decoder)

add_executable(encode encode.cpp) # C++, the encoder API, then the decoder
set_target_properties(encode PROPERTIES CXX_STANDARD 20 CXX_STANDARD_REQUIRED ON)
target_link_libraries(encode PRIVATE mrmesh::encoder mrmesh::decoder)
