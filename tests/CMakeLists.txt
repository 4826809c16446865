# One doctest executable; every TEST_CASE becomes its own ctest test. A test that prints
# MRMESH_SKIPPED (tests/support/SharedMeshes.h) is reported as skipped, e.g. when the
# shared meshes are absent.
include(doctest)
file(GLOB MRMESH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_executable(mrmesh_tests ${MRMESH_TEST_SOURCES})
target_include_directories(mrmesh_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mrmesh_tests PRIVATE mrmesh_encode mrmesh_decode mrmesh_convert mrmesh_measure mrmesh_mesh doctest::doctest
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
