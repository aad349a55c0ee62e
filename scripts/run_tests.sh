#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs the dependencies, builds everything with the tests' checks enabled, and runs the
# whole test suite through CTest; then the hostile-input checks of run_sanitized_tests.sh: the
# suite again under AddressSanitizer + UndefinedBehaviorSanitizer, the decoder fuzzer
# (seeds, stored reproducers, a one-minute run) and the concurrent decoding of the golden
# streams under ThreadSanitizer. MSC_SANITIZED=0 skips the second part.
# Shared real data is looked up in ../shared/data or $MESH_SEQUENCE_DATA_DIR; its tests are
# skipped with a message when it is absent.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh
mkdir -p build
build=build/tests
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DMSC_BUILD_TESTS=ON > "$build.configure.log" 2>&1 \
  || { mkdir -p build; cat "$build.configure.log"; exit 1; }
cmake --build "$build" -j "$(nproc)"
ctest --test-dir "$build" --output-on-failure -j "$(nproc)"
if [ "${MSC_SANITIZED:-1}" != 0 ]; then
  bash scripts/run_sanitized_tests.sh
fi
