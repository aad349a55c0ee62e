# SPDX-License-Identifier: GPL-3.0-or-later
# The Python module mesh_sequence_compression (pybind11), built by the top-level project when
# Python 3 and pybind11 are found (skipped with a message otherwise). With the tests, CTest
# runs its pytest suite (python/tests) as the test python_bindings.
cmake_minimum_required(VERSION 3.14)
project(Mesh_sequence_compression_Python LANGUAGES CXX)

if(MSC_SANITIZE)
  message(STATUS "Python module: not built with MSC_SANITIZE (an instrumented extension cannot be loaded by an uninstrumented interpreter)")
  return()
endif()
if(CMAKE_VERSION VERSION_LESS 3.18)
  message(STATUS "Python module: skipped, CMake 3.18 or later is needed to find Python's module development files")
  return()
endif()

# The interpreter: the first python3 on the PATH that imports numpy and pytest, else Debian's
# /usr/bin/python3 (where python3-numpy and python3-pytest install them): a pyenv or virtual
# environment python3 earlier on the PATH may lack them. -DPython3_EXECUTABLE=... chooses.
if(NOT Python3_EXECUTABLE)
  find_program(MSC_PYTHON3_ON_PATH python3)
  foreach(candidate IN ITEMS "${MSC_PYTHON3_ON_PATH}" /usr/bin/python3)
    if(candidate AND EXISTS "${candidate}")
      execute_process(COMMAND "${candidate}" -c "import numpy, pytest" RESULT_VARIABLE missing OUTPUT_QUIET ERROR_QUIET)
      if(missing EQUAL 0)
        set(Python3_EXECUTABLE "${candidate}" CACHE FILEPATH "The Python interpreter of the module and of its tests")
        break()
      endif()
    endif()
  endforeach()
endif()
find_package(Python3 3.7 QUIET COMPONENTS Interpreter Development.Module)
if(NOT Python3_FOUND)
  message(STATUS "Python module: Python 3 and its development files not found (python3-dev), the module is skipped")
  return()
endif()
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "Python module: pybind11 not found (pybind11-dev), the module is skipped")
  return()
endif()
message(STATUS "Python module: mesh_sequence_compression for ${Python3_EXECUTABLE} (Python ${Python3_VERSION}, pybind11 ${pybind11_VERSION})")

# No link-time optimisation (pybind11's default in Release builds): the module is one
# translation unit, so it would gain little for its build time. (The codec's bit-exactness
# does not depend on it: internal/support/rounded_arithmetic.h.)
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
pybind11_add_module(mesh_sequence_compression mesh_sequence_compression_module.cpp)
target_link_libraries(mesh_sequence_compression PRIVATE CGAL::Mesh_sequence_compression)
# reports.h: info() and encode()'s statistics report what the command-line tool does
target_include_directories(mesh_sequence_compression PRIVATE
  "${CMAKE_CURRENT_SOURCE_DIR}/../examples/Mesh_sequence_compression/mesh_sequence_codec")
target_compile_definitions(mesh_sequence_compression PRIVATE MSC_PYTHON_VERSION="${Mesh_sequence_compression_VERSION}")

if(BUILD_TESTING AND MSC_BUILD_TESTS)
  execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import numpy, pytest" RESULT_VARIABLE missing OUTPUT_QUIET ERROR_QUIET)
  if(NOT missing EQUAL 0)
    message(WARNING "Python module: ${Python3_EXECUTABLE} cannot import numpy and pytest (python3-numpy, "
                    "python3-pytest): the test python_bindings will fail")
  endif()
  # The shared data as for the C++ tests: $MESH_SEQUENCE_DATA_DIR when set (CTest passes the
  # environment on), else MSC_DATA_DIR; no cache or bytecode written into the source tree.
  add_test(NAME python_bindings
           COMMAND "${Python3_EXECUTABLE}" -m pytest -q -rs -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}/tests")
  set_tests_properties(python_bindings PROPERTIES
    ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:mesh_sequence_compression>;PYTHONDONTWRITEBYTECODE=1;MSC_DATA_DIR=${MSC_DATA_DIR}")
endif()
