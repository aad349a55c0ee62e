// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_EXCEPTIONS_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_EXCEPTIONS_H

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Mesh_sequence_compression {

/// \ingroup PkgMeshSequenceCompressionRef
/// Base class of every exception thrown by the package. Its message says what is wrong
/// and, for files, which file.
class Mesh_sequence_error : public std::runtime_error
{
public:
  /// creates the exception with the message `what`.
  explicit Mesh_sequence_error(const std::string& what) : std::runtime_error(what) {}
};

/// \ingroup PkgMeshSequenceCompressionRef
/// Thrown when input data (a mesh, frames, parameters) cannot be used: mismatched vertex
/// counts, NaN or infinite coordinates, non-triangle or non-manifold meshes, no frames, ...
class Invalid_input_error : public Mesh_sequence_error
{
public:
  /// creates the exception with the message `what`.
  explicit Invalid_input_error(const std::string& what) : Mesh_sequence_error(what) {}
};

/// \ingroup PkgMeshSequenceCompressionRef
/// Thrown when a file cannot be read or written, or does not follow its format.
/// The message starts with the file name.
class IO_error : public Mesh_sequence_error
{
public:
  /// creates the exception with the message `what`.
  explicit IO_error(const std::string& what) : Mesh_sequence_error(what) {}
};

/// \ingroup PkgMeshSequenceCompressionRef
/// Thrown by the decoder when a compressed stream is truncated, corrupted or not a stream
/// of this package.
class Corrupted_stream_error : public Mesh_sequence_error
{
public:
  /// creates the exception with the message `what`.
  explicit Corrupted_stream_error(const std::string& what) : Mesh_sequence_error(what) {}
};

} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_EXCEPTIONS_H
