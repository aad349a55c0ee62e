// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The package's one timer: wall-clock seconds per stage, for the statistics of the encoder
// and of the segmentation.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SUPPORT_STOPWATCH_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SUPPORT_STOPWATCH_H

#include <chrono>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {

class Stopwatch
{
public:
  Stopwatch() : start_(now()), last_(start_) {}
  /// seconds since the previous lap (or the start), and starts the next lap
  double lap()
  {
    const Clock::time_point t = now();
    const double s = std::chrono::duration<double>(t - last_).count();
    last_ = t;
    return s;
  }
  /// seconds since the start
  double elapsed() const { return std::chrono::duration<double>(now() - start_).count(); }

private:
  typedef std::chrono::steady_clock Clock;
  static Clock::time_point now() { return Clock::now(); }
  Clock::time_point start_, last_;
};

} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SUPPORT_STOPWATCH_H
