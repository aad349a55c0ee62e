// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Uses the installed headers: builds a sequence from a Surface_mesh and measures it.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_sequence_compression/Mesh_sequence.h>
#include <CGAL/Mesh_sequence_compression/metrics.h>
#include <CGAL/Surface_mesh.h>
#include <iostream>

int main()
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  CGAL::Surface_mesh<K::Point_3> sm;
  auto a = sm.add_vertex(K::Point_3(0, 0, 0)), b = sm.add_vertex(K::Point_3(1, 0, 0)),
       c = sm.add_vertex(K::Point_3(0, 1, 0));
  sm.add_face(a, b, c);
  CGAL::Mesh_sequence_compression::Mesh_sequence seq(sm);
  const double d = CGAL::Mesh_sequence_compression::bounding_box_diagonal(seq);
  std::cout << "consumer: " << seq.number_of_vertices() << " vertices, diagonal " << d << std::endl;
  return (seq.number_of_vertices() == 3 && d > 1.41 && d < 1.42) ? 0 : 1;
}
