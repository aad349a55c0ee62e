# SPDX-License-Identifier: GPL-3.0-or-later
# The decoder gives the same bits whatever the consumer compiles it with. consumer_build.cpp is
# compiled with every compiler of COMPILERS at -O0 and at -O3 -ffp-contract=fast -march=native
# (GNU mode, where GCC fuses multiply-adds by default; without the -ffp-contract=off of the
# package's own builds, whose -O3 decoder cli_golden checks against the same digests), and each
# build
#  1. passes the contraction probes (consumer_build --probes), and
#  2. decodes every golden stream that carries its connectivity to the PC2 whose SHA-256 is
#     recorded in golden/decoded_sha256.txt (the streams were written by the Release encoder:
#     for lossless.msc this is a bit-exact round trip of the input across builds), and
#  3. given the tool and the sample generator, decodes the lossless stream the tool (the
#     package's build) writes of a 642-vertex, 40-frame sample to the sample's own PC2, byte
#     for byte: the golden streams are too small for a fused multiply-add to show, this one is
#     not (the headers before rounded_arithmetic.h got 957 bytes wrong, GCC and Clang alike).
#   cmake -DCOMPILERS=<c++|c++|...> -DSOURCE=<consumer_build.cpp> -DINCLUDES=<dir|...>
#         -DDEFINITIONS=<def|...> -DGOLDEN_DIR=<golden> -DWORK_DIR=<dir>
#         [-DTOOL=<mesh_sequence_codec> -DSAMPLE=<make_sample_sequence>] -P check_consumer_flags.cmake
cmake_minimum_required(VERSION 3.14)
string(REPLACE "|" ";" compilers "${COMPILERS}")
include("${CMAKE_CURRENT_LIST_DIR}/compile_arguments.cmake")
msc_compile_arguments(package_args)
set(common -std=gnu++17 -pthread ${package_args})
set(configurations "-O0" "-O3 -ffp-contract=fast -march=native")

file(STRINGS "${GOLDEN_DIR}/decoded_sha256.txt" digest_lines)
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(sample "")
if(TOOL AND SAMPLE)
  set(sample "${WORK_DIR}/sample")
  execute_process(COMMAND "${SAMPLE}" "${sample}" --level 3 --frames 40 RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(rc EQUAL 0)
    execute_process(COMMAND "${TOOL}" encode --mesh "${sample}/creature.obj" --frames "${sample}/creature.pc2"
                            -o "${sample}/lossless.msc" --lossless RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  endif()
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "decoder_under_consumer_flags: the sample's lossless stream could not be made: ${err}")
  endif()
endif()
set(builds 0)
foreach(cxx IN LISTS compilers)
  if(NOT cxx)
    continue()
  endif()
  get_filename_component(cxx_name "${cxx}" NAME)
  foreach(configuration IN LISTS configurations)
    separate_arguments(flags UNIX_COMMAND "${configuration}")
    string(MAKE_C_IDENTIFIER "${cxx_name}${configuration}" id)
    set(exe "${WORK_DIR}/${id}")
    execute_process(COMMAND "${cxx}" ${common} ${flags} "${SOURCE}" -o "${exe}"
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "decoder_under_consumer_flags: ${cxx} ${configuration}: the build failed:\n${err}")
    endif()
    execute_process(COMMAND "${exe}" --probes RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "decoder_under_consumer_flags: ${cxx} ${configuration}: ${out}${err}")
    endif()
    string(STRIP "${out}" out)
    set(decoded 0)
    foreach(line IN LISTS digest_lines)
      if(NOT line MATCHES "^([0-9a-f]+)  (.+)\\.msc$")
        message(FATAL_ERROR "decoder_under_consumer_flags: unexpected line in decoded_sha256.txt: ${line}")
      endif()
      set(expected "${CMAKE_MATCH_1}")
      set(name "${CMAKE_MATCH_2}")
      if(name STREQUAL "no_connectivity")
        continue() # needs the reference mesh's file: cli_golden decodes it
      endif()
      set(pc2 "${WORK_DIR}/${id}_${name}.pc2")
      execute_process(COMMAND "${exe}" "${GOLDEN_DIR}/${name}.msc" "${pc2}" RESULT_VARIABLE rc ERROR_VARIABLE err)
      if(NOT rc EQUAL 0)
        message(FATAL_ERROR "decoder_under_consumer_flags: ${cxx} ${configuration}: ${name}.msc does not decode: ${err}")
      endif()
      file(SHA256 "${pc2}" digest)
      if(NOT digest STREQUAL expected)
        message(FATAL_ERROR "decoder_under_consumer_flags: ${cxx} ${configuration}: ${name}.msc decodes to "
                            "${digest}, the recorded digest is ${expected}")
      endif()
      math(EXPR decoded "${decoded} + 1")
    endforeach()
    if(decoded EQUAL 0)
      message(FATAL_ERROR "decoder_under_consumer_flags: no golden stream decoded; is the check still valid?")
    endif()
    set(round_trip "")
    if(sample)
      set(pc2 "${WORK_DIR}/${id}_sample.pc2")
      execute_process(COMMAND "${exe}" "${sample}/lossless.msc" "${pc2}" RESULT_VARIABLE rc ERROR_VARIABLE err)
      if(NOT rc EQUAL 0)
        message(FATAL_ERROR "decoder_under_consumer_flags: ${cxx} ${configuration}: the sample's lossless stream does not decode: ${err}")
      endif()
      execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${pc2}" "${sample}/creature.pc2" RESULT_VARIABLE rc)
      if(NOT rc EQUAL 0)
        message(FATAL_ERROR "decoder_under_consumer_flags: ${cxx} ${configuration}: the sample's lossless stream "
                            "decodes to other bytes than the sample (${pc2} against ${sample}/creature.pc2)")
      endif()
      set(round_trip "; the sample's lossless stream decodes to its input, byte for byte")
    endif()
    message(STATUS "${cxx_name} ${configuration}: ${out}; ${decoded} golden streams decode to their digests${round_trip}")
    math(EXPR builds "${builds} + 1")
  endforeach()
endforeach()
if(builds EQUAL 0)
  message(FATAL_ERROR "decoder_under_consumer_flags: no compiler given")
endif()
file(REMOVE_RECURSE "${WORK_DIR}")
