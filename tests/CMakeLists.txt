# One doctest executable; every TEST_CASE becomes its own ctest test. A test that prints
# MRMESH_SKIPPED (tests/support/SharedMeshes.h) is reported as skipped, e.g. when the
# shared meshes are absent.
include(doctest)
file(GLOB MRMESH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_executable(mrmesh_tests ${MRMESH_TEST_SOURCES})
target_include_directories(mrmesh_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mrmesh_tests PRIVATE mrmesh_encode mrmesh_decode mrmesh_convert mrmesh_measure mrmesh_render mrmesh_mesh doctest::doctest
  nlohmann_json::nlohmann_json)
target_compile_definitions(mrmesh_tests PRIVATE
  MRMESH_SHARED_MESHES_DIR="${MRMESH_SHARED_MESHES}"
  MRMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MRMESH_CLI_PATH="$<TARGET_FILE:mrmesh>")
# The format tests check kFormatVersion against the "Format version:" line of the spec.
target_compile_definitions(mrmesh_tests PRIVATE MRMESH_SPEC_DIR="${PROJECT_SOURCE_DIR}/spec")
# The JS clients' tests (test_js_clients.cpp, label "js") run node on tests/js and Debian's
# chromium; an empty path makes them skip.
find_program(MRMESH_NODE node)
find_program(MRMESH_CHROMIUM NAMES chromium chromium-browser)
target_compile_definitions(mrmesh_tests PRIVATE
  MRMESH_NODE_PATH="$<$<BOOL:${MRMESH_NODE}>:${MRMESH_NODE}>"
  MRMESH_CHROMIUM_PATH="$<$<BOOL:${MRMESH_CHROMIUM}>:${MRMESH_CHROMIUM}>"
  MRMESH_JS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/js")
add_dependencies(mrmesh_tests mrmesh)
doctest_discover_tests(mrmesh_tests
  ADD_LABELS 1
  PROPERTIES SKIP_REGULAR_EXPRESSION "MRMESH_SKIPPED" TIMEOUT 600)

# The embedder's view: a C program linked with mrmesh::decoder alone, on a file the CLI encodes.
add_executable(mrmesh_c_api_smoke c_api/decoder_smoke.c)
set_target_properties(mrmesh_c_api_smoke PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_link_libraries(mrmesh_c_api_smoke PRIVATE mrmesh::decoder m)
add_test(NAME c_api_encode_sample
         COMMAND mrmesh encode ${PROJECT_SOURCE_DIR}/data/cat_head.obj ${CMAKE_CURRENT_BINARY_DIR}/c_api_sample.mrm
                 --eps1 1% --eps2 0.5% --quiet)
set_tests_properties(c_api_encode_sample PROPERTIES FIXTURES_SETUP c_api_sample)
add_test(NAME c_api_smoke COMMAND mrmesh_c_api_smoke ${CMAKE_CURRENT_BINARY_DIR}/c_api_sample.mrm)
set_tests_properties(c_api_smoke PROPERTIES FIXTURES_REQUIRED c_api_sample PASS_REGULAR_EXPRESSION "^ok")
# stb_image (reading back the renderer's PNGs): third-party code, its warnings are not ours.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/support/PngImage.cpp PROPERTIES COMPILE_OPTIONS "-w")

# The encoder API as a consumer sees it: public headers and mrmesh::encoder only.
add_executable(mrmesh_api_tests main.cpp api/test_encoder_api.cpp)
target_link_libraries(mrmesh_api_tests PRIVATE mrmesh::encoder doctest::doctest)
target_compile_definitions(mrmesh_api_tests PRIVATE MRMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MRMESH_CLI_PATH="$<TARGET_FILE:mrmesh>" MRMESH_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(mrmesh_api_tests mrmesh)
doctest_discover_tests(mrmesh_api_tests ADD_LABELS 1 PROPERTIES TIMEOUT 300)

# The C form of the encoder API, from a C program (with the decoder to check what it wrote).
add_executable(mrmesh_c_encoder_smoke c_api/encoder_smoke.c)
set_target_properties(mrmesh_c_encoder_smoke PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_link_libraries(mrmesh_c_encoder_smoke PRIVATE mrmesh::encoder mrmesh::decoder m)
add_test(NAME c_api_encoder_smoke COMMAND mrmesh_c_encoder_smoke)
set_tests_properties(c_api_encoder_smoke PROPERTIES PASS_REGULAR_EXPRESSION "^ok")

# The Python module (pytest, label "python") and the installed tree with examples/ (label "install").
add_subdirectory(python)
add_subdirectory(install)
