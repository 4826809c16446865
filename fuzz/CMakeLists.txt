# Fuzz targets (docs/fuzzing.md). Each fuzz_<name>.cpp defines LLVMFuzzerTestOneInput and is
# built one of two ways:
#   - MRMESH_FUZZ=ON (clang only): a libFuzzer binary, with the libraries it links compiled
#     with coverage instrumentation and AddressSanitizer + UndefinedBehaviorSanitizer. Build
#     only the fuzz targets (`cmake --build B --target mrmesh_fuzz_all`, what
#     scripts/run-fuzz.sh does) so the encoder and CLI are never compiled there.
#   - otherwise: linked with ReplayMain.cpp into fuzz_replay_<name>, and registered as the
#     ctest test of that name over fuzz/corpus/<name>/ and fuzz/crashes/<name>/ (files whose
#     name starts with a dot are skipped, a missing folder is empty), so every
#     seed and every past crash is re-run by an ordinary build (and under the sanitizer
#     build of scripts/run-tests.sh) without libFuzzer.
# Adding a target is one mrmesh_fuzz_target() line plus its source file and corpus folder.

set(MRMESH_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)

if(MRMESH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MRMESH_FUZZ needs clang (libFuzzer); configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Instrument the code under test, not only the target: coverage feedback must see the
  # readers' branches. Draco is a prebuilt system library and stays uninstrumented.
  foreach(lib mrmesh_decode mrmesh_mesh mrmesh_convert)
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link ${MRMESH_FUZZ_FLAGS})
  endforeach()
  add_custom_target(mrmesh_fuzz_all)
endif()

# mrmesh_fuzz_target(NAME LIBRARY): fuzz/fuzz_NAME.cpp against LIBRARY; libFuzzer binary
# fuzz_NAME, replay binary and ctest test fuzz_replay_NAME, seeds fuzz/corpus/NAME/.
function(mrmesh_fuzz_target name library)
  if(MRMESH_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer ${MRMESH_FUZZ_FLAGS})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer ${MRMESH_FUZZ_FLAGS})
    target_link_libraries(fuzz_${name} PRIVATE ${library})
    add_dependencies(mrmesh_fuzz_all fuzz_${name})
  else()
    add_executable(fuzz_replay_${name} fuzz_${name}.cpp ReplayMain.cpp)
    target_link_libraries(fuzz_replay_${name} PRIVATE ${library})
    if(BUILD_TESTING)
      add_test(NAME fuzz_replay_${name}
               COMMAND fuzz_replay_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
                       ${CMAKE_CURRENT_SOURCE_DIR}/crashes/${name})
      set_tests_properties(fuzz_replay_${name} PROPERTIES LABELS fuzz TIMEOUT 300)
    endif()
  endif()
endfunction()

mrmesh_fuzz_target(mrm_header mrmesh_decode)
mrmesh_fuzz_target(mrm_decode mrmesh_decode)
mrmesh_fuzz_target(import_obj mrmesh_convert)
mrmesh_fuzz_target(import_ply mrmesh_convert)
mrmesh_fuzz_target(import_off mrmesh_convert)
mrmesh_fuzz_target(import_stl mrmesh_convert)
mrmesh_fuzz_target(import_gltf mrmesh_convert)
mrmesh_fuzz_target(import_drc mrmesh_convert)
mrmesh_fuzz_target(mrm_stream mrmesh_decode)
mrmesh_fuzz_target(base_complex mrmesh_decode)
