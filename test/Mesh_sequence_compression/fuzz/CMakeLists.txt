# SPDX-License-Identifier: GPL-3.0-or-later
# The decoder fuzzer (MSC_FUZZ=ON, clang++ only): fuzz_decoder (libFuzzer + ASan + UBSan),
# make_seed_corpus and its output seed_corpus/ (valid streams of the shipped sample of every
# residual coder and encoder mode, made at build time, never stored), and a CTest replaying
# the seeds and the stored regressions.
#
#   cmake -S . -B build/fuzz -DCMAKE_CXX_COMPILER=clang++ -DMSC_FUZZ=ON
#   cmake --build build/fuzz --target fuzz_decoder fuzz_seed_corpus
#   build/fuzz/test/Mesh_sequence_compression/fuzz/fuzz_decoder -rss_limit_mb=2048 -malloc_limit_mb=512 \
#     -timeout=10 -max_total_time=60 CORPUS_DIR build/fuzz/test/Mesh_sequence_compression/fuzz/seed_corpus
#
# A long run, faster without the sanitizers, and the line coverage of its corpus:
#   cmake ... -B build/fuzz_plain -DMSC_FUZZ_SANITIZERS=fuzzer          (then fuzz as above)
#   cmake ... -B build/fuzz_cov -DMSC_FUZZ_SANITIZERS=fuzzer \
#     "-DCMAKE_CXX_FLAGS=-fprofile-instr-generate -fcoverage-mapping" -DCMAKE_EXE_LINKER_FLAGS=-fprofile-instr-generate
#   LLVM_PROFILE_FILE=corpus.profraw build/fuzz_cov/.../fuzz_decoder -runs=0 CORPUS_DIR
#   llvm-profdata merge -sparse corpus.profraw -o corpus.profdata
#   llvm-cov report build/fuzz_cov/.../fuzz_decoder -instr-profile=corpus.profdata \
#     include/CGAL/Mesh_sequence_decoder.h include/CGAL/Mesh_sequence_compression/internal/*/*.h

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MSC_FUZZ=ON needs clang++ (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

# The decoder keeps its checks (CGAL preconditions, asserts): no NDEBUG.
foreach(flags CMAKE_CXX_FLAGS_RELEASE CMAKE_CXX_FLAGS_RELWITHDEBINFO CMAKE_CXX_FLAGS_MINSIZEREL)
  string(REPLACE "-DNDEBUG" "" ${flags} "${${flags}}")
endforeach()

# The sanitizers of the fuzzer: ASan + UBSan by default; "fuzzer,undefined" or "fuzzer" give
# a faster binary for long runs (and, with -fprofile-instr-generate -fcoverage-mapping in
# CMAKE_CXX_FLAGS, one for line coverage of the corpus).
set(MSC_FUZZ_SANITIZERS "fuzzer,address,undefined" CACHE STRING "-fsanitize= list of the decoder fuzzer")
set(msc_fuzz_flags -fsanitize=${MSC_FUZZ_SANITIZERS} -fno-omit-frame-pointer -g)
if(MSC_FUZZ_SANITIZERS MATCHES "undefined")
  list(APPEND msc_fuzz_flags -fno-sanitize-recover=undefined)
endif()
add_executable(fuzz_decoder fuzz_decoder.cpp)
target_link_libraries(fuzz_decoder PRIVATE CGAL::Mesh_sequence_compression)
# the seed corpus' meshes, for the streams without connectivity
target_include_directories(fuzz_decoder PRIVATE ${PROJECT_SOURCE_DIR}/examples/Mesh_sequence_compression)
target_compile_options(fuzz_decoder PRIVATE ${msc_fuzz_flags})
target_link_options(fuzz_decoder PRIVATE ${msc_fuzz_flags})

add_executable(make_seed_corpus make_seed_corpus.cpp)
target_link_libraries(make_seed_corpus PRIVATE CGAL::Mesh_sequence_compression)
target_include_directories(make_seed_corpus PRIVATE ${PROJECT_SOURCE_DIR}/examples/Mesh_sequence_compression)

set(MSC_FUZZ_SEED_DIR ${CMAKE_CURRENT_BINARY_DIR}/seed_corpus)
add_custom_command(OUTPUT ${MSC_FUZZ_SEED_DIR}/.stamp
                   COMMAND ${CMAKE_COMMAND} -E rm -rf ${MSC_FUZZ_SEED_DIR}
                   COMMAND make_seed_corpus ${MSC_FUZZ_SEED_DIR}
                   COMMAND ${CMAKE_COMMAND} -E touch ${MSC_FUZZ_SEED_DIR}/.stamp
                   DEPENDS make_seed_corpus
                   COMMENT "Writing the decoder fuzzer's seed corpus")
add_custom_target(fuzz_seed_corpus ALL DEPENDS ${MSC_FUZZ_SEED_DIR}/.stamp)

# Every seed and every stored reproducer of a finding (regressions/, one small .msc file each)
# decodes without a finding: with -runs=0, libFuzzer runs the inputs of the folders once and
# fails on a finding.
add_test(NAME fuzz_decoder_replay
         COMMAND fuzz_decoder -rss_limit_mb=2048 -malloc_limit_mb=512 -timeout=30 -runs=0
                 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/replay- ${MSC_FUZZ_SEED_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/regressions)

# ThreadSanitizer: the golden streams decoded from several threads sharing one decoder, and
# copies of it (decoder_only/decode_concurrently.cpp; decoder-only, so it builds in seconds;
# test_codec's concurrency case checks the same under TSan only at a cost CI cannot pay).
set(msc_tsan_flags -fsanitize=thread -fno-omit-frame-pointer -g)
add_executable(decode_concurrently_tsan ../decoder_only/decode_concurrently.cpp)
target_link_libraries(decode_concurrently_tsan PRIVATE CGAL::Mesh_sequence_compression)
target_compile_options(decode_concurrently_tsan PRIVATE ${msc_tsan_flags})
target_link_options(decode_concurrently_tsan PRIVATE ${msc_tsan_flags})
add_test(NAME decode_concurrently_tsan
         COMMAND decode_concurrently_tsan ${CMAKE_CURRENT_SOURCE_DIR}/../golden 4)
# the first report fails the test
set_tests_properties(decode_concurrently_tsan PROPERTIES ENVIRONMENT "TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1")
