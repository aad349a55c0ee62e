// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of the I/O of the package: PC2 and MDD point caches, glTF output (read back with
// tinygltf, when found), reference meshes, sequences of mesh
// files, OBJ output and atomic file replacement. Test files are made here, byte by byte
// where the format matters, so that the readers are checked against an independent encoder.

#include <CGAL/Mesh_sequence_compression/Frame_timing.h>
#include <CGAL/Mesh_sequence_compression/IO/MDD.h>
#include <CGAL/Mesh_sequence_compression/IO/PC2.h>
#include <CGAL/Mesh_sequence_compression/IO/mesh_sequence_io.h>
#ifdef MSC_HAVE_TINYGLTF
#include <CGAL/Mesh_sequence_compression/IO/glTF_writer.h>
#endif
#include <CGAL/Mesh_sequence_compression/IO/temporary_files.h>
#include <CGAL/Mesh_sequence_compression/internal/support/atomic_file.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include "test_support.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <new>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#ifdef __unix__
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#endif

// ---------------------------------------------------------------- allocation probe
// The largest single allocation made while `g_probe` is on, to check that absurd PC2
// headers are rejected before memory is reserved for them.
static std::atomic<bool> g_probe{false};
static std::atomic<std::size_t> g_largest_allocation{0};

void* operator new(std::size_t n)
{
  if(g_probe.load(std::memory_order_relaxed)) {
    std::size_t cur = g_largest_allocation.load();
    while(n > cur && !g_largest_allocation.compare_exchange_weak(cur, n)) {}
  }
  if(void* p = std::malloc(n == 0 ? 1 : n))
    return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

namespace MSC = CGAL::Mesh_sequence_compression;
namespace fs = std::filesystem;
using MSC::Mesh_sequence;
using MSC::IO_error;
using MSC::Invalid_input_error;

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Surface_mesh;
typedef CGAL::Polyhedron_3<K> Polyhedron;

// ---------------------------------------------------------------- helpers

// A temporary folder removed at the end of the case, also when a check aborts it.
struct Temp_dir
{
  fs::path path = msc_test::temp_dir("io");
  ~Temp_dir() { std::error_code ec; fs::remove_all(path, ec); }
};

std::uint32_t bits_of(float f) { std::uint32_t u; std::memcpy(&u, &f, 4); return u; }
float float_of(std::uint32_t u) { float f; std::memcpy(&f, &u, 4); return f; }
std::uint64_t bits_of(double d) { std::uint64_t u; std::memcpy(&u, &d, 8); return u; }

// An independent little-endian PC2 encoder.
struct Bytes
{
  std::string b;
  void u32(std::uint32_t u) { for(int i = 0; i < 4; ++i) b.push_back(char((u >> (8 * i)) & 0xFF)); }
  void i32(std::int32_t i) { u32(static_cast<std::uint32_t>(i)); }
  void f32(float f) { u32(bits_of(f)); }
};

Bytes pc2_header(std::int32_t points, std::int32_t samples, std::int32_t version = 1,
                 float start = 0.f, float rate = 1.f)
{
  Bytes h;
  h.b.append("POINTCACHE2", 11);
  h.b.push_back('\0');
  h.i32(version); h.i32(points); h.f32(start); h.f32(rate); h.i32(samples);
  return h;
}

// A PC2 file of `points` points and `samples` samples: coordinate c of vertex v in sample s is
// value(s, v, c).
template <typename Value>
std::string pc2_bytes(std::int32_t points, std::int32_t samples, Value value, float start = 0.f)
{
  Bytes b = pc2_header(points, samples, 1, start);
  for(int s = 0; s < samples; ++s)
    for(int v = 0; v < points; ++v)
      for(int c = 0; c < 3; ++c)
        b.f32(value(s, v, c));
  return b.b;
}

float simple_value(int s, int v, int c) { return float(s) * 100.f + float(v) + 0.25f * float(c); }

void write_bytes(const fs::path& p, const std::string& bytes)
{
  std::ofstream os(p, std::ios::binary);
  os.write(bytes.data(), std::streamsize(bytes.size()));
  MSC_REQUIRE(os.good());
}

std::string read_bytes(const fs::path& p)
{
  std::ifstream is(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(is), std::istreambuf_iterator<char>());
}

void write_text(const fs::path& p, const std::string& text) { write_bytes(p, text); }

std::size_t count_files(const fs::path& dir)
{
  return std::size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

// A sequence of V vertices (no triangles) whose frames come from the given values.
Mesh_sequence points_only(std::size_t V, const std::vector<std::vector<double> >& frames)
{
  Mesh_sequence seq(V, {});
  for(const std::vector<double>& f : frames)
    seq.append_frame(f.data());
  return seq;
}

// A tetrahedron written with a shuffled vertex order, plus an isolated vertex (index 2).
// Vertex i is at (i, 10 i + 1, -i / 4) so its position identifies it.
const char* tetra_obj =
  "# tetrahedron, vertex 2 isolated\n"
  "v 0 1 -0\n"
  "v 1 11 -0.25\n"
  "v 2 21 -0.5\n"
  "v 3 31 -0.75\n"
  "v 4 41 -1\n"
  "f 1 4 2\n"
  "f 1 5 4\n"
  "f 1 2 5\n"
  "f 2 4 5\n";
const std::vector<Mesh_sequence::Triangle> tetra_triangles = {{{0, 3, 1}}, {{0, 4, 3}}, {{0, 1, 4}}, {{1, 3, 4}}};
std::array<double, 3> tetra_point(std::size_t i) { return {{double(i), 10.0 * double(i) + 1.0, -double(i) / 4.0}}; }

std::string tetra_obj_shifted(double shift)
{
  std::ostringstream os;
  os.precision(17);
  for(std::size_t i = 0; i < 5; ++i) {
    const std::array<double, 3> p = tetra_point(i);
    os << "v " << p[0] + shift << ' ' << p[1] << ' ' << p[2] << '\n';
  }
  for(const auto& t : tetra_triangles)
    os << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  return os.str();
}

template <typename Mesh>
void check_reference_order(const Mesh& tm)
{
  MSC_REQUIRE(num_vertices(tm) == 5);
  MSC_REQUIRE(num_faces(tm) == 4);
  auto vim = CGAL::get_initialized_vertex_index_map(tm);
  auto vpm = get(CGAL::vertex_point, tm);
  std::vector<bool> seen(5, false);
  for(auto v : vertices(tm)) {
    const std::size_t i = std::size_t(get(vim, v));
    MSC_REQUIRE(i < 5);
    seen[i] = true;
    const std::array<double, 3> expected = tetra_point(i);
    MSC_CHECK(get(vpm, v).x() == expected[0]);
    MSC_CHECK(get(vpm, v).y() == expected[1]);
    MSC_CHECK(get(vpm, v).z() == expected[2]);
  }
  MSC_CHECK(std::count(seen.begin(), seen.end(), true) == 5);
  // Through the package's own conversion, which uses the vertex index map.
  const Mesh_sequence seq(tm);
  MSC_CHECK(seq.number_of_vertices() == 5);
  MSC_CHECK(seq.triangles() == tetra_triangles);
  for(std::size_t i = 0; i < 5; ++i)
    MSC_CHECK(seq.position(0, i) == tetra_point(i));
}

std::vector<std::vector<std::size_t> > components(const Mesh_sequence& seq)
{
  std::vector<std::size_t> parent(seq.number_of_vertices());
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  auto find = [&](std::size_t x) { while(parent[x] != x) x = parent[x] = parent[parent[x]]; return x; };
  for(const auto& t : seq.triangles()) {
    parent[find(t[0])] = find(t[1]);
    parent[find(t[1])] = find(t[2]);
  }
  std::map<std::size_t, std::vector<std::size_t> > groups;
  for(std::size_t v = 0; v < parent.size(); ++v)
    groups[find(v)].push_back(v);
  std::vector<std::vector<std::size_t> > out;
  for(auto& g : groups)
    out.push_back(g.second);
  return out;
}

} // namespace

// ================================================================ PC2

MSC_TEST_CASE("pc2/read_independently_encoded_file")
{
  const Temp_dir scratch; const fs::path& dir = scratch.path;
  const fs::path f = dir / "a.pc2";
  write_bytes(f, pc2_bytes(4, 3, simple_value, 7.5f));
  const MSC::IO::PC2_header h = MSC::IO::read_PC2_header(f.string());
  MSC_CHECK(h.version == 1);
  MSC_CHECK(h.number_of_points == 4);
  MSC_CHECK(h.number_of_samples == 3);
  MSC_CHECK(h.start_frame == 7.5f);
  MSC_CHECK(h.sample_rate == 1.f);

  Mesh_sequence seq(4, {});
  MSC::IO::read_PC2(f.string(), seq);
  MSC_REQUIRE(seq.number_of_frames() == 3);
  for(int s = 0; s < 3; ++s)
    for(int v = 0; v < 4; ++v)
      for(int c = 0; c < 3; ++c)
        MSC_CHECK(seq.position(std::size_t(s), std::size_t(v))[std::size_t(c)] == double(simple_value(s, v, c)));
}

MSC_TEST_CASE("pc2/round_trip_bit_exact")
{
  // Random float bit patterns (all finite ones are fair game), plus the edge cases.
  std::mt19937 rng(12345);
  const std::size_t V = 37, F = 11;
  std::vector<float> values;
  const float specials[] = {0.f, -0.f, std::numeric_limits<float>::denorm_min(), -std::numeric_limits<float>::denorm_min(),
                            float_of(0x007FFFFFu), float_of(0x807FFFFFu), std::numeric_limits<float>::min(),
                            std::numeric_limits<float>::max(), -std::numeric_limits<float>::max(), 1.f, -1.f};
  values.assign(std::begin(specials), std::end(specials));
  while(values.size() < 3 * V * F) {
    const float x = float_of(static_cast<std::uint32_t>(rng()));
    if(std::isfinite(x))
      values.push_back(x);
  }
  std::size_t subnormals = 0;
  for(float x : values) subnormals += (std::fpclassify(x) == FP_SUBNORMAL);
  MSC_CHECK(subnormals >= 4);

  std::vector<std::vector<double> > frames(F, std::vector<double>(3 * V));
  for(std::size_t i = 0; i < values.size(); ++i)
    frames[i / (3 * V)][i % (3 * V)] = double(values[i]);
  const Mesh_sequence seq = points_only(V, frames);

  const Temp_dir scratch; const fs::path& dir = scratch.path;
  const fs::path f = dir / "r.pc2";
  MSC::IO::write_PC2(f.string(), seq, 3.f, 0.5f);

  // The bytes are exactly those of the independent encoder.
  const std::string expected = pc2_bytes(std::int32_t(V), std::int32_t(F),
    [&](int s, int v, int c) { return values[3 * V * std::size_t(s) + 3 * std::size_t(v) + std::size_t(c)]; }, 3.f);
  std::string got = read_bytes(f);
  MSC_REQUIRE(got.size() == expected.size());
  MSC_CHECK(got.substr(0, 24) == expected.substr(0, 24));
  MSC_CHECK(got.substr(32) == expected.substr(32));
  MSC_CHECK(MSC::IO::read_PC2_header(f.string()).sample_rate == 0.5f);
  MSC_CHECK(MSC::IO::read_PC2_header(f.string()).start_frame == 3.f);

  Mesh_sequence back(V, {});
  MSC::IO::read_PC2(f.string(), back);
  MSC_REQUIRE(back.number_of_frames() == F);
  std::size_t mismatches = 0;
  for(std::size_t i = 0; i < values.size(); ++i)
    mismatches += bits_of(float(back.coordinates()[i])) != bits_of(values[i])
               || bits_of(back.coordinates()[i]) != bits_of(double(values[i]));
  MSC_CHECK(mismatches == 0);
  MSC_CHECK(std::signbit(back.coordinates()[1]) && back.coordinates()[1] == 0.0); // -0 kept
}

MSC_TEST_CASE("pc2_mdd/write_from_a_frame_source")
{
  // A frame at a time from a source: the same bytes as from the sequence, the source called
  // once per frame in order; a source that throws leaves the previous file and no temporary.
  const std::size_t V = 3, F = 4;
  std::vector<std::vector<double> > frames(F, std::vector<double>(3 * V));
  for(std::size_t f = 0; f < F; ++f)
    for(std::size_t i = 0; i < 3 * V; ++i) frames[f][i] = double(simple_value(int(f), int(i / 3), int(i % 3)));
  const Mesh_sequence seq = points_only(V, frames);
  const Temp_dir scratch; const fs::path& dir = scratch.path;
  std::vector<double> buffer(3 * V);
  std::vector<std::size_t> asked;
  auto source = [&](std::size_t f) {
    asked.push_back(f);
    std::copy(frames[f].begin(), frames[f].end(), buffer.begin());
    return static_cast<const double*>(buffer.data());
  };
  MSC::IO::write_PC2((dir / "a.pc2").string(), seq, 2.f, 0.5f);
  MSC::IO::write_PC2((dir / "b.pc2").string(), V, F, source, 2.f, 0.5f);
  MSC_CHECK(read_bytes(dir / "a.pc2") == read_bytes(dir / "b.pc2"));
  MSC_CHECK((asked == std::vector<std::size_t>{0, 1, 2, 3}));
  const std::vector<float> times = {0.f, 0.25f, 0.5f, 1.f};
  MSC::IO::write_MDD((dir / "a.mdd").string(), seq, times);
  MSC::IO::write_MDD((dir / "b.mdd").string(), V, F, source, times);
  MSC_CHECK(read_bytes(dir / "a.mdd") == read_bytes(dir / "b.mdd"));

  auto failing = [&](std::size_t f) -> const double* {
    if(f == 2) throw MSC::Corrupted_stream_error("frame 2 is corrupted");
    return frames[f].data();
  };
  const std::string before = read_bytes(dir / "b.pc2");
  MSC_CHECK_THROWS(MSC::IO::write_PC2((dir / "b.pc2").string(), V, F, failing), MSC::Corrupted_stream_error,
                   "frame 2 is corrupted");
  MSC_CHECK_THROWS(MSC::IO::write_MDD((dir / "b.mdd").string(), V, F, failing, times), MSC::Corrupted_stream_error,
                   "frame 2 is corrupted");
  MSC_CHECK(read_bytes(dir / "b.pc2") == before);
  MSC_CHECK(read_bytes(dir / "b.mdd") == read_bytes(dir / "a.mdd"));
  MSC_CHECK(count_files(dir) == 4); // no temporary left behind
  MSC_CHECK_THROWS(MSC::IO::write_PC2((dir / "c.pc2").string(), V, 0, source), Invalid_input_error, "at least one");
  MSC_CHECK_THROWS(MSC::IO::write_MDD((dir / "c.mdd").string(), V, F, source, std::vector<float>(3, 0.f)),
                   Invalid_input_error, "3 frame times given for 4 frames");
  MSC_CHECK(count_files(dir) == 4);
}

MSC_TEST_CASE("pc2/write_rounds_to_nearest_float")
{
  const std::vector<double> frame = {0.1, 1.0 / 3.0, -2.0 / 3.0, 1e-40, 16777217.0, 3.4028235e38};
  const Mesh_sequence seq = points_only(2, {frame});
  const Temp_dir scratch; const fs::path& dir = scratch.path;
  const fs::path f = dir / "r.pc2";
  MSC::IO::write_PC2(f.string(), seq);
  Mesh_sequence back(2, {});
  MSC::IO::read_PC2(f.string(), back);
  for(std::size_t i = 0; i < frame.size(); ++i) {
    MSC_CHECK(back.coordinates()[i] == double(static_cast<float>(frame[i])));
    // nearest: no float is closer
    const float x = static_cast<float>(frame[i]);
    MSC_CHECK(std::abs(double(x) - frame[i]) <= std::abs(double(std::nextafter(x, std::numeric_limits<float>::infinity())) - frame[i]));
    MSC_CHECK(std::abs(double(x) - frame[i]) <= std::abs(double(std::nextafter(x, -std::numeric_limits<float>::infinity())) - frame[i]));
  }
  MSC_CHECK(back.coordinates()[4] == 16777216.0); // tie rounded to even
}

MSC_TEST_CASE("pc2/multi_file_concatenation")
{
  const Temp_dir scratch; const fs::path& dir = scratch.path;
  write_bytes(dir / "p1.pc2", pc2_bytes(3, 2, simple_value, 0.f));
  write_bytes(dir / "p2.pc2", pc2_bytes(3, 3, [](int s, int v, int c) { return simple_value(s + 2, v, c); }, 2.f));
  Mesh_sequence seq(3, {});
  const std::vector<MSC::IO::PC2_header> h =
    MSC::IO::read_PC2({(dir / "p1.pc2").string(), (dir / "p2.pc2").string()}, seq);
  MSC_REQUIRE(h.size() == 2);
  MSC_CHECK(h[0].number_of_samples == 2 && h[1].number_of_samples == 3 && h[1].start_frame == 2.f);
  MSC_REQUIRE(seq.number_of_frames() == 5);
  for(int s = 0; s < 5; ++s)
    for(int v = 0; v < 3; ++v)
      MSC_CHECK(seq.position(std::size_t(s), std::size_t(v))[2] == double(simple_value(s, v, 2)));

  // A bad second part leaves the sequence unchanged (all parts are checked first).
  write_bytes(dir / "bad.pc2", pc2_bytes(4, 1, simple_value));
  MSC_CHECK_THROWS(MSC::IO::read_PC2({(dir / "p1.pc2").string(), (dir / "bad.pc2").string()}, seq),
                   Invalid_input_error, "bad.pc2");
  MSC_CHECK(seq.number_of_frames() == 5);
  MSC_CHECK_THROWS(MSC::IO::read_PC2(std::vector<std::string>{}, seq), Invalid_input_error, "no PC2 file");
}

MSC_TEST_CASE("pc2/bad_input_each_has_its_error")
{
  const Temp_dir scratch; const fs::path& dir = scratch.path;
  const std::string good = pc2_bytes(3, 2, simple_value);
  Mesh_sequence seq(3, {});
  auto file = [&](const std::string& name, const std::string& bytes) {
    write_bytes(dir / name, bytes);
    return (dir / name).string();
  };

  std::string b = good; b[5] = 'X';
  MSC_CHECK_THROWS(MSC::IO::read_PC2(file("magic.pc2", b), seq), IO_error, "magic.pc2: not a PC2 point cache (wrong magic");
  b = good; b[11] = 'Z'; // the terminating zero is part of the magic
  MSC_CHECK_THROWS(MSC::IO::read_PC2(file("magic0.pc2", b), seq), IO_error, "wrong magic");
  MSC_CHECK_THROWS(MSC::IO::read_PC2(file("short.pc2", good.substr(0, 20)), seq), IO_error, "too short for a PC2 header");
  MSC_CHECK_THROWS(MSC::IO::read_PC2(file("trunc.pc2", good.substr(0, good.size() - 1)), seq), IO_error,
                   "trunc.pc2: truncated PC2 file");
  MSC_CHECK_THROWS(MSC::IO::read_PC2(file("trail.pc2", good + "xyz"), seq), IO_error, "3 trailing bytes");
  MSC_CHECK_THROWS(MSC::IO::read_PC2(file("trailframe.pc2", good + std::string(36, '\0')), seq), IO_error,
                   "36 trailing bytes");
  b = good; { Bytes v; v.i32(2); b.replace(12, 4, v.b); }
  MSC_CHECK_THROWS(MSC::IO::read_PC2(file("version.pc2", b), seq), IO_error, "unsupported PC2 version 2");
  MSC_CHECK_THROWS(MSC::IO::read_PC2(file("negpts.pc2", pc2_header(-3, 1).b + std::string(36, '\0')), seq), IO_error,
                   "invalid number of points -3");
  MSC_CHECK_THROWS(MSC::IO::read_PC2(file("negs.pc2", pc2_header(3, -1).b), seq), IO_error,
                   "invalid negative number of samples -1");

  // Absurd counts in a 100-byte file: rejected from the header, without allocating for them.
  const std::int32_t big = std::numeric_limits<std::int32_t>::max();
  const std::string absurd[] = {pc2_header(big, big).b + std::string(68, '\0'),
                                pc2_header(1 << 30, 1).b + std::string(68, '\0'),
                                pc2_header(1, big).b + std::string(68, '\0')};
  for(int i = 0; i < 3; ++i) {
    const std::string name = file("absurd" + std::to_string(i) + ".pc2", absurd[i]);
    MSC_CHECK(fs::file_size(name) == 100);
    g_largest_allocation = 0;
    g_probe = true;
    bool thrown = false;
    try { MSC::IO::read_PC2(name, seq); } catch(const IO_error& e) {
      thrown = std::string(e.what()).find("truncated PC2 file or corrupt header") != std::string::npos;
    }
    g_probe = false;
    MSC_CHECK(thrown);
    MSC_CHECK(g_largest_allocation.load() < (1u << 16));
  }

  MSC_CHECK_THROWS(MSC::IO::read_PC2(file("nan.pc2", pc2_bytes(3, 2, [](int s, int v, int c) {
                     return (s == 1 && v == 2 && c == 1) ? std::numeric_limits<float>::quiet_NaN() : 1.f; })), seq),
                   Invalid_input_error, "nan.pc2: frame 1, vertex 2 has a non-finite coordinate (NaN)");
  MSC_CHECK_THROWS(MSC::IO::read_PC2(file("inf.pc2", pc2_bytes(3, 2, [](int s, int v, int c) {
                     return (s == 0 && v == 1 && c == 0) ? -std::numeric_limits<float>::infinity() : 1.f; })), seq),
                   Invalid_input_error, "inf.pc2: frame 0, vertex 1 has a non-finite coordinate (infinite)");
  MSC_CHECK_THROWS(MSC::IO::read_PC2(file("count.pc2", pc2_bytes(4, 2, simple_value)), seq), Invalid_input_error,
                   "count.pc2: the PC2 file has 4 points per sample but the mesh has 3 vertices");
  MSC_CHECK_THROWS(MSC::IO::read_PC2(file("zero.pc2", pc2_header(3, 0).b), seq), Invalid_input_error,
                   "zero.pc2: the PC2 file contains zero frames");
  MSC_CHECK_THROWS(MSC::IO::read_PC2((dir / "missing.pc2").string(), seq), IO_error, "missing.pc2: no such file");
  MSC_CHECK_THROWS(MSC::IO::read_PC2(dir.string(), seq), IO_error, "is a folder");
  MSC_CHECK(seq.number_of_frames() == 0); // nothing appended by any failed read

  // An unreadable file (permissions; skipped when running as root, who reads anything).
  const std::string locked = file("locked.pc2", good);
  fs::permissions(locked, fs::perms::none);
  if(!std::ifstream(locked))
    MSC_CHECK_THROWS(MSC::IO::read_PC2(locked, seq), IO_error, "locked.pc2: cannot open the file for reading");
  fs::permissions(locked, fs::perms::owner_all);
}

MSC_TEST_CASE("pc2/write_errors_leave_target_untouched")
{
  const Temp_dir scratch; const fs::path& dir = scratch.path;
  const fs::path target = dir / "out.pc2";
  write_text(target, "previous content");
  MSC_CHECK_THROWS(MSC::IO::write_PC2(target.string(), Mesh_sequence(3, {})), Invalid_input_error,
                   "at least one of each");
  const Mesh_sequence huge = points_only(1, {{0.0, 1.0, 2.0}, {0.0, 1e300, 2.0}});
  MSC_CHECK_THROWS(MSC::IO::write_PC2(target.string(), huge), Invalid_input_error,
                   "frame 1, vertex 0: coordinate 1e+300 is outside the float32 range");
  MSC_CHECK_THROWS(MSC::IO::write_PC2(target.string(), points_only(1, {{0.0, 1.0, 2.0}}), std::nanf("")),
                   Invalid_input_error, "must be finite");
  MSC_CHECK(read_bytes(target) == "previous content");
  MSC_CHECK(count_files(dir) == 1); // no temporary left behind
  MSC_CHECK_THROWS(MSC::IO::write_PC2((dir / "no_such_folder" / "x.pc2").string(), points_only(1, {{0.0, 1.0, 2.0}})),
                   IO_error, "cannot create a temporary file");
}

// ================================================================ MDD

namespace {

// An independent big-endian MDD encoder.
struct Bytes_be
{
  std::string b;
  void u32(std::uint32_t u) { for(int i = 3; i >= 0; --i) b.push_back(char((u >> (8 * i)) & 0xFF)); }
  void i32(std::int32_t i) { u32(static_cast<std::uint32_t>(i)); }
  void f32(float f) { u32(bits_of(f)); }
};

template <typename Value>
std::string mdd_bytes(std::int32_t frames, std::int32_t points, Value value, float fps = 25.f)
{
  Bytes_be b;
  b.i32(frames); b.i32(points);
  for(int s = 0; s < frames; ++s) b.f32(float(s) / fps);
  for(int s = 0; s < frames; ++s)
    for(int v = 0; v < points; ++v)
      for(int c = 0; c < 3; ++c)
        b.f32(value(s, v, c));
  return b.b;
}

std::string mdd_counts(std::int32_t frames, std::int32_t points)
{
  Bytes_be b;
  b.i32(frames); b.i32(points);
  return b.b;
}

} // namespace

MSC_TEST_CASE("mdd/read_hand_made_bytes")
{
  // 2 frames of 1 point, written byte by byte: known big-endian encodings of the values.
  const unsigned char image[] = {
    0x00, 0x00, 0x00, 0x02,  0x00, 0x00, 0x00, 0x01,  // 2 frames, 1 point
    0x00, 0x00, 0x00, 0x00,  0x3D, 0x08, 0x88, 0x89,  // times 0, 1/30 (0x3D088889)
    0x3F, 0x80, 0x00, 0x00,  0xC0, 0x00, 0x00, 0x00,  0x3E, 0x80, 0x00, 0x00,  // ( 1, -2, 0.25)
    0x42, 0xF6, 0xE9, 0x79,  0x80, 0x00, 0x00, 0x00,  0x00, 0x00, 0x00, 0x01}; // (123.456, -0, 2^-149)
  const Temp_dir scratch; const fs::path& dir = scratch.path;
  write_bytes(dir / "hand.mdd", std::string(reinterpret_cast<const char*>(image), sizeof(image)));
  const MSC::IO::MDD_header h = MSC::IO::read_MDD_header((dir / "hand.mdd").string());
  MSC_CHECK(h.number_of_frames == 2 && h.number_of_points == 1);
  MSC_REQUIRE(h.frame_times.size() == 2);
  MSC_CHECK(h.frame_times[0] == 0.f && h.frame_times[1] == 1.f / 30.f);
  Mesh_sequence seq(1, {});
  MSC::IO::read_MDD((dir / "hand.mdd").string(), seq);
  MSC_REQUIRE(seq.number_of_frames() == 2);
  MSC_CHECK(seq.position(0, 0)[0] == 1.0 && seq.position(0, 0)[1] == -2.0 && seq.position(0, 0)[2] == 0.25);
  MSC_CHECK(seq.position(1, 0)[0] == double(123.456f));
  MSC_CHECK(seq.position(1, 0)[1] == 0.0 && std::signbit(seq.position(1, 0)[1]));
  MSC_CHECK(seq.position(1, 0)[2] == double(std::numeric_limits<float>::denorm_min()));

  // The writer produces these bytes again (times 0 and 1/30 are those of 30 frames per second).
  MSC::IO::write_MDD((dir / "again.mdd").string(), seq, 30.0);
  MSC_CHECK(read_bytes(dir / "again.mdd") == read_bytes(dir / "hand.mdd"));

  // A range: frame 1 only.
  Mesh_sequence one(1, {});
  MSC::IO::read_MDD((dir / "hand.mdd").string(), one, 1, 2);
  MSC_REQUIRE(one.number_of_frames() == 1);
  MSC_CHECK(one.position(0, 0)[0] == double(123.456f));
  MSC_CHECK_THROWS(MSC::IO::read_MDD((dir / "hand.mdd").string(), one, 1, 3), Invalid_input_error,
                   "frames 1 to 3 (excluded) are not a non-empty range within the file's 2 frames");
  MSC_CHECK_THROWS(MSC::IO::read_MDD((dir / "hand.mdd").string(), one, 1, 1), Invalid_input_error, "non-empty range");
  MSC_CHECK(one.number_of_frames() == 1);
}

MSC_TEST_CASE("mdd/round_trip_bit_exact")
{
  std::mt19937 rng(54321);
  const std::size_t V = 29, F = 7;
  std::vector<float> values = {0.f, -0.f, std::numeric_limits<float>::denorm_min(), std::numeric_limits<float>::max(),
                               -std::numeric_limits<float>::max(), float_of(0x807FFFFFu)};
  while(values.size() < 3 * V * F) {
    const float x = float_of(static_cast<std::uint32_t>(rng()));
    if(std::isfinite(x)) values.push_back(x);
  }
  std::vector<std::vector<double> > frames(F, std::vector<double>(3 * V));
  for(std::size_t i = 0; i < values.size(); ++i)
    frames[i / (3 * V)][i % (3 * V)] = double(values[i]);
  const Mesh_sequence seq = points_only(V, frames);

  const Temp_dir scratch; const fs::path& dir = scratch.path;
  const std::vector<float> times = {0.f, 0.5f, 1.f, 1.5f, 2.f, -3.f, 1e30f}; // stored as given
  MSC::IO::write_MDD((dir / "r.mdd").string(), seq, times);
  const std::string expected = [&] {
    Bytes_be b; b.i32(std::int32_t(F)); b.i32(std::int32_t(V));
    for(float t : times) b.f32(t);
    for(float x : values) b.f32(x);
    return b.b;
  }();
  MSC_CHECK(read_bytes(dir / "r.mdd") == expected);
  Mesh_sequence back(V, {});
  const MSC::IO::MDD_header h = MSC::IO::read_MDD((dir / "r.mdd").string(), back);
  MSC_CHECK(h.frame_times == times);
  MSC_REQUIRE(back.number_of_frames() == F);
  std::size_t mismatches = 0;
  for(std::size_t i = 0; i < values.size(); ++i)
    mismatches += bits_of(back.coordinates()[i]) != bits_of(double(values[i]));
  MSC_CHECK(mismatches == 0);

  // PC2 -> MDD -> PC2 gives the PC2 file back byte for byte.
  MSC::IO::write_PC2((dir / "a.pc2").string(), seq);
  Mesh_sequence from_pc2(V, {});
  MSC::IO::read_PC2((dir / "a.pc2").string(), from_pc2);
  MSC::IO::write_MDD((dir / "a.mdd").string(), from_pc2);
  Mesh_sequence from_mdd(V, {});
  MSC::IO::read_MDD((dir / "a.mdd").string(), from_mdd);
  MSC::IO::write_PC2((dir / "b.pc2").string(), from_mdd);
  MSC_CHECK(read_bytes(dir / "a.pc2") == read_bytes(dir / "b.pc2"));
  MSC_CHECK(MSC::IO::read_MDD_header((dir / "a.mdd").string()).frame_times[3] == float(3.0 / 30.0)); // default 30 fps

  // A mesh plus caches: PC2 and MDD parts may be mixed, chosen by extension (letter case ignored).
  write_text(dir / "tetra.obj", tetra_obj);
  write_bytes(dir / "p.pc2", pc2_bytes(5, 2, simple_value));
  write_bytes(dir / "q.MDD", mdd_bytes(3, 5, [](int s, int v, int c) { return simple_value(s + 2, v, c); }));
  const Mesh_sequence mixed = MSC::IO::read_mesh_sequence((dir / "tetra.obj").string(),
                                                          {(dir / "p.pc2").string(), (dir / "q.MDD").string()});
  MSC_REQUIRE(mixed.number_of_frames() == 5);
  for(std::size_t s = 0; s < 5; ++s)
    MSC_CHECK(mixed.position(s, 4)[1] == double(simple_value(int(s), 4, 1)));
  MSC_CHECK_THROWS(MSC::IO::read_mesh_sequence((dir / "tetra.obj").string(), {(dir / "r.mdd").string()}),
                   Invalid_input_error, "r.mdd: the MDD file has 29 points per frame but the mesh has 5 vertices");
}

MSC_TEST_CASE("caches from a stream (standard input): the file readers' results and checks, named as asked")
{
  const Temp_dir scratch; const fs::path& dir = scratch.path;
  const std::string pc2 = pc2_bytes(4, 3, simple_value, 7.5f), mdd = mdd_bytes(3, 4, simple_value);
  write_bytes(dir / "a.pc2", pc2);
  write_bytes(dir / "a.mdd", mdd);
  Mesh_sequence from_file(4, {}), from_stream(4, {});
  const MSC::IO::PC2_header hf = MSC::IO::read_PC2((dir / "a.pc2").string(), from_file);
  std::istringstream is(pc2);
  const MSC::IO::PC2_header hs = MSC::IO::read_PC2(is, from_stream);
  MSC_CHECK(hs.start_frame == 7.5f && hs.start_frame == hf.start_frame && hs.number_of_samples == 3);
  MSC_CHECK(from_stream.coordinates() == from_file.coordinates());
  Mesh_sequence mdd_file(4, {}), mdd_stream(4, {});
  const MSC::IO::MDD_header mf = MSC::IO::read_MDD((dir / "a.mdd").string(), mdd_file);
  std::istringstream im(mdd);
  const MSC::IO::MDD_header ms = MSC::IO::read_MDD(im, mdd_stream, "pipe");
  MSC_CHECK(ms.frame_times == mf.frame_times && mdd_stream.coordinates() == mdd_file.coordinates());
  // the checks of the files, the stream named in the messages; the sequence left unchanged
  std::istringstream truncated(pc2.substr(0, pc2.size() - 1));
  MSC_CHECK_THROWS(MSC::IO::read_PC2(truncated, from_stream), IO_error, "standard input: truncated PC2 file");
  std::istringstream wrong(mdd);
  Mesh_sequence five(5, {});
  MSC_CHECK_THROWS(MSC::IO::read_MDD(wrong, five, "pipe"), Invalid_input_error, "pipe: the MDD file has 4 points");
  MSC_CHECK(five.number_of_frames() == 0 && from_stream.number_of_frames() == 3);
  std::istringstream empty("");
  MSC_CHECK_THROWS(MSC::IO::read_MDD(empty, five), IO_error, "standard input: too short for an MDD header");
}

MSC_TEST_CASE("frame timing: the default, sub-ranges, and the conversions between PC2 and MDD timings")
{
  using MSC::Frame_timing;
  MSC_CHECK(Frame_timing().is_default() && Frame_timing(0.f, 1.f).is_default() && !Frame_timing(1.f, 1.f).is_default());
  MSC_CHECK(Frame_timing(std::vector<float>{0.f, float(1 / 30.0), float(2 / 30.0)}).is_default());
  MSC_CHECK(!Frame_timing(std::vector<float>{0.f, float(1 / 24.0)}).is_default());
  MSC_CHECK_THROWS(Frame_timing(std::numeric_limits<float>::infinity(), 1.f), Invalid_input_error, "finite");
  MSC_CHECK_THROWS(Frame_timing(std::vector<float>{0.f, std::numeric_limits<float>::quiet_NaN()}), Invalid_input_error, "frame 1");
  MSC_CHECK_THROWS(Frame_timing(std::vector<float>()), Invalid_input_error, "no frame time");
  // frames [first, last): the start moved by `first` samples, or those times
  const Frame_timing pc2(101.f, 0.5f);
  MSC_CHECK(pc2.frames(4, 9) == Frame_timing(103.f, 0.5f));
  MSC_CHECK(Frame_timing(std::vector<float>{1.f, 2.f, 4.f}).frames(1, 3) == Frame_timing(std::vector<float>{2.f, 4.f}));
  MSC_CHECK_THROWS(Frame_timing(std::vector<float>{1.f, 2.f}).frames(1, 3), Invalid_input_error, "not within the 2 frame times");
  // PC2 -> MDD: (start + k rate) / fps, as write_MDD()'s default for the default timing
  const std::vector<float> t = pc2.times_in_seconds(4, 25.0);
  MSC_CHECK(t.size() == 4 && t[0] == float(101.0 / 25.0) && t[3] == float(102.5 / 25.0));
  std::vector<float> thirtieths(50), uneven(50);
  for(std::size_t k = 0; k < 50; ++k) thirtieths[k] = float(double(k) / 30.0);
  MSC_CHECK(Frame_timing().times_in_seconds(50, 30.0) == thirtieths);
  MSC_CHECK_THROWS(Frame_timing(thirtieths).times_in_seconds(49, 30.0), Invalid_input_error, "50 frame times for 49");
  MSC_CHECK_THROWS(pc2.times_in_seconds(4, 0.0), Invalid_input_error, "frame rate");
  // MDD -> PC2: exactly the timing that made the times, at the frame rate that made them
  for(double fps : {24.0, 25.0, 29.97, 30.0, 60.0})
    for(const Frame_timing& p : {Frame_timing(), Frame_timing(101.f, 0.5f), Frame_timing(-3.f, 2.f), Frame_timing(0.f, 1.25f)}) {
      const Frame_timing times(p.times_in_seconds(1000, fps));
      MSC_CHECK(times.start_frame_and_sample_rate(fps) == std::make_pair(p.start_frame(), p.sample_rate()));
      MSC_CHECK(Frame_timing(times.start_frame_and_sample_rate(fps).first, times.start_frame_and_sample_rate(fps).second)
                  .times_in_seconds(1000, fps) == times.frame_times());
    }
  MSC_CHECK(Frame_timing(thirtieths).start_frame_and_sample_rate(24.0) == std::make_pair(0.f, 0.8f));
  MSC_CHECK(Frame_timing(std::vector<float>{2.f}).start_frame_and_sample_rate(30.0) == std::make_pair(60.f, 1.f)); // one frame
  // times accumulated in float (drifting by rounding) are evenly spaced within a hundredth of a frame
  float clock = 0.f;
  for(std::size_t k = 0; k < 50; ++k, clock += 1.f / 30.f) uneven[k] = clock;
  const std::pair<float, float> fit = Frame_timing(uneven).start_frame_and_sample_rate(30.0);
  MSC_CHECK(fit.first == 0.f && std::abs(fit.second - 1.f) < 1e-5f);
  // a frame off by a tenth of a frame is refused: a PC2 cannot hold it
  uneven = thirtieths;
  uneven[17] += float(0.1 / 30.0);
  MSC_CHECK_THROWS(Frame_timing(uneven).start_frame_and_sample_rate(30.0), Invalid_input_error,
                   "not evenly spaced (frame 17");
}

MSC_TEST_CASE("mdd/bad_input_each_has_its_error")
{
  const Temp_dir scratch; const fs::path& dir = scratch.path;
  const std::string good = mdd_bytes(2, 3, simple_value);
  Mesh_sequence seq(3, {});
  auto file = [&](const std::string& name, const std::string& bytes) {
    write_bytes(dir / name, bytes);
    return (dir / name).string();
  };
  MSC_CHECK_THROWS(MSC::IO::read_MDD(file("short.mdd", good.substr(0, 7)), seq), IO_error,
                   "short.mdd: too short for an MDD header (7 bytes");
  MSC_CHECK_THROWS(MSC::IO::read_MDD(file("trunc.mdd", good.substr(0, good.size() - 1)), seq), IO_error,
                   "trunc.mdd: truncated MDD file or corrupt header: the header announces 2 frames of 3 points");
  MSC_CHECK_THROWS(MSC::IO::read_MDD(file("trail.mdd", good + "ab"), seq), IO_error,
                   "trail.mdd: 2 trailing bytes after the 2 frames of 3 points");
  MSC_CHECK_THROWS(MSC::IO::read_MDD(file("rest.mdd", good + std::string(36, '\0')), seq), IO_error,
                   "rest.mdd: 36 trailing bytes after the 2 frames of 3 points announced by the MDD header (exactly one "
                   "more frame of positions: an uncounted rest pose");
  MSC_CHECK_THROWS(MSC::IO::read_MDD(file("negf.mdd", mdd_counts(-1, 3)), seq), IO_error,
                   "invalid negative number of frames -1");
  MSC_CHECK_THROWS(MSC::IO::read_MDD(file("zerop.mdd", mdd_counts(1, 0) + std::string(4, '\0')), seq), IO_error,
                   "invalid number of points 0");
  MSC_CHECK_THROWS(MSC::IO::read_MDD(file("negp.mdd", mdd_counts(1, -5) + std::string(64, '\0')), seq), IO_error,
                   "invalid number of points -5");
  MSC_CHECK_THROWS(MSC::IO::read_MDD(file("zero.mdd", mdd_counts(0, 3)), seq), Invalid_input_error,
                   "zero.mdd: the MDD file contains zero frames");
  // Little-endian counts (a PC2-style writer's mistake) read as huge big-endian ones.
  { Bytes le; le.i32(2); le.i32(3); std::string b = good; b.replace(0, 8, le.b);
    MSC_CHECK_THROWS(MSC::IO::read_MDD(file("le.mdd", b), seq), IO_error, "truncated MDD file or corrupt header"); }

  // Absurd counts in a 100-byte file: rejected from the counts, without allocating for them.
  const std::int32_t big = std::numeric_limits<std::int32_t>::max();
  const std::string absurd[] = {mdd_counts(big, big) + std::string(92, '\0'), mdd_counts(1, 1 << 30) + std::string(92, '\0'),
                                mdd_counts(big, 1) + std::string(92, '\0')};
  for(int i = 0; i < 3; ++i) {
    const std::string name = file("absurd" + std::to_string(i) + ".mdd", absurd[i]);
    MSC_CHECK(fs::file_size(name) == 100);
    g_largest_allocation = 0;
    g_probe = true;
    bool thrown = false;
    try { MSC::IO::read_MDD(name, seq); } catch(const IO_error& e) {
      thrown = std::string(e.what()).find("truncated MDD file or corrupt header") != std::string::npos;
    }
    g_probe = false;
    MSC_CHECK(thrown);
    MSC_CHECK(g_largest_allocation.load() < (1u << 16));
  }
  MSC_CHECK_THROWS(MSC::IO::read_MDD(file("nan.mdd", mdd_bytes(2, 3, [](int s, int v, int c) {
                     return (s == 1 && v == 0 && c == 2) ? std::numeric_limits<float>::quiet_NaN() : 1.f; })), seq),
                   Invalid_input_error, "nan.mdd: frame 1, vertex 0 has a non-finite coordinate (NaN)");
  MSC_CHECK_THROWS(MSC::IO::read_MDD(file("count.mdd", mdd_bytes(2, 4, simple_value)), seq), Invalid_input_error,
                   "count.mdd: the MDD file has 4 points per frame but the mesh has 3 vertices");
  MSC_CHECK_THROWS(MSC::IO::read_MDD((dir / "missing.mdd").string(), seq), IO_error, "missing.mdd: no such file");
  MSC_CHECK_THROWS(MSC::IO::read_MDD(dir.string(), seq), IO_error, "is a folder");
  // A bad second part leaves the sequence unchanged.
  MSC_CHECK_THROWS(MSC::IO::read_MDD({file("ok.mdd", good), (dir / "count.mdd").string()}, seq), Invalid_input_error,
                   "count.mdd");
  MSC_CHECK_THROWS(MSC::IO::read_MDD(std::vector<std::string>{}, seq), Invalid_input_error, "no MDD file");
  MSC_CHECK(seq.number_of_frames() == 0);
  MSC::IO::read_MDD({(dir / "ok.mdd").string(), (dir / "ok.mdd").string()}, seq);
  MSC_CHECK(seq.number_of_frames() == 4);
}

MSC_TEST_CASE("mdd/write_errors_leave_target_untouched")
{
  const Temp_dir scratch; const fs::path& dir = scratch.path;
  const fs::path target = dir / "out.mdd";
  write_text(target, "previous content");
  MSC_CHECK_THROWS(MSC::IO::write_MDD(target.string(), Mesh_sequence(3, {})), Invalid_input_error,
                   "at least one of each");
  MSC_CHECK_THROWS(MSC::IO::write_MDD(target.string(), points_only(1, {{0.0, 1.0, 2.0}, {0.0, -1e39, 2.0}})),
                   Invalid_input_error, "frame 1, vertex 0: coordinate -1e+39 is outside the float32 range");
  MSC_CHECK_THROWS(MSC::IO::write_MDD(target.string(), points_only(1, {{0.0, 1.0, 2.0}}), 0.0), Invalid_input_error,
                   "frame rate must be finite and positive");
  MSC_CHECK_THROWS(MSC::IO::write_MDD(target.string(), points_only(1, {{0.0, 1.0, 2.0}}), std::vector<float>{0.f, 1.f}),
                   Invalid_input_error, "2 frame times given for 1 frames");
  MSC_CHECK_THROWS(MSC::IO::write_MDD(target.string(), points_only(1, {{0.0, 1.0, 2.0}}),
                                      std::vector<float>{std::numeric_limits<float>::infinity()}),
                   Invalid_input_error, "the time of frame 0 is not finite");
  MSC_CHECK(read_bytes(target) == "previous content");
  MSC_CHECK(count_files(dir) == 1);
}

// ================================================================ glTF output
#ifdef MSC_HAVE_TINYGLTF

namespace {

// The float32 values of accessor `a` of `model`, tightly packed as the writer makes them.
std::vector<float> gltf_floats(const tinygltf::Model& model, int a)
{
  const tinygltf::Accessor& acc = model.accessors[std::size_t(a)];
  const tinygltf::BufferView& view = model.bufferViews[std::size_t(acc.bufferView)];
  MSC_REQUIRE(acc.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT);
  const std::size_t n = acc.count * std::size_t(tinygltf::GetNumComponentsInType(std::uint32_t(acc.type)));
  MSC_REQUIRE(view.byteLength == 4 * n);
  std::vector<float> out(n);
  std::memcpy(out.data(), model.buffers[std::size_t(view.buffer)].data.data() + view.byteOffset + acc.byteOffset, 4 * n);
  return out;
}

} // namespace

MSC_TEST_CASE("gltf/targets_and_weights_play_the_frames")
{
  // 4 frames of the tetrahedron (5 vertices, one isolated), moved differently in each frame.
  Mesh_sequence seq(5, tetra_triangles);
  for(int f = 0; f < 4; ++f) {
    std::vector<double> xyz;
    for(std::size_t i = 0; i < 5; ++i) {
      const std::array<double, 3> p = tetra_point(i);
      xyz.insert(xyz.end(), {p[0] + 0.1 * f, p[1] * (1 + 0.01 * f), p[2] - 1.0 / 3.0 * f * double(i)});
    }
    seq.append_frame(xyz.data());
  }
  const Temp_dir scratch; const fs::path& dir = scratch.path;
  for(const char* name : {"a.glb", "a.gltf"}) {
    MSC::IO::glTF_animation_options o;
    o.frames_per_second = 8;
    o.step_interpolation = std::string(name) == "a.gltf";
    MSC::IO::write_glTF_animation((dir / name).string(), seq, o);
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string err, warn;
    const bool ok = std::string(name) == "a.glb"
                      ? loader.LoadBinaryFromFile(&model, &err, &warn, (dir / name).string())
                      : loader.LoadASCIIFromFile(&model, &err, &warn, (dir / name).string());
    MSC_REQUIRE(ok);
    MSC_CHECK(err.empty());
    MSC_REQUIRE(model.meshes.size() == 1 && model.meshes[0].primitives.size() == 1 && model.nodes.size() == 1);
    MSC_CHECK(model.asset.generator == "CGAL Mesh_sequence_compression");
    const tinygltf::Primitive& prim = model.meshes[0].primitives[0];
    MSC_CHECK(prim.mode == TINYGLTF_MODE_TRIANGLES);
    // indices: unsigned short, the triangles in order
    const tinygltf::Accessor& ia = model.accessors[std::size_t(prim.indices)];
    MSC_REQUIRE(ia.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT && ia.count == 12);
    const tinygltf::BufferView& iv = model.bufferViews[std::size_t(ia.bufferView)];
    const unsigned char* ib = model.buffers[0].data.data() + iv.byteOffset;
    for(std::size_t k = 0; k < 12; ++k)
      MSC_CHECK(std::size_t(ib[2 * k] | (ib[2 * k + 1] << 8)) == tetra_triangles[k / 3][k % 3]);
    // frame 0 + target f-1 is frame f in float32; min and max are those of the values
    const std::vector<float> base = gltf_floats(model, prim.attributes.at("POSITION"));
    MSC_REQUIRE(prim.targets.size() == 3);
    for(std::size_t f = 0; f < 4; ++f) {
      const int a = f == 0 ? prim.attributes.at("POSITION") : prim.targets[f - 1].at("POSITION");
      const std::vector<float> d = f == 0 ? std::vector<float>(15, 0.f) : gltf_floats(model, a);
      const tinygltf::Accessor& acc = model.accessors[std::size_t(a)];
      MSC_REQUIRE(acc.minValues.size() == 3 && acc.maxValues.size() == 3);
      const std::vector<float> values = f == 0 ? base : d;
      for(std::size_t c = 0; c < 3; ++c) {
        float lo = values[c], hi = values[c];
        for(std::size_t v = 0; v < 5; ++v) { lo = std::min(lo, values[3 * v + c]); hi = std::max(hi, values[3 * v + c]); }
        MSC_CHECK(acc.minValues[c] == double(lo) && acc.maxValues[c] == double(hi));
      }
      for(std::size_t i = 0; i < 15; ++i)
        MSC_CHECK(std::abs(double(base[i] + d[i]) - seq.frame(f)[i]) <= 4e-7 * std::max(1.0, std::abs(seq.frame(f)[i])));
    }
    // one key per frame at k / 8, one-hot weights, the interpolation asked for
    MSC_REQUIRE(model.animations.size() == 1 && model.animations[0].channels.size() == 1);
    const tinygltf::AnimationChannel& ch = model.animations[0].channels[0];
    MSC_CHECK(ch.target_node == 0 && ch.target_path == "weights");
    const tinygltf::AnimationSampler& sa = model.animations[0].samplers[std::size_t(ch.sampler)];
    MSC_CHECK(sa.interpolation == (o.step_interpolation ? "STEP" : "LINEAR"));
    MSC_CHECK(gltf_floats(model, sa.input) == (std::vector<float>{0.f, 0.125f, 0.25f, 0.375f}));
    MSC_CHECK(model.accessors[std::size_t(sa.input)].maxValues == std::vector<double>{0.375});
    const std::vector<float> w = gltf_floats(model, sa.output);
    MSC_REQUIRE(w.size() == 12);
    for(std::size_t k = 0; k < 4; ++k)
      for(std::size_t j = 0; j < 3; ++j)
        MSC_CHECK(w[3 * k + j] == (j + 1 == k ? 1.f : 0.f));
  }

  // A single frame: a static mesh, no target, no animation.
  Mesh_sequence one(5, tetra_triangles);
  one.append_frame(seq.frame(2));
  MSC::IO::write_glTF_animation((dir / "one.glb").string(), one);
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  MSC_REQUIRE(loader.LoadBinaryFromFile(&model, &err, &warn, (dir / "one.glb").string()));
  MSC_CHECK(model.animations.empty() && model.meshes[0].primitives[0].targets.empty());
}

MSC_TEST_CASE("gltf/refusals_leave_no_file")
{
  const Temp_dir scratch; const fs::path& dir = scratch.path;
  Mesh_sequence seq(5, tetra_triangles);
  std::vector<double> xyz;
  for(std::size_t i = 0; i < 5; ++i) { const auto p = tetra_point(i); xyz.insert(xyz.end(), p.begin(), p.end()); }
  for(int f = 0; f < 5; ++f) seq.append_frame(xyz.data());
  const std::string out = (dir / "x.glb").string();
  MSC_CHECK_THROWS(MSC::IO::write_glTF_animation((dir / "x.pc2").string(), seq), Invalid_input_error,
                   "x.pc2: a glTF file name ends with .glb (binary) or .gltf (JSON)");
  MSC::IO::glTF_animation_options o;
  o.maximum_number_of_frames = 4;
  MSC_CHECK_THROWS(MSC::IO::write_glTF_animation(out, seq, o), Invalid_input_error,
                   "5 frames would make 4 morph targets, more than the limit of 4 frames");
  o = MSC::IO::glTF_animation_options();
  o.frames_per_second = -1;
  MSC_CHECK_THROWS(MSC::IO::write_glTF_animation(out, seq, o), Invalid_input_error, "frame rate must be finite and positive");
  o.frames_per_second = 1e-40; // frame 1 at 1e40 s: not a float32
  MSC_CHECK_THROWS(MSC::IO::write_glTF_animation(out, seq, o), Invalid_input_error, "are not distinct finite float32 values");
  MSC_CHECK_THROWS(MSC::IO::write_glTF_animation(out, Mesh_sequence(5, tetra_triangles)), Invalid_input_error,
                   "at least one of each");
  MSC_CHECK_THROWS(MSC::IO::write_glTF_animation(out, points_only(1, {{0.0, 1.0, 2.0}})), Invalid_input_error,
                   "at least one of each");
  // a frame each of whose coordinates is a float32, but whose displacement from frame 0 is not
  // (-3e38 - float(3e38), printed with 9 digits)
  Mesh_sequence wide(5, tetra_triangles);
  std::vector<double> a(15, 3e38), b(15, 3e38);
  b[7] = -3e38;
  wide.append_frame(a.data());
  wide.append_frame(b.data());
  MSC_CHECK_THROWS(MSC::IO::write_glTF_animation(out, wide), Invalid_input_error,
                   "frame 1, vertex 2: displacement from frame 0 -6.00000001e+38 is outside the float32 range");
  b[7] = 1e39;
  Mesh_sequence wider(5, tetra_triangles);
  wider.append_frame(a.data());
  wider.append_frame(b.data());
  MSC_CHECK_THROWS(MSC::IO::write_glTF_animation(out, wider), Invalid_input_error,
                   "frame 1, vertex 2: coordinate 1e+39 is outside the float32 range");
  MSC_CHECK(count_files(dir) == 0);
}

#endif // MSC_HAVE_TINYGLTF

// ================================================================ atomic output

MSC_TEST_CASE("atomic/throwing_writer_keeps_old_file")
{
  const Temp_dir scratch; const fs::path& dir = scratch.path;
  const fs::path target = dir / "t.bin";
  write_text(target, "old");
  struct Boom {};
  bool caught = false;
  try {
    MSC::internal::write_file_atomically(target.string(), [](std::ostream& os) {
      os << "new partial content";
      os.flush();
      throw Boom();
    });
  } catch(const Boom&) { caught = true; }
  MSC_CHECK(caught);
  MSC_CHECK(read_bytes(target) == "old");
  MSC_CHECK(count_files(dir) == 1);

  // A writer that puts its stream in a failed state is an IO_error, not a silent success.
  MSC_CHECK_THROWS(MSC::internal::write_file_atomically(target.string(), [](std::ostream& os) {
                     os << "x"; os.setstate(std::ios::badbit); }),
                   IO_error, "write error");
  MSC_CHECK(read_bytes(target) == "old");
  MSC_CHECK(count_files(dir) == 1);

  // Success replaces the content, binary-safe.
  const std::string payload("a\0b\r\nc", 6);
  MSC::internal::write_file_atomically(target.string(), [&](std::ostream& os) { os.write(payload.data(), 6); });
  MSC_CHECK(read_bytes(target) == payload);
  MSC_CHECK(count_files(dir) == 1);
  MSC_CHECK_THROWS(MSC::internal::write_file_atomically(dir.string(), [](std::ostream&) {}), IO_error, "is a folder");
}

#ifdef __unix__

MSC_TEST_CASE("atomic/symlink_followed_and_mode_kept")
{
  const Temp_dir scratch; const fs::path& dir = scratch.path;
  const fs::path real = dir / "real.bin", link = dir / "link.bin";
  write_text(real, "old");
  fs::permissions(real, fs::perms(0640), fs::perm_options::replace);
  fs::create_symlink("real.bin", link); // relative, as `ln -s` makes them
  MSC::internal::write_file_atomically(link.string(), [](std::ostream& os) { os << "new"; });
  MSC_CHECK(fs::is_symlink(fs::symlink_status(link)));          // the link stays a link
  MSC_CHECK(fs::read_symlink(link) == fs::path("real.bin"));
  MSC_CHECK(read_bytes(real) == "new");                         // its target was rewritten
  MSC_CHECK((fs::status(real).permissions() & fs::perms::all) == fs::perms(0640));
  MSC_CHECK(count_files(dir) == 2);                             // no temporary left
  // without a link: the replaced file's mode is kept too
  fs::permissions(real, fs::perms(0600), fs::perm_options::replace);
  MSC::internal::write_file_atomically(real.string(), [](std::ostream& os) { os << "newer"; });
  MSC_CHECK((fs::status(real).permissions() & fs::perms::all) == fs::perms(0600));
  // a dangling link creates its target
  fs::create_symlink(dir / "later.bin", dir / "dangling.bin");
  MSC::internal::write_file_atomically((dir / "dangling.bin").string(), [](std::ostream& os) { os << "x"; });
  MSC_CHECK(fs::is_symlink(fs::symlink_status(dir / "dangling.bin")));
  MSC_CHECK(read_bytes(dir / "later.bin") == "x");
}

MSC_TEST_CASE("atomic/special_files_written_in_place")
{
  const Temp_dir scratch; const fs::path& dir = scratch.path;
  const fs::path fifo = dir / "pipe.pc2";
  MSC_CHECK(::mkfifo(fifo.c_str(), 0600) == 0);
  // a reader first (non-blocking, so this one thread can also write), then the write
  const int fd = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  MSC_CHECK(fd >= 0);
  MSC::internal::write_file_atomically(fifo.string(), [](std::ostream& os) { os << "through the pipe"; });
  char buffer[64] = {};
  const ssize_t n = ::read(fd, buffer, sizeof buffer - 1);
  ::close(fd);
  MSC_CHECK(n == 16 && std::string(buffer) == "through the pipe");
  MSC_CHECK(fs::is_fifo(fs::symlink_status(fifo)));              // not renamed over
  MSC_CHECK(count_files(dir) == 1);
  // a character device
  MSC::internal::write_file_atomically("/dev/null", [](std::ostream& os) { os << "discarded"; });
  MSC_CHECK(fs::is_character_file(fs::status("/dev/null")));
}

MSC_TEST_CASE("atomic/temporary_registered_while_written")
{
  const Temp_dir scratch; const fs::path& dir = scratch.path;
  const fs::path target = dir / "t.bin";
  write_text(target, "old");
  // what a signal handler does while a writer runs: the temporary goes, the target stays
  std::size_t files_while_writing = 0, files_after_removal = 0;
  MSC_CHECK_THROWS(MSC::internal::write_file_atomically(target.string(), [&](std::ostream& os) {
                     os << "new";
                     files_while_writing = count_files(dir);
                     MSC::IO::remove_temporary_files();
                     files_after_removal = count_files(dir);
                   }),
                   IO_error, "cannot replace");
  MSC_CHECK(files_while_writing == 2 && files_after_removal == 1);
  MSC_CHECK(read_bytes(target) == "old");
  // a completed write leaves nothing registered: the next removal touches no file
  MSC::internal::write_file_atomically(target.string(), [](std::ostream& os) { os << "new"; });
  MSC::IO::remove_temporary_files();
  MSC_CHECK(read_bytes(target) == "new" && count_files(dir) == 1);
}

#endif // __unix__

// ================================================================ reference meshes

MSC_TEST_CASE("mesh/order_kept_surface_mesh_and_polyhedron")
{
  const Temp_dir scratch; const fs::path& dir = scratch.path;
  write_text(dir / "tetra.obj", tetra_obj);
  Surface_mesh sm;
  CGAL::make_triangle(K::Point_3(9, 9, 9), K::Point_3(8, 8, 8), K::Point_3(7, 7, 7), sm); // cleared by the reader
  MSC::IO::read_reference_mesh((dir / "tetra.obj").string(), sm);
  check_reference_order(sm);
  // Surface_mesh: face j is the j-th triangle of the file, starting at the same vertex.
  for(std::size_t j = 0; j < 4; ++j) {
    const Surface_mesh::Face_index f(static_cast<Surface_mesh::size_type>(j));
    auto h = halfedge(f, sm);
    MSC_CHECK(std::size_t(source(h, sm)) == tetra_triangles[j][0]
           || std::size_t(target(h, sm)) == tetra_triangles[j][0]
           || std::size_t(target(next(h, sm), sm)) == tetra_triangles[j][0]);
  }
  // A user vertex point map receives the points.
  Surface_mesh sm2;
  auto p2 = sm2.add_property_map<Surface_mesh::Vertex_index, K::Point_3>("v:p2", K::Point_3(-7, -7, -7)).first;
  MSC::IO::read_reference_mesh((dir / "tetra.obj").string(), sm2, CGAL::parameters::vertex_point_map(p2));
  MSC_REQUIRE(num_vertices(sm2) == 5);
  for(auto v : vertices(sm2)) {
    MSC_CHECK(get(p2, v).y() == tetra_point(std::size_t(v))[1]);
    MSC_CHECK(sm2.point(v) != get(p2, v));
  }
  Polyhedron P;
  MSC::IO::read_reference_mesh((dir / "tetra.obj").string(), P);
  check_reference_order(P);

  // OFF and PLY give the same mesh.
  std::ostringstream off, ply;
  off << "OFF\n5 4 0\n";
  ply << "ply\nformat ascii 1.0\nelement vertex 5\nproperty double x\nproperty double y\nproperty double z\n"
         "element face 4\nproperty list uchar int vertex_indices\nend_header\n";
  for(std::size_t i = 0; i < 5; ++i) {
    const auto p = tetra_point(i);
    off << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
    ply << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  }
  for(const auto& t : tetra_triangles) {
    off << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
    ply << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  }
  write_text(dir / "tetra.off", off.str());
  write_text(dir / "tetra.PLY", ply.str()); // extension case ignored
  Surface_mesh sm_off, sm_ply;
  MSC::IO::read_reference_mesh((dir / "tetra.off").string(), sm_off);
  check_reference_order(sm_off);
  MSC::IO::read_reference_mesh((dir / "tetra.PLY").string(), sm_ply);
  check_reference_order(sm_ply);

  // Soup level: same order, the isolated vertex kept, the file's positions as frame 0.
  const Mesh_sequence seq = MSC::IO::read_mesh_sequence((dir / "tetra.obj").string());
  MSC_CHECK(seq.number_of_vertices() == 5 && seq.number_of_frames() == 1);
  MSC_CHECK(seq.triangles() == tetra_triangles);
  for(std::size_t i = 0; i < 5; ++i)
    MSC_CHECK(seq.position(0, i) == tetra_point(i));
}

MSC_TEST_CASE("mesh/bad_input_each_has_its_error")
{
  const Temp_dir scratch; const fs::path& dir = scratch.path;
  auto file = [&](const std::string& name, const std::string& text) {
    write_text(dir / name, text);
    return (dir / name).string();
  };
  Surface_mesh sm;
  const std::string v4 = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n";
  MSC_CHECK_THROWS(MSC::IO::read_reference_mesh(file("quad.obj", v4 + "f 1 2 3\nf 1 2 3 4\n"), sm),
                   Invalid_input_error, "quad.obj:6: face 1 has 4 vertices; only triangle meshes are supported");
  MSC_CHECK_THROWS(MSC::IO::read_reference_mesh(file("range.obj", v4 + "f 1 2 3\nf 1 2 5\n"), sm),
                   Invalid_input_error, "range.obj:6: face 1 refers to vertex 5, the file has 4 vertices");
  // OBJ index 0 does not exist (CGAL's reader mapped it to one past the last vertex)
  MSC_CHECK_THROWS(MSC::IO::read_reference_mesh(file("zero.obj", v4 + "f 1 2 0\n"), sm),
                   Invalid_input_error, "zero.obj:5: face 0: vertex index 0 does not exist");
  MSC_CHECK_THROWS(MSC::IO::read_reference_mesh(file("negrange.obj", v4 + "f 1 2 -7\n"), sm),
                   Invalid_input_error, "negrange.obj:5: face 0: vertex index -7 refers before the first vertex");
  MSC_CHECK_THROWS(MSC::IO::read_reference_mesh(file("repeat.obj", v4 + "f 1 2 2\n"), sm),
                   Invalid_input_error, "repeat.obj:5: face 0 repeats a vertex");
  // three triangles on the edge (0, 1)
  MSC_CHECK_THROWS(MSC::IO::read_reference_mesh(
                     file("fin.obj", v4 + "v 1 1 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n"), sm),
                   Invalid_input_error, "fin.obj: the mesh is non-manifold or inconsistently oriented");
  // two triangles sharing the edge (0, 1) in the same direction
  MSC_CHECK_THROWS(MSC::IO::read_reference_mesh(file("orient.obj", v4 + "f 1 2 3\nf 1 2 4\n"), sm),
                   Invalid_input_error, "non-manifold or inconsistently oriented: edge (0, 1) is used in the same direction");
  // two fans joined at a vertex (a "bow tie")
  MSC_CHECK_THROWS(MSC::IO::read_reference_mesh(
                     file("bowtie.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv -1 0 0\nv 0 -1 0\nf 1 2 3\nf 1 4 5\n"), sm),
                   Invalid_input_error, "non-manifold or inconsistently oriented");
  MSC_CHECK_THROWS(MSC::IO::read_reference_mesh(file("noface.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), sm),
                   IO_error, "noface.off");
  MSC_CHECK_THROWS(MSC::IO::read_reference_mesh(file("empty.obj", ""), sm), IO_error, "empty.obj: the mesh has no vertex");
  MSC_CHECK_THROWS(MSC::IO::read_reference_mesh(file("syntax.obj", "v 0 0 0\nqq 1 2\n"), sm), IO_error,
                   "syntax.obj:2: unknown statement 'qq'");
  MSC_CHECK_THROWS(MSC::IO::read_reference_mesh(file("mesh.stl", "solid x\nendsolid x\n"), sm), IO_error,
                   "unsupported mesh file extension '.stl'");
  MSC_CHECK_THROWS(MSC::IO::read_reference_mesh((dir / "missing.obj").string(), sm), IO_error, "missing.obj: no such file");
  // A binary PLY can hold a NaN, which the text readers refuse to parse.
  {
    Bytes b;
    b.b = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
          "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
    const float xyz[9] = {0, 0, 0, 1, 0, 0, 0, std::numeric_limits<float>::quiet_NaN(), 0};
    for(float x : xyz) b.f32(x);
    b.b.push_back(3); b.i32(0); b.i32(1); b.i32(2);
    MSC_CHECK_THROWS(MSC::IO::read_reference_mesh(file("nan.ply", b.b), sm), Invalid_input_error,
                     "nan.ply: vertex 2 has a non-finite coordinate");
  }
}

// Our OBJ reader refuses what CGAL's polygon-soup reader read leniently (`f 10.9 9xyz 2` was
// `f 10 9 2`), and names the file and the line of every error.
MSC_TEST_CASE("mesh/obj_tokens_strict_errors_name_the_line")
{
  const Temp_dir scratch; const fs::path& dir = scratch.path;
  auto file = [&](const std::string& name, const std::string& text) {
    write_text(dir / name, text);
    return (dir / name).string();
  };
  std::string v10;
  for(int i = 0; i < 10; ++i)
    v10 += "v " + std::to_string(i) + " " + std::to_string(i * i) + " 0\n";
  const std::string v4 = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n";
  Surface_mesh sm;
  MSC_CHECK_THROWS(MSC::IO::read_mesh_sequence(file("issue.obj", v10 + "f 10.9 9xyz 2\n")), IO_error,
                   "issue.obj:11: face 0: '10.9' is not a vertex index");
  MSC_CHECK_THROWS(MSC::IO::read_mesh_sequence(file("issue2.obj", v10 + "f 10 9xyz 2\n")), IO_error,
                   "issue2.obj:11: face 0: '9xyz' is not a vertex index");
  MSC_CHECK_THROWS(MSC::IO::read_mesh_sequence(file("coord.obj", "v 0 0 1.0abc\n" + v4 + "f 2 3 4\n")), IO_error,
                   "coord.obj:1: vertex 0: '1.0abc' is not a number");
  MSC_CHECK_THROWS(MSC::IO::read_mesh_sequence(file("few.obj", "v 0 0\n" + v4 + "f 2 3 4\n")), IO_error,
                   "few.obj:1: vertex 0 has 2 coordinates");
  MSC_CHECK_THROWS(MSC::IO::read_mesh_sequence(file("tex.obj", v4 + "vt 0 0\nf 1/1 2/x 3/1\n")), IO_error,
                   "tex.obj:6: face 0: '2/x' is not a vertex index");
  MSC_CHECK_THROWS(MSC::IO::read_mesh_sequence(file("slash.obj", v4 + "f 1/ 2 3\n")), IO_error,
                   "slash.obj:5: face 0: '1/' is not a vertex index");
  MSC_CHECK_THROWS(MSC::IO::read_reference_mesh(file("zero.obj", v4 + "f 1 2 0\n"), sm), Invalid_input_error,
                   "zero.obj:5: face 0: vertex index 0 does not exist");
  MSC_CHECK_THROWS(MSC::IO::read_reference_mesh(file("big.obj", v4 + "f 1 2 99999999999999999999999\n"), sm),
                   Invalid_input_error, "big.obj:5: face 0: vertex index 99999999999999999999999 overflows");
  MSC_CHECK_THROWS(MSC::IO::read_reference_mesh(file("bigneg.obj", v4 + "f 1 2 -99999999999999999999999\n"), sm),
                   Invalid_input_error, "bigneg.obj:5: face 0: vertex index -99999999999999999999999 overflows");
  MSC_CHECK_THROWS(MSC::IO::read_reference_mesh(file("far.obj", v4 + "\nf 1 2 5\n"), sm), Invalid_input_error,
                   "far.obj:6: face 0 refers to vertex 5, the file has 4 vertices");
  MSC_CHECK_THROWS(MSC::IO::read_reference_mesh(file("line.obj", v4 + "l 1 2\nf 1 2 3\n"), sm), IO_error,
                   "line.obj:5: 'l' statements (line elements) are not supported");
  MSC_CHECK_THROWS(MSC::IO::read_reference_mesh(file("two.obj", v4 + "f 1 2\n"), sm), IO_error,
                   "two.obj:5: face 0 has 2 vertices");
  MSC_CHECK_THROWS(MSC::IO::read_reference_mesh(file("inf.obj", v4 + "v 1e999 0 0\nf 1 2 3\n"), sm), IO_error,
                   "inf.obj:5: vertex 4: '1e999' is out of the range of double");
  // a quad is refused naming the face, its line and the way out
  MSC_CHECK_THROWS(MSC::IO::read_reference_mesh(file("quad.obj", v4 + "# a comment\nf 1 2 3\nf 1 3 4 2\n"), sm),
                   Invalid_input_error, "quad.obj:7: face 1 has 4 vertices; only triangle meshes are supported");
  MSC_CHECK_THROWS(MSC::IO::read_reference_mesh(file("quad2.obj", v4 + "f 1 3 4 2\n"), sm), Invalid_input_error,
                   "--triangulate");
  MSC_CHECK_THROWS(MSC::IO::read_reference_mesh(file("quad.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n"), sm),
                   Invalid_input_error, "quad.off: face 0 has 4 vertices");
  // OFF: CGAL's reader took the number part of a token too; checked first
  const std::string off3 = "OFF\n3 1 0\n0 0 0\n1 0 0\n";
  MSC_CHECK_THROWS(MSC::IO::read_mesh_sequence(file("b.off", off3 + "0 1 0\n3 0 1 2.9\n")), IO_error,
                   "b.off:6: face 0: '2.9' is not a vertex index");
  MSC_CHECK_THROWS(MSC::IO::read_mesh_sequence(file("c.off", off3 + "0 1 0.5abc\n3 0 1 2\n")), IO_error,
                   "c.off:5: vertex 2: '0.5abc' is not a number");
  MSC_CHECK_THROWS(MSC::IO::read_mesh_sequence(file("d.off", off3 + "0 1 0\n3 0 1 2x\n")), IO_error,
                   "d.off:6: face 0: '2x' is not a vertex index");
  MSC_CHECK_THROWS(MSC::IO::read_mesh_sequence(file("e.off", "OFF\n3 1.5 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")),
                   IO_error, "e.off:2: '1.5' is not a whole number");
  const Mesh_sequence coff = MSC::IO::read_mesh_sequence(
    file("good.off", "COFF\n# a comment\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n"
                     "3 0 1 2 0.5 0.5 0.5\n"));
  MSC_CHECK(coff.number_of_vertices() == 3 && coff.number_of_triangles() == 1 && coff.position(0, 2)[1] == 1.0);
  // a frame file is read by the same reader
  write_text(dir / "f0.obj", v4 + "f 1 2 3\n");
  write_text(dir / "f1.obj", v4 + "f 1 2 3x\n");
  MSC_CHECK_THROWS(MSC::IO::read_mesh_frames({(dir / "f0.obj").string(), (dir / "f1.obj").string()}), IO_error,
                   "f1.obj:5: face 0: '3x' is not a vertex index");

  // What the reader accepts: i, i/t, i/t/n, i//n, negative indices relative to the vertices
  // read so far, w, comments, line continuations, CRLF, the statements it ignores.
  const Mesh_sequence seq = MSC::IO::read_mesh_sequence(file(
    "good.obj", "mtllib a.mtl\r\no thing\r\n# comment\r\nv 0 0 0 1\r\nv +1 0 0\r\nv 0 1 \\\r\n  0\r\nvt 0 0\r\nvn 0 0 1\r\n"
                "g part\r\nusemtl m\r\ns off\r\nf 1/1 2/1 3/1 # trailing comment\r\nv 1 1 0\r\nf -3//1 -1//1 -2//1\r\n"
                "v 0 0 1\r\nf 1/1/1 3/1/1 5/1/1\r\n"));
  MSC_REQUIRE(seq.number_of_vertices() == 5);
  const std::vector<Mesh_sequence::Triangle> expected = {{{0, 1, 2}}, {{1, 3, 2}}, {{0, 2, 4}}};
  MSC_CHECK(seq.triangles() == expected);
  MSC_CHECK(seq.position(0, 2)[1] == 1.0 && seq.position(0, 1)[0] == 1.0);
}

// triangulate_faces(true): polygons become triangles (CGAL's triangulate_faces), the vertices
// are kept in place, and frame files must repeat the reference's polygons exactly.
MSC_TEST_CASE("mesh/triangulate_faces_parameter")
{
  const Temp_dir scratch; const fs::path& dir = scratch.path;
  auto file = [&](const std::string& name, const std::string& text) {
    write_text(dir / name, text);
    return (dir / name).string();
  };
  auto cube = [](double shift) {
    std::string s;
    for(int i = 0; i < 8; ++i)
      s += "v " + std::to_string((i & 1) + shift) + " " + std::to_string((i >> 1) & 1) + " " + std::to_string(i >> 2) + "\n";
    return s + "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
  };
  const auto tri = MSC::parameters::triangulate_faces(true);
  Surface_mesh sm;
  MSC_CHECK_THROWS(MSC::IO::read_reference_mesh(file("cube.obj", cube(0)), sm), Invalid_input_error,
                   "cube.obj:9: face 0 has 4 vertices");
  MSC::IO::read_reference_mesh(file("cube.obj", cube(0)), sm, tri);
  MSC_CHECK(num_vertices(sm) == 8 && num_faces(sm) == 12 && CGAL::is_closed(sm) && CGAL::is_triangle_mesh(sm));
  MSC_CHECK(get(CGAL::vertex_point, sm, *std::next(vertices(sm).begin(), 5)) == K::Point_3(1, 0, 1));
  Polyhedron P;
  MSC::IO::read_reference_mesh(file("cube.obj", cube(0)), P, tri);
  MSC_CHECK(P.size_of_vertices() == 8 && P.size_of_facets() == 12);
  const Mesh_sequence one = MSC::IO::read_mesh_sequence((dir / "cube.obj").string(), tri);
  MSC_REQUIRE(one.number_of_triangles() == 12 && one.number_of_vertices() == 8);
  MSC_CHECK(one.position(0, 5)[0] == 1.0 && one.position(0, 5)[2] == 1.0);
  write_text(dir / "c.pc2", pc2_bytes(8, 2, simple_value));
  const Mesh_sequence cached = MSC::IO::read_mesh_sequence((dir / "cube.obj").string(), {(dir / "c.pc2").string()}, tri);
  MSC_CHECK(cached.triangles() == one.triangles() && cached.number_of_frames() == 2);
  // frames: triangulated once, on the first file; the others must have the same polygons
  fs::create_directories(dir / "frames");
  for(int k = 0; k < 3; ++k)
    write_text(dir / "frames" / ("c" + std::to_string(k) + ".obj"), cube(k));
  const Mesh_sequence frames = MSC::IO::read_mesh_frames_in_folder((dir / "frames").string(), tri);
  MSC_REQUIRE(frames.number_of_frames() == 3);
  MSC_CHECK(frames.triangles() == one.triangles());
  MSC_CHECK(frames.position(2, 0)[0] == 2.0);
  MSC_CHECK_THROWS(MSC::IO::read_mesh_frames_in_folder((dir / "frames").string()), Invalid_input_error,
                   "c0.obj:9: face 0 has 4 vertices");
  std::string turned = cube(1);
  turned.replace(turned.find("f 1 2 6 5"), 9, "f 2 6 5 1"); // the same quad from another corner
  file("turned.obj", turned);
  MSC_CHECK_THROWS(MSC::IO::read_mesh_frames({(dir / "cube.obj").string(), (dir / "turned.obj").string()}, tri),
                   Invalid_input_error, "turned.obj:11: connectivity differs from the reference");
  MSC_CHECK_THROWS(MSC::IO::read_mesh_frames({(dir / "cube.obj").string(), (dir / "turned.obj").string()}, tri),
                   Invalid_input_error, "at face 2: (1, 5, 4, 0) instead of (0, 1, 5, 4)");
  // a triangle mesh is left as it is
  const Mesh_sequence tetra = MSC::IO::read_mesh_sequence(file("tetra.obj", tetra_obj), tri);
  MSC_CHECK(tetra.triangles() == tetra_triangles);
  // OFF goes through CGAL's reader, then the same triangulation
  const Mesh_sequence off = MSC::IO::read_mesh_sequence(
    file("quad.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n"), tri);
  MSC_CHECK(off.number_of_triangles() == 2 && off.number_of_vertices() == 4);
}

// ================================================================ sequences of mesh files

MSC_TEST_CASE("frames/natural_order")
{
  using MSC::IO::internal::natural_less;
  MSC_CHECK(natural_less("frame2.obj", "frame10.obj"));
  MSC_CHECK(!natural_less("frame10.obj", "frame2.obj"));
  MSC_CHECK(natural_less("frame0009.obj", "frame10.obj"));
  MSC_CHECK(natural_less("a.obj", "b.obj"));
  MSC_CHECK(natural_less("f1.obj", "f1a.obj") != natural_less("f1a.obj", "f1.obj"));
  MSC_CHECK(natural_less("x01", "x1") != natural_less("x1", "x01")); // strict weak order: a fixed tie-break
  MSC_CHECK(!natural_less("x1", "x1"));
}

MSC_TEST_CASE("frames/list_and_folder")
{
  const Temp_dir scratch; const fs::path& dir = scratch.path;
  const fs::path frames = dir / "frames";
  fs::create_directories(frames);
  // written out of order; frame k shifted by k in x
  const int order[] = {10, 2, 1, 0};
  for(int k : order)
    write_text(frames / ("frame" + std::to_string(k) + ".obj"), tetra_obj_shifted(double(k)));
  write_text(frames / "notes.txt", "not a frame");
  write_text(frames / ".hidden.obj", "junk");
  const Mesh_sequence seq = MSC::IO::read_mesh_frames_in_folder(frames.string());
  MSC_REQUIRE(seq.number_of_frames() == 4);
  MSC_CHECK(seq.triangles() == tetra_triangles);
  const double expected_shift[] = {0, 1, 2, 10};
  for(std::size_t f = 0; f < 4; ++f)
    for(std::size_t v = 0; v < 5; ++v)
      MSC_CHECK(seq.position(f, v)[0] == tetra_point(v)[0] + expected_shift[f]);

  const Mesh_sequence listed = MSC::IO::read_mesh_frames({(frames / "frame2.obj").string(), (frames / "frame1.obj").string()});
  MSC_REQUIRE(listed.number_of_frames() == 2);
  MSC_CHECK(listed.position(0, 0)[0] == 2.0 && listed.position(1, 0)[0] == 1.0);

  // Different connectivity: the file and the first differing face are named.
  std::string other = tetra_obj_shifted(0);
  other.replace(other.find("f 1 5 4"), 7, "f 5 4 1"); // face 1, same triangle rotated: different
  write_text(dir / "rot.obj", other);
  MSC_CHECK_THROWS(MSC::IO::read_mesh_frames({(frames / "frame0.obj").string(), (dir / "rot.obj").string()}),
                   Invalid_input_error, "rot.obj:7: connectivity differs from the reference");
  MSC_CHECK_THROWS(MSC::IO::read_mesh_frames({(frames / "frame0.obj").string(), (dir / "rot.obj").string()}),
                   Invalid_input_error, "at face 1: (4, 3, 0) instead of (0, 4, 3)");
  write_text(dir / "fewer.obj", tetra_obj_shifted(0).substr(0, tetra_obj_shifted(0).rfind("f ")));
  MSC_CHECK_THROWS(MSC::IO::read_mesh_frames({(frames / "frame0.obj").string(), (dir / "fewer.obj").string()}),
                   Invalid_input_error, "fewer.obj: connectivity differs from the reference");
  write_text(dir / "morev.obj", "v 9 9 9\n" + tetra_obj_shifted(0));
  MSC_CHECK_THROWS(MSC::IO::read_mesh_frames({(frames / "frame0.obj").string(), (dir / "morev.obj").string()}),
                   Invalid_input_error, "morev.obj: has 6 vertices but the reference");
  MSC_CHECK_THROWS(MSC::IO::read_mesh_frames({(frames / "frame0.obj").string(), (dir / "gone.obj").string()}),
                   IO_error, "gone.obj: no such file");
  MSC_CHECK_THROWS(MSC::IO::read_mesh_frames({}), Invalid_input_error, "no mesh file");

  // Folder errors.
  fs::create_directories(dir / "empty");
  MSC_CHECK_THROWS(MSC::IO::read_mesh_frames_in_folder((dir / "empty").string()), IO_error, "no .obj, .off or .ply file");
  MSC_CHECK_THROWS(MSC::IO::read_mesh_frames_in_folder((dir / "nope").string()), IO_error, "not a folder");
  write_text(frames / "frame11.off", "OFF\n");
  MSC_CHECK_THROWS(MSC::IO::read_mesh_frames_in_folder(frames.string()), IO_error, "mixes");
}

MSC_TEST_CASE("frames/obj_write_read_bit_exact")
{
  std::mt19937_64 rng(777);
  std::uniform_real_distribution<double> U(-100.0, 100.0);
  Mesh_sequence seq(5, tetra_triangles);
  for(int f = 0; f < 3; ++f) {
    std::vector<double> xyz(15);
    for(double& x : xyz) x = U(rng) * std::pow(10.0, double(int(rng() % 40)) - 20.0);
    if(f == 0) { xyz[0] = -0.0; xyz[1] = 0.1; xyz[2] = 1.0 / 3.0; xyz[3] = 1e-300; xyz[4] = 5e-324; xyz[5] = 1.7976931348623157e308; }
    seq.append_frame(xyz.data());
  }
  const Temp_dir scratch; const fs::path& dir = scratch.path;
  const std::vector<std::string> files = MSC::IO::write_OBJ_frames((dir / "out").string(), "pose_", seq);
  MSC_REQUIRE(files.size() == 3);
  MSC_CHECK(fs::path(files[2]).filename() == "pose_0002.obj");
  const Mesh_sequence back = MSC::IO::read_mesh_frames_in_folder((dir / "out").string());
  MSC_REQUIRE(back.number_of_frames() == 3);
  MSC_CHECK(back.triangles() == seq.triangles());
  std::size_t mismatches = 0;
  for(std::size_t i = 0; i < seq.coordinates().size(); ++i)
    mismatches += bits_of(back.coordinates()[i]) != bits_of(seq.coordinates()[i]);
  MSC_CHECK(mismatches == 0);

  MSC::IO::write_OBJ((dir / "one.obj").string(), seq, 1);
  const Mesh_sequence one = MSC::IO::read_mesh_sequence((dir / "one.obj").string());
  MSC_CHECK(one.coordinates() == std::vector<double>(seq.frame(1), seq.frame(1) + 15));
  MSC_CHECK_THROWS(MSC::IO::write_OBJ((dir / "bad.obj").string(), seq, 3), Invalid_input_error, "cannot write frame 3");
  MSC_CHECK(!fs::exists(dir / "bad.obj"));
}

MSC_TEST_CASE("frames/mesh_plus_pc2")
{
  const Temp_dir scratch; const fs::path& dir = scratch.path;
  write_text(dir / "tetra.obj", tetra_obj);
  write_bytes(dir / "a.pc2", pc2_bytes(5, 2, simple_value));
  write_bytes(dir / "b.pc2", pc2_bytes(5, 1, [](int s, int v, int c) { return simple_value(s + 2, v, c); }));
  const Mesh_sequence seq = MSC::IO::read_mesh_sequence((dir / "tetra.obj").string(),
                                                        {(dir / "a.pc2").string(), (dir / "b.pc2").string()});
  MSC_CHECK(seq.triangles() == tetra_triangles);
  MSC_REQUIRE(seq.number_of_frames() == 3); // the OBJ positions are not a frame
  MSC_CHECK(seq.position(0, 4)[0] == double(simple_value(0, 4, 0)));
  MSC_CHECK(seq.position(2, 3)[1] == double(simple_value(2, 3, 1)));
  write_bytes(dir / "c.pc2", pc2_bytes(4, 1, simple_value));
  MSC_CHECK_THROWS(MSC::IO::read_mesh_sequence((dir / "tetra.obj").string(), {(dir / "c.pc2").string()}),
                   Invalid_input_error, "4 points per sample but the mesh has 5 vertices");
}

// ================================================================ shared data

namespace {

struct Data_case { const char* dir; const char* obj; std::vector<const char*> pc2; std::size_t V, T, F, components; };

void check_data_sequence(const Data_case& c)
{
  const fs::path root = msc_test::require_data_dir() / c.dir;
  std::vector<std::string> pc2;
  for(const char* p : c.pc2) pc2.push_back((root / p).string());
  const Mesh_sequence seq = MSC::IO::read_mesh_sequence((root / c.obj).string(), pc2);
  MSC_CHECK(seq.number_of_vertices() == c.V);
  MSC_CHECK(seq.number_of_triangles() == c.T);
  MSC_CHECK(seq.number_of_frames() == c.F);
  MSC_CHECK(components(seq).size() == c.components);

  // README: the PC2 values are the OBJ text rounded to float32, so frame 0 matches the OBJ
  // within half a float32 ulp (|x| < 32 in every set here: at most 2^-20).
  const Mesh_sequence obj = MSC::IO::read_mesh_sequence((root / c.obj).string());
  MSC_REQUIRE(obj.number_of_vertices() == c.V);
  double max_err = 0;
  for(std::size_t i = 0; i < 3 * c.V; ++i) {
    max_err = std::max(max_err, std::abs(obj.frame(0)[i] - seq.frame(0)[i]));
    MSC_CHECK(seq.frame(0)[i] == double(static_cast<float>(obj.frame(0)[i])));
  }
  MSC_CHECK(max_err <= 1e-6);

  Surface_mesh sm;
  MSC::IO::read_reference_mesh((root / c.obj).string(), sm);
  MSC_CHECK(num_vertices(sm) == c.V && num_faces(sm) == c.T);
  const Mesh_sequence from_sm(sm);
  MSC_CHECK(from_sm.triangles() == seq.triangles());
  MSC_CHECK(from_sm.coordinates() == obj.coordinates());
}

} // namespace

MSC_TEST_CASE("data/cow")
{
  check_data_sequence({"cow", "cow_frame0000.obj", {"cow.pc2"}, 2904, 5804, 204, 1});
}

MSC_TEST_CASE("data/dance_two_parts")
{
  check_data_sequence({"dance", "dance_frame0000.obj", {"dance_part1.pc2", "dance_part2.pc2"}, 7061, 14118, 201, 1});
  const fs::path root = msc_test::require_data_dir() / "dance";
  MSC_CHECK(MSC::IO::read_PC2_header((root / "dance_part1.pc2").string()).number_of_samples == 101);
  MSC_CHECK(MSC::IO::read_PC2_header((root / "dance_part2.pc2").string()).start_frame == 101.f);
}

MSC_TEST_CASE("data/chicken_41_components")
{
  check_data_sequence({"chicken_crossing", "chicken_crossing_frame0000.obj", {"chicken_crossing.pc2"},
                       3030, 5664, 400, 41});
}

MSC_TEST_CASE("data/pc2_rewrite_is_byte_identical")
{
  // Reading then writing a real cache reproduces the original file byte for byte.
  const fs::path root = msc_test::require_data_dir() / "cow";
  const Mesh_sequence seq = MSC::IO::read_mesh_sequence((root / "cow_frame0000.obj").string(),
                                                        {(root / "cow.pc2").string()});
  const MSC::IO::PC2_header h = MSC::IO::read_PC2_header((root / "cow.pc2").string());
  const Temp_dir scratch; const fs::path& dir = scratch.path;
  MSC::IO::write_PC2((dir / "cow.pc2").string(), seq, h.start_frame, h.sample_rate);
  MSC_CHECK(read_bytes(dir / "cow.pc2") == read_bytes(root / "cow.pc2"));
  Mesh_sequence back(seq.number_of_vertices(), seq.triangles());
  MSC::IO::read_PC2((dir / "cow.pc2").string(), back);
  MSC_CHECK(back.coordinates() == seq.coordinates());
}

MSC_TEST_CASE("data/horse_pc2_mdd_pc2_byte_identical")
{
  const fs::path root = msc_test::require_data_dir() / "horse_gallop";
  const std::string obj = (root / "horse_gallop_frame0000.obj").string();
  const Mesh_sequence seq = MSC::IO::read_mesh_sequence(obj, {(root / "horse_gallop.pc2").string()});
  const Temp_dir scratch; const fs::path& dir = scratch.path;
  MSC::IO::write_MDD((dir / "h.mdd").string(), seq, 24.0);
  const Mesh_sequence back = MSC::IO::read_mesh_sequence(obj, {(dir / "h.mdd").string()});
  MSC_CHECK(back.coordinates() == seq.coordinates());
  const MSC::IO::PC2_header h = MSC::IO::read_PC2_header((root / "horse_gallop.pc2").string());
  MSC::IO::write_PC2((dir / "h.pc2").string(), back, h.start_frame, h.sample_rate);
  MSC_CHECK(read_bytes(dir / "h.pc2") == read_bytes(root / "horse_gallop.pc2"));
}

MSC_TEST_MAIN()
