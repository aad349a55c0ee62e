# SPDX-License-Identifier: GPL-3.0-or-later
# Installs the package from BUILD_DIR into a fresh prefix, then configures, builds and runs
# the consumer project against that prefix only; then configures the examples folder on its
# own against the prefix, and builds and runs one light example of it.
set(prefix "${WORK_DIR}/prefix")
file(REMOVE_RECURSE "${WORK_DIR}")
macro(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}")
  endif()
endmacro()
run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
run(${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${WORK_DIR}/build" -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build "${WORK_DIR}/build")
run("${WORK_DIR}/build/consumer")
message(STATUS "${out}")
if(NOT EXISTS "${prefix}/include/CGAL/Mesh_sequence_compression/Mesh_sequence.h")
  message(FATAL_ERROR "headers not installed")
endif()

# The examples folder, standalone: the package and its dependencies through find_package only.
set(examples "${CMAKE_CURRENT_LIST_DIR}/../../../examples/Mesh_sequence_compression")
run(${CMAKE_COMMAND} -S "${examples}" -B "${WORK_DIR}/examples" -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_BUILD_TYPE=Release)
file(STRINGS "${WORK_DIR}/examples/CMakeCache.txt" found REGEX "^Mesh_sequence_compression_DIR:")
if(NOT found MATCHES "=${prefix}/")
  message(FATAL_ERROR "the examples did not find the installed package: ${found}")
endif()
run(${CMAKE_COMMAND} --build "${WORK_DIR}/examples" --target make_sample_sequence)
run("${WORK_DIR}/examples/make_sample_sequence" "${WORK_DIR}/sample" --level 2 --frames 5)
if(NOT EXISTS "${WORK_DIR}/sample/creature.pc2")
  message(FATAL_ERROR "the standalone make_sample_sequence wrote no sample:\n${out}")
endif()
message(STATUS "examples configured and built standalone against ${prefix}")
