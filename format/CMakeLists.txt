# The decoder core: the .mrm container (format/) and synthesis (codec/decode/). Standard
# library and zstd only, so renderers can embed it; never includes the encoder.
file(GLOB MRMESH_DECODE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/format/*.cpp
     ${PROJECT_SOURCE_DIR}/codec/decode/*.cpp)
add_library(mrmesh_decode STATIC ${MRMESH_DECODE_SOURCES})
target_include_directories(mrmesh_decode PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(mrmesh_decode PUBLIC zstd::libzstd_shared)
# Spec §10 fixes the order of every rounding; a fused multiply-add would change the bits.
target_compile_options(mrmesh_decode PRIVATE -ffp-contract=off)
# What embedders link: the C API of codec/decode/mrmesh_decoder.h, in this one static library
# whose only dependency is zstd (tests/c_api/ links a C program against nothing else).
# Installed (cmake/mrmeshPackage.cmake) as libmrmesh_decoder.a, target mrmesh::decoder, header
# <mrmesh/mrmesh_decoder.h>.
target_include_directories(mrmesh_decode PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/codec/decode>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(mrmesh_decode PROPERTIES OUTPUT_NAME mrmesh_decoder EXPORT_NAME decoder)
add_library(mrmesh::decoder ALIAS mrmesh_decode)
