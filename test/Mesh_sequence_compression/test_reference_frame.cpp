// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of the reference-frame stage: the static mesh coder of frame 0 (connectivity,
// vertex and face order, geometry), its round trips and its rejection of bad input.

#include "test_support.h"

#include <CGAL/Mesh_sequence_compression/internal/reference_frame/Static_mesh_coder.h>
#include <CGAL/Mesh_sequence_compression/internal/support/byte_io.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace MSC = CGAL::Mesh_sequence_compression;
namespace MI = CGAL::Mesh_sequence_compression::internal;

// ------------------------------------------------------------------------ static mesh coder
namespace {

typedef MI::Static_mesh_triangle Tri;
struct Test_mesh { std::vector<double> xyz; std::vector<Tri> tris; std::size_t V() const { return xyz.size() / 3; } };

Test_mesh icosphere(int levels, double r = 1.0, std::array<double, 3> c = {{0, 0, 0}})
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<std::array<double, 3> > p = {{{-1, t, 0}}, {{1, t, 0}}, {{-1, -t, 0}}, {{1, -t, 0}}, {{0, -1, t}}, {{0, 1, t}},
    {{0, -1, -t}}, {{0, 1, -t}}, {{t, 0, -1}}, {{t, 0, 1}}, {{-t, 0, -1}}, {{-t, 0, 1}}};
  std::vector<Tri> f = {{{0, 11, 5}}, {{0, 5, 1}}, {{0, 1, 7}}, {{0, 7, 10}}, {{0, 10, 11}}, {{1, 5, 9}}, {{5, 11, 4}},
    {{11, 10, 2}}, {{10, 7, 6}}, {{7, 1, 8}}, {{3, 9, 4}}, {{3, 4, 2}}, {{3, 2, 6}}, {{3, 6, 8}}, {{3, 8, 9}}, {{4, 9, 5}},
    {{2, 4, 11}}, {{6, 2, 10}}, {{8, 6, 7}}, {{9, 8, 1}}};
  for(int l = 0; l < levels; ++l) {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> mid;
    auto m = [&](std::size_t a, std::size_t b) {
      auto k = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = mid.find(k);
      if(it != mid.end()) return it->second;
      p.push_back({{(p[a][0] + p[b][0]) / 2, (p[a][1] + p[b][1]) / 2, (p[a][2] + p[b][2]) / 2}});
      mid[k] = p.size() - 1;
      return p.size() - 1;
    };
    std::vector<Tri> g;
    for(const Tri& tr : f) {
      const std::size_t a = m(tr[0], tr[1]), b = m(tr[1], tr[2]), cc = m(tr[2], tr[0]);
      g.push_back({{tr[0], a, cc}}); g.push_back({{tr[1], b, a}}); g.push_back({{tr[2], cc, b}}); g.push_back({{a, b, cc}});
    }
    f.swap(g);
  }
  Test_mesh out;
  for(auto& q : p) {
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
    for(int a = 0; a < 3; ++a) out.xyz.push_back(c[a] + r * q[a] / n);
  }
  out.tris = f;
  return out;
}

Test_mesh grid(std::size_t nx, std::size_t ny)
{
  Test_mesh g;
  for(std::size_t j = 0; j < ny; ++j)
    for(std::size_t i = 0; i < nx; ++i) {
      g.xyz.push_back(double(i)); g.xyz.push_back(double(j)); g.xyz.push_back(0.1 * std::sin(0.3 * i + 0.2 * j));
    }
  for(std::size_t j = 0; j + 1 < ny; ++j)
    for(std::size_t i = 0; i + 1 < nx; ++i) {
      const std::size_t a = j * nx + i, b = a + 1, c = a + nx, d = c + 1;
      g.tris.push_back({{a, b, d}});
      g.tris.push_back({{a, d, c}});
    }
  return g;
}

void append(Test_mesh& m, const Test_mesh& o)
{
  const std::size_t off = m.V();
  m.xyz.insert(m.xyz.end(), o.xyz.begin(), o.xyz.end());
  for(Tri t : o.tris) m.tris.push_back({{t[0] + off, t[1] + off, t[2] + off}});
}

// Renumbers the vertices with a random permutation and shuffles and rotates the faces.
Test_mesh scramble(const Test_mesh& m, unsigned seed)
{
  std::mt19937 rng(seed);
  std::vector<std::size_t> perm(m.V());
  for(std::size_t i = 0; i < perm.size(); ++i) perm[i] = i;
  std::shuffle(perm.begin(), perm.end(), rng);
  Test_mesh o;
  o.xyz.resize(m.xyz.size());
  for(std::size_t v = 0; v < m.V(); ++v)
    for(int a = 0; a < 3; ++a) o.xyz[3 * perm[v] + a] = m.xyz[3 * v + a];
  for(Tri t : m.tris) {
    const unsigned r = rng() % 3;
    o.tris.push_back({{perm[t[r]], perm[t[(r + 1) % 3]], perm[t[(r + 2) % 3]]}});
  }
  std::shuffle(o.tris.begin(), o.tris.end(), rng);
  return o;
}

// Encodes, decodes and checks: same triangles (order and rotation), positions within half a
// step per axis, decoder output bit-identical to what the encoder reports.
// Without face order, the triangles must be the same set of oriented triangles.
bool same_oriented_triangles(std::vector<Tri> a, std::vector<Tri> b)
{
  auto canon = [](std::vector<Tri>& v) {
    for(Tri& t : v) std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    std::sort(v.begin(), v.end());
  };
  canon(a); canon(b);
  return a == b;
}

MI::Static_mesh_encoding check_round_trip(const Test_mesh& m, unsigned bits, const std::string& name,
                                          bool preserve_face_order = true, bool cubic = false)
{
  MI::Static_mesh_coder_options o;
  o.bits = bits;
  o.preserve_face_order = preserve_face_order;
  o.cubic_cells = cubic;
  MI::Static_mesh_encoding e = MI::encode_static_mesh(m.xyz.data(), m.V(), m.tris, o);
  MI::Decoded_static_mesh d = MI::decode_static_mesh(e.bytes);
  MSC_CHECK(d.number_of_vertices == m.V());
  if(preserve_face_order) MSC_CHECK(d.triangles == m.tris);
  else MSC_CHECK(same_oriented_triangles(d.triangles, m.tris));
  MSC_CHECK(d.quantized == e.quantized);
  MSC_CHECK(d.positions.size() == e.dequantized.size()
            && (d.positions.empty()
                || std::memcmp(d.positions.data(), e.dequantized.data(), 8 * d.positions.size()) == 0));
  MSC_CHECK(MI::static_mesh_dequantized_positions(m.xyz.data(), m.V(), bits, cubic) == e.dequantized);
  double worst = 0.0; // error / bound
  for(std::size_t i = 0; i < m.xyz.size() && d.positions.size() == m.xyz.size(); ++i) {
    const int a = int(i % 3);
    const double bound = (e.grid.hi[a] - e.grid.lo[a]) / double((1u << bits) - 1) / 2.0
                         + 1e-12 * (std::abs(e.grid.hi[a]) + std::abs(e.grid.lo[a]) + 1.0);
    worst = std::max(worst, std::abs(d.positions[i] - m.xyz[i]) / bound);
  }
  MSC_CHECK(worst <= 1.0);
  const MI::Static_mesh_coding_statistics& s = e.statistics;
  const double V = double(std::max<std::size_t>(1, m.V()));
  std::cout << "  " << name << (preserve_face_order ? "" : " [faces unordered]") << (cubic ? " [cubic]" : "") << ": V " << m.V() << ", F " << m.tris.size() << ", " << bits << " bits: "
            << 8.0 * s.total() / V << " bits/vertex (connectivity " << 8.0 * s.connectivity / V
            << ", vertex order " << 8.0 * s.vertex_order / V << ", face order " << 8.0 * s.face_order / V
            << ", geometry " << 8.0 * s.geometry / V << "), max error / half step " << worst << std::endl;
  return e;
}

} // namespace

MSC_TEST_CASE("static_mesh/closed_icosphere")
{
  const Test_mesh m = icosphere(3);
  for(unsigned bits : {4u, 12u, 24u}) check_round_trip(m, bits, "icosphere(3)");
  check_round_trip(scramble(m, 7), 12, "icosphere(3) scrambled");
}

MSC_TEST_CASE("static_mesh/open_grid")
{
  check_round_trip(grid(30, 20), 12, "grid 30x20");
  check_round_trip(grid(2, 2), 12, "grid 2x2");
  check_round_trip(scramble(grid(17, 9), 3), 10, "grid 17x9 scrambled");
}

MSC_TEST_CASE("static_mesh/several_components")
{
  Test_mesh m = icosphere(2);
  append(m, icosphere(1, 0.5, {{3, 0, 0}}));
  append(m, grid(5, 4));
  append(m, icosphere(0, 2.0, {{-4, 1, 0}}));
  check_round_trip(m, 12, "4 components");
  check_round_trip(scramble(m, 11), 12, "4 components scrambled");
  check_round_trip(scramble(m, 11), 12, "4 components scrambled", false, true);
  // Two spheres sharing one vertex (a non-manifold vertex): weld vertex 0 of the second.
  Test_mesh w = icosphere(1);
  Test_mesh s2 = icosphere(1, 1.0, {{2, 0, 0}});
  const std::size_t off = w.V();
  append(w, s2);
  for(Tri& t : w.tris)
    for(std::size_t& v : t)
      if(v == off) v = 0;
  check_round_trip(w, 12, "two spheres sharing a vertex (+1 isolated)");
}

MSC_TEST_CASE("static_mesh/soup_non_manifold_isolated")
{
  Test_mesh m;
  // vertices 0..6, 7 isolated
  const double p[8][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {1, 1, 1}, {2, 2, 0}, {5, 5, 5}};
  for(auto& q : p) m.xyz.insert(m.xyz.end(), q, q + 3);
  m.tris = {{{0, 1, 2}}, {{1, 0, 3}}, {{0, 1, 4}}, // edge 0-1 shared by three faces, one flipped
            {{2, 1, 5}}, {{5, 1, 2}},             // the same triangle twice, opposite orientations
            {{2, 5, 6}}, {{4, 5, 6}}, {{0, 2, 1}}};// duplicated face 0 flipped
  check_round_trip(m, 12, "soup");
  check_round_trip(scramble(m, 5), 8, "soup scrambled");
  check_round_trip(scramble(m, 5), 8, "soup scrambled", false, false);
  // random soup
  std::mt19937 rng(9);
  Test_mesh r;
  for(int i = 0; i < 60; ++i) r.xyz.push_back(double(rng() % 1000) / 7.0);
  for(int f = 0; f < 50; ++f) {
    std::size_t a = rng() % 20, b = rng() % 20, c = rng() % 20;
    if(a == b || b == c || a == c) continue;
    r.tris.push_back({{a, b, c}});
  }
  check_round_trip(r, 12, "random soup");
}

MSC_TEST_CASE("static_mesh/tiny_meshes")
{
  Test_mesh t;
  t.xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  t.tris = {{{0, 1, 2}}};
  check_round_trip(t, 12, "single triangle");
  t.tris = {{{2, 0, 1}}};
  check_round_trip(t, 12, "single rotated triangle");
  Test_mesh pts;
  pts.xyz = {1, 2, 3, 1, 2, 3, -1, 0, 7};
  check_round_trip(pts, 12, "3 points, no face");
  Test_mesh empty;
  check_round_trip(empty, 12, "empty");
  Test_mesh flat; // zero extent on two axes
  flat.xyz = {0, 0, 0, 1, 0, 0, 2, 0, 0};
  flat.tris = {{{0, 1, 2}}};
  check_round_trip(flat, 12, "degenerate box");
}

MSC_TEST_CASE("static_mesh/invalid_input")
{
  Test_mesh t;
  t.xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  t.tris = {{{0, 1, 3}}};
  MSC_CHECK_THROWS(MI::encode_static_mesh(t.xyz, t.tris), MSC::Invalid_input_error, "vertex");
  t.tris = {{{0, 1, 1}}};
  MSC_CHECK_THROWS(MI::encode_static_mesh(t.xyz, t.tris), MSC::Invalid_input_error, "repeats");
  t.tris = {{{0, 1, 2}}};
  MSC_CHECK_THROWS(MI::encode_static_mesh(t.xyz, t.tris, 3), MSC::Invalid_input_error, "bits");
  t.xyz[4] = std::numeric_limits<double>::quiet_NaN();
  MSC_CHECK_THROWS(MI::encode_static_mesh(t.xyz, t.tris), MSC::Invalid_input_error, "non-finite");
}

MSC_TEST_CASE("static_mesh/truncated_and_corrupted")
{
  Test_mesh m = icosphere(1);
  append(m, grid(4, 3));
  m.xyz.insert(m.xyz.end(), {9, 9, 9});
  const MI::Static_mesh_encoding e = MI::encode_static_mesh(m.xyz, m.tris, 12);
  std::size_t wrong = 0;
  for(std::size_t len = 0; len < e.bytes.size(); ++len) {
    std::vector<std::uint8_t> b(e.bytes.begin(), e.bytes.begin() + len); // own buffer: ASan sees overreads
    try { (void)MI::decode_static_mesh(b); ++wrong; }
    catch(const MSC::Corrupted_stream_error&) {}
  }
  MSC_CHECK(wrong == 0); // every truncation is detected (section lengths)
  std::mt19937 rng(17);
  std::size_t thrown = 0, decoded = 0, other = 0;
  for(int trial = 0; trial < 3000; ++trial) {
    std::vector<std::uint8_t> b = e.bytes;
    const int flips = 1 + int(rng() % 4);
    for(int k = 0; k < flips; ++k) b[rng() % b.size()] ^= std::uint8_t(1u << (rng() % 8));
    if(trial % 10 == 0) b.resize(rng() % (b.size() + 1));
    try {
      MI::Decoded_static_mesh d = MI::decode_static_mesh(b);
      ++decoded;
      bool ok = d.positions.size() == 3 * d.number_of_vertices;
      for(const Tri& t : d.triangles)
        ok = ok && t[0] < d.number_of_vertices && t[1] < d.number_of_vertices && t[2] < d.number_of_vertices
             && t[0] != t[1] && t[1] != t[2] && t[0] != t[2];
      MSC_CHECK(ok);
    } catch(const MSC::Corrupted_stream_error&) { ++thrown; }
    catch(...) { ++other; }
  }
  std::cout << "  3000 corrupted streams: " << thrown << " rejected, " << decoded
            << " decoded to a valid mesh (no CRC at this level)" << std::endl;
  MSC_CHECK(other == 0);
  // Hostile headers: huge counts in a tiny buffer must be refused before allocating.
  std::vector<std::uint8_t> h;
  MI::Byte_writer w(h);
  w.write_u8(1); w.write_u8(12); w.write_varint(std::uint64_t(1) << 27); w.write_varint(std::uint64_t(1) << 28);
  for(int i = 0; i < 6; ++i) w.write_f64(double(i));
  w.write_u8(0);
  for(int i = 0; i < 4; ++i) w.write_varint(4);
  for(int i = 0; i < 16; ++i) w.write_u8(0);
  MSC_CHECK_THROWS(MI::decode_static_mesh(h), MSC::Corrupted_stream_error, "too large");
  h[0] = 2;
  MSC_CHECK_THROWS(MI::decode_static_mesh(h), MSC::Corrupted_stream_error, "version");
}

namespace {

// Minimal OBJ reader: `v x y z` and `f a b c` (1-based, `a/b/c` forms accepted) lines.
bool read_obj(const std::string& path, Test_mesh& m)
{
  std::ifstream in(path);
  if(!in) return false;
  std::string line;
  while(std::getline(in, line)) {
    std::istringstream ss(line);
    std::string tag;
    ss >> tag;
    if(tag == "v") {
      double x, y, z;
      ss >> x >> y >> z;
      m.xyz.insert(m.xyz.end(), {x, y, z});
    } else if(tag == "f") {
      std::vector<std::size_t> idx;
      std::string tok;
      while(ss >> tok) idx.push_back(std::stoul(tok.substr(0, tok.find('/'))) - 1);
      for(std::size_t k = 1; k + 1 < idx.size(); ++k) m.tris.push_back({{idx[0], idx[k], idx[k + 1]}});
    }
  }
  return true;
}

} // namespace

MSC_TEST_CASE("data/static_mesh/frame0_round_trip")
{
  const std::filesystem::path dir = msc_test::require_data_dir();
  for(const char* name : {"cow/cow_frame0000.obj", "dance/dance_frame0000.obj",
                          "chicken_crossing/chicken_crossing_frame0000.obj",
                          "horse_gallop/horse_gallop_frame0000.obj", "samba/samba_frame0000.obj"}) {
    Test_mesh m;
    if(!read_obj((dir / name).string(), m)) { std::cout << "  missing " << name << std::endl; continue; }
    check_round_trip(m, 12, name);
    check_round_trip(m, 12, name, false, true);
  }
}

MSC_TEST_MAIN()
