# Benchmarks, run by hand (never by ctest): their numbers go into the RESULTS.md files.
add_executable(mrmesh_bench_decode_speed decode_speed.cpp)
target_link_libraries(mrmesh_bench_decode_speed PRIVATE mrmesh_decode draco::draco_static)
set_target_properties(mrmesh_bench_decode_speed PROPERTIES OUTPUT_NAME decode-speed
                      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
add_executable(mrmesh_bench_incremental_moves incremental_moves.cpp)
target_link_libraries(mrmesh_bench_incremental_moves PRIVATE mrmesh_decode)
set_target_properties(mrmesh_bench_incremental_moves PROPERTIES OUTPUT_NAME incremental-moves
                      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
add_executable(mrmesh_bench_peer_decode peer_decode.cpp)
target_link_libraries(mrmesh_bench_peer_decode PRIVATE mrmesh_decode draco::draco_static)
set_target_properties(mrmesh_bench_peer_decode PROPERTIES OUTPUT_NAME peer-decode
                      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
add_executable(mrmesh_bench_coefficient_coding coefficient_coding.cpp)
target_link_libraries(mrmesh_bench_coefficient_coding PRIVATE mrmesh_decode)
set_target_properties(mrmesh_bench_coefficient_coding PROPERTIES OUTPUT_NAME coefficient-coding
                      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
add_executable(mrmesh_bench_segment_contexts segment_contexts.cpp)
target_link_libraries(mrmesh_bench_segment_contexts PRIVATE mrmesh_decode)
set_target_properties(mrmesh_bench_segment_contexts PROPERTIES OUTPUT_NAME segment-contexts
                      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
