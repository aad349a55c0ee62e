#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs the dependencies, builds the command-line tool, makes the shipped sample (an
# animated articulated creature) and runs the main job on it: compress, decompress, compare.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh
build=build/demo
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DMSC_BUILD_TESTS=OFF -DMSC_BUILD_BENCHMARKS=OFF > /dev/null
cmake --build "$build" -j "$(nproc)" --target mesh_sequence_codec make_sample_sequence
examples="$build/examples/Mesh_sequence_compression"
tool="$examples/mesh_sequence_codec/mesh_sequence_codec"
"$examples/make_sample_sequence" "$build/sample"
# Compress the sample at 4 bits per vertex per frame, decompress it, and measure the error.
sample="$build/sample"
"$tool" encode --mesh "$sample/creature.obj" --frames "$sample/creature.pc2" -o "$sample/creature.msc" --bpvf 4
"$tool" decode "$sample/creature.msc" -o "$sample/creature_decoded.pc2"
"$tool" compare --mesh "$sample/creature.obj" --frames "$sample/creature.pc2" --against "$sample/creature_decoded.pc2"
