// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Point Cache 2 (PC2) files, the vertex-animation caches of Maya, 3ds Max and Blender:
//   char[12] "POINTCACHE2\0"; int32 version = 1; int32 numPoints; float32 startFrame;
//   float32 sampleRate; int32 numSamples; then numSamples * numPoints * (float32 x, y, z),
// all little-endian, read and written with the package's byte-I/O layer (support/byte_io.h:
// independent of the machine's byte order, IEEE-754 `float` checked at compile time).

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_IO_PC2_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_IO_PC2_H

#include <CGAL/Mesh_sequence_compression/Mesh_sequence.h>
#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/internal/support/atomic_file.h>
#include <CGAL/Mesh_sequence_compression/internal/support/byte_io.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <istream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
namespace IO {

/// \ingroup PkgMeshSequenceCompressionRef
/// The header of a PC2 point cache, as stored in the file.
struct PC2_header
{
  /// format version; always 1 in a file accepted by `read_PC2_header()`.
  std::int32_t version = 1;
  /// number of points (vertices) of every sample.
  std::int32_t number_of_points = 0;
  /// time of the first sample, in frames.
  float start_frame = 0.f;
  /// time between two samples, in frames.
  float sample_rate = 1.f;
  /// number of samples (frames) in the file.
  std::int32_t number_of_samples = 0;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

constexpr std::size_t PC2_header_size = 32;
constexpr std::uint8_t PC2_magic[12] = {'P', 'O', 'I', 'N', 'T', 'C', 'A', 'C', 'H', 'E', '2', '\0'};

typedef Mesh_sequence_compression::internal::Byte_reader Byte_reader;
typedef Mesh_sequence_compression::internal::Byte_writer Byte_writer;

inline std::string float_to_string(double x)
{
  std::ostringstream os;
  os.imbue(std::locale::classic());
  os.precision(9);
  os << x;
  return os.str();
}

// Opens `filename` for reading, binary, with the usual errors; returns its size in bytes.
inline std::uintmax_t open_cache_file(const std::string& filename, const char* format, std::ifstream& is)
{
  std::error_code ec;
  const std::filesystem::path path(filename);
  if(!std::filesystem::exists(path, ec))
    throw IO_error(filename + ": no such file");
  if(std::filesystem::is_directory(path, ec))
    throw IO_error(filename + ": is a folder, not " + format + " file");
  is.open(path, std::ios::binary);
  if(!is)
    throw IO_error(filename + ": cannot open the file for reading");
  const std::uintmax_t file_size = std::filesystem::file_size(path, ec);
  if(ec)
    throw IO_error(filename + ": cannot get the file size (" + ec.message() + ")");
  return file_size;
}

// Reads and checks a PC2 header from `is`, at the start of the `file_size` bytes of the cache
// `filename` (a file, or a stream read into memory). Everything is checked before any
// allocation that depends on the header: the counts must describe exactly the bytes of the
// cache, so absurd counts fail here, whatever their product.
inline PC2_header read_PC2_header_from(const std::string& filename, std::istream& is, std::uintmax_t file_size)
{
  if(file_size < PC2_header_size)
    throw IO_error(filename + ": too short for a PC2 header (" + std::to_string(file_size)
                   + " bytes, the header alone takes 32)");
  std::uint8_t h[PC2_header_size];
  if(!is.read(reinterpret_cast<char*>(h), PC2_header_size))
    throw IO_error(filename + ": read error in the PC2 header");
  if(std::memcmp(h, PC2_magic, 12) != 0)
    throw IO_error(filename + ": not a PC2 point cache (wrong magic, expected \"POINTCACHE2\\0\")");

  Byte_reader r(h + 12, PC2_header_size - 12, filename);
  PC2_header header;
  header.version = r.read_i32();
  header.number_of_points = r.read_i32();
  header.start_frame = r.read_f32();
  header.sample_rate = r.read_f32();
  header.number_of_samples = r.read_i32();

  if(header.version != 1)
    throw IO_error(filename + ": unsupported PC2 version " + std::to_string(header.version)
                   + " (only version 1 exists)");
  if(header.number_of_points <= 0)
    throw IO_error(filename + ": invalid number of points " + std::to_string(header.number_of_points)
                   + " in the PC2 header");
  if(header.number_of_samples < 0)
    throw IO_error(filename + ": invalid negative number of samples "
                   + std::to_string(header.number_of_samples) + " in the PC2 header");

  // Sizes in 64 bits: frame_bytes < 12 * 2^31 fits; the product with the sample count may
  // not, so compare by division.
  const std::uintmax_t frame_bytes = 12u * std::uintmax_t(header.number_of_points);
  const std::uintmax_t data_bytes = file_size - PC2_header_size;
  const std::uintmax_t samples = std::uintmax_t(header.number_of_samples);
  const std::uintmax_t whole_frames = data_bytes / frame_bytes;
  const std::string announced = std::to_string(header.number_of_samples) + " samples of "
                                + std::to_string(header.number_of_points) + " points";
  if(samples > whole_frames) {
    const bool overflow = samples > std::numeric_limits<std::uintmax_t>::max() / frame_bytes;
    throw IO_error(filename + ": truncated PC2 file or corrupt header: the header announces " + announced
                   + " (" + (overflow ? std::string("more than 2^64") : std::to_string(samples * frame_bytes))
                   + " bytes of data) but the file holds only " + std::to_string(data_bytes)
                   + " bytes after the header");
  }
  if(samples * frame_bytes != data_bytes)
    throw IO_error(filename + ": " + std::to_string(data_bytes - samples * frame_bytes)
                   + " trailing bytes after the " + announced + " announced by the PC2 header");
  return header;
}

// Opens `filename`, reads and checks its header against the file length.
inline PC2_header open_PC2(const std::string& filename, std::ifstream& is)
{
  const std::uintmax_t file_size = open_cache_file(filename, "a PC2", is);
  return read_PC2_header_from(filename, is, file_size);
}

// Reads all of `is` (to its end) into memory: the size of a cache read from a pipe is known
// only then, and the readers check every count against it before allocating.
inline std::string read_whole_stream(std::istream& is, const std::string& name)
{
  std::string bytes((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
  if(is.bad()) throw IO_error(name + ": read error");
  return bytes;
}

// Reads `count` frames of `V` points (float32 x, y, z, little- or big-endian) from `is`, at
// its position, as doubles (exact conversion), checking that each coordinate is finite;
// `first` numbers the frames in the messages. The file's length was checked by its opener,
// so `out` can be sized before reading. Shared by the PC2 and MDD readers.
inline void read_float32_frames(const std::string& filename, std::istream& is, std::size_t V, std::size_t first,
                                std::size_t count, bool big_endian, std::vector<double>& out)
{
  std::vector<std::uint8_t> bytes(12 * V);
  out.resize(3 * V * count);
  for(std::size_t k = 0; k < count; ++k) {
    const std::size_t f = first + k;
    if(!is.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(bytes.size())))
      throw IO_error(filename + ": read error in frame " + std::to_string(f)
                     + " (was the file modified while reading?)");
    Byte_reader r(bytes.data(), bytes.size(), filename);
    double* dst = out.data() + 3 * V * k;
    for(std::size_t i = 0; i < 3 * V; ++i) {
      const float x = big_endian ? r.read_f32_be() : r.read_f32();
      if(!std::isfinite(x))
        throw Invalid_input_error(filename + ": frame " + std::to_string(f) + ", vertex "
                                  + std::to_string(i / 3) + " has a non-finite coordinate ("
                                  + (std::isnan(x) ? "NaN" : "infinite") + ")");
      dst[i] = double(x);
    }
  }
}

// Reads all the samples of an opened, checked PC2 file.
inline void read_PC2_samples(const std::string& filename, std::istream& is, const PC2_header& header,
                             std::vector<double>& out)
{
  read_float32_frames(filename, is, static_cast<std::size_t>(header.number_of_points), 0,
                      static_cast<std::size_t>(header.number_of_samples), false, out);
}

// Reads a PC2 cache of `size` bytes from `is` and appends its samples to `seq` (read_PC2()).
inline PC2_header read_PC2_from(const std::string& filename, std::istream& is, std::uintmax_t size, Mesh_sequence& seq)
{
  const PC2_header header = read_PC2_header_from(filename, is, size);
  if(std::size_t(header.number_of_points) != seq.number_of_vertices())
    throw Invalid_input_error(filename + ": the PC2 file has " + std::to_string(header.number_of_points)
                              + " points per sample but the mesh has "
                              + std::to_string(seq.number_of_vertices()) + " vertices");
  if(header.number_of_samples == 0)
    throw Invalid_input_error(filename + ": the PC2 file contains zero frames");
  std::vector<double> xyz;
  read_PC2_samples(filename, is, header, xyz);

  const std::size_t V = seq.number_of_vertices();
  seq.reserve_frames(seq.number_of_frames() + std::size_t(header.number_of_samples));
  for(std::size_t f = 0; f < std::size_t(header.number_of_samples); ++f)
    seq.append_frame(xyz.data() + 3 * V * f);
  return header;
}

} // namespace internal
/// \endcond

/// \ingroup PkgMeshSequenceCompressionRef
///
/// reads the header of the PC2 file `filename` and checks it against the file: magic,
/// version 1, a positive number of points, and sample and point counts that account for
/// exactly the bytes of the file.
///
/// \throws IO_error naming the file and the problem if the file cannot be read, is not a
/// PC2 file, or is truncated or followed by trailing bytes.
inline PC2_header read_PC2_header(const std::string& filename)
{
  std::ifstream is;
  return internal::open_PC2(filename, is);
}

/// \ingroup PkgMeshSequenceCompressionRef
///
/// reads the PC2 file `filename` and appends its samples to `seq` as frames, in file order.
/// The float32 values are converted exactly to `double`.
///
/// The file must hold at least one sample of exactly `seq.number_of_vertices()` points;
/// the point order of the file is the vertex order of `seq`. `start_frame` and
/// `sample_rate` are returned, not interpreted.
///
/// On an exception `seq` is left unchanged.
/// \returns the header of the file.
/// \throws IO_error if the file cannot be read or is not a well-formed PC2 file
/// (see `read_PC2_header()`).
/// \throws Invalid_input_error if its point count differs from the vertex count of `seq`,
/// if it holds no sample, or if a coordinate is NaN or infinite (the message names the frame
/// and the vertex).
inline PC2_header read_PC2(const std::string& filename, Mesh_sequence& seq)
{
  std::ifstream is;
  const std::uintmax_t size = internal::open_cache_file(filename, "a PC2", is);
  return internal::read_PC2_from(filename, is, size, seq);
}

/// \ingroup PkgMeshSequenceCompressionRef
///
/// reads a PC2 point cache from `is`, all of it (to its end: a pipe such as standard input is
/// fine, the cache is read into memory first), and appends its samples to `seq`, with the
/// checks of the file overload; `name` names the cache in the messages.
/// \returns the header of the cache.
/// \throws IO_error, Invalid_input_error as the file overload.
inline PC2_header read_PC2(std::istream& is, Mesh_sequence& seq, const std::string& name = "standard input")
{
  const std::string bytes = internal::read_whole_stream(is, name);
  std::istringstream in(bytes);
  return internal::read_PC2_from(name, in, bytes.size(), seq);
}

/// \ingroup PkgMeshSequenceCompressionRef
///
/// reads the PC2 files `filenames` in the given order and appends their samples to `seq`,
/// concatenated, as for a sequence split in parts (the order of `filenames` is used as is:
/// `start_frame` is not checked). Every file is read and checked by `read_PC2()` before
/// `seq` is modified, so on an exception `seq` is left unchanged.
/// \returns the headers of the files, in the same order.
/// \throws IO_error, Invalid_input_error as `read_PC2()`; Invalid_input_error if `filenames` is empty.
inline std::vector<PC2_header> read_PC2(const std::vector<std::string>& filenames, Mesh_sequence& seq)
{
  if(filenames.empty())
    throw Invalid_input_error("read_PC2: no PC2 file given");
  Mesh_sequence parts(seq.number_of_vertices(), {}); // the frames only, connectivity not needed
  std::vector<PC2_header> headers;
  for(const std::string& f : filenames)
    headers.push_back(read_PC2(f, parts));
  seq.reserve_frames(seq.number_of_frames() + parts.number_of_frames());
  for(std::size_t f = 0; f < parts.number_of_frames(); ++f)
    seq.append_frame(parts.frame(f));
  return headers;
}

/// \ingroup PkgMeshSequenceCompressionRef
///
/// writes `number_of_frames` frames of `number_of_vertices` vertices to the PC2 file
/// `filename`, atomically (a temporary file in the same folder is renamed over `filename` once
/// complete; on an error, one of `frame_source` included, the previous file is left untouched),
/// without holding the frames: frame `f` is the `3 V` coordinates (`x y z` per vertex) at the
/// pointer that `frame_source(f)` returns, read before the next call, for `f = 0, 1, ...` in
/// turn. This writes a sequence as it is decoded (`Mesh_sequence_decoder::decode_frames()`
/// into one buffer), in memory proportional to V.
///
/// PC2 stores float32: each `double` coordinate is rounded to the nearest `float` (ties to
/// even), so a sequence read from a PC2 file is written back bit-exactly, while other
/// values lose precision (relative error at most 2^-24).
///
/// \tparam FrameSource a function object `const double* (std::size_t f)`
/// \param filename the file to write
/// \param number_of_vertices V, at least 1
/// \param number_of_frames at least 1
/// \param frame_source gives the frames
/// \param start_frame the `startFrame` field of the header
/// \param sample_rate the `sampleRate` field of the header
/// \throws Invalid_input_error if there is no vertex or no frame, more than 2^31-1 vertices
/// or frames, a coordinate outside the float32 range (the message names frame and vertex), or
/// if `start_frame` or `sample_rate` is not finite.
/// \throws IO_error if the file cannot be written; and what `frame_source` throws.
template <typename FrameSource>
void write_PC2(const std::string& filename, std::size_t number_of_vertices, std::size_t number_of_frames,
               const FrameSource& frame_source, float start_frame = 0.f, float sample_rate = 1.f)
{
  const std::size_t V = number_of_vertices;
  const std::size_t F = number_of_frames;
  const std::size_t int32_max = std::size_t(std::numeric_limits<std::int32_t>::max());
  if(V == 0 || F == 0)
    throw Invalid_input_error(filename + ": cannot write a PC2 file of " + std::to_string(V) + " vertices and "
                              + std::to_string(F) + " frames (at least one of each is needed)");
  if(V > int32_max || F > int32_max)
    throw Invalid_input_error(filename + ": too many vertices or frames for a PC2 file (int32 counts)");
  if(!std::isfinite(start_frame) || !std::isfinite(sample_rate))
    throw Invalid_input_error(filename + ": the PC2 start frame and sample rate must be finite");

  Mesh_sequence_compression::internal::write_file_atomically(filename, [&](std::ostream& os) {
    std::vector<std::uint8_t> bytes;
    bytes.reserve(std::max(internal::PC2_header_size, 12 * V));
    internal::Byte_writer w(bytes);
    w.write_bytes(internal::PC2_magic, 12);
    w.write_i32(1);
    w.write_i32(std::int32_t(V));
    w.write_f32(start_frame);
    w.write_f32(sample_rate);
    w.write_i32(std::int32_t(F));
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
        w.write_f32(x);
      }
      if(!os.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size())))
        throw IO_error(filename + ": write error in frame " + std::to_string(f));
    }
  });
}

/// \ingroup PkgMeshSequenceCompressionRef
///
/// writes all the frames of `seq` to the PC2 file `filename`, atomically, as the other
/// overload (which see for the rounding to float32 and the errors).
///
/// \param filename the file to write
/// \param seq the sequence; it needs at least one vertex and one frame
/// \param start_frame the `startFrame` field of the header
/// \param sample_rate the `sampleRate` field of the header
/// \throws Invalid_input_error, IO_error as the other overload.
inline void write_PC2(const std::string& filename, const Mesh_sequence& seq,
                      float start_frame = 0.f, float sample_rate = 1.f)
{
  write_PC2(filename, seq.number_of_vertices(), seq.number_of_frames(),
            [&seq](std::size_t f) { return seq.frame(f); }, start_frame, sample_rate);
}

} // namespace IO
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_IO_PC2_H
