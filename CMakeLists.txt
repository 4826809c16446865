cmake_minimum_required(VERSION 3.20)
project(mrmesh VERSION 0.1.0 DESCRIPTION "Compressed multiresolution triangle meshes" LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The installed static libraries may be linked into shared objects (the Python module, an
# embedder's plugin), so all code is position independent.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(MRMESH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MRMESH_FUZZ "Build fuzz/ as libFuzzer binaries (clang; build target mrmesh_fuzz_all)" OFF)
set(MRMESH_SHARED_MESHES "${CMAKE_SOURCE_DIR}/../shared/meshes" CACHE PATH
    "Folder of real test meshes (tests skip when it is absent)")

add_compile_options(-Wall -Wextra)
# GCC 12 at -O3 reports impossible overlaps in std::string concatenation (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-restrict)
endif()
if(MRMESH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# CTest must come before CGAL: CGAL's config otherwise defines its own testing hooks.
include(CTest)

find_package(zstd REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(draco REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
include(GNUInstallDirs)

# <mrmesh/version.h>: the version macros, the same as `mrmesh --version`.
set(MRMESH_GENERATED_INCLUDE_DIR ${CMAKE_BINARY_DIR}/include)
configure_file(cmake/version.h.in ${MRMESH_GENERATED_INCLUDE_DIR}/mrmesh/version.h @ONLY)

add_subdirectory(format) # with codec/decode: the decoder core
add_subdirectory(mesh)
add_subdirectory(codec/encode)
add_subdirectory(api) # the public encoder API
add_subdirectory(convert)
add_subdirectory(measure)
add_subdirectory(render)
add_subdirectory(frontend) # shared by cli/ and python/

add_subdirectory(cli)
add_subdirectory(python) # the mrmesh Python module, when pybind11 and numpy are there
add_subdirectory(bench)
add_subdirectory(fuzz) # after the libraries it instruments

include(cmake/mrmeshPackage.cmake) # install rules, CMake package, pkg-config

if(BUILD_TESTING)
  find_package(doctest REQUIRED)
  add_subdirectory(tests)
endif()
