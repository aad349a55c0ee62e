// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writes the package's sample, an animated articulated creature, as OUT/creature.obj
// (connectivity and frame 0) and OUT/creature.pc2 (every frame).
//   make_sample_sequence OUT [--level L] [--frames F]

#include "sample_sequence.h"

#include <CGAL/Mesh_sequence_compression/IO/PC2.h>
#include <CGAL/Mesh_sequence_compression/IO/mesh_sequence_io.h>

#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>

int main(int argc, char** argv)
{
  namespace MSC = CGAL::Mesh_sequence_compression;
  if(argc < 2) {
    std::cerr << "usage: make_sample_sequence OUT_FOLDER [--level L] [--frames F]\n";
    return 2;
  }
  unsigned level = 4;
  std::size_t frames = 120;
  for(int i = 2; i + 1 < argc; i += 2) {
    if(std::strcmp(argv[i], "--level") == 0) level = unsigned(std::stoul(argv[i + 1]));
    else if(std::strcmp(argv[i], "--frames") == 0) frames = std::stoul(argv[i + 1]);
    else { std::cerr << "make_sample_sequence: unknown option " << argv[i] << "\n"; return 2; }
  }
  if(level > 7 || frames < 1 || frames > 100000) {
    std::cerr << "make_sample_sequence: --level must be at most 7 and --frames in [1, 100000]\n";
    return 2;
  }
  try {
    const std::filesystem::path out(argv[1]);
    std::filesystem::create_directories(out);
    const MSC::Mesh_sequence seq = MSC::examples::make_sample_sequence(level, frames);
    MSC::IO::write_OBJ((out / "creature.obj").string(), seq, 0);
    MSC::IO::write_PC2((out / "creature.pc2").string(), seq);
    std::cout << "wrote " << (out / "creature.obj").string() << " and " << (out / "creature.pc2").string() << ": "
              << seq.number_of_vertices() << " vertices, " << seq.number_of_frames() << " frames\n";
  } catch(const std::exception& e) {
    std::cerr << "make_sample_sequence: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
