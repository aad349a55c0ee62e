// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Section frame_timing (format version 6, optional): the timing of the frames, as the point
// cache the input came from stored it; absent for the default timing (Frame_timing.h). Layout:
// u8 form, then for form 1 (PC2) f32 start frame and f32 sample rate, for form 2 (MDD) varint
// number of times (the stream's frame count) and that many f32 times.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_STREAM_FORMAT_FRAME_TIMING_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_STREAM_FORMAT_FRAME_TIMING_H

#include <CGAL/Mesh_sequence_compression/Frame_timing.h>
#include <CGAL/Mesh_sequence_compression/internal/stream_format/chunk_index.h>
#include <CGAL/Mesh_sequence_compression/internal/support/byte_io.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {

enum Frame_timing_form : std::uint8_t {
  start_and_rate_timing = 1, ///< PC2: start frame, sample rate
  frame_times_timing = 2     ///< MDD: one time per frame
};

inline Section_payload write_frame_timing_section(const Frame_timing& t)
{
  std::vector<std::uint8_t> out;
  Byte_writer w(out);
  if(t.has_frame_times()) {
    w.write_u8(frame_times_timing);
    w.write_varint(t.frame_times().size());
    for(float x : t.frame_times()) w.write_f32(x);
  } else {
    w.write_u8(start_and_rate_timing);
    w.write_f32(t.start_frame());
    w.write_f32(t.sample_rate());
  }
  return whole_section(std::move(out));
}

/// Reads the frame_timing section (its CRC checked by the caller) of a stream of `F` frames.
/// \throws Corrupted_stream_error on an unknown form, a value that is not finite, a number of
/// times other than `F`, or bytes after the timing.
inline Frame_timing read_frame_timing_section(const std::uint8_t* data, std::size_t size, std::uint64_t F)
{
  Byte_reader r(data, size, "compressed mesh sequence: section frame_timing");
  const std::uint8_t form = r.read_u8();
  Frame_timing t;
  if(form == start_and_rate_timing) {
    const float start = r.read_f32(), rate = r.read_f32();
    if(!std::isfinite(start) || !std::isfinite(rate)) r.fail("a start frame or a sample rate that is not finite");
    t = Frame_timing(start, rate);
  } else if(form == frame_times_timing) {
    const std::uint64_t n = r.read_varint();
    if(n != F)
      r.fail(std::to_string(n) + " frame times for the stream's " + std::to_string(F) + " frames");
    if(n > r.remaining() / 4) r.fail("truncated: " + std::to_string(n) + " frame times do not fit");
    std::vector<float> times(static_cast<std::size_t>(n));
    for(std::size_t k = 0; k < times.size(); ++k) {
      times[k] = r.read_f32();
      if(!std::isfinite(times[k])) r.fail("the time of frame " + std::to_string(k) + " is not finite");
    }
    t = Frame_timing(std::move(times));
  } else {
    r.fail("unknown form of timing " + std::to_string(form) + " (a newer encoder?)");
  }
  if(!r.at_end()) r.fail("bytes after the timing");
  return t;
}

} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_STREAM_FORMAT_FRAME_TIMING_H
