// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// MDD point caches (LightWave/Maya/Blender "Motion Designer" caches), all big-endian:
//   int32 numFrames; int32 numPoints; float32 time[numFrames];
//   then numFrames * numPoints * (float32 x, y, z).
// Read and written with the package's byte-I/O layer (support/byte_io.h, its `_be` values),
// with the checks and the atomic output of the PC2 functions (IO/PC2.h).

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_IO_MDD_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_IO_MDD_H

#include <CGAL/Mesh_sequence_compression/IO/PC2.h>
#include <CGAL/Mesh_sequence_compression/Mesh_sequence.h>
#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/internal/support/atomic_file.h>
#include <CGAL/Mesh_sequence_compression/internal/support/byte_io.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <istream>
#include <sstream>
#include <limits>
#include <string>
#include <system_error>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
namespace IO {

/// \ingroup PkgMeshSequenceCompressionRef
/// The header of an MDD point cache: the counts and the time of every frame.
struct MDD_header
{
  /// number of frames in the file.
  std::int32_t number_of_frames = 0;
  /// number of points (vertices) of every frame.
  std::int32_t number_of_points = 0;
  /// the time of each frame, as stored (usually seconds); `number_of_frames` values.
  std::vector<float> frame_times;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

constexpr std::size_t MDD_counts_size = 8;

// Reads the counts of an MDD cache of `file_size` bytes from `is` (at its start), checks them
// against that size, then reads the frame times. The counts must describe exactly the bytes of
// the cache before anything that depends on them is allocated, so absurd counts fail here,
// whatever their product.
inline MDD_header read_MDD_header_from(const std::string& filename, std::istream& is, std::uintmax_t file_size)
{
  if(file_size < MDD_counts_size)
    throw IO_error(filename + ": too short for an MDD header (" + std::to_string(file_size)
                   + " bytes, the two counts alone take 8)");

  std::uint8_t h[MDD_counts_size];
  if(!is.read(reinterpret_cast<char*>(h), MDD_counts_size))
    throw IO_error(filename + ": read error in the MDD header");
  Byte_reader r(h, MDD_counts_size, filename);
  MDD_header header;
  header.number_of_frames = r.read_i32_be();
  header.number_of_points = r.read_i32_be();
  if(header.number_of_frames < 0)
    throw IO_error(filename + ": invalid negative number of frames " + std::to_string(header.number_of_frames)
                   + " in the MDD header");
  if(header.number_of_points <= 0)
    throw IO_error(filename + ": invalid number of points " + std::to_string(header.number_of_points)
                   + " in the MDD header");

  // 64-bit sizes: a frame (times entry included) takes 4 + 12 V < 2^35 bytes; compare the
  // frame count by division so that the product cannot overflow.
  const std::uintmax_t frame_bytes = 4u + 12u * std::uintmax_t(header.number_of_points);
  const std::uintmax_t data_bytes = file_size - MDD_counts_size;
  const std::uintmax_t frames = std::uintmax_t(header.number_of_frames);
  const std::string announced = std::to_string(header.number_of_frames) + " frames of "
                                + std::to_string(header.number_of_points) + " points";
  if(frames > data_bytes / frame_bytes) {
    const bool overflow = frames > std::numeric_limits<std::uintmax_t>::max() / frame_bytes;
    throw IO_error(filename + ": truncated MDD file or corrupt header: the header announces " + announced + " ("
                   + (overflow ? std::string("more than 2^64") : std::to_string(frames * frame_bytes))
                   + " bytes of times and positions) but the file holds only " + std::to_string(data_bytes)
                   + " bytes after the counts");
  }
  if(frames * frame_bytes != data_bytes) {
    const std::uintmax_t extra = data_bytes - frames * frame_bytes;
    // Blender's exporter before 2.8 wrote a rest pose before the frames without counting it.
    const bool one_more_frame = extra == 12u * std::uintmax_t(header.number_of_points);
    throw IO_error(filename + ": " + std::to_string(extra) + " trailing bytes after the " + announced
                   + " announced by the MDD header"
                   + (one_more_frame ? std::string(" (exactly one more frame of positions: an uncounted rest pose, "
                                                   "as old Blender exporters wrote before the frames?)")
                                     : std::string()));
  }

  std::vector<std::uint8_t> bytes(4 * std::size_t(frames)); // at most the file size: checked above
  if(!bytes.empty() && !is.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(bytes.size())))
    throw IO_error(filename + ": read error in the MDD frame times");
  Byte_reader t(bytes.data(), bytes.size(), filename);
  header.frame_times.resize(std::size_t(frames));
  for(float& x : header.frame_times)
    x = t.read_f32_be();
  return header;
}

// Opens `filename`, reads and checks its header against the file length.
inline MDD_header open_MDD(const std::string& filename, std::ifstream& is)
{
  const std::uintmax_t file_size = open_cache_file(filename, "an MDD", is);
  return read_MDD_header_from(filename, is, file_size);
}

// Reads frames [first, end) of an opened, checked MDD file (positioned after the times).
inline void read_MDD_frames(const std::string& filename, std::istream& is, const MDD_header& header,
                            std::size_t first, std::size_t end, std::vector<double>& out)
{
  const std::size_t V = static_cast<std::size_t>(header.number_of_points);
  if(first > 0 && !is.seekg(std::streamoff(12 * V * first), std::ios::cur))
    throw IO_error(filename + ": cannot seek to frame " + std::to_string(first));
  read_float32_frames(filename, is, V, first, end - first, true, out);
}

// Checks the header just read from `is` against `seq` and the range, then appends frames
// [first, end) to `seq` (read_MDD()); `seq` is left unchanged on an exception.
inline void append_MDD_frames(const std::string& filename, std::istream& is, const MDD_header& header,
                              std::size_t first, std::size_t end, Mesh_sequence& seq)
{
  if(std::size_t(header.number_of_points) != seq.number_of_vertices())
    throw Invalid_input_error(filename + ": the MDD file has " + std::to_string(header.number_of_points)
                              + " points per frame but the mesh has " + std::to_string(seq.number_of_vertices())
                              + " vertices");
  if(header.number_of_frames == 0)
    throw Invalid_input_error(filename + ": the MDD file contains zero frames");
  if(first >= end || end > std::size_t(header.number_of_frames))
    throw Invalid_input_error(filename + ": frames " + std::to_string(first) + " to " + std::to_string(end)
                              + " (excluded) are not a non-empty range within the file's "
                              + std::to_string(header.number_of_frames) + " frames");
  std::vector<double> xyz;
  read_MDD_frames(filename, is, header, first, end, xyz);
  const std::size_t V = seq.number_of_vertices();
  seq.reserve_frames(seq.number_of_frames() + (end - first));
  for(std::size_t f = 0; f < end - first; ++f)
    seq.append_frame(xyz.data() + 3 * V * f);
}

} // namespace internal
/// \endcond

/// \ingroup PkgMeshSequenceCompressionRef
///
/// reads the header of the MDD file `filename` (its frame and point counts and its frame
/// times) and checks it against the file: a non-negative frame count, a positive point count,
/// and counts that account for exactly the bytes of the file.
///
/// \throws IO_error naming the file and the problem if the file cannot be read, or its counts
/// are invalid, announce more data than the file holds, or leave trailing bytes.
inline MDD_header read_MDD_header(const std::string& filename)
{
  std::ifstream is;
  return internal::open_MDD(filename, is);
}

/// \ingroup PkgMeshSequenceCompressionRef
///
/// reads frames `first` to `end - 1` of the MDD file `filename` and appends them to `seq`,
/// in file order (the frames before `first` are skipped, not read). The float32 values are
/// converted exactly to `double`. The point order of the file is the vertex order of `seq`.
/// The frame times are returned in the header, all of them, not interpreted.
///
/// On an exception `seq` is left unchanged.
/// \returns the header of the file.
/// \throws IO_error as `read_MDD_header()`.
/// \throws Invalid_input_error if the point count differs from `seq.number_of_vertices()`, if
/// the range is empty or not within the frames of the file, or if a coordinate read is NaN or
/// infinite (the message names the frame and the vertex).
inline MDD_header read_MDD(const std::string& filename, Mesh_sequence& seq, std::size_t first, std::size_t end)
{
  std::ifstream is;
  MDD_header header = internal::open_MDD(filename, is);
  internal::append_MDD_frames(filename, is, header, first, end, seq);
  return header;
}

/// \ingroup PkgMeshSequenceCompressionRef
///
/// reads all the frames of the MDD file `filename` and appends them to `seq`, as
/// `read_MDD(filename, seq, 0, number_of_frames)`; the file must hold at least one frame.
/// \returns the header of the file, frame times included.
/// \throws IO_error, Invalid_input_error as the range overload.
inline MDD_header read_MDD(const std::string& filename, Mesh_sequence& seq)
{
  // The header is read twice (it is small); a file without frames fails in the range overload.
  return read_MDD(filename, seq, 0, std::size_t(read_MDD_header(filename).number_of_frames));
}

/// \ingroup PkgMeshSequenceCompressionRef
///
/// reads an MDD point cache from `is`, all of it (to its end: a pipe such as standard input is
/// fine, the cache is read into memory first), and appends all its frames to `seq`, with the
/// checks of the file overloads; `name` names the cache in the messages.
/// \returns the header of the cache, frame times included.
/// \throws IO_error, Invalid_input_error as the file overloads.
inline MDD_header read_MDD(std::istream& is, Mesh_sequence& seq, const std::string& name = "standard input")
{
  const std::string bytes = internal::read_whole_stream(is, name);
  std::istringstream in(bytes);
  MDD_header header = internal::read_MDD_header_from(name, in, bytes.size());
  internal::append_MDD_frames(name, in, header, 0, std::size_t(header.number_of_frames), seq);
  return header;
}

/// \ingroup PkgMeshSequenceCompressionRef
///
/// reads the MDD files `filenames` in the given order and appends their frames to `seq`,
/// concatenated (frame times are returned, not checked for continuity). Every file is read and
/// checked before `seq` is modified, so on an exception `seq` is left unchanged.
/// \returns the headers of the files, in the same order.
/// \throws IO_error, Invalid_input_error as `read_MDD()`; Invalid_input_error if `filenames` is empty.
inline std::vector<MDD_header> read_MDD(const std::vector<std::string>& filenames, Mesh_sequence& seq)
{
  if(filenames.empty())
    throw Invalid_input_error("read_MDD: no MDD file given");
  Mesh_sequence parts(seq.number_of_vertices(), {});
  std::vector<MDD_header> headers;
  for(const std::string& f : filenames)
    headers.push_back(read_MDD(f, parts));
  seq.reserve_frames(seq.number_of_frames() + parts.number_of_frames());
  for(std::size_t f = 0; f < parts.number_of_frames(); ++f)
    seq.append_frame(parts.frame(f));
  return headers;
}

/// \ingroup PkgMeshSequenceCompressionRef
///
/// writes `number_of_frames` frames of `number_of_vertices` vertices to the MDD file
/// `filename`, atomically (a temporary file in the same folder is renamed over `filename` once
/// complete; on an error, one of `frame_source` included, the previous file is left untouched),
/// with the frame times `frame_times` and without holding the frames: frame `f` is the `3 V`
/// coordinates at the pointer that `frame_source(f)` returns, read before the next call, for
/// `f = 0, 1, ...` in turn (as `write_PC2()` with a frame source).
///
/// MDD stores float32: each `double` coordinate is rounded to the nearest `float`, so a
/// sequence read from a PC2 or MDD file is written back bit-exactly.
///
/// \tparam FrameSource a function object `const double* (std::size_t f)`
/// \throws Invalid_input_error if there is no vertex or no frame, more than 2^31-1 vertices
/// or frames, a coordinate outside the float32 range (the message names frame and vertex), or
/// if `frame_times` does not hold one finite value per frame.
/// \throws IO_error if the file cannot be written; and what `frame_source` throws.
template <typename FrameSource>
void write_MDD(const std::string& filename, std::size_t number_of_vertices, std::size_t number_of_frames,
               const FrameSource& frame_source, const std::vector<float>& frame_times)
{
  const std::size_t V = number_of_vertices;
  const std::size_t F = number_of_frames;
  const std::size_t int32_max = std::size_t(std::numeric_limits<std::int32_t>::max());
  if(V == 0 || F == 0)
    throw Invalid_input_error(filename + ": cannot write an MDD file of " + std::to_string(V) + " vertices and "
                              + std::to_string(F) + " frames (at least one of each is needed)");
  if(V > int32_max || F > int32_max)
    throw Invalid_input_error(filename + ": too many vertices or frames for an MDD file (int32 counts)");
  if(frame_times.size() != F)
    throw Invalid_input_error(filename + ": " + std::to_string(frame_times.size()) + " frame times given for "
                              + std::to_string(F) + " frames");
  for(std::size_t f = 0; f < F; ++f)
    if(!std::isfinite(frame_times[f]))
      throw Invalid_input_error(filename + ": the time of frame " + std::to_string(f) + " is not finite");

  Mesh_sequence_compression::internal::write_file_atomically(filename, [&](std::ostream& os) {
    std::vector<std::uint8_t> bytes;
    bytes.reserve(std::max(internal::MDD_counts_size + 4 * F, 12 * V));
    internal::Byte_writer w(bytes);
    w.write_i32_be(std::int32_t(F));
    w.write_i32_be(std::int32_t(V));
    for(float t : frame_times)
      w.write_f32_be(t);
    os.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));

    for(std::size_t f = 0; f < F; ++f) {
      const double* xyz = frame_source(f);
      bytes.clear();
      for(std::size_t i = 0; i < 3 * V; ++i) {
        const float x = static_cast<float>(xyz[i]); // round to nearest
        if(!std::isfinite(x))
          throw Invalid_input_error(filename + ": frame " + std::to_string(f) + ", vertex "
                                    + std::to_string(i / 3) + ": coordinate "
                                    + internal::float_to_string(xyz[i]) + " is outside the float32 range");
        w.write_f32_be(x);
      }
      if(!os.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size())))
        throw IO_error(filename + ": write error in frame " + std::to_string(f));
    }
  });
}

/// \ingroup PkgMeshSequenceCompressionRef
///
/// writes all the frames of `seq` to the MDD file `filename`, atomically, with the frame times
/// `frame_times`, as the other overload (which see for the rounding to float32 and the errors).
/// \throws Invalid_input_error, IO_error as the other overload.
inline void write_MDD(const std::string& filename, const Mesh_sequence& seq, const std::vector<float>& frame_times)
{
  write_MDD(filename, seq.number_of_vertices(), seq.number_of_frames(),
            [&seq](std::size_t f) { return seq.frame(f); }, frame_times);
}

/// \ingroup PkgMeshSequenceCompressionRef
///
/// writes all the frames of `seq` to the MDD file `filename` as the other overload, frame `k`
/// at time `k / frames_per_second` (seconds, the usual unit of MDD times).
/// \throws Invalid_input_error if `frames_per_second` is not finite and positive; and as the
/// other overload.
inline void write_MDD(const std::string& filename, const Mesh_sequence& seq, double frames_per_second = 30.0)
{
  if(!std::isfinite(frames_per_second) || !(frames_per_second > 0))
    throw Invalid_input_error(filename + ": the frame rate must be finite and positive (got "
                              + internal::float_to_string(frames_per_second) + ")");
  std::vector<float> times(seq.number_of_frames());
  for(std::size_t k = 0; k < times.size(); ++k)
    times[k] = static_cast<float>(double(k) / frames_per_second);
  write_MDD(filename, seq, times);
}

} // namespace IO
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_IO_MDD_H
