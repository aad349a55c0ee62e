// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Static (reference-frame) mesh coder on the frame-0 meshes of the shared data: bits per
// vertex by part, encode / decode times, and, when `draco_encoder` is on the PATH, Draco's
// size at -qp 12 -cl 10 on the same OBJ. Also the range coder's decoding speed.
//
// Usage: benchmark_static_mesh_coder [DATA_DIR]   (default $MESH_SEQUENCE_DATA_DIR or MSC_DATA_DIR)
//
// Draco quantizes the three axes with one step (cubic cells) and keeps neither vertex nor
// face order; the row "cubic, unordered faces" is the comparable setting (our vertex order
// is still kept and reported separately).

#include <CGAL/Mesh_sequence_compression/internal/entropy_coding/Range_coder.h>
#include <CGAL/Mesh_sequence_compression/internal/reference_frame/Static_mesh_coder.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace MI = CGAL::Mesh_sequence_compression::internal;

namespace {

bool read_obj(const std::string& path, std::vector<double>& xyz, std::vector<MI::Static_mesh_triangle>& tris)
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
      xyz.insert(xyz.end(), {x, y, z});
    } else if(tag == "f") {
      std::vector<std::size_t> idx;
      std::string tok;
      while(ss >> tok) idx.push_back(std::stoul(tok.substr(0, tok.find('/'))) - 1);
      for(std::size_t k = 1; k + 1 < idx.size(); ++k) tris.push_back({{idx[0], idx[k], idx[k + 1]}});
    }
  }
  return true;
}

double seconds_since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Size in bytes of Draco's stream, or -1 if draco_encoder is unavailable or fails.
long draco_size(const std::string& obj)
{
  if(std::system("command -v draco_encoder > /dev/null 2>&1") != 0) return -1;
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "msc_benchmark_static_mesh.drc";
  const std::string cmd = "draco_encoder -i '" + obj + "' -o '" + out.string() + "' -qp 12 -cl 10 > /dev/null 2>&1";
  if(std::system(cmd.c_str()) != 0) return -1;
  const long s = static_cast<long>(std::filesystem::file_size(out));
  std::filesystem::remove(out);
  return s;
}

void range_coder_speed()
{
  std::mt19937 rng(1);
  const std::size_t n = 10000000;
  std::cout << "Range coder, " << n << " symbols (geometric sources):\n";
  for(unsigned a : {8u, 33u, 256u}) {
    std::vector<unsigned> s(n);
    std::geometric_distribution<unsigned> g(a == 8 ? 0.4 : (a == 33 ? 0.2 : 0.03));
    for(unsigned& x : s) x = std::min(a - 1, g(rng));
    MI::Range_encoder enc;
    MI::Adaptive_symbol_model m(a);
    auto t0 = std::chrono::steady_clock::now();
    for(unsigned x : s) enc.encode_symbol(m, x);
    const std::vector<std::uint8_t> buf = enc.finish();
    const double te = seconds_since(t0);
    MI::Range_decoder dec(buf.data(), buf.size());
    MI::Adaptive_symbol_model dm(a);
    std::size_t errors = 0;
    t0 = std::chrono::steady_clock::now();
    for(std::size_t i = 0; i < n; ++i) errors += dec.decode_symbol(dm) != s[i];
    const double td = seconds_since(t0);
    std::cout << "  alphabet " << std::setw(3) << a << ": encode " << std::setprecision(3) << n / te / 1e6
              << " M/s, decode " << n / td / 1e6 << " M/s" << (errors ? " DECODING ERRORS" : "") << "\n";
  }
}

} // namespace

int main(int argc, char** argv)
{
  std::filesystem::path dir;
  if(argc > 1) dir = argv[1];
  else if(const char* e = std::getenv("MESH_SEQUENCE_DATA_DIR")) dir = e;
  else dir = MSC_DATA_DIR;

  range_coder_speed();

  const char* meshes[] = {"cow/cow_frame0000.obj", "dance/dance_frame0000.obj",
                          "chicken_crossing/chicken_crossing_frame0000.obj",
                          "horse_gallop/horse_gallop_frame0000.obj", "samba/samba_frame0000.obj"};
  std::cout << "\nStatic mesh coder, 12 bits, bits per vertex (conn = connectivity, vord = vertex order,"
               " ford = face order + rotations, geom = geometry)\n";
  std::cout << std::left << std::setw(18) << "mesh" << std::setw(24) << "setting" << std::right
            << std::setw(7) << "V" << std::setw(7) << "conn" << std::setw(7) << "vord" << std::setw(7) << "ford"
            << std::setw(7) << "geom" << std::setw(8) << "total" << std::setw(10) << "enc ms" << std::setw(10)
            << "dec ms" << std::setw(12) << "draco bpv" << "\n";
  bool any = false;
  for(const char* name : meshes) {
    std::vector<double> xyz;
    std::vector<MI::Static_mesh_triangle> tris;
    const std::string path = (dir / name).string();
    if(!read_obj(path, xyz, tris)) { std::cout << "missing " << path << "\n"; continue; }
    any = true;
    const std::size_t V = xyz.size() / 3;
    const long draco = draco_size(path);
    for(int setting = 0; setting < 2; ++setting) {
      MI::Static_mesh_coder_options o;
      o.bits = 12;
      o.preserve_face_order = setting == 0;
      o.cubic_cells = setting == 1;
      const int reps = 5;
      MI::Static_mesh_encoding e;
      auto t0 = std::chrono::steady_clock::now();
      for(int r = 0; r < reps; ++r) e = MI::encode_static_mesh(xyz.data(), V, tris, o);
      const double te = seconds_since(t0) / reps;
      MI::Decoded_static_mesh d;
      t0 = std::chrono::steady_clock::now();
      for(int r = 0; r < reps; ++r) d = MI::decode_static_mesh(e.bytes);
      const double td = seconds_since(t0) / reps;
      const bool ok = d.positions == e.dequantized && (setting == 1 || d.triangles == tris);
      const MI::Static_mesh_coding_statistics& s = e.statistics;
      auto bpv = [&](std::size_t bytes) { return 8.0 * double(bytes) / double(V); };
      std::string short_name(name);
      short_name = short_name.substr(0, short_name.find('/'));
      std::cout << std::left << std::setw(18) << short_name << std::setw(24)
                << (setting == 0 ? "per-axis, faces kept" : "cubic, unordered faces") << std::right << std::fixed
                << std::setprecision(2) << std::setw(7) << V << std::setw(7) << bpv(s.connectivity) << std::setw(7)
                << bpv(s.vertex_order) << std::setw(7) << bpv(s.face_order) << std::setw(7) << bpv(s.geometry)
                << std::setw(8) << bpv(s.total()) << std::setw(10) << 1e3 * te << std::setw(10) << 1e3 * td;
      if(setting == 1 && draco > 0) std::cout << std::setw(12) << 8.0 * double(draco) / double(V);
      else if(setting == 1) std::cout << std::setw(12) << "n/a";
      std::cout << (ok ? "" : "  ROUND TRIP FAILED") << "\n";
      std::cout.unsetf(std::ios::fixed);
    }
  }
  if(!any) std::cout << "no mesh found in " << dir << " (pass the data folder as argument)\n";
  return 0;
}
