// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The decoder as a consumer compiles it, with the consumer's compiler and flags (the package is
// header-only). The test decoder_under_consumer_flags (check_consumer_flags.cmake) builds this
// file with GCC and Clang at -O0, -O3 and -O3 -ffp-contract=fast -march=native, then
//
//   consumer_build --probes          checks that the codec's products are not fused into
//                                    multiply-adds: each probe's inputs are chosen so that a
//                                    fused multiply-add gives another double than a product
//                                    rounded then added (the truth, computed through a
//                                    volatile); exit 1 if a codec function gives the fused one
//   consumer_build IN.msc OUT.pc2    decodes IN and writes its frames (and timing) as the PC2 file that
//                                    `mesh_sequence_codec decode` writes, byte for byte, whose
//                                    SHA-256 the script compares with golden/decoded_sha256.txt

#include <CGAL/Mesh_sequence_decoder.h>
#include <CGAL/Mesh_sequence_compression/IO/PC2.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

namespace MSCI = CGAL::Mesh_sequence_compression::internal;

namespace {

int failures = 0, checks = 0;

// a * b rounded, then + c: what the codec must compute, whatever the flags (a volatile
// store is a rounding no compiler may skip)
double unfused(double a, double b, double c)
{
  volatile double p = a * b;
  return p + c;
}

// The first multiplier q = 1, 2, ... for which fusing q * s + c changes the double, c being
// -round(q * s) (the sum is 0 unfused, the product's rounding error fused).
double telling_multiplier(double s)
{
  for(int q = 1; q < 1000; ++q) {
    const double c = -unfused(q, s, 0.0);
    if(std::fma(double(q), s, c) != unfused(q, s, c)) return q;
  }
  return 0; // cannot happen for the steps below (they have 53 significant bits)
}

void check(bool ok, const std::string& what)
{
  ++checks;
  if(!ok) {
    std::cerr << "consumer_build: probe failed: " << what << "\n";
    ++failures;
  }
}

// 1 + 2^-30 + 2^-52: every product of it by a small odd integer needs more than 53 bits
const double step = 1.0 + std::ldexp(1.0, -30) + std::ldexp(1.0, -52);

void probe_rounded_product(double q)
{
  volatile double vq = q, vs = step; // runtime values: no constant folding
  const double c = -unfused(q, step, 0.0);
  check(MSCI::rounded_product(vq, vs) + c == unfused(q, step, c), "rounded_product followed by a sum");
}

// a lossy frame: prediction + level * step
void probe_reconstruct_frame(double q)
{
  const double c = -unfused(q, step, 0.0);
  const double prediction[3] = {c, c, c}, steps[3] = {step, step, step};
  const std::int32_t levels[3] = {std::int32_t(q), std::int32_t(q), std::int32_t(q)};
  double out[3];
  MSCI::reconstruct_frame(prediction, levels, steps, 1, out);
  check(out[0] == unfused(q, step, c), "reconstruct_frame");
}

// the motion prediction (lossy and lossless frames): row (1, 0, step, 0) of frame 1's
// transform applied to frame 0's vertex (c, 0, q)
void probe_predict_frame(double q)
{
  MSCI::Motion_model m;
  m.V = 1;
  m.F = 2;
  m.K = 1;
  m.cluster = {0};
  m.has_weights = {0};
  m.reset_transforms(1);
  m.allocate_transform_chunk(1);
  std::vector<double>& T = m.t_chunk[1];
  for(int r = 0; r < 3; ++r) T[std::size_t(5 * r)] = 1.0; // identity, then row 0 changed
  T[2] = step;
  const double c = -unfused(q, step, 0.0);
  const double frame0[3] = {c, 0.0, q};
  double out[3];
  MSCI::predict_frame(m, frame0, 1, out);
  check(out[0] == unfused(step, q, c), "predict_frame");
  check(MSCI::lossless_prediction(out[0]) == float(unfused(step, q, c)), "the lossless coder's float32 prediction");
}

// frame 0 (the reference frame's grid): lo + q * step(a)
void probe_reference_grid()
{
  MSCI::Quantization_grid g;
  g.bits = 12;
  volatile double lo = -1.0 / 3, hi = 2.0 / 7; // runtime values: no constant folding
  for(int a = 0; a < 3; ++a) {
    g.lo[a] = lo;
    g.hi[a] = hi;
  }
  for(int q = 1; q < 4096; ++q)
    if(std::fma(double(q), g.step(0), g.lo[0]) != unfused(q, g.step(0), g.lo[0])) {
      check(g.dequantize(q, 0) == unfused(q, g.step(0), g.lo[0]), "the reference frame's dequantization");
      return;
    }
  check(false, "no telling level for the reference grid (probe invalid)");
}

// the transforms' dequantization: L = I + q e / r
void probe_transform_dequantization()
{
  MSCI::Motion_model m;
  m.V = 1;
  m.F = 2;
  m.K = 1;
  m.bits = 12;
  m.scale = 1.0 / 3;
  m.cluster = {0};
  m.cluster_centre = {0.0, 0.0, 0.0};
  m.cluster_radius = {2.0 / 7};
  m.reset_transforms(1);
  m.allocate_transform_chunk(1);
  const double eL = m.position_step() / m.cluster_radius[0];
  for(int q = 1; q < 4096; ++q)
    if(std::fma(double(q), eL, 1.0) != unfused(q, eL, 1.0)) {
      m.q_frame(1)[0] = q;
      m.dequantize_transforms(1);
      check(m.frame_transforms(1)[0] == unfused(q, eL, 1.0), "the transforms' dequantization");
      return;
    }
  check(false, "no telling level for the transforms (probe invalid)");
}

int run_probes()
{
  const double q = telling_multiplier(step);
  if(q == 0) {
    std::cerr << "consumer_build: no telling multiplier (probe invalid)\n";
    return 1;
  }
  probe_rounded_product(q);
  probe_reconstruct_frame(q);
  probe_predict_frame(q);
  probe_reference_grid();
  probe_transform_dequantization();
#if defined(__FMA__)
  const char* fma = "this build may fuse (FMA instructions enabled)";
#else
  const char* fma = "this build has no FMA instructions, the probes cannot tell";
#endif
  std::cout << "consumer_build: " << (checks - failures) << " of " << checks << " contraction probes passed; " << fma
            << "\n";
  return failures ? 1 : 0;
}

int decode_to_pc2(const char* in_name, const char* out_name)
{
  std::ifstream in(in_name, std::ios::binary);
  if(!in) {
    std::cerr << "consumer_build: cannot open " << in_name << "\n";
    return 1;
  }
  const CGAL::Mesh_sequence_decoder decoder(in);
  // the stream's timing, MDD times as a start frame and sample rate at the default frame rate
  // (the tool's --fps default), written by the package's PC2 writer, as the tool's decode does
  const CGAL::Mesh_sequence_compression::Frame_timing timing = decoder.frame_timing();
  std::pair<float, float> start_and_rate(timing.start_frame(), timing.sample_rate());
  if(timing.has_frame_times())
    start_and_rate =
      timing.start_frame_and_sample_rate(CGAL::Mesh_sequence_compression::Frame_timing::default_frames_per_second);
  CGAL::Mesh_sequence_compression::IO::write_PC2(out_name, decoder.decode(), start_and_rate.first, start_and_rate.second);
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  try {
    if(argc == 2 && std::string(argv[1]) == "--probes") return run_probes();
    if(argc == 3) return decode_to_pc2(argv[1], argv[2]);
  } catch(const std::exception& e) {
    std::cerr << "consumer_build: " << e.what() << "\n";
    return 1;
  }
  std::cerr << "usage: consumer_build --probes | consumer_build IN.msc OUT.pc2\n";
  return 2;
}
