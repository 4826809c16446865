# Install rules and the relocatable CMake and pkg-config packages (docs/library.md):
# `cmake --install build --prefix P` gives
#   P/bin/mrmesh                                  the CLI
#   P/include/mrmesh/                             public headers
#   P/lib/libmrmesh_decoder.a                     the decoder core (zstd only)
#   P/lib/cmake/mrmesh/mrmeshConfig.cmake (+ version, targets)
#   P/lib/pkgconfig/mrmesh-decoder.pc
# Included from the top-level CMakeLists.txt after every library is defined.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(MRMESH_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/mrmesh)

# The C++ runtime a C program linking the static libraries needs (GCC's by default; set
# MRMESH_CXX_RUNTIME to c++ for a libc++ build).
set(MRMESH_CXX_RUNTIME stdc++ CACHE STRING "C++ runtime library that C consumers of the static libraries link")
set(MRMESH_CXX_RUNTIME_FLAGS "-l${MRMESH_CXX_RUNTIME}")
# libm too: the C++ runtime needs it, and a program linked by the C compiler does not get it
# through libstdc++ as one linked by the C++ compiler does.
set(MRMESH_CXX_RUNTIME_LIBS "\$<\$<NOT:\$<LINK_LANGUAGE:CXX>>:${MRMESH_CXX_RUNTIME}>;\$<\$<NOT:\$<LINK_LANGUAGE:CXX>>:m>")

# ---- The CLI and the decoder core -----------------------------------------------------------
install(TARGETS mrmesh RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS mrmesh_decode EXPORT mrmeshDecoderTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_SOURCE_DIR}/codec/decode/mrmesh_decoder.h ${MRMESH_GENERATED_INCLUDE_DIR}/mrmesh/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mrmesh)
install(EXPORT mrmeshDecoderTargets NAMESPACE mrmesh:: DESTINATION ${MRMESH_CMAKE_INSTALL_DIR})

# ---- The package files -------------------------------------------------------------------------
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/mrmeshConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/cmake/mrmeshConfig.cmake
                              INSTALL_DESTINATION ${MRMESH_CMAKE_INSTALL_DIR})
# 0.x: a minor release may break the API, so only the same minor version is compatible.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/cmake/mrmeshConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/cmake/mrmeshConfig.cmake ${CMAKE_BINARY_DIR}/cmake/mrmeshConfigVersion.cmake
        DESTINATION ${MRMESH_CMAKE_INSTALL_DIR})

# pkg-config: ${pcfiledir} climbs from LIBDIR/pkgconfig back to the prefix.
set(MRMESH_PC_TO_PREFIX "..")
string(REPLACE "/" ";" _mrmesh_libdir_parts "${CMAKE_INSTALL_LIBDIR}")
foreach(_part IN LISTS _mrmesh_libdir_parts)
  string(APPEND MRMESH_PC_TO_PREFIX "/..")
endforeach()
configure_file(${CMAKE_CURRENT_LIST_DIR}/mrmesh-decoder.pc.in ${CMAKE_BINARY_DIR}/pkgconfig/mrmesh-decoder.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/pkgconfig/mrmesh-decoder.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# ---- The encoder: its C++ API and the static libraries behind it -------------------------------
# mrmesh::encoder is libmrmesh_encoder.a; the implementation libraries come along because
# static libraries carry no dependencies of their own (mrmesh::encoder_core, mrmesh::mesh_core:
# no headers installed, not for direct use).
set_target_properties(mrmesh_encode PROPERTIES EXPORT_NAME encoder_core)
set_target_properties(mrmesh_mesh PROPERTIES EXPORT_NAME mesh_core)
install(TARGETS mrmesh_encoder mrmesh_encode mrmesh_mesh EXPORT mrmeshEncoderTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_SOURCE_DIR}/api/include/mrmesh/encoder.h ${PROJECT_SOURCE_DIR}/api/include/mrmesh/mrmesh_encoder.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mrmesh)
install(EXPORT mrmeshEncoderTargets NAMESPACE mrmesh:: DESTINATION ${MRMESH_CMAKE_INSTALL_DIR})
