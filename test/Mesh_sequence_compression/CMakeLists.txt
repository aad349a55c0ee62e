# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.14)
project(Mesh_sequence_compression_Tests LANGUAGES CXX)

# Tests keep their checks: no NDEBUG, whatever the build type.
foreach(flags CMAKE_CXX_FLAGS_RELEASE CMAKE_CXX_FLAGS_RELWITHDEBINFO CMAKE_CXX_FLAGS_MINSIZEREL)
  string(REPLACE "-DNDEBUG" "" ${flags} "${${flags}}")
endforeach()

# msc_add_test(NAME [NO_DATA] [LIBS ...]): one executable NAME from NAME.cpp, registered twice in
# CTest: NAME (cases that need nothing) and NAME_shared_data (cases on ../shared/data, skipped
# when absent); NO_DATA: the program has no such cases, only NAME is registered.
function(msc_add_test name)
  cmake_parse_arguments(ARG "NO_DATA" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::Mesh_sequence_compression ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                             ${PROJECT_SOURCE_DIR}/../../examples/Mesh_sequence_compression)
  target_compile_definitions(${name} PRIVATE MSC_DATA_DIR="${MSC_DATA_DIR}"
                                             MSC_SOURCE_DIR="${PROJECT_SOURCE_DIR}/../..")
  add_test(NAME ${name} COMMAND ${name})
  if(NOT ARG_NO_DATA)
    add_test(NAME ${name}_shared_data COMMAND ${name} --data)
    # the real sequences under the sanitizers take minutes (test_codec: 10 min on 2 cores)
    set_tests_properties(${name}_shared_data PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 3600)
  endif()
endfunction()

# One program per part: the input side (sequence, metrics, I/O), each pipeline stage
# (internal/<stage>/: test_<stage>), the codec as a whole, the baselines.
msc_add_test(test_mesh_sequence NO_DATA)
msc_add_test(test_metrics)
msc_add_test(test_io)
# glTF (IO/glTF_reader.h, IO/glTF_writer.h) needs tinygltf, an optional dependency (Debian:
# libtinygltf-dev), whose CMake package names the target TinyGLTF::TinyGLTF. test_io reads the
# writer's output back with it; test_glTF checks the reader.
find_package(TinyGLTF CONFIG QUIET)
if(TARGET TinyGLTF::TinyGLTF)
  target_link_libraries(test_io PRIVATE TinyGLTF::TinyGLTF)
  target_compile_definitions(test_io PRIVATE MSC_HAVE_TINYGLTF)
  msc_add_test(test_glTF LIBS TinyGLTF::TinyGLTF)
else()
  message(STATUS "tinygltf not found (libtinygltf-dev): test_glTF and the glTF CLI tests are skipped")
endif()

# The installed package works for another project through find_package.
add_test(NAME install_and_consume
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
                 -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install_consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer/run_install_test.cmake)
msc_add_test(test_entropy_coding NO_DATA)
msc_add_test(test_stream_format NO_DATA)
msc_add_test(test_reference_frame)
msc_add_test(test_diffusion_distance)
msc_add_test(test_segmentation)
msc_add_test(test_motion_model NO_DATA)
msc_add_test(test_residual_coding NO_DATA)
msc_add_test(test_rate_control NO_DATA)

# A decoder-only program pulls in nothing of the encoder side: checked on the compiler's
# dependency listing of a file that includes only <CGAL/Mesh_sequence_decoder.h> (the target,
# never built, only gives the include folders and definitions of the package).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_library(msc_decoder_only_probe OBJECT EXCLUDE_FROM_ALL decoder_only/decoder_only.cpp)
  target_link_libraries(msc_decoder_only_probe PRIVATE CGAL::Mesh_sequence_compression)
  add_test(NAME decoder_needs_no_encoder
           COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER}
                   -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/decoder_only/decoder_only.cpp
                   "-DINCLUDES=$<JOIN:$<TARGET_PROPERTY:msc_decoder_only_probe,INCLUDE_DIRECTORIES>,|>"
                   "-DDEFINITIONS=$<JOIN:$<TARGET_PROPERTY:msc_decoder_only_probe,COMPILE_DEFINITIONS>,|>"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/decoder_only/check_decoder_dependencies.cmake)
  # The decoder as consumers compile it: GCC and Clang (those found), -O0 and -O3
  # -ffp-contract=fast -march=native, without the package's -ffp-contract=off; the same bits
  # every time (contraction probes, golden streams' digests, the lossless round trip of a
  # sample the tool encodes). About 45 s of CPU: 4 small builds.
  find_program(MSC_GXX NAMES g++)
  find_program(MSC_CLANGXX NAMES clang++)
  set(msc_sample_round_trip "")
  if(TARGET mesh_sequence_codec AND TARGET make_sample_sequence)
    set(msc_sample_round_trip -DTOOL=$<TARGET_FILE:mesh_sequence_codec> -DSAMPLE=$<TARGET_FILE:make_sample_sequence>)
  endif()
  add_test(NAME decoder_under_consumer_flags
           COMMAND ${CMAKE_COMMAND} "-DCOMPILERS=${MSC_GXX}|${MSC_CLANGXX}"
                   -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/decoder_only/consumer_build.cpp
                   "-DINCLUDES=$<JOIN:$<TARGET_PROPERTY:msc_decoder_only_probe,INCLUDE_DIRECTORIES>,|>"
                   "-DDEFINITIONS=$<JOIN:$<TARGET_PROPERTY:msc_decoder_only_probe,COMPILE_DEFINITIONS>,|>"
                   -DGOLDEN_DIR=${CMAKE_CURRENT_SOURCE_DIR}/golden
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/decoder_under_consumer_flags
                   ${msc_sample_round_trip}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/decoder_only/check_consumer_flags.cmake)
endif()

# The command-line tool, end to end on the shipped sample. glTF output exists when the tool
# was built with TinyGLTF (examples/.../mesh_sequence_codec/CMakeLists.txt finds it the same way).
if(TARGET TinyGLTF::TinyGLTF)
  set(MSC_TOOL_HAS_GLTF ON)
else()
  set(MSC_TOOL_HAS_GLTF OFF)
endif()
if(TARGET mesh_sequence_codec AND TARGET make_sample_sequence)
  # gltf_out: glTF output of the sample; gltf_in: import of the shared glTF files, encode
  # --gltf, decode to .glb (skipped without the shared data)
  set(steps stats compare errors codec no_connectivity formats timing golden verify gltf_in file_safety mesh_input)
  if(MSC_TOOL_HAS_GLTF)
    list(APPEND steps gltf_out)
  endif()
  foreach(step ${steps})
    add_test(NAME cli_${step}
             COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:mesh_sequence_codec>
                     -DSAMPLE=$<TARGET_FILE:make_sample_sequence>
                     -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli_${step} -DSTEP=${step} -DHAS_GLTF=${MSC_TOOL_HAS_GLTF}
                     -DDATA_DIR=${MSC_DATA_DIR} -DGOLDEN_DIR=${CMAKE_CURRENT_SOURCE_DIR}/golden
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli_test.cmake)
  endforeach()
  set_tests_properties(cli_gltf_in PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED: ")
  if(MSC_TOOL_HAS_GLTF)
    # The glTF files the tool wrote, checked by the Khronos glTF validator (npm gltf-validator,
    # installed by scripts/install_dependencies.sh into tools/gltf-validator): no error allowed,
    # warnings printed. Skipped, with its reason, without node (at configure time) or without
    # the validator (code 77); the shared files' test also without the shared data.
    set_tests_properties(cli_gltf_out PROPERTIES FIXTURES_SETUP msc_gltf_files)
    set_tests_properties(cli_gltf_in PROPERTIES FIXTURES_SETUP msc_gltf_shared_files)
    set(MSC_GLTF_VALIDATOR_DIR "${PROJECT_SOURCE_DIR}/../../tools/gltf-validator" CACHE PATH
        "Folder whose node_modules holds the npm package gltf-validator")
    find_program(MSC_NODE node)
    set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/cli_gltf_out)
    set(in_dir ${CMAKE_CURRENT_BINARY_DIR}/cli_gltf_in)
    if(MSC_NODE)
      add_test(NAME gltf_validator
               COMMAND ${MSC_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/gltf/validate.mjs --modules ${MSC_GLTF_VALIDATOR_DIR}
                       ${out_dir}/sample.glb ${out_dir}/sample_step.glb ${out_dir}/sample.gltf ${out_dir}/decoded.glb)
      add_test(NAME gltf_validator_shared_data
               COMMAND ${MSC_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/gltf/validate.mjs --modules ${MSC_GLTF_VALIDATOR_DIR}
                       --skip-if-missing ${in_dir}/horse.glb ${in_dir}/fox.glb ${in_dir}/robot.glb)
    else()
      foreach(t gltf_validator gltf_validator_shared_data)
        add_test(NAME ${t}
                 COMMAND ${CMAKE_COMMAND} -E echo "skipped: node not found (install nodejs and npm, then run scripts/install_dependencies.sh)")
      endforeach()
    endif()
    set_tests_properties(gltf_validator PROPERTIES FIXTURES_REQUIRED msc_gltf_files SKIP_RETURN_CODE 77
                                                   SKIP_REGULAR_EXPRESSION "^skipped: ")
    set_tests_properties(gltf_validator_shared_data PROPERTIES FIXTURES_REQUIRED msc_gltf_shared_files
                                                               SKIP_RETURN_CODE 77 SKIP_REGULAR_EXPRESSION "^skipped: ")
  endif()
endif()
msc_add_test(test_codec)
msc_add_test(test_baselines)
target_include_directories(test_baselines PRIVATE ${PROJECT_SOURCE_DIR}/../../benchmark/Mesh_sequence_compression)
# meshopt_zstd is tested when meshoptimizer and zstd are there (as for rd_benchmark).
find_package(meshoptimizer CONFIG QUIET)
find_path(MSC_ZSTD_INCLUDE_DIR zstd.h)
find_library(MSC_ZSTD_LIBRARY zstd)
if(TARGET meshoptimizer::meshoptimizer AND MSC_ZSTD_INCLUDE_DIR AND MSC_ZSTD_LIBRARY)
  target_link_libraries(test_baselines PRIVATE meshoptimizer::meshoptimizer ${MSC_ZSTD_LIBRARY})
  target_include_directories(test_baselines PRIVATE ${MSC_ZSTD_INCLUDE_DIR})
  target_compile_definitions(test_baselines PRIVATE MSC_HAVE_MESHOPTIMIZER MSC_HAVE_ZSTD)
endif()
