#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Hostile-input checks:
#  1. builds the test suite (and the tools its command-line tests run) with AddressSanitizer
#     and UndefinedBehaviorSanitizer (MSC_SANITIZE=ON; clang++, else g++) and runs it through
#     CTest (the documentation, install, decoder-dependency and consumer-flags tests are left
#     to run_tests.sh: they build with their own flags, or run no code of ours);
#  2. builds the decoder fuzzer (MSC_FUZZ=ON, clang++ and libFuzzer), writes its seed corpus
#     (valid streams of the shipped sample, every residual coder and encoder mode), replays
#     the seeds and the stored reproducers, and fuzzes for MSC_FUZZ_SECONDS seconds (default
#     60); any finding fails the script and leaves its reproducer in the fuzz build folder
#     (crash-*, oom-*, timeout-*, leak-*);
#  3. in the same clang build, decodes the golden streams from several threads sharing one
#     decoder, and copies of it, under ThreadSanitizer (decode_concurrently_tsan, decoder-only:
#     seconds to build and run); a data race fails it.
# Build folders: $MSC_ASAN_BUILD (default build/asan) and $MSC_FUZZ_BUILD (default build/fuzz).
#   run_sanitized_tests.sh [tests|fuzz]   one step only (default: both; fuzz includes 3.)
set -euo pipefail
step=${1:-all}
case "$step" in all|tests|fuzz) ;; *) echo "usage: $0 [tests|fuzz]"; exit 2 ;; esac
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh
mkdir -p build
asan_build=${MSC_ASAN_BUILD:-build/asan}
fuzz_build=${MSC_FUZZ_BUILD:-build/fuzz}
fuzz_seconds=${MSC_FUZZ_SECONDS:-60}
jobs=$(nproc)

configure() { # configure BUILD_DIR ARGS...: quiet unless it fails
  local dir=$1
  shift
  mkdir -p "$dir"
  cmake -S . -B "$dir" "$@" > "$dir/configure.log" 2>&1 || { cat "$dir/configure.log"; exit 1; }
}

# ---- 1. the test suite under ASan + UBSan
if [ "$step" != fuzz ]; then
cxx=$(command -v clang++ || command -v g++)
echo "sanitized tests: $cxx, ASan + UBSan, in $asan_build"
configure "$asan_build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$cxx" -DMSC_SANITIZE=ON \
  -DMSC_BUILD_BENCHMARKS=OFF
cmake --build "$asan_build" -j "$jobs"
# halt_on_error: the first report fails its test; detect_leaks: leaks are findings too.
export ASAN_OPTIONS=${ASAN_OPTIONS:-halt_on_error=1:detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# Left out here: numerical properties of the codec on the real sequences (invariance, the
# rate-distortion guard, the number of clusters chosen by rate), checked by the plain run; they
# run code the other cases run (the search over K runs in data/rate control's first encodes),
# with other numbers, and took most of test_codec_shared_data's 22 minutes under the sanitizers.
export MSC_SKIP_CASES=${MSC_SKIP_CASES:-"data/invariance|data/rate-distortion regression guard|data/quality targets|data/number of clusters"}
ctest --test-dir "$asan_build" --output-on-failure -j "$jobs" -E '^(doc_no_warnings|install_and_consume|decoder_needs_no_encoder|decoder_under_consumer_flags)$'
fi
[ "$step" = tests ] && exit 0

# ---- 2. the decoder fuzzer
clangxx=$(command -v clang++) || { echo "run_sanitized_tests: clang++ is needed for the fuzzer"; exit 1; }
echo "decoder fuzzer and concurrent decoding: $clangxx, libFuzzer + ASan + UBSan and TSan, in $fuzz_build"
configure "$fuzz_build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$clangxx" -DMSC_FUZZ=ON \
  -DMSC_BUILD_TESTS=OFF -DMSC_BUILD_EXAMPLES=OFF -DMSC_BUILD_BENCHMARKS=OFF
cmake --build "$fuzz_build" -j "$jobs" --target fuzz_decoder fuzz_seed_corpus decode_concurrently_tsan
fuzz_dir="$fuzz_build/test/Mesh_sequence_compression/fuzz"
# The concurrent decoding under TSan, the seeds and stored reproducers, then fuzzing from
# them; the corpus grown by the run stays in the build folder (never in the repository).
ctest --test-dir "$fuzz_build" --output-on-failure -R '^(decode_concurrently_tsan|fuzz_decoder_replay)$'
mkdir -p "$fuzz_dir/corpus"
"$fuzz_dir/fuzz_decoder" -rss_limit_mb=2048 -malloc_limit_mb=512 -timeout=10 -max_total_time="$fuzz_seconds" \
  -print_final_stats=1 -artifact_prefix="$fuzz_dir/" "$fuzz_dir/corpus" "$fuzz_dir/seed_corpus" \
  > "$fuzz_dir/fuzz.log" 2>&1 \
  || { tail -n 80 "$fuzz_dir/fuzz.log"; echo "decoder fuzzer: FINDING (reproducer in $fuzz_dir)"; exit 1; }
grep -E '^#[0-9]+ +DONE|stat::number_of_executed_units' "$fuzz_dir/fuzz.log" || true
echo "decoder fuzzer: no finding in ${fuzz_seconds} s"
