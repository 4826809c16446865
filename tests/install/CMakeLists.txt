# The installed tree as its users see it (label "install"): `cmake --install` into a scratch
# prefix under the build folder, examples/ built against it with CMake (find_package) and with
# pkg-config alone, then every example run. A broken install rule fails here.
# Not with MRMESH_SANITIZE: the installed static libraries would need the sanitizer runtimes
# that an outside project does not link.
if(MRMESH_SANITIZE)
  return()
endif()
set(prefix ${CMAKE_BINARY_DIR}/install-test/prefix)
set(work ${CMAKE_BINARY_DIR}/install-test)
find_program(MRMESH_PKG_CONFIG pkg-config)

add_test(NAME install_tree COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DPREFIX=${prefix}
                                   -DSOURCE=${PROJECT_SOURCE_DIR} -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
                                   -P ${CMAKE_CURRENT_SOURCE_DIR}/Install.cmake)
set_tests_properties(install_tree PROPERTIES FIXTURES_SETUP mrmesh_installed)

add_test(NAME install_build_examples_cmake
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR}/examples -DBINARY=${work}/examples
                 -DPREFIX=${prefix} -DGENERATOR=${CMAKE_GENERATOR} -DC_COMPILER=${CMAKE_C_COMPILER}
                 -DCXX_COMPILER=${CMAKE_CXX_COMPILER} -P ${CMAKE_CURRENT_SOURCE_DIR}/BuildExamples.cmake)
set_tests_properties(install_build_examples_cmake PROPERTIES FIXTURES_REQUIRED mrmesh_installed
                     FIXTURES_SETUP mrmesh_examples_cmake)

add_test(NAME install_build_example_c_only
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/c-only -DBINARY=${work}/c-only
                 -DPREFIX=${prefix} -DGENERATOR=${CMAKE_GENERATOR} -DC_COMPILER=${CMAKE_C_COMPILER}
                 -DCXX_COMPILER=${CMAKE_CXX_COMPILER} -P ${CMAKE_CURRENT_SOURCE_DIR}/BuildExamples.cmake)
set_tests_properties(install_build_example_c_only PROPERTIES FIXTURES_REQUIRED mrmesh_installed
                     FIXTURES_SETUP mrmesh_examples_c_only)

# The C example again with nothing but pkg-config (PKG_CONFIG_LIBDIR: no system .pc files).
add_test(NAME install_build_example_pkg_config
         COMMAND sh -c "${CMAKE_C_COMPILER} \"$0\" -o \"$1\" $(${MRMESH_PKG_CONFIG} --cflags --libs --static mrmesh-decoder)"
                 ${PROJECT_SOURCE_DIR}/examples/decode.c ${work}/decode-pkg-config)
set_tests_properties(install_build_example_pkg_config PROPERTIES FIXTURES_REQUIRED mrmesh_installed
  FIXTURES_SETUP mrmesh_examples_pc
  ENVIRONMENT "PKG_CONFIG_PATH=${prefix}/${CMAKE_INSTALL_LIBDIR}/pkgconfig")

add_test(NAME install_cli_encode_sample
         COMMAND ${prefix}/bin/mrmesh encode ${PROJECT_SOURCE_DIR}/data/cat_head.obj ${work}/cat_head.mrm
                 --eps1 1% --eps2 0.5% --quiet)
set_tests_properties(install_cli_encode_sample PROPERTIES FIXTURES_REQUIRED mrmesh_installed
                     FIXTURES_SETUP mrmesh_installed_sample)

foreach(how cmake c_only pkg_config)
  if(how STREQUAL "cmake")
    set(program ${work}/examples/decode)
    set(fixture mrmesh_examples_cmake)
  elseif(how STREQUAL "c_only")
    set(program ${work}/c-only/decode)
    set(fixture mrmesh_examples_c_only)
  else()
    set(program ${work}/decode-pkg-config)
    set(fixture mrmesh_examples_pc)
  endif()
  add_test(NAME install_example_decode_${how} COMMAND ${program} ${work}/cat_head.mrm)
  add_test(NAME install_example_decode_tolerance_${how} COMMAND ${program} ${work}/cat_head.mrm 0.2)
  set_tests_properties(install_example_decode_${how} install_example_decode_tolerance_${how} PROPERTIES
    FIXTURES_REQUIRED "${fixture};mrmesh_installed_sample"
    PASS_REGULAR_EXPRESSION "checkpoint [0-9]+: [0-9]+ vertices, [0-9]+ triangles, error bound")
  # <mrmesh/version.h> as installed says what the installed CLI says.
  add_test(NAME install_version_header_${how}
           COMMAND ${CMAKE_COMMAND} "-DA=${prefix}/bin/mrmesh;--version" "-DB=${program};--version"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/SameOutput.cmake)
  set_tests_properties(install_version_header_${how} PROPERTIES FIXTURES_REQUIRED "${fixture}")
endforeach()

add_test(NAME install_example_encode COMMAND ${work}/examples/encode ${work}/sphere.mrm)
set_tests_properties(install_example_encode PROPERTIES FIXTURES_REQUIRED mrmesh_examples_cmake
                     PASS_REGULAR_EXPRESSION "\nok\n")

# The Python example, from the installed tree and from the build tree.
if(TARGET mrmesh_python)
  add_test(NAME install_example_python
           COMMAND ${MRMESH_PYTHON_EXECUTABLE_FOUND} ${PROJECT_SOURCE_DIR}/examples/encode_decode.py
                   ${PROJECT_SOURCE_DIR}/data/cat_head.obj)
  set_tests_properties(install_example_python PROPERTIES FIXTURES_REQUIRED mrmesh_installed
    ENVIRONMENT "PYTHONPATH=${prefix}/${MRMESH_PYTHON_INSTALL_DIR};PYTHONDONTWRITEBYTECODE=1"
    PASS_REGULAR_EXPRESSION "mrmesh [0-9.]+ from ${prefix}/.*\nok\n" LABELS "install;python")
  add_test(NAME python_example_build_tree
           COMMAND ${MRMESH_PYTHON_EXECUTABLE_FOUND} ${PROJECT_SOURCE_DIR}/examples/encode_decode.py
                   ${PROJECT_SOURCE_DIR}/data/cat_head.obj)
  set_tests_properties(python_example_build_tree PROPERTIES
    ENVIRONMENT "PYTHONPATH=${MRMESH_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1"
    PASS_REGULAR_EXPRESSION "mrmesh [0-9.]+ from ${MRMESH_PYTHON_DIR}/.*\nok\n" LABELS python)
endif()

get_property(install_tests DIRECTORY PROPERTY TESTS)
foreach(t IN LISTS install_tests)
  get_test_property(${t} LABELS labels)
  if(NOT labels)
    set_tests_properties(${t} PROPERTIES LABELS install)
  endif()
endforeach()
set_tests_properties(${install_tests} PROPERTIES TIMEOUT 300)
