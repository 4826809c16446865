# The Python module `mrmesh` (pybind11): the package python/mrmesh/ and its extension _mrmesh,
# laid out in ${CMAKE_BINARY_DIR}/python, so that `PYTHONPATH=build/python python3 -c "import
# mrmesh"` works from the build tree; `cmake --install` puts the package in
# MRMESH_PYTHON_INSTALL_DIR under the prefix. Built when an interpreter with numpy and pybind11
# is found (Debian: python3-pybind11 python3-numpy python3-dev); MRMESH_PYTHON_EXECUTABLE picks
# one. MRMESH_PYTHON_STATUS says why not, for tests/python/.
option(MRMESH_PYTHON "Build the Python module when an interpreter with numpy and pybind11 is found" ON)
set(MRMESH_PYTHON_STATUS "" PARENT_SCOPE)
if(NOT MRMESH_PYTHON)
  set(MRMESH_PYTHON_STATUS "MRMESH_PYTHON is OFF" PARENT_SCOPE)
  return()
endif()
if(MRMESH_SANITIZE)
  # An instrumented extension would need libasan preloaded into an uninstrumented python.
  set(MRMESH_PYTHON_STATUS "the Python module is not built with MRMESH_SANITIZE" PARENT_SCOPE)
  return()
endif()

# The first interpreter that imports numpy and pybind11: the one named, the first python3 on
# PATH (which may be a pyenv or virtualenv one without them), then the system's.
set(MRMESH_PYTHON_EXECUTABLE "" CACHE FILEPATH "Python interpreter for the mrmesh module (empty: search)")
find_program(_mrmesh_path_python NAMES python3 NO_CACHE)
set(_mrmesh_python "")
foreach(candidate IN ITEMS "${MRMESH_PYTHON_EXECUTABLE}" "${_mrmesh_path_python}" /usr/bin/python3)
  if(candidate AND EXISTS "${candidate}")
    execute_process(COMMAND "${candidate}" -c "import numpy, pybind11; print(pybind11.get_cmake_dir(), end='')"
                    RESULT_VARIABLE _result OUTPUT_VARIABLE _pybind11_dir ERROR_QUIET)
    if(_result EQUAL 0)
      set(_mrmesh_python "${candidate}")
      break()
    endif()
  endif()
endforeach()
if(NOT _mrmesh_python)
  message(STATUS "mrmesh: no python3 with numpy and pybind11; the Python module is not built")
  set(MRMESH_PYTHON_STATUS "no python3 with numpy and pybind11 at configure time (apt-get install python3-pybind11 python3-numpy python3-dev)" PARENT_SCOPE)
  return()
endif()
set(Python3_EXECUTABLE "${_mrmesh_python}")
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG HINTS "${_pybind11_dir}")
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "mrmesh: ${_mrmesh_python} lacks its headers (python3-dev) or pybind11's CMake files; the Python module is not built")
  set(MRMESH_PYTHON_STATUS "the Python headers or pybind11's CMake package are missing (python3-dev, python3-pybind11)" PARENT_SCOPE)
  return()
endif()
message(STATUS "mrmesh: Python module for ${Python3_EXECUTABLE} (${Python3_VERSION})")

set(MRMESH_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
pybind11_add_module(mrmesh_python MODULE NO_EXTRAS Module.cpp)
target_link_libraries(mrmesh_python PRIVATE mrmesh_frontend)
target_include_directories(mrmesh_python PRIVATE ${MRMESH_GENERATED_INCLUDE_DIR})
set_target_properties(mrmesh_python PROPERTIES OUTPUT_NAME _mrmesh CXX_VISIBILITY_PRESET hidden
                      LIBRARY_OUTPUT_DIRECTORY ${MRMESH_PYTHON_DIR}/mrmesh)
configure_file(mrmesh/__init__.py ${MRMESH_PYTHON_DIR}/mrmesh/__init__.py COPYONLY)

# The site directory relative to the prefix, as this interpreter's scheme names it (Debian's
# python3 reads PREFIX/lib/python3.X/dist-packages for PREFIX=/usr/local).
execute_process(COMMAND "${Python3_EXECUTABLE}" -c
  "import site, sysconfig; v = sysconfig.get_python_version(); d = 'dist-packages' if any(p.endswith('dist-packages') for p in site.getsitepackages()) else 'site-packages'; print(f'lib/python{v}/{d}', end='')"
  OUTPUT_VARIABLE _site)
set(MRMESH_PYTHON_INSTALL_DIR "${_site}" CACHE STRING "Where cmake --install puts the mrmesh package, relative to the prefix")
install(TARGETS mrmesh_python LIBRARY DESTINATION ${MRMESH_PYTHON_INSTALL_DIR}/mrmesh)
install(FILES mrmesh/__init__.py DESTINATION ${MRMESH_PYTHON_INSTALL_DIR}/mrmesh)

set(MRMESH_PYTHON_DIR ${MRMESH_PYTHON_DIR} PARENT_SCOPE)
set(MRMESH_PYTHON_EXECUTABLE_FOUND ${Python3_EXECUTABLE} PARENT_SCOPE)
set(MRMESH_PYTHON_INSTALL_DIR ${MRMESH_PYTHON_INSTALL_DIR} PARENT_SCOPE)
