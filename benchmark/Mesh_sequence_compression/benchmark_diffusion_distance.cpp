// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Time and peak memory of the Laplace–Beltrami eigenpair computation of
// Heat_kernel_diffusion_distance_3 (assembly, factorization, Lanczos) on spheres of about
// 1k, 10k and 100k vertices and on the shared meshes, 100 eigenpairs each. Each mesh is
// measured in a child process, so that its peak resident memory (VmHWM) is its own.
//
//   benchmark_diffusion_distance [--eigenpairs N] [--quick]      (--quick: no 100k sphere)
// The spheres are then solved again by the single-window method (the fallback of spectrum
// slicing), so that the speed-up is a ratio measured in the same run.
// Target (issue 3): 100 eigenpairs of a 100k-vertex mesh in under 15 s on 2 cores, the cost
// growing close to linearly in V (the printed exponent is log(t2/t1) / log(V2/V1)).

#include "../../test/Mesh_sequence_compression/diffusion_test_meshes.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Heat_kernel_diffusion_distance_3.h>
#include <CGAL/Mesh_sequence_compression/IO/mesh_sequence_io.h>
#include <CGAL/Surface_mesh.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace MSC = CGAL::Mesh_sequence_compression;

// Peak resident set size of this process, in MiB.
double peak_mib()
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while(std::getline(status, line))
    if(line.rfind("VmHWM:", 0) == 0) return std::atof(line.c_str() + 6) / 1024.;
  return -1.;
}

struct Result { double vertices, seconds, cpu, mib, lambda1; int ok; };

// User + system CPU seconds of this process.
double cpu_seconds()
{
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// The eigenpairs of `tm` by the single-window shift-invert solve (the method before spectrum
// slicing, still the fallback), for a ratio measured in the same run.
Result single_window(const Mesh& tm, unsigned int n)
{
  namespace MSCI = CGAL::Mesh_sequence_compression::internal;
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = cpu_seconds();
  std::vector<K::Point_3> points(tm.points().begin(), tm.points().end());
  std::vector<std::array<std::size_t, 3> > triangles;
  for(Mesh::Face_index f : tm.faces())
  {
    std::array<std::size_t, 3> t;
    std::size_t i = 0;
    for(Mesh::Vertex_index v : CGAL::vertices_around_face(tm.halfedge(f), tm)) t[i++ % 3] = std::size_t(v);
    triangles.push_back(t);
  }
  MSCI::Laplace_beltrami_matrices lb = MSCI::assemble_laplace_beltrami(points, triangles, K());
  MSCI::Sparse_component_solver solver(std::move(lb.stiffness), std::move(lb.mass), MSCI::default_number_of_threads());
  const MSCI::Component_eigenpairs e = solver.solve_single_window(Eigen::Index(n));
  Result r{double(points.size()), 0, 0, 0, e.values.size() > 1 ? e.values[1] : 0., 1};
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.cpu = cpu_seconds() - cpu_start;
  return r;
}

// Runs `make` then the eigenpair computation (`single`: the single-window solve instead of
// Heat_kernel_diffusion_distance_3) in a child process; the result comes back by pipe.
Result measure(const std::function<Mesh()>& make, unsigned int n, bool single = false)
{
  int fd[2];
  if(pipe(fd) != 0) { std::perror("pipe"); std::exit(1); }
  const pid_t pid = fork();
  if(pid == 0)
  {
    close(fd[0]);
    Result r{0, 0, 0, 0, 0, 0};
    try {
      const Mesh tm = make();
      if(single)
      {
        r = single_window(tm, n);
        r.mib = peak_mib();
        if(write(fd[1], &r, sizeof r) != ssize_t(sizeof r)) std::_Exit(2);
        std::_Exit(0);
      }
      const auto start = std::chrono::steady_clock::now();
      const double cpu_start = cpu_seconds();
      const CGAL::Heat_kernel_diffusion_distance_3<Mesh> dd(tm, MSC::parameters::number_of_eigenpairs(n));
      r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      r.cpu = cpu_seconds() - cpu_start;
      r.vertices = double(dd.number_of_vertices());
      const std::size_t largest = dd.largest_connected_component();
      r.lambda1 = dd.number_of_eigenpairs(largest) > 1 ? dd.eigenvalues(largest)[1] : 0.;
      r.mib = peak_mib();
      r.ok = 1;
    } catch(const std::exception& e) {
      std::cerr << "error: " << e.what() << std::endl;
    }
    if(write(fd[1], &r, sizeof r) != ssize_t(sizeof r)) std::_Exit(2);
    std::_Exit(0);
  }
  close(fd[1]);
  Result r{0, 0, 0, 0, 0, 0};
  if(read(fd[0], &r, sizeof r) != ssize_t(sizeof r)) r.ok = 0;
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return r;
}

int main(int argc, char** argv)
{
  unsigned int n = 100;
  bool quick = false;
  for(int i = 1; i < argc; ++i)
  {
    if(std::strcmp(argv[i], "--eigenpairs") == 0 && i + 1 < argc) n = unsigned(std::atoi(argv[++i]));
    else if(std::strcmp(argv[i], "--quick") == 0) quick = true;
    else { std::cerr << "usage: benchmark_diffusion_distance [--eigenpairs N] [--quick]\n"; return 2; }
  }
  std::printf("Laplace-Beltrami eigenpairs (Heat_kernel_diffusion_distance_3), %u eigenpairs, 1 process at a time\n", n);
  std::printf("(seconds: wall clock; cpu: user + system of the process, less sensitive to other load;\n"
              " lambda_1: the first non-zero eigenvalue of the largest component; %u eigenpairs per component)\n", n);
  std::printf("%-28s %9s %9s %9s %10s %12s\n", "mesh", "vertices", "seconds", "cpu", "peak MiB", "lambda_1");

  std::vector<Result> spheres;
  std::vector<int> grid = {13, 41, 129}; // 6 n^2 + 2 vertices: 1016, 10088, 99848
  if(quick) grid.pop_back();
  for(int g : grid)
  {
    const Result r = measure([g]() { return msc_test::to_mesh<Mesh>(msc_test::cube_sphere(g)); }, n);
    std::printf("%-28s %9.0f %9.3f %9.3f %10.1f %12.6f%s\n", ("unit sphere (cube " + std::to_string(g) + ")").c_str(),
                r.vertices, r.seconds, r.cpu, r.mib, r.lambda1, r.ok ? "" : "  FAILED");
    spheres.push_back(r);
  }
  for(std::size_t i = 1; i < spheres.size(); ++i)
    if(spheres[i].ok && spheres[i - 1].ok)
      std::printf("growth exponent %.0f -> %.0f vertices: wall %.2f, cpu %.2f (1 = linear)\n", spheres[i - 1].vertices,
                  spheres[i].vertices,
                  std::log(spheres[i].seconds / spheres[i - 1].seconds) / std::log(spheres[i].vertices / spheres[i - 1].vertices),
                  std::log(spheres[i].cpu / spheres[i - 1].cpu) / std::log(spheres[i].vertices / spheres[i - 1].vertices));
  if(!quick && spheres.back().ok)
    std::printf("target: %u eigenpairs of the ~100k sphere in < 15 s: %.2f s wall (%.2f s cpu), %s\n", n,
                spheres.back().seconds, spheres.back().cpu, spheres.back().seconds < 15. ? "met" : "NOT met");
  // the same spheres by the single-window solve (one Lanczos run below the spectrum): the
  // ratio of spectrum slicing to it, measured in the same run
  for(std::size_t i = 0; i < grid.size(); ++i)
  {
    const int g = grid[i];
    const Result r = measure([g]() { return msc_test::to_mesh<Mesh>(msc_test::cube_sphere(g)); }, n, true);
    std::printf("%-28s %9.0f %9.3f %9.3f %10.1f %12.6f%s   sliced/single: wall %.2f, cpu %.2f\n",
                ("  single window (cube " + std::to_string(g) + ")").c_str(), r.vertices, r.seconds, r.cpu, r.mib,
                r.lambda1, r.ok ? "" : "  FAILED", spheres[i].seconds / r.seconds, spheres[i].cpu / r.cpu);
  }

  const char* env = std::getenv("MESH_SEQUENCE_DATA_DIR");
  const std::filesystem::path data = env ? env : MSC_DATA_DIR;
  for(const char* name : {"chicken_crossing", "cow", "dance", "horse_gallop", "samba"})
  {
    const std::filesystem::path f = data / name / (std::string(name) + "_frame0000.obj");
    if(!std::filesystem::exists(f)) { std::printf("%-28s (not found: %s)\n", name, f.string().c_str()); continue; }
    const Result r = measure([f]() { Mesh tm; MSC::IO::read_reference_mesh(f.string(), tm); return tm; }, n);
    std::printf("%-28s %9.0f %9.3f %9.3f %10.1f %12.6g%s\n", name, r.vertices, r.seconds, r.cpu, r.mib, r.lambda1,
                r.ok ? "" : "  FAILED");
  }
  return 0;
}
