# The Python module's tests: pytest under ctest, one ctest per file (label "python"). They
# skip, saying why, only when the module was not built (no pybind11 or numpy at configure time,
# or an MRMESH_SANITIZE build) or pytest is missing; scripts/setup.sh installs all of them.
file(GLOB MRMESH_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
if(TARGET mrmesh_python)
  execute_process(COMMAND "${MRMESH_PYTHON_EXECUTABLE_FOUND}" -c "import pytest" RESULT_VARIABLE _no_pytest
                  OUTPUT_QUIET ERROR_QUIET)
  if(_no_pytest)
    set(MRMESH_PYTHON_STATUS "pytest is missing for ${MRMESH_PYTHON_EXECUTABLE_FOUND} (apt-get install python3-pytest)")
  endif()
endif()
foreach(file IN LISTS MRMESH_PYTHON_TESTS)
  get_filename_component(name ${file} NAME_WE)
  if(MRMESH_PYTHON_STATUS)
    add_test(NAME python_${name} COMMAND ${CMAKE_COMMAND} -E echo "MRMESH_SKIPPED: ${MRMESH_PYTHON_STATUS}")
  else()
    add_test(NAME python_${name}
             COMMAND "${MRMESH_PYTHON_EXECUTABLE_FOUND}" -m pytest -q -p no:cacheprovider ${file}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    set_tests_properties(python_${name} PROPERTIES ENVIRONMENT
      "PYTHONPATH=${MRMESH_PYTHON_DIR};MRMESH_CLI=$<TARGET_FILE:mrmesh>;MRMESH_DATA=${PROJECT_SOURCE_DIR}/data;PYTHONDONTWRITEBYTECODE=1")
  endif()
  set_tests_properties(python_${name} PROPERTIES LABELS python TIMEOUT 300 SKIP_REGULAR_EXPRESSION "MRMESH_SKIPPED")
endforeach()
