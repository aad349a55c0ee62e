// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The decoder of the streams of Mesh_sequence_encoder.

#ifndef CGAL_MESH_SEQUENCE_DECODER_H
#define CGAL_MESH_SEQUENCE_DECODER_H

#include <CGAL/Mesh_sequence_compression/Mesh_sequence.h>
#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/internal/stream_format/stream_header.h>
#include <CGAL/Mesh_sequence_compression/internal/motion_model/key_vector_coder.h>
#include <CGAL/Mesh_sequence_compression/internal/residual_coding/lossless_residual_coder.h>
#include <CGAL/Mesh_sequence_compression/internal/motion_model/motion_model.h>
#include <CGAL/Mesh_sequence_compression/internal/motion_model/transform_coding.h>
#include <CGAL/Mesh_sequence_compression/internal/motion_model/weight_coding.h>
#include <CGAL/Mesh_sequence_compression/internal/reference_frame/reference_frame_coding.h>
#include <CGAL/Mesh_sequence_compression/internal/residual_coding/quantization.h>
#include <CGAL/Mesh_sequence_compression/internal/residual_coding/residual_coder.h>
#include <CGAL/Mesh_sequence_compression/internal/residual_coding/trajectory_basis.h>
#include <CGAL/Mesh_sequence_compression/internal/mesh/vertex_adjacency.h>
#include <CGAL/Mesh_sequence_compression/internal/stream_format/principal_axes.h>
#include <CGAL/Mesh_sequence_compression/internal/stream_format/quality_target.h>
#include <CGAL/Mesh_sequence_compression/internal/stream_format/frame_timing.h>
#include <CGAL/Mesh_sequence_compression/Frame_timing.h>
#include <CGAL/Mesh_sequence_compression/parameters.h>

#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <istream>
#include <iterator>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {

/// \ingroup PkgMeshSequenceCompressionRef
///
/// The decoder of the streams written by `Mesh_sequence_encoder`.
///
/// The constructor reads the stream and checks its header only (magic number, format
/// version, header CRC, counts against sane limits and against the stream's length); the
/// sections are checked (CRC32) and decoded when first needed, and what they give (the
/// reference mesh, the motion model) is kept for later calls. Frames decode independently
/// given the side information, so `decode_frames()` of a range only decodes the residual
/// chunks of that range.
///
/// Every inconsistency of the stream (truncation, bit errors, impossible counts) raises
/// `Mesh_sequence_compression::Corrupted_stream_error` with a message naming the section; the
/// decoder allocates nothing from a count before the stream's size has made it plausible.
/// The const member functions of one decoder may be called from several threads at once: the
/// sections decoded on first use are loaded under a lock, and each call decodes its frames in
/// buffers of its own. What a call computed for the frames after its last (its residual chunk,
/// the residual basis's contributions to the next few frames of the group) is kept for the call
/// that continues it, so decoding frame after frame, from one thread or from each of several,
/// costs the same as decoding a range. A copy of a
/// decoder shares the (immutable) stream bytes and nothing else: it decodes its sections again.
///
/// \sa `Mesh_sequence_encoder`
class Mesh_sequence_decoder
{
public:
  /// a part of the stream and its size
  struct Section
  {
    /// `header`, `reference_mesh`, `key_vector`, `transforms`, `weights`, `residuals`, `residual_basis`,
    /// `principal_axes`, `quality_target` or `frame_timing`
    std::string name;
    /// its size in bytes
    std::size_t bytes;
  };

  /// reads the whole of `is` and its header.
  /// \throws Mesh_sequence_compression::Corrupted_stream_error if the stream is not one of this
  /// package, is of another format version, truncated, or its header is corrupted.
  explicit Mesh_sequence_decoder(std::istream& is)
    : bytes_(std::make_shared<const std::vector<std::uint8_t> >(std::istreambuf_iterator<char>(is),
                                                                std::istreambuf_iterator<char>())),
      state_(new State)
  {
    read_header();
  }

  /// reads the stream held in `bytes` and its header.
  /// \throws Mesh_sequence_compression::Corrupted_stream_error as the other constructor.
  explicit Mesh_sequence_decoder(std::vector<std::uint8_t> bytes)
    : bytes_(std::make_shared<const std::vector<std::uint8_t> >(std::move(bytes))), state_(new State)
  {
    read_header();
  }

  /// copies the decoder: the copy shares the stream's bytes and the connectivity given to
  /// `set_reference_connectivity()`, not the decoded sections.
  Mesh_sequence_decoder(const Mesh_sequence_decoder& other)
    : bytes_(other.bytes_), header_(other.header_), state_(new State), connectivity_(other.connectivity_)
  {}

  /// makes this decoder a copy of `other` (see the copy constructor).
  Mesh_sequence_decoder& operator=(const Mesh_sequence_decoder& other)
  {
    if(this != &other) {
      bytes_ = other.bytes_;
      header_ = other.header_;
      state_.reset(new State);
      connectivity_ = other.connectivity_;
    }
    return *this;
  }

  /// returns the format version of the stream (the constructor refuses versions this decoder does not read).
  unsigned format_version() const { return header_.format_version; }
  /// returns the number of vertices `V`.
  std::size_t number_of_vertices() const { return std::size_t(header_.number_of_vertices); }
  /// returns the number of frames `F`.
  std::size_t number_of_frames() const { return std::size_t(header_.number_of_frames); }
  /// returns the number of triangles of the connectivity.
  std::size_t number_of_triangles() const { return std::size_t(header_.number_of_triangles); }
  /// returns the number of clusters `K`.
  std::size_t number_of_clusters() const { return std::size_t(header_.number_of_clusters); }
  /// returns the quantization bits of the reference frame.
  unsigned reference_quantization_bits() const { return header_.reference_bits; }
  /// returns the quantization bits of the side information.
  unsigned side_information_quantization_bits() const { return header_.side_information_bits; }
  /// returns the identifier of the residual coder of the stream (3: context rANS coder of the quantized
  /// errors; 2: lossless float32 coder).
  unsigned residual_coder() const { return header_.residual_coder; }
  /// returns the name of the residual coder of the stream.
  std::string residual_coder_name() const { return lossless() ? "lossless-float32" : "context-rans"; }
  /// returns `true` if the stream approximates the prediction errors by a trajectory basis (see the
  /// encoder's named parameter `trajectory_basis`).
  bool has_trajectory_basis() const
  {
    return header_.find(Mesh_sequence_compression::internal::residual_basis_section) != nullptr;
  }
  /// returns `true` if the positions are coded in principal axes stored in the stream (see the
  /// encoder's named parameter `principal_axes`); the decoder returns them in the input's axes.
  bool has_principal_axes() const
  {
    return header_.find(Mesh_sequence_compression::internal::principal_axes_section) != nullptr;
  }
  /// returns `true` if the stream is lossless: every frame decodes to the encoder's float32 input exactly.
  bool lossless() const { return (header_.flags & Mesh_sequence_compression::internal::lossless_stream_flag) != 0; }
  /// returns the rate the encoder was asked for, in bits per vertex per frame (0 for a quality target).
  double target_bpvf() const { return header_.target_bpvf; }
  /// returns what the stream was encoded for: a rate (`target` the rate asked for, `achieved` the
  /// stream's rate), or a quality target of the encoder (`target_kg_error`, `max_vertex_error`) and what
  /// the decoded sequence achieves, as the encoder measured it on what this decoder computes.
  /// \throws Mesh_sequence_compression::Corrupted_stream_error if the stream's quality_target section is corrupted.
  Mesh_sequence_compression::Encoding_target encoding_target() const
  {
    namespace MSCI = Mesh_sequence_compression::internal;
    if(header_.find(MSCI::quality_target_section) == nullptr)
      return {Mesh_sequence_compression::Encoding_target_kind::rate, target_bpvf(), bpvf()};
    std::lock_guard<std::mutex> lock(state_->mutex);
    return MSCI::read_quality_target_section(payload_locked(MSCI::quality_target_section),
                                             length(MSCI::quality_target_section));
  }
  /// returns the timing of the frames the stream keeps (the encoder's named parameter `frame_timing`):
  /// the input's PC2 start frame and sample rate or MDD frame times, bit for bit, or the default
  /// `Frame_timing()` for a stream without a frame_timing section (every stream before format version 6).
  /// \throws Mesh_sequence_compression::Corrupted_stream_error if the stream's frame_timing section is corrupted
  /// (a CRC mismatch, a value that is not finite, a number of frame times other than `number_of_frames()`).
  Mesh_sequence_compression::Frame_timing frame_timing() const
  {
    namespace MSCI = Mesh_sequence_compression::internal;
    if(header_.find(MSCI::frame_timing_section) == nullptr) return Mesh_sequence_compression::Frame_timing();
    std::lock_guard<std::mutex> lock(state_->mutex);
    return MSCI::read_frame_timing_section(payload_locked(MSCI::frame_timing_section), length(MSCI::frame_timing_section),
                                           header_.number_of_frames);
  }
  /// returns the size of the stream in bytes.
  std::size_t size_in_bytes() const { return bytes_->size(); }
  /// returns the rate of the stream in bits per vertex per frame.
  double bpvf() const { return 8.0 * double(bytes_->size()) / (double(number_of_vertices()) * double(number_of_frames())); }
  /// returns the parts of the stream, in stream order, the header first.
  std::vector<Section> sections() const
  {
    std::vector<Section> out;
    out.push_back({"header", std::size_t(header_.header_bytes)});
    for(const auto& s : header_.sections)
      out.push_back({Mesh_sequence_compression::internal::section_name(s.id), std::size_t(s.length)});
    return out;
  }

  /// returns `false` if the stream was encoded without its connectivity (named parameter
  /// `omit_connectivity`): nothing is decoded before the receiver's mesh is given to
  /// `set_reference_connectivity()`.
  bool has_connectivity() const
  {
    return (header_.flags & Mesh_sequence_compression::internal::no_connectivity_stream_flag) == 0;
  }
  /// returns `true` if the connectivity is known: the stream carries it, or it was given to
  /// `set_reference_connectivity()`.
  bool knows_connectivity() const { return has_connectivity() || connectivity_ != nullptr; }

  /// returns the 64-bit hash of the connectivity the stream was encoded with (vertex count and
  /// triangles, whatever their order and first vertex; see the user manual, "Bitstream"): the one
  /// stored in a stream without connectivity, else that of the decoded triangles.
  /// \throws Mesh_sequence_compression::Corrupted_stream_error if the reference mesh section is corrupted.
  std::uint64_t connectivity_hash() const
  {
    namespace MSCI = Mesh_sequence_compression::internal;
    if(has_connectivity())
      return MSCI::connectivity_hash(number_of_vertices(), MSCI::canonical_triangles(reference().triangles));
    std::lock_guard<std::mutex> lock(state_->mutex);
    return MSCI::stored_connectivity_hash(payload_locked(MSCI::reference_mesh_section), length(MSCI::reference_mesh_section));
  }

  /// gives the decoder of a stream without connectivity (`has_connectivity()` is `false`) the
  /// receiver's triangles, as vertex indices in `[0, number_of_vertices())`. Their order and
  /// first vertex do not matter; their orientation and vertex indices must be those of the
  /// encoded mesh. They are the triangles of what the decoder returns afterwards (in this order).
  /// Not to be called while another thread uses the decoder.
  /// \throws Mesh_sequence_compression::Invalid_input_error if the stream carries its connectivity, or if
  /// the triangle count, an index or the connectivity hash does not match the stream's.
  /// \throws Mesh_sequence_compression::Corrupted_stream_error if the reference mesh section is corrupted.
  void set_reference_connectivity(const std::vector<Mesh_sequence_compression::Mesh_sequence::Triangle>& triangles)
  {
    namespace MSC = Mesh_sequence_compression;
    const std::string who = "Mesh_sequence_decoder::set_reference_connectivity: ";
    if(has_connectivity())
      throw MSC::Invalid_input_error(who + "the stream carries its own connectivity (it was not encoded with omit_connectivity)");
    const std::size_t V = number_of_vertices();
    if(triangles.size() != number_of_triangles())
      throw MSC::Invalid_input_error(who + "the mesh has " + std::to_string(triangles.size()) + " triangles, the stream was "
                                     + "encoded with " + std::to_string(number_of_triangles()));
    for(std::size_t f = 0; f < triangles.size(); ++f) {
      const MSC::Mesh_sequence::Triangle& t = triangles[f];
      if(t[0] >= V || t[1] >= V || t[2] >= V || t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
        throw MSC::Invalid_input_error(who + "triangle " + std::to_string(f) + " repeats a vertex or refers to one "
                                       + "outside the stream's " + std::to_string(V) + " vertices");
    }
    const std::uint64_t h = MSC::internal::connectivity_hash(V, MSC::internal::canonical_triangles(triangles));
    const std::uint64_t stored = connectivity_hash();
    if(h != stored)
      throw MSC::Invalid_input_error(who + "the mesh's connectivity (hash " + hex(h) + ") is not the one the stream was "
                                     + "encoded with (hash " + hex(stored) + "): other triangles, another orientation "
                                     + "or another vertex order");
    connectivity_ = std::make_shared<const std::vector<MSC::Mesh_sequence::Triangle> >(triangles);
    state_.reset(new State);
  }

  /// gives the decoder of a stream without connectivity the receiver's mesh `tm`: vertex `i` of
  /// the stream is the vertex of index `i` in the vertex index map (as for the encoder).
  /// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles
  /// \tparam NamedParameters a sequence of named parameters
  /// \param tm the receiver's mesh
  /// \param np optional named parameters among:
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{vertex_index_map}
  ///     \cgalParamDescription{a property map associating to each vertex of `tm` a unique index in
  ///                           `[0, num_vertices(tm))`: the vertex order the encoder was given}
  ///     \cgalParamDefault{an automatically indexed internal map}
  ///   \cgalParamNEnd
  /// \cgalNamedParamsEnd
  /// \throws Mesh_sequence_compression::Invalid_input_error as the other overload, and if `tm` does not
  /// have `number_of_vertices()` vertices or has a face that is not a triangle.
  template <typename TriangleMesh,
            typename NamedParameters = Mesh_sequence_compression::parameters::Default_named_parameters>
  void set_reference_connectivity(const TriangleMesh& tm,
                                  const NamedParameters& np = Mesh_sequence_compression::parameters::default_values())
  {
    namespace MSC = Mesh_sequence_compression;
    if(std::size_t(num_vertices(tm)) != number_of_vertices())
      throw MSC::Invalid_input_error("Mesh_sequence_decoder::set_reference_connectivity: the mesh has "
                                     + std::to_string(num_vertices(tm)) + " vertices, the stream was encoded with "
                                     + std::to_string(number_of_vertices()));
    std::vector<MSC::Mesh_sequence::Triangle> triangles;
    if(!MSC::internal::triangles_by_index(tm, CGAL::get_initialized_vertex_index_map(tm, np), triangles))
      throw MSC::Invalid_input_error("Mesh_sequence_decoder::set_reference_connectivity: the mesh has a face that is not a triangle");
    set_reference_connectivity(triangles);
  }

  /// returns the cluster of each vertex (the key vector).
  /// \throws Mesh_sequence_compression::Corrupted_stream_error if the sections needed are corrupted.
  const std::vector<std::uint32_t>& key_vector() const { return model().cluster; }

  /// decodes the connectivity and frame 0 into `tm`, which is cleared first: vertex `i` of the
  /// stream is the `i`-th vertex added to `tm`. The faces are those of the encoded mesh, with
  /// their orientation, possibly in another order (for a stream without connectivity, those given
  /// to `set_reference_connectivity()`, in their order).
  /// \tparam TriangleMesh a model of `MutableFaceGraph` and `FaceListGraph`
  /// \tparam NamedParameters a sequence of named parameters
  /// \param tm the mesh to fill
  /// \param np optional named parameters among:
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{vertex_point_map}
  ///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
  ///     \cgalParamType{a model of `WritablePropertyMap` whose value type is constructible from three `double`s}
  ///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
  ///   \cgalParamNEnd
  /// \cgalNamedParamsEnd
  /// \throws Mesh_sequence_compression::Corrupted_stream_error if the reference mesh section is corrupted.
  /// \throws Mesh_sequence_compression::Invalid_input_error if the stream has no connectivity and none was
  /// given to `set_reference_connectivity()` (so do every function decoding frames or the key vector).
  template <typename TriangleMesh,
            typename NamedParameters = Mesh_sequence_compression::parameters::Default_named_parameters>
  void decode_reference_mesh(TriangleMesh& tm,
                             const NamedParameters& np = Mesh_sequence_compression::parameters::default_values()) const
  {
    const Mesh_sequence_compression::internal::Decoded_reference_frame& r = reference();
    std::vector<std::array<double, 3> > points(number_of_vertices());
    std::vector<double> xyz(r.positions);
    if(has_principal_axes()) principal_axes().to_input_axes(xyz.data(), number_of_vertices());
    for(std::size_t v = 0; v < points.size(); ++v) points[v] = {{xyz[3 * v], xyz[3 * v + 1], xyz[3 * v + 2]}};
    if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(r.triangles))
      throw Mesh_sequence_compression::Corrupted_stream_error(
        "compressed mesh sequence: section reference_mesh: the triangles do not form an oriented 2-manifold");
    CGAL::clear(tm);
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, r.triangles, tm,
                                                                CGAL::parameters::default_values(), np);
  }

  /// decodes every frame.
  /// \throws Mesh_sequence_compression::Corrupted_stream_error if a section is corrupted.
  Mesh_sequence_compression::Mesh_sequence decode() const { return decode_frames(0, number_of_frames()); }

  /// decodes the frames `first` to `last - 1` (the result's frame 0 is frame `first`); only the
  /// residual chunks of these frames are read.
  /// \pre `first < last <= number_of_frames()`
  /// \throws Mesh_sequence_compression::Invalid_input_error if the range is not as required.
  /// \throws Mesh_sequence_compression::Corrupted_stream_error if a section needed is corrupted.
  Mesh_sequence_compression::Mesh_sequence decode_frames(std::size_t first, std::size_t last) const
  {
    check_range(first, last);
    const std::size_t V = number_of_vertices();
    Mesh_sequence_compression::Mesh_sequence out(V, reference().triangles);
    // No reservation of last - first frames: nothing has made the header's frame count
    // plausible yet (a forged one would allocate gigabytes); the output grows with the frames
    // that decode.
    std::vector<double> frame(3 * V);
    for(std::size_t f = first; f < last; ++f) {
      decode_frames(f, f + 1, frame.data());
      out.append_frame(static_cast<const double*>(frame.data()));
    }
    return out;
  }

  /// decodes the frames `first` to `last - 1` into `xyz`, which must hold `3 V (last - first)`
  /// doubles, frame after frame, vertex after vertex, `x y z` (the layout of
  /// `Mesh_sequence::coordinates()`). Decoding consecutive frames one call at a time costs the
  /// same as one call: the residual chunk last decoded is kept.
  /// \pre `first < last <= number_of_frames()`
  /// \throws as the other overload.
  void decode_frames(std::size_t first, std::size_t last, double* xyz) const
  {
    check_range(first, last);
    Cache_lease lease(*state_, first);
    Frame_cache& cache = lease.cache();
    try {
      if(lossless()) decode_lossless_frames(first, last, xyz, cache);
      else decode_lossy_frames(first, last, xyz, cache);
    } catch(...) {
      cache.forget();
      throw;
    }
  }

private:
  typedef Mesh_sequence_compression::internal::Decoded_reference_frame Reference_frame;
  typedef Mesh_sequence_compression::internal::Vertex_adjacency Vertex_adjacency;
  typedef Mesh_sequence_compression::internal::Motion_model Motion_model;
  typedef Mesh_sequence_compression::internal::Residual_section_index Residual_index;
  typedef Mesh_sequence_compression::internal::Residual_tables Residual_tables;
  typedef Mesh_sequence_compression::internal::Lossless_chunk_decoder Lossless_chunk_decoder;
  typedef Mesh_sequence_compression::internal::Basis_section_index Basis_index;
  typedef Mesh_sequence_compression::internal::Basis_group Basis_group;
  typedef Mesh_sequence_compression::internal::Principal_axes Principal_axes;

  // What one call decodes into: the prediction buffer, the residual chunk last decoded, and the
  // residual basis's contributions to the next frames of a group, computed together (up to 4
  // frames for one read of the coefficients) when frames are decoded in order.
  struct Frame_cache
  {
    std::vector<double> prediction;
    std::vector<std::int32_t> chunk_values;
    std::unique_ptr<Lossless_chunk_decoder> lossless_chunk;
    std::size_t chunk = std::size_t(-1);
    std::vector<double> basis_ahead;
    std::size_t ahead_group = std::size_t(-1), ahead_first = 0, ahead_count = 0;
    std::size_t next_frame = std::size_t(-1); // the frame after the last one decoded
    void forget_chunk() { lossless_chunk.reset(); chunk = std::size_t(-1); }
    void forget()
    {
      forget_chunk();
      ahead_group = std::size_t(-1);
      next_frame = std::size_t(-1);
    }
  };

  // The sections decoded on first use, and a frame cache for the next call; `mutex` guards
  // everything here. Loaded sections never change afterwards, except the motion model's
  // transform chunks, each written once under the lock before any call reads it.
  struct State
  {
    std::mutex mutex;
    unsigned checked = 0; // sections whose CRC was checked, by id
    std::unique_ptr<const Reference_frame> reference;
    std::unique_ptr<const Vertex_adjacency> adjacency;
    std::unique_ptr<Motion_model> model;
    std::unique_ptr<const Residual_index> residual_index;
    std::unique_ptr<const Residual_tables> residual_tables;
    std::unique_ptr<const Basis_index> basis_index;
    std::vector<std::unique_ptr<const Basis_group> > basis_groups; // by group, decoded on first use
    std::unique_ptr<std::once_flag[]> basis_group_once;            // by group: its decoding
    std::unique_ptr<const Principal_axes> axes;
    std::vector<std::unique_ptr<Frame_cache> > spare_caches; // of the calls that ended
  };

  // A call's frame cache: a spare one of an earlier call (the one that decoded the frame before
  // `first`, if any: it holds what the next frames reuse), else a new one; handed back when
  // the call ends. Up to `max_spare_caches` are kept, one per thread that decodes at once.
  static constexpr std::size_t max_spare_caches = 16;
  class Cache_lease
  {
  public:
    Cache_lease(State& s, std::size_t first) : state_(s)
    {
      std::lock_guard<std::mutex> lock(state_.mutex);
      std::vector<std::unique_ptr<Frame_cache> >& spare = state_.spare_caches;
      if(!spare.empty()) {
        std::size_t i = spare.size() - 1;
        for(std::size_t j = 0; j < spare.size(); ++j)
          if(spare[j]->next_frame == first) i = j;
        cache_ = std::move(spare[i]);
        spare.erase(spare.begin() + std::ptrdiff_t(i));
      } else {
        cache_.reset(new Frame_cache);
      }
    }
    ~Cache_lease()
    {
      std::lock_guard<std::mutex> lock(state_.mutex);
      if(state_.spare_caches.size() < max_spare_caches) state_.spare_caches.push_back(std::move(cache_));
    }
    Cache_lease(const Cache_lease&) = delete;
    Cache_lease& operator=(const Cache_lease&) = delete;
    Frame_cache& cache() { return *cache_; }

  private:
    State& state_;
    std::unique_ptr<Frame_cache> cache_;
  };

  void check_range(std::size_t first, std::size_t last) const
  {
    if(!(first < last && last <= number_of_frames()))
      throw Mesh_sequence_compression::Invalid_input_error(
        "Mesh_sequence_decoder: invalid frame range [" + std::to_string(first) + ", " + std::to_string(last)
        + ") of a sequence of " + std::to_string(number_of_frames()) + " frames");
  }

  static std::string hex(std::uint64_t x)
  {
    static const char digits[] = "0123456789abcdef";
    std::string s = "0x";
    for(int i = 15; i >= 0; --i) s += digits[(x >> (4 * i)) & 15];
    return s;
  }

  void read_header()
  {
    const std::vector<std::uint8_t>& b = *bytes_;
    header_ = Mesh_sequence_compression::internal::read_stream_header(b.data(), b.size(), b.size());
  }

  // Every frame of a lossless stream is coded, frame 0 against the reference frame's
  // positions; a frame may refer to the earlier frames of its chunk, so the chunk is decoded
  // from its start (and kept: the next frames continue it).
  void decode_lossless_frames(std::size_t first, std::size_t last, double* xyz, Frame_cache& cache) const
  {
    const Motion_model& m = model();
    const Residual_index& ix = residual_index();
    const std::size_t V = number_of_vertices(), G = ix.frames_per_chunk;
    cache.prediction.resize(3 * V);
    for(std::size_t f = first; f < last; ++f) {
      const std::size_t c = f / G;
      const std::size_t f0 = c * G, nf = (std::min)(number_of_frames(), f0 + G) - f0;
      if(!cache.lossless_chunk || cache.chunk != c) {
        cache.forget_chunk();
        ix.chunks.check(c);
        cache.lossless_chunk.reset(
          new Lossless_chunk_decoder(adjacency(), m.cluster, m.K, ix.chunks.data[c], ix.chunks.size[c], V, f0, nf));
        cache.chunk = c;
      }
      while(cache.lossless_chunk->decoded() <= f - f0) {
        const std::size_t g = f0 + cache.lossless_chunk->decoded();
        predict(g, cache.prediction.data());
        cache.lossless_chunk->decode_next(cache.prediction.data());
      }
      const float* x = cache.lossless_chunk->frame(f - f0);
      std::copy(x, x + 3 * V, xyz + 3 * V * (f - first));
    }
  }

  // Frame 0 is the reference frame; frame f >= 1 is its motion prediction plus the
  // dequantized residuals of its chunk.
  void decode_lossy_frames(std::size_t first, std::size_t last, double* xyz, Frame_cache& cache) const
  {
    const Reference_frame& ref = reference();
    const Residual_index& ix = residual_index();
    const std::size_t V = number_of_vertices(), G = ix.frames_per_chunk;
    cache.prediction.resize(3 * V);
    // frames per group of the residual basis (0: none), read once rather than per frame
    const std::size_t basis_frames = has_trajectory_basis() ? basis_index().group_frames : 0;
    // the positions are computed in the coding axes, then rotated into the input's
    const Principal_axes* axes = has_principal_axes() ? &principal_axes() : nullptr;
    for(std::size_t f = first; f < last; ++f) {
      double* out = xyz + 3 * V * (f - first);
      if(f == 0) {
        std::copy(ref.positions.begin(), ref.positions.end(), out);
        if(axes != nullptr) axes->to_input_axes(out, V);
        continue;
      }
      const std::size_t c = (f - 1) / G;
      const std::size_t f0 = c * G, nf = (std::min)(number_of_frames() - 1, f0 + G) - f0;
      if(c != cache.chunk) {
        cache.forget_chunk();
        ix.chunks.check(c);
        cache.chunk_values.resize(3 * V * nf);
        Mesh_sequence_compression::internal::decode_residual_chunk(residual_tables(), adjacency(), ix.chunks.data[c],
                                                                   ix.chunks.size[c], V, nf, cache.chunk_values.data());
        cache.chunk = c;
      }
      predict(f, cache.prediction.data());
      if(basis_frames > 0) add_basis(f, last, cache);
      cache.next_frame = f + 1;
      Mesh_sequence_compression::internal::reconstruct_frame(cache.prediction.data(),
                                                             cache.chunk_values.data() + 3 * V * (f - 1 - f0), ix.step,
                                                             V, out);
      if(axes != nullptr) axes->to_input_axes(out, V);
    }
  }

  // Adds the residual basis's contribution to frame f >= 1 to cache.prediction. The
  // contributions of the following frames of the group are computed with it (up to 4 in all)
  // when the call asks for them or when the caller decodes frame after frame.
  void add_basis(std::size_t f, std::size_t last, Frame_cache& cache) const
  {
    namespace MSCI = Mesh_sequence_compression::internal;
    const std::size_t V = number_of_vertices(), n = basis_index().group_frames;
    const std::size_t g = (f - 1) / n, t = f - 1 - g * n;
    const Basis_group& group = basis_group(g);
    if(group.components == 0) return;
    if(!(cache.ahead_group == g && cache.ahead_first <= t && t < cache.ahead_first + cache.ahead_count)) {
      const std::size_t wanted = cache.next_frame == f ? std::size_t(4) : last - f;
      const std::size_t m = (std::min)({wanted, std::size_t(4), group.frames - t});
      cache.basis_ahead.resize(3 * V * m);
      MSCI::basis_contributions(group, t, m, V, cache.basis_ahead.data());
      cache.ahead_group = g;
      cache.ahead_first = t;
      cache.ahead_count = m;
    }
    const double* c = cache.basis_ahead.data() + 3 * V * (t - cache.ahead_first);
    double* p = cache.prediction.data();
    for(std::size_t i = 0; i < 3 * V; ++i) p[i] += c[i];
  }

  // The motion prediction of frame f (frame 0: the reference frame's positions).
  void predict(std::size_t f, double* out) const
  {
    const Reference_frame& ref = reference();
    if(f == 0) {
      std::copy(ref.positions.begin(), ref.positions.end(), out);
      return;
    }
    const Motion_model& m = model();
    {
      std::lock_guard<std::mutex> lock(state_->mutex);
      Mesh_sequence_compression::internal::decode_transform_chunk(*state_->model, f);
    }
    Mesh_sequence_compression::internal::predict_frame(m, ref.positions.data(), f, out);
  }

  // The payload of section `id`, its CRC checked on first use; the caller holds the lock.
  const std::uint8_t* payload_locked(std::uint8_t id) const
  {
    const Mesh_sequence_compression::internal::Section_entry* s = header_.find(id);
    const std::uint8_t* p = bytes_->data() + s->offset;
    if(!(state_->checked & (1u << id))) {
      Mesh_sequence_compression::internal::check_section_crc(*s, p);
      state_->checked |= 1u << id;
    }
    return p;
  }
  std::size_t length(std::uint8_t id) const { return std::size_t(header_.find(id)->length); }
  std::size_t checked_length(std::uint8_t id) const { return std::size_t(header_.find(id)->checked); }

  const Reference_frame& reference_locked() const
  {
    namespace MSCI = Mesh_sequence_compression::internal;
    if(!state_->reference && !has_connectivity()) {
      if(!connectivity_)
        throw Mesh_sequence_compression::Invalid_input_error(
          "Mesh_sequence_decoder: the stream was encoded without its connectivity (omit_connectivity, encode "
          "--no-connectivity): give the receiver's mesh to set_reference_connectivity() before decoding");
      state_->reference.reset(new Reference_frame(MSCI::decode_reference_geometry(
        payload_locked(MSCI::reference_mesh_section), length(MSCI::reference_mesh_section), number_of_vertices(),
        *connectivity_, header_.reference_bits)));
    }
    if(!state_->reference)
      state_->reference.reset(new Reference_frame(MSCI::decode_reference_frame(
        payload_locked(MSCI::reference_mesh_section), length(MSCI::reference_mesh_section), number_of_vertices(),
        number_of_triangles(), header_.reference_bits)));
    return *state_->reference;
  }

  const Vertex_adjacency& adjacency_locked() const
  {
    if(!state_->adjacency)
      state_->adjacency.reset(new Vertex_adjacency(number_of_vertices(), reference_locked().triangles));
    return *state_->adjacency;
  }

  const Motion_model& model_locked() const
  {
    namespace MSCI = Mesh_sequence_compression::internal;
    if(!state_->model) {
      std::unique_ptr<Motion_model> m(new Motion_model);
      m->V = number_of_vertices();
      m->F = number_of_frames();
      m->K = number_of_clusters();
      m->bits = header_.side_information_bits;
      const Vertex_adjacency& adj = adjacency_locked();
      m->cluster = MSCI::decode_key_vector(adj, m->K, payload_locked(MSCI::key_vector_section),
                                           length(MSCI::key_vector_section));
      for(std::uint32_t c : m->cluster)
        if(c >= m->K)
          throw Mesh_sequence_compression::Corrupted_stream_error(
            "compressed mesh sequence: section key_vector: cluster index out of range");
      m->candidates = MSCI::cluster_neighbors(adj, m->cluster, m->K);
      MSCI::read_transforms_index(*m, reference_locked().positions.data(), payload_locked(MSCI::transforms_section),
                                  length(MSCI::transforms_section), checked_length(MSCI::transforms_section));
      MSCI::decode_weights(*m, adj, payload_locked(MSCI::weights_section), length(MSCI::weights_section));
      state_->model = std::move(m);
    }
    return *state_->model;
  }

  const Residual_index& residual_index_locked() const
  {
    namespace MSCI = Mesh_sequence_compression::internal;
    if(!state_->residual_index)
      state_->residual_index.reset(new Residual_index(MSCI::read_residual_index(
        payload_locked(MSCI::residuals_section), length(MSCI::residuals_section),
        checked_length(MSCI::residuals_section), number_of_vertices(),
        lossless() ? number_of_frames() : number_of_frames() - 1)));
    return *state_->residual_index;
  }

  const Residual_tables& residual_tables_locked() const
  {
    if(!state_->residual_tables) {
      const Residual_index& ix = residual_index_locked();
      state_->residual_tables.reset(
        new Residual_tables(Mesh_sequence_compression::internal::read_residual_tables(ix.tables, ix.tables_size)));
    }
    return *state_->residual_tables;
  }

  const Basis_index& basis_index_locked() const
  {
    namespace MSCI = Mesh_sequence_compression::internal;
    if(!state_->basis_index)
      state_->basis_index.reset(new Basis_index(MSCI::read_basis_index(
        payload_locked(MSCI::residual_basis_section), length(MSCI::residual_basis_section),
        checked_length(MSCI::residual_basis_section), number_of_frames() - 1)));
    return *state_->basis_index;
  }

  // Group g of the residual basis, decoded (and its CRC checked) on first use.
  const Basis_group& basis_group(std::size_t g) const
  {
    namespace MSCI = Mesh_sequence_compression::internal;
    const Basis_index* ix = nullptr;
    const Vertex_adjacency* adjacency = nullptr;
    std::once_flag* once = nullptr;
    {
      std::lock_guard<std::mutex> lock(state_->mutex);
      ix = &basis_index_locked();
      if(state_->basis_groups.size() != ix->groups.number_of_chunks()) {
        state_->basis_groups.resize(ix->groups.number_of_chunks());
        state_->basis_group_once.reset(new std::once_flag[ix->groups.number_of_chunks()]);
      }
      if(state_->basis_groups[g]) return *state_->basis_groups[g];
      adjacency = &adjacency_locked();
      once = &state_->basis_group_once[g];
    }
    // Decoded without the lock, so that the calls that need something else go on meanwhile
    // (the index and the adjacency never change once loaded); the calls that need this group
    // wait for it. If decoding throws, the next call tries again.
    std::call_once(*once, [&] {
      ix->groups.check(g);
      const MSCI::Basis_group_levels q =
        MSCI::decode_basis_group(ix->groups.data[g], ix->groups.size[g], *adjacency, ix->frames_of(g, number_of_frames() - 1));
      std::unique_ptr<const Basis_group> group(new Basis_group(MSCI::dequantize_basis_group(q, number_of_vertices())));
      std::lock_guard<std::mutex> lock(state_->mutex);
      state_->basis_groups[g] = std::move(group);
    });
    std::lock_guard<std::mutex> lock(state_->mutex);
    return *state_->basis_groups[g];
  }

  const Principal_axes& principal_axes_locked() const
  {
    namespace MSCI = Mesh_sequence_compression::internal;
    if(!state_->axes)
      state_->axes.reset(new Principal_axes(MSCI::read_principal_axes_section(
        payload_locked(MSCI::principal_axes_section), length(MSCI::principal_axes_section))));
    return *state_->axes;
  }

  // Each loads its section on first use, under the lock; what it returns never changes.
  const Reference_frame& reference() const { return locked(&Mesh_sequence_decoder::reference_locked); }
  const Vertex_adjacency& adjacency() const { return locked(&Mesh_sequence_decoder::adjacency_locked); }
  const Motion_model& model() const { return locked(&Mesh_sequence_decoder::model_locked); }
  const Residual_index& residual_index() const { return locked(&Mesh_sequence_decoder::residual_index_locked); }
  const Residual_tables& residual_tables() const { return locked(&Mesh_sequence_decoder::residual_tables_locked); }
  const Basis_index& basis_index() const { return locked(&Mesh_sequence_decoder::basis_index_locked); }
  const Principal_axes& principal_axes() const { return locked(&Mesh_sequence_decoder::principal_axes_locked); }
  template <typename T>
  const T& locked(const T& (Mesh_sequence_decoder::*load)() const) const
  {
    std::lock_guard<std::mutex> lock(state_->mutex);
    return (this->*load)();
  }

  std::shared_ptr<const std::vector<std::uint8_t> > bytes_;
  Mesh_sequence_compression::internal::Stream_header header_;
  std::unique_ptr<State> state_;
  std::shared_ptr<const std::vector<Mesh_sequence_compression::Mesh_sequence::Triangle> > connectivity_; // the receiver's
};

} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_DECODER_H
