// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The coordinate axes a stream is coded in (format version 4, section principal_axes): a
// rotation M, stored as a unit quaternion in four float64. The encoder codes y = M^T x for
// every position x of the input; the decoder returns x = M y. The encoder chooses M from the
// motion (internal/encoder/principal_axes_fitting.h) so that a rotated input is coded in the
// same axes, hence the same way: the codec's axis-aligned quantizers then do not depend on how
// the animation is oriented. Encoder and decoder both use the matrix of this file, computed
// from the stored quaternion.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_STREAM_FORMAT_PRINCIPAL_AXES_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_STREAM_FORMAT_PRINCIPAL_AXES_H

#include <CGAL/Mesh_sequence_compression/internal/stream_format/chunk_index.h>
#include <CGAL/Mesh_sequence_compression/internal/support/byte_io.h>
#include <CGAL/Mesh_sequence_compression/internal/support/rounded_arithmetic.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {

/// A rotation, as a unit quaternion (w, x, y, z), and its matrix (row major; column j is
/// coding axis j in the input's coordinates).
class Principal_axes
{
public:
  Principal_axes() : Principal_axes(std::array<double, 4>{{1, 0, 0, 0}}) {}

  /// \pre `q` is finite and not zero (it is normalized here)
  explicit Principal_axes(const std::array<double, 4>& q) : q_(q)
  {
    const double n = std::sqrt(rounded_dot3(q.data(), q[0], q[1], q[2]) + rounded_product(q[3], q[3]));
    for(double& c : q_) c /= n;
    const double w = q_[0], x = q_[1], y = q_[2], z = q_[3];
    // every product rounded (rounded_arithmetic.h): the decoder's matrix is the encoder's
    auto p = [](double a, double b) { return rounded_product(a, b); };
    m_ = {{1 - 2 * (p(y, y) + p(z, z)), 2 * (p(x, y) - p(w, z)), 2 * (p(x, z) + p(w, y)),
           2 * (p(x, y) + p(w, z)), 1 - 2 * (p(x, x) + p(z, z)), 2 * (p(y, z) - p(w, x)),
           2 * (p(x, z) - p(w, y)), 2 * (p(y, z) + p(w, x)), 1 - 2 * (p(x, x) + p(y, y))}};
  }

  const std::array<double, 4>& quaternion() const { return q_; }
  double operator()(int row, int column) const { return m_[std::size_t(3 * row + column)]; }

  /// Replaces each of the `n` points of `xyz` (x y z interleaved) by M^T p: into the coding axes.
  void to_coding_axes(double* xyz, std::size_t n) const { multiply(xyz, n, 1, 3); }
  /// Replaces each of the `n` points of `xyz` by M p: back to the input's axes.
  void to_input_axes(double* xyz, std::size_t n) const { multiply(xyz, n, 3, 1); }

private:
  // p <- A p, A(i, j) = m_[i * row + j * column]: M for (3, 1), its transpose for (1, 3)
  void multiply(double* xyz, std::size_t n, std::size_t row, std::size_t column) const
  {
    for(std::size_t i = 0; i < n; ++i, xyz += 3) {
      const double p[3] = {xyz[0], xyz[1], xyz[2]};
      for(std::size_t a = 0; a < 3; ++a)
        xyz[a] = (rounded_product(m_[a * row], p[0]) + rounded_product(m_[a * row + column], p[1]))
                 + rounded_product(m_[a * row + 2 * column], p[2]);
    }
  }

  std::array<double, 4> q_;
  std::array<double, 9> m_;
};

/// The payload of the principal_axes section: the quaternion's four float64, w x y z.
inline Section_payload write_principal_axes_section(const Principal_axes& axes)
{
  std::vector<std::uint8_t> out;
  Byte_writer w(out);
  for(double c : axes.quaternion()) w.write_f64(c);
  return whole_section(std::move(out));
}

/// Reads the principal_axes section (its CRC checked by the caller).
/// \throws Corrupted_stream_error if it is not four finite float64 of a unit quaternion (to
/// 1e-9: the encoder writes one normalized in double precision).
inline Principal_axes read_principal_axes_section(const std::uint8_t* data, std::size_t size)
{
  Byte_reader r(data, size, "compressed mesh sequence: section principal_axes");
  std::array<double, 4> q;
  double n = 0;
  for(double& c : q) {
    c = r.read_f64();
    if(!std::isfinite(c)) r.fail("a non-finite quaternion component");
    n += rounded_product(c, c);
  }
  if(!r.at_end()) r.fail("bytes after the quaternion");
  if(!(std::abs(n - 1) <= 1e-9)) r.fail("not a unit quaternion");
  return Principal_axes(q);
}

} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_STREAM_FORMAT_PRINCIPAL_AXES_H
