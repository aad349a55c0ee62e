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
#include <CGAL/Mesh_sequence_compression/internal/reference_frame/reference_frame_coding.h>
#include <CGAL/Mesh_sequence_compression/internal/residual_coding/quantization.h>
#include <CGAL/Mesh_sequence_compression/internal/residual_coding/residual_coder.h>
#include <CGAL/Mesh_sequence_compression/internal/mesh/vertex_adjacency.h>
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
/// A decoder object is not meant to be used from several threads at once.
///
/// \sa `Mesh_sequence_encoder`
class Mesh_sequence_decoder
{
public:
  /// a part of the stream and its size
  struct Section
  {
    /// `header`, `reference_mesh`, `key_vector`, `transforms`, `weights` or `residuals`
    std::string name;
    /// its size in bytes
    std::size_t bytes;
  };

  /// reads the whole of `is` and its header.
  /// \throws Mesh_sequence_compression::Corrupted_stream_error if the stream is not one of this
  /// package, is of another format version, truncated, or its header is corrupted.
  explicit Mesh_sequence_decoder(std::istream& is)
    : bytes_(std::make_shared<std::vector<std::uint8_t> >(std::istreambuf_iterator<char>(is),
                                                          std::istreambuf_iterator<char>()))
  {
    read_header();
  }

  /// reads the stream held in `bytes` and its header.
  /// \throws Mesh_sequence_compression::Corrupted_stream_error as the other constructor.
  explicit Mesh_sequence_decoder(std::vector<std::uint8_t> bytes)
    : bytes_(std::make_shared<std::vector<std::uint8_t> >(std::move(bytes)))
  {
    read_header();
  }

  /// returns the format version of the stream; the constructor opens only streams of the version
  /// this decoder reads, so it is that version.
  unsigned format_version() const { return Mesh_sequence_compression::internal::stream_format_version; }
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
  /// returns `true` if the stream is lossless: every frame decodes to the encoder's float32 input exactly.
  bool lossless() const { return (header_.flags & Mesh_sequence_compression::internal::lossless_stream_flag) != 0; }
  /// returns the rate the encoder was asked for, in bits per vertex per frame.
  double target_bpvf() const { return header_.target_bpvf; }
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

  /// returns the cluster of each vertex (the key vector).
  /// \throws Mesh_sequence_compression::Corrupted_stream_error if the sections needed are corrupted.
  const std::vector<std::uint32_t>& key_vector() const { return model().cluster; }

  /// decodes the connectivity and frame 0 into `tm`, which is cleared first: vertex `i` of the
  /// stream is the `i`-th vertex added to `tm`. The faces are those of the encoded mesh, with
  /// their orientation, possibly in another order.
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
  template <typename TriangleMesh,
            typename NamedParameters = Mesh_sequence_compression::parameters::Default_named_parameters>
  void decode_reference_mesh(TriangleMesh& tm,
                             const NamedParameters& np = Mesh_sequence_compression::parameters::default_values()) const
  {
    const Mesh_sequence_compression::internal::Decoded_reference_frame& r = reference();
    std::vector<std::array<double, 3> > points(number_of_vertices());
    for(std::size_t v = 0; v < points.size(); ++v)
      points[v] = {{r.positions[3 * v], r.positions[3 * v + 1], r.positions[3 * v + 2]}};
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
    out.reserve_frames(last - first);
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
    namespace MSCI = Mesh_sequence_compression::internal;
    check_range(first, last);
    const MSCI::Decoded_reference_frame& ref = reference();
    MSCI::Motion_model& m = model();
    const MSCI::Residual_section_index& ix = residual_index();
    const std::size_t V = number_of_vertices(), G = ix.frames_per_chunk;
    std::vector<double>& prediction = prediction_;
    prediction.resize(3 * V);
    if(lossless()) {
      // Every frame is coded, frame 0 against the reference frame's positions; a frame may
      // refer to the earlier frames of its chunk, so the chunk is decoded from its start (and
      // kept: the next frames continue it).
      for(std::size_t f = first; f < last; ++f) {
        const std::size_t c = f / G;
        const std::size_t f0 = c * G, nf = (std::min)(number_of_frames(), f0 + G) - f0;
        if(!lossless_chunk_ || loaded_chunk_ != c) {
          lossless_chunk_.reset();
          ix.chunks.check(c);
          lossless_chunk_ = std::make_shared<MSCI::Lossless_chunk_decoder>(
            adjacency(), m.cluster, m.K, ix.chunks.data[c], ix.chunks.size[c], V, f0, nf);
          loaded_chunk_ = c;
        }
        try {
          while(lossless_chunk_->decoded() <= f - f0) {
            const std::size_t g = f0 + lossless_chunk_->decoded();
            if(g == 0) std::copy(ref.positions.begin(), ref.positions.end(), prediction.begin());
            else {
              MSCI::decode_transform_chunk(m, g);
              MSCI::predict_frame(m, ref.positions.data(), g, prediction.data());
            }
            lossless_chunk_->decode_next(prediction.data());
          }
        } catch(...) {
          lossless_chunk_.reset();
          throw;
        }
        const float* x = lossless_chunk_->frame(f - f0);
        std::copy(x, x + 3 * V, xyz + 3 * V * (f - first));
      }
      return;
    }
    for(std::size_t f = first; f < last; ++f) {
      double* out = xyz + 3 * V * (f - first);
      if(f == 0) {
        std::copy(ref.positions.begin(), ref.positions.end(), out);
        continue;
      }
      const std::size_t c = (f - 1) / G;
      const std::size_t f0 = c * G, nf = (std::min)(number_of_frames() - 1, f0 + G) - f0;
      if(c != loaded_chunk_) {
        loaded_chunk_ = std::size_t(-1);
        ix.chunks.check(c);
        chunk_values_.resize(3 * V * nf);
        MSCI::decode_residual_chunk(residual_tables(), adjacency(), ix.chunks.data[c], ix.chunks.size[c], V, nf,
                                    chunk_values_.data());
        loaded_chunk_ = c;
      }
      MSCI::decode_transform_chunk(m, f);
      MSCI::predict_frame(m, ref.positions.data(), f, prediction.data());
      MSCI::reconstruct_frame(prediction.data(), chunk_values_.data() + 3 * V * (f - 1 - f0), ix.step, V, out);
    }
  }

private:
  void check_range(std::size_t first, std::size_t last) const
  {
    if(!(first < last && last <= number_of_frames()))
      throw Mesh_sequence_compression::Invalid_input_error(
        "Mesh_sequence_decoder: invalid frame range [" + std::to_string(first) + ", " + std::to_string(last)
        + ") of a sequence of " + std::to_string(number_of_frames()) + " frames");
  }

  void read_header()
  {
    const std::vector<std::uint8_t>& b = *bytes_;
    header_ = Mesh_sequence_compression::internal::read_stream_header(b.data(), b.size(), b.size());
  }

  const std::uint8_t* payload(std::uint8_t id) const
  {
    const Mesh_sequence_compression::internal::Section_entry* s = header_.find(id);
    const std::uint8_t* p = bytes_->data() + s->offset;
    if(!(checked_ & (1u << id))) {
      Mesh_sequence_compression::internal::check_section_crc(*s, p);
      checked_ |= 1u << id;
    }
    return p;
  }
  std::size_t length(std::uint8_t id) const { return std::size_t(header_.find(id)->length); }
  std::size_t checked_length(std::uint8_t id) const { return std::size_t(header_.find(id)->checked); }

  const Mesh_sequence_compression::internal::Decoded_reference_frame& reference() const
  {
    namespace MSCI = Mesh_sequence_compression::internal;
    if(!reference_) {
      const std::uint8_t* p = payload(MSCI::reference_mesh_section);
      reference_ = std::make_shared<MSCI::Decoded_reference_frame>(MSCI::decode_reference_frame(
        p, length(MSCI::reference_mesh_section), number_of_vertices(), number_of_triangles(), header_.reference_bits));
    }
    return *reference_;
  }

  const Mesh_sequence_compression::internal::Vertex_adjacency& adjacency() const
  {
    if(!adjacency_)
      adjacency_ = std::make_shared<Mesh_sequence_compression::internal::Vertex_adjacency>(number_of_vertices(),
                                                                                          reference().triangles);
    return *adjacency_;
  }

  Mesh_sequence_compression::internal::Motion_model& model() const
  {
    namespace MSCI = Mesh_sequence_compression::internal;
    if(!model_) {
      auto m = std::make_shared<MSCI::Motion_model>();
      m->V = number_of_vertices();
      m->F = number_of_frames();
      m->K = number_of_clusters();
      m->bits = header_.side_information_bits;
      const MSCI::Vertex_adjacency& adj = adjacency();
      m->cluster = MSCI::decode_key_vector(adj, m->K, payload(MSCI::key_vector_section), length(MSCI::key_vector_section));
      for(std::uint32_t c : m->cluster)
        if(c >= m->K)
          throw Mesh_sequence_compression::Corrupted_stream_error(
            "compressed mesh sequence: section key_vector: cluster index out of range");
      m->candidates = MSCI::cluster_neighbors(adj, m->cluster, m->K);
      MSCI::read_transforms_index(*m, reference().positions.data(), payload(MSCI::transforms_section),
                                  length(MSCI::transforms_section), checked_length(MSCI::transforms_section));
      MSCI::decode_weights(*m, adj, payload(MSCI::weights_section), length(MSCI::weights_section));
      model_ = m;
    }
    return *model_;
  }

  const Mesh_sequence_compression::internal::Residual_section_index& residual_index() const
  {
    namespace MSCI = Mesh_sequence_compression::internal;
    if(!residual_index_)
      residual_index_ = std::make_shared<MSCI::Residual_section_index>(
        MSCI::read_residual_index(payload(MSCI::residuals_section), length(MSCI::residuals_section),
                                  checked_length(MSCI::residuals_section), number_of_vertices(),
                                  lossless() ? number_of_frames() : number_of_frames() - 1));
    return *residual_index_;
  }

  const Mesh_sequence_compression::internal::Residual_tables& residual_tables() const
  {
    namespace MSCI = Mesh_sequence_compression::internal;
    if(!residual_tables_) {
      const MSCI::Residual_section_index& ix = residual_index();
      residual_tables_ = std::make_shared<MSCI::Residual_tables>(MSCI::read_residual_tables(ix.tables, ix.tables_size));
    }
    return *residual_tables_;
  }

  std::shared_ptr<std::vector<std::uint8_t> > bytes_;
  Mesh_sequence_compression::internal::Stream_header header_;
  mutable unsigned checked_ = 0;
  mutable std::shared_ptr<Mesh_sequence_compression::internal::Decoded_reference_frame> reference_;
  mutable std::shared_ptr<Mesh_sequence_compression::internal::Vertex_adjacency> adjacency_;
  mutable std::shared_ptr<Mesh_sequence_compression::internal::Motion_model> model_;
  mutable std::shared_ptr<Mesh_sequence_compression::internal::Residual_section_index> residual_index_;
  mutable std::shared_ptr<Mesh_sequence_compression::internal::Residual_tables> residual_tables_;
  mutable std::vector<double> prediction_;
  mutable std::vector<std::int32_t> chunk_values_;
  mutable std::shared_ptr<Mesh_sequence_compression::internal::Lossless_chunk_decoder> lossless_chunk_;
  mutable std::size_t loaded_chunk_ = std::size_t(-1);
};

} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_DECODER_H
