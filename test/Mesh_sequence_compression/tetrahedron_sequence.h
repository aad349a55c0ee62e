// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Test support: a tiny sequence with hand-computable properties, shared by the tests of the
// sequence container and of the metrics.

#ifndef MSC_TEST_TETRAHEDRON_SEQUENCE_H
#define MSC_TEST_TETRAHEDRON_SEQUENCE_H

#include <CGAL/Mesh_sequence_compression/Mesh_sequence.h>

#include <cstddef>
#include <vector>

namespace msc_test {

// A small sequence: a tetrahedron moving in F frames.
inline CGAL::Mesh_sequence_compression::Mesh_sequence tetrahedron_sequence(std::size_t F)
{
  CGAL::Mesh_sequence_compression::Mesh_sequence seq(4, {{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {0, 2, 3}});
  for(std::size_t f = 0; f < F; ++f) {
    const double s = double(f);
    std::vector<double> xyz = {0 + s, 0, 0, 1 + s, 0, 0, 0, 1, s, 0, 0, 1 + 2 * s};
    seq.append_frame(xyz.data());
  }
  return seq;
}

} // namespace msc_test

#endif // MSC_TEST_TETRAHEDRON_SEQUENCE_H
