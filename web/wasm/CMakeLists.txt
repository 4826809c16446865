# The decoder core (format/ + codec/decode/) and zstd's decompressor as one WebAssembly module,
# mrmesh_decoder.js, exporting the C API of codec/decode/mrmesh_decoder.h. Configured by
# scripts/build-wasm.sh with emcmake (Debian's emscripten); not part of the native build.
#
# zstd's C sources come from the npm package zstd-napi (pinned in web/package-lock.json,
# installed by scripts/setup.sh with --ignore-scripts), which ships zstd's lib/ unchanged:
# Debian 12 ships no package with them. Only the decompressor is compiled.
cmake_minimum_required(VERSION 3.20)
project(mrmesh_wasm LANGUAGES C CXX)

if(NOT EMSCRIPTEN)
  message(FATAL_ERROR "web/wasm is built with emscripten: run scripts/build-wasm.sh")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

get_filename_component(MRMESH_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
set(MRMESH_ZSTD_LIB ${MRMESH_ROOT}/web/node_modules/zstd-napi/deps/zstd/lib CACHE PATH
    "zstd's lib/ folder (C sources)")
if(NOT EXISTS ${MRMESH_ZSTD_LIB}/decompress/zstd_decompress.c)
  message(FATAL_ERROR "no zstd sources in ${MRMESH_ZSTD_LIB}: run scripts/setup.sh (npm ci in web/)")
endif()

# -O2 for the release, and C++ exceptions caught in wasm itself (the core catches bad_alloc).
set(CMAKE_C_FLAGS_RELEASE "-O2 -DNDEBUG")
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
set(MRMESH_WASM_EH -fwasm-exceptions)

# zstd's decompressor: no assembly (x86-64 only), no legacy formats, no tracing hooks.
add_library(zstd_decompress STATIC
  ${MRMESH_ZSTD_LIB}/common/debug.c
  ${MRMESH_ZSTD_LIB}/common/entropy_common.c
  ${MRMESH_ZSTD_LIB}/common/error_private.c
  ${MRMESH_ZSTD_LIB}/common/fse_decompress.c
  ${MRMESH_ZSTD_LIB}/common/xxhash.c
  ${MRMESH_ZSTD_LIB}/common/zstd_common.c
  ${MRMESH_ZSTD_LIB}/decompress/huf_decompress.c
  ${MRMESH_ZSTD_LIB}/decompress/zstd_ddict.c
  ${MRMESH_ZSTD_LIB}/decompress/zstd_decompress.c
  ${MRMESH_ZSTD_LIB}/decompress/zstd_decompress_block.c)
target_include_directories(zstd_decompress SYSTEM PUBLIC ${MRMESH_ZSTD_LIB})
target_compile_definitions(zstd_decompress PRIVATE ZSTD_DISABLE_ASM=1 ZSTD_LEGACY_SUPPORT=0 ZSTD_TRACE=0
  XXH_NAMESPACE=ZSTD_)

# The decoder core, as format/CMakeLists.txt builds it natively.
file(GLOB MRMESH_DECODE_SOURCES CONFIGURE_DEPENDS ${MRMESH_ROOT}/format/*.cpp ${MRMESH_ROOT}/codec/decode/*.cpp)
add_library(mrmesh_decode STATIC ${MRMESH_DECODE_SOURCES})
target_include_directories(mrmesh_decode PUBLIC ${MRMESH_ROOT})
target_link_libraries(mrmesh_decode PUBLIC zstd_decompress)
# Spec §10 fixes the order of every rounding; a fused multiply-add would change the bits.
target_compile_options(mrmesh_decode PRIVATE -Wall -Wextra -ffp-contract=off ${MRMESH_WASM_EH})

# The C API, and the heap helpers web/mrmesh.js needs.
set(MRMESH_EXPORTS
  _malloc _free
  _mrm_result_name
  _mrm_decoder_create _mrm_decoder_destroy _mrm_decoder_message
  _mrm_decoder_feed _mrm_decoder_finish
  _mrm_decoder_file_info _mrm_decoder_checkpoint_info
  _mrm_decoder_decode
  _mrm_decoder_write_positions _mrm_decoder_write_positions_f64
  _mrm_decoder_write_normals _mrm_decoder_write_indices
  _mrm_decoder_decode_morph _mrm_decoder_write_morph_positions)
list(JOIN MRMESH_EXPORTS "," MRMESH_EXPORT_LIST)

# abi_check.c asserts the struct layouts web/mrmesh.js relies on; the archives bring in only the
# objects the exports reach (the writer is never linked).
add_executable(mrmesh_decoder ${CMAKE_CURRENT_SOURCE_DIR}/abi_check.c)
target_link_libraries(mrmesh_decoder PRIVATE mrmesh_decode)
set_target_properties(mrmesh_decoder PROPERTIES SUFFIX ".js" LINKER_LANGUAGE CXX)
option(MRMESH_WASM_SINGLE_FILE "Embed the .wasm in mrmesh_decoder.js" OFF)
target_link_options(mrmesh_decoder PRIVATE
  ${MRMESH_WASM_EH}
  "-sEXPORTED_FUNCTIONS=${MRMESH_EXPORT_LIST}"
  "-sEXPORTED_RUNTIME_METHODS=UTF8ToString"
  -sMODULARIZE=1 -sEXPORT_ES6=1 -sEXPORT_NAME=createMrmeshModule
  -sALLOW_MEMORY_GROWTH=1 -sMAXIMUM_MEMORY=2GB
  # web and worker only: emscripten 3.1.6 emits CommonJS (__dirname, require) for node even in an
  # ES module, so node passes the .wasm bytes as wasmBinary (web/mrmesh.js does this).
  -sENVIRONMENT=web,worker
  -sFILESYSTEM=0
  $<$<BOOL:${MRMESH_WASM_SINGLE_FILE}>:-sSINGLE_FILE=1>)
