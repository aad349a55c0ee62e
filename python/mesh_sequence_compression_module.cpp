// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The Python module mesh_sequence_compression (pybind11): the encoder, the decoder, the
// metrics and the PC2 and mesh readers of the package on numpy arrays. Frames are (F, V, 3)
// arrays, triangles (T, 3) arrays of vertex indices; the library's exceptions become Python
// exceptions with its messages, and the GIL is released while the library works.

#include "reports.h" // the items of the tool's encode --json and info --json

#include <CGAL/Mesh_sequence_decoder.h>
#include <CGAL/Mesh_sequence_encoder.h>
#include <CGAL/Mesh_sequence_compression/IO/PC2.h>
#include <CGAL/Mesh_sequence_compression/IO/mesh_sequence_io.h>
#include <CGAL/Mesh_sequence_compression/Mesh_sequence.h>
#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/metrics.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace py = pybind11;
namespace MSC = CGAL::Mesh_sequence_compression;

namespace {

typedef CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3> Surface_mesh;
typedef std::vector<MSC::Mesh_sequence::Triangle> Triangles;

// ------------------------------------------------------------------ numpy arrays in and out

std::string shape_of(const py::array& a)
{
  std::string s = "(";
  for(py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

// `object` as a numpy array (lists and tuples are converted), or a ValueError naming `name`.
py::array as_array(const py::handle& object, const std::string& name, const std::string& expected)
{
  py::array a = py::array::ensure(object);
  if(!a) throw py::value_error(name + " must be " + expected + ", got an object of type "
                               + std::string(py::str(py::type::handle_of(object).attr("__name__"))));
  return a;
}

// A (T, 3) array of non-negative integers as triangles. A float array is refused rather than
// truncated; the indices are checked against V by Mesh_sequence.
Triangles triangles_from(const py::handle& object, const std::string& name = "triangles")
{
  const std::string expected = "an integer array of shape (T, 3)";
  const py::array a = as_array(object, name, expected);
  if(a.dtype().kind() != 'i' && a.dtype().kind() != 'u')
    throw py::value_error(name + " must be " + expected + ", got dtype " + std::string(py::str(a.dtype())));
  if(a.ndim() != 2 || a.shape(1) != 3)
    throw py::value_error(name + " must be " + expected + ", got shape " + shape_of(a));
  // int64 and C order (a copy only if the array is of another type or layout)
  const auto t = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(a);
  const std::int64_t* p = t.data();
  Triangles out(std::size_t(t.shape(0)));
  for(std::size_t i = 0; i < out.size(); ++i)
    for(std::size_t k = 0; k < 3; ++k) {
      if(p[3 * i + k] < 0)
        throw py::value_error(name + ": triangle " + std::to_string(i) + " has the negative vertex index "
                              + std::to_string(p[3 * i + k]));
      out[i][k] = std::size_t(p[3 * i + k]);
    }
  return out;
}

// Frames as given: float32 arrays are read as they are (what PC2 holds, and what lossless
// coding needs), other real arrays as float64; C order, copied only if the layout is another.
struct Frames_array
{
  py::array array;
  bool float32 = false;
  std::size_t F = 0, V = 0;
};

Frames_array frames_from(const py::handle& object, const std::string& name)
{
  const std::string expected = "a float array of shape (F, V, 3)";
  const py::array a = as_array(object, name, expected);
  const char kind = a.dtype().kind();
  if(kind != 'f' && kind != 'i' && kind != 'u')
    throw py::value_error(name + " must be " + expected + ", got dtype " + std::string(py::str(a.dtype())));
  if(a.ndim() != 3 || a.shape(2) != 3)
    throw py::value_error(name + " must be " + expected + ", got shape " + shape_of(a));
  if(a.shape(0) == 0 || a.shape(1) == 0)
    throw py::value_error(name + " must hold at least one frame of one vertex, got shape " + shape_of(a));
  Frames_array out;
  out.float32 = py::isinstance<py::array_t<float> >(a);
  if(out.float32) out.array = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(a);
  else out.array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  out.F = std::size_t(a.shape(0));
  out.V = std::size_t(a.shape(1));
  return out;
}

// The library's sequence of the frames (and triangles): it checks them (finite coordinates,
// indices below V). Touches no Python object, so it may run without the GIL.
MSC::Mesh_sequence sequence_from(const Frames_array& frames, Triangles triangles = {})
{
  MSC::Mesh_sequence seq(frames.V, std::move(triangles));
  seq.reserve_frames(frames.F);
  const std::size_t n = 3 * frames.V;
  for(std::size_t f = 0; f < frames.F; ++f) {
    if(frames.float32) seq.append_frame(static_cast<const float*>(frames.array.data()) + n * f);
    else seq.append_frame(static_cast<const double*>(frames.array.data()) + n * f);
  }
  return seq;
}

py::array_t<std::int64_t> triangles_to_array(const Triangles& triangles)
{
  py::array_t<std::int64_t> out({py::ssize_t(triangles.size()), py::ssize_t(3)});
  std::int64_t* p = out.mutable_data();
  for(std::size_t i = 0; i < triangles.size(); ++i)
    for(std::size_t k = 0; k < 3; ++k) p[3 * i + k] = std::int64_t(triangles[i][k]);
  return out;
}

// The bytes of a bytes-like object (bytes, bytearray, memoryview, a uint8 array), copied
// into the vector the decoder keeps.
std::vector<std::uint8_t> bytes_from(const py::buffer& data)
{
  const py::buffer_info info = data.request();
  py::ssize_t expected_stride = info.itemsize;
  for(py::ssize_t i = info.ndim - 1; i >= 0; --i) {
    if(info.shape[std::size_t(i)] > 1 && info.strides[std::size_t(i)] != expected_stride)
      throw py::value_error("data must be a contiguous bytes-like object (bytes, bytearray, memoryview)");
    expected_stride *= info.shape[std::size_t(i)];
  }
  const auto* p = static_cast<const std::uint8_t*>(info.ptr);
  return std::vector<std::uint8_t>(p, p + info.size * info.itemsize);
}

// ------------------------------------------------------------------ encoding

// The keywords of encode() after `bpvf`, one a line: Python name, C++ type, default, the line
// of the docstring. A new keyword is a row here and one line: in encoder_parameters() for a
// named parameter always passed, in encode_sequence() for one the encoder must not see unless
// it is set (an optional_parameter) or for a setter of the encoder.
#define MSC_PYTHON_ENCODE_KEYWORDS(X)                                                                              \
  X(lossless, bool, false,                                                                                         \
    "if True, the stream decodes to the input's float32 coordinates bit for bit (bpvf is then ignored); "          \
    "every coordinate must be a float32 value")                                                                    \
  X(clusters, std::optional<unsigned>, std::nullopt,                                                               \
    "number of clusters of the segmentation; None: chosen by rate among 1, 30, 60, 120, ...")                     \
  X(threads, std::optional<unsigned>, std::nullopt,                                                                \
    "number of threads; None: the hardware's (the stream does not depend on it)")                                 \
  X(trajectory_basis, bool, true,                                                                                  \
    "approximate the motion model's errors by a few basis trajectories first; False: the paper's scheme")          \
  X(principal_axes, bool, true, "code the positions in the principal axes of the motion; False: the input's axes") \
  X(omit_connectivity, bool, false,                                                                                \
    "leave the connectivity and vertex order out of the stream (a hash of them is kept), for a receiver that "     \
    "has the mesh: decode() then needs triangles=")                                                                \
  X(reference_bits, std::optional<unsigned>, std::nullopt,                                                         \
    "quantization bits per coordinate of frame 0, in [4, 24]; None: chosen by rate (12 with the paper's scheme)")  \
  X(side_information_bits, unsigned, 12, "quantization bits of the affine transforms and weights, in [4, 24]") \
  X(kg, std::optional<double>, std::nullopt,                                                                       \
    "a KG error in percent to meet instead of bpvf: the decoded KG error lies in [0.97, 1] x kg, never above")    \
  X(max_error, std::optional<double>, std::nullopt,                                                                \
    "a guaranteed bound on the distance of every decoded vertex of every frame to the input, in mesh units, "      \
    "instead of bpvf (the encoder checks what the decoder computes)")                                              \
  X(relative, bool, false, "max_error is a fraction of the bounding-box diagonal of frame 0")                     \
  X(start_frame, std::optional<float>, std::nullopt,                                                               \
    "the PC2 start frame of the frames, kept in the stream (info()['frame_timing']); None: 0")                     \
  X(sample_rate, std::optional<float>, std::nullopt, "the PC2 sample rate of the frames, kept likewise; None: 1")  \
  X(frame_times, std::optional<std::vector<float> >, std::nullopt,                                                 \
    "the MDD time of each frame, kept likewise (exclusive with start_frame and sample_rate)")

struct Encode_options
{
  double bpvf = 6.0;
#define MSC_PYTHON_FIELD(name, type, default_value, doc) type name = default_value;
  MSC_PYTHON_ENCODE_KEYWORDS(MSC_PYTHON_FIELD)
#undef MSC_PYTHON_FIELD
};

// The encoder's named parameters that are always passed.
auto encoder_parameters(const Encode_options& o)
{
  return MSC::parameters::target_bpvf(o.bpvf)
    .lossless(o.lossless)
    .trajectory_basis(o.trajectory_basis)
    .principal_axes(o.principal_axes)
    .omit_connectivity(o.omit_connectivity)
    .side_information_quantization_bits(o.side_information_bits)
    .number_of_threads(o.threads ? *o.threads : MSC::internal::default_number_of_threads());
}

// An optional keyword the encoder reads by its presence (number_of_clusters: given, the
// encoder does not try one cluster): its value and how to append it to a chain.
template <typename T, typename Append>
struct Optional_parameter
{
  const std::optional<T>& value;
  Append append;
};
template <typename T, typename Append>
Optional_parameter<T, Append> optional_parameter(const std::optional<T>& value, Append append)
{
  return {value, append};
}

// Calls `body` with `np` followed by the optional parameters that are set. Each optional
// parameter doubles the chain types the encoder is instantiated with.
template <typename NamedParameters, typename Body>
auto with_set_parameters(const NamedParameters& np, const Body& body)
{
  return body(np);
}
template <typename NamedParameters, typename Body, typename First, typename... Rest>
auto with_set_parameters(const NamedParameters& np, const Body& body, const First& first, const Rest&... rest)
{
  if(first.value) return with_set_parameters(first.append(np, *first.value), body, rest...);
  return with_set_parameters(np, body, rest...);
}

struct Encoded
{
  std::string bytes;
  MSC::Mesh_sequence_encoding_statistics statistics;
};

// The reference mesh of the encoder: the triangles, with frame 0 as its points (the
// segmentation's geometry). Vertex i of the Surface_mesh is vertex i of the frames.
Surface_mesh reference_mesh(const MSC::Mesh_sequence& seq)
{
  if(seq.number_of_triangles() == 0) throw MSC::Invalid_input_error("encode: triangles is empty: the mesh has no face");
  if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(seq.triangles()))
    throw MSC::Invalid_input_error("encode: the triangles are not an oriented 2-manifold: "
                                   + MSC::IO::internal::non_manifold_reason(seq.triangles()));
  std::vector<std::array<double, 3> > points(seq.number_of_vertices());
  for(std::size_t v = 0; v < points.size(); ++v) points[v] = seq.position(0, v);
  Surface_mesh mesh;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, seq.triangles(), mesh);
  return mesh;
}

Encoded encode_sequence(const MSC::Mesh_sequence& seq, const Encode_options& o)
{
  const Surface_mesh mesh = reference_mesh(seq);
  const auto run = [&](const auto& np) {
    CGAL::Mesh_sequence_encoder<Surface_mesh> encoder(mesh, np);
    // a quality target replaces the rate (setters: one parameter chain for every target)
    if(o.kg) encoder.set_target_kg_error(*o.kg);
    if(o.max_error) {
      if(o.relative) encoder.set_relative_max_vertex_error(*o.max_error);
      else encoder.set_max_vertex_error(*o.max_error);
    }
    if(o.frame_times) encoder.set_frame_timing(MSC::Frame_timing(*o.frame_times));
    else if(o.start_frame || o.sample_rate)
      encoder.set_frame_timing(MSC::Frame_timing(o.start_frame.value_or(0.f), o.sample_rate.value_or(1.f)));
    std::ostringstream os;
    Encoded out;
    out.statistics = encoder.encode(seq, os);
    out.bytes = os.str();
    return out;
  };
  return with_set_parameters(encoder_parameters(o), run,
                             optional_parameter(o.clusters, [](const auto& np, unsigned k) { return np.number_of_clusters(k); }),
                             optional_parameter(o.reference_bits,
                                                [](const auto& np, unsigned b) { return np.reference_quantization_bits(b); }));
}

// Each item of the tool's reports (reports.h) as an entry of `out`, named values as a dict.
struct Dict_items
{
  py::dict& out;
  template <typename T>
  void operator()(const char* name, const T& value) const { out[name] = value; }
  template <typename T>
  void operator()(const char* name, const mesh_sequence_codec::Named_values<T>& values) const
  {
    py::dict d;
    for(const auto& p : values) d[py::str(p.first)] = p.second;
    out[name] = d;
  }
};

// What `mesh_sequence_codec encode --json` reports, but the file names and the load time.
py::dict statistics_dict(const MSC::Mesh_sequence_encoding_statistics& s, const Encode_options& o)
{
  py::dict d;
  mesh_sequence_codec::report_encoding(s, o.lossless, !o.omit_connectivity, Dict_items{d});
  d["seconds"] = s.total_seconds;
  return d;
}

// The docstring of encode(), its signature and keyword lines made from the table.
std::string encode_docstring()
{
  std::string signature = "encode(triangles, frames, bpvf=" + std::string(py::repr(py::cast(Encode_options().bpvf))) + ", *";
  std::string keywords;
#define MSC_PYTHON_DOC(name, type, default_value, text)                                            \
  signature += std::string(", " #name "=") + std::string(py::repr(py::cast(type(default_value)))); \
  keywords += std::string(#name ": ") + text + ".\n";
  MSC_PYTHON_ENCODE_KEYWORDS(MSC_PYTHON_DOC)
#undef MSC_PYTHON_DOC
  return signature + ", return_statistics=False) -> bytes\n\n"
         "Compresses an animated triangle mesh.\n\n"
         "triangles: (T, 3) integer array of vertex indices, an oriented 2-manifold (the connectivity of every frame).\n"
         "frames: (F, V, 3) float array, F >= 2 (float32 or float64; float32 is what lossless coding needs). Frame 0\n"
         "    also gives the geometry the encoder segments.\n"
         "bpvf: target rate in bits per vertex per frame, every bit of the stream counted (the stream lands\n"
         "    between 3 % below and 1 % above it).\n"
         + keywords
         + "return_statistics: if True, returns (bytes, dict): the dict is what `mesh_sequence_codec encode --json`\n"
           "    reports (bytes, bpvf, minimum_bpvf, kg_error and rmse of what the decoder will reconstruct, clusters,\n"
           "    sections, seconds_per_stage, ...).\n\n"
           "Raises ValueError on unusable input (shapes, NaN, non-manifold triangles, a rate below the minimum\n"
           "achievable rate: the message gives it). The GIL is released while encoding.";
}

// ------------------------------------------------------------------ decoding

CGAL::Mesh_sequence_decoder open_stream(const py::buffer& data)
{
  std::vector<std::uint8_t> bytes = bytes_from(data);
  py::gil_scoped_release release;
  return CGAL::Mesh_sequence_decoder(std::move(bytes));
}

std::size_t frame_index(const std::optional<std::int64_t>& i, std::size_t otherwise, const char* name)
{
  if(!i) return otherwise;
  if(*i < 0) throw py::value_error(std::string(name) + " must be a non-negative frame index, got " + std::to_string(*i));
  return std::size_t(*i);
}

// A decoder of `data` that knows its connectivity: the stream's, or the receiver's `triangles`
// (checked against the stream's hash) for a stream of omit_connectivity=True.
CGAL::Mesh_sequence_decoder open_stream_with_connectivity(const py::buffer& data, const py::object& triangles,
                                                          const char* function)
{
  CGAL::Mesh_sequence_decoder decoder = open_stream(data);
  if(!triangles.is_none()) decoder.set_reference_connectivity(triangles_from(triangles));
  if(!decoder.knows_connectivity())
    throw py::value_error(std::string(function) + ": the stream was encoded with omit_connectivity=True: pass the "
                          "receiver's triangles (those given to encode) with triangles=");
  return decoder;
}

py::object decode(const py::buffer& data, const std::optional<std::int64_t>& first_frame,
                  const std::optional<std::int64_t>& last_frame, const py::object& triangles, bool return_triangles)
{
  CGAL::Mesh_sequence_decoder decoder = open_stream_with_connectivity(data, triangles, "decode");
  const std::size_t first = frame_index(first_frame, 0, "first");
  const std::size_t last = frame_index(last_frame, decoder.number_of_frames(), "last");
  const std::size_t V = decoder.number_of_vertices();
  if(!(first < last && last <= decoder.number_of_frames()))
    throw py::value_error("decode: frames first=" + std::to_string(first) + " to last=" + std::to_string(last)
                          + " (excluded) are not a non-empty range of the stream's " + std::to_string(decoder.number_of_frames())
                          + " frames");
  // The frames are decoded straight into the array's buffer.
  py::array_t<double> out({py::ssize_t(last - first), py::ssize_t(V), py::ssize_t(3)});
  double* xyz = out.mutable_data();
  Triangles decoded_triangles;
  {
    py::gil_scoped_release release;
    decoder.decode_frames(first, last, xyz);
    if(return_triangles) decoded_triangles = decoder.decode_frames(first, first + 1).triangles();
  }
  if(return_triangles) return py::make_tuple(out, triangles_to_array(decoded_triangles));
  return std::move(out);
}

// Frame after frame into a PC2 file, the stream's timing kept: memory proportional to V.
void decode_to_pc2(const py::buffer& data, const std::filesystem::path& path, const py::object& triangles)
{
  CGAL::Mesh_sequence_decoder decoder = open_stream_with_connectivity(data, triangles, "decode_to_pc2");
  py::gil_scoped_release release;
  const std::pair<float, float> timing =
    decoder.frame_timing().start_frame_and_sample_rate(MSC::Frame_timing::default_frames_per_second);
  std::vector<double> frame(3 * decoder.number_of_vertices());
  MSC::IO::write_PC2(path.string(), decoder.number_of_vertices(), decoder.number_of_frames(), [&](std::size_t f) {
    decoder.decode_frames(f, f + 1, frame.data());
    return static_cast<const double*>(frame.data());
  }, timing.first, timing.second);
}

// What `mesh_sequence_codec info --json` reports, but the file name.
py::dict info(const py::buffer& data)
{
  const CGAL::Mesh_sequence_decoder d = open_stream(data);
  py::dict out;
  mesh_sequence_codec::report_stream_header(d, Dict_items{out});
  const MSC::Frame_timing t = d.frame_timing();
  py::dict timing;
  timing["default"] = t.is_default();
  if(t.has_frame_times()) {
    timing["frame_times"] = t.frame_times();
  } else {
    timing["start_frame"] = t.start_frame();
    timing["sample_rate"] = t.sample_rate();
  }
  out["frame_timing"] = timing;
  return out;
}

// ------------------------------------------------------------------ metrics

// `measure(original, decoded)` on two frame arrays, without the GIL.
double compare(const py::handle& original, const py::handle& decoded,
               double (*measure)(const MSC::Mesh_sequence&, const MSC::Mesh_sequence&))
{
  const Frames_array a = frames_from(original, "original"), b = frames_from(decoded, "decoded");
  if(a.F != b.F || a.V != b.V)
    throw py::value_error("original and decoded differ in shape: (" + std::to_string(a.F) + ", " + std::to_string(a.V)
                          + ", 3) and (" + std::to_string(b.F) + ", " + std::to_string(b.V) + ", 3)");
  py::gil_scoped_release release;
  return measure(sequence_from(a), sequence_from(b));
}

// ------------------------------------------------------------------ files

py::array_t<float> frames_to_float32(const MSC::Mesh_sequence& seq)
{
  py::array_t<float> out({py::ssize_t(seq.number_of_frames()), py::ssize_t(seq.number_of_vertices()), py::ssize_t(3)});
  float* p = out.mutable_data();
  const std::vector<double>& xyz = seq.coordinates();
  for(std::size_t i = 0; i < xyz.size(); ++i) p[i] = float(xyz[i]); // exact: the values were read as float32
  return out;
}

// A path (str, bytes or os.PathLike) or a sequence of paths.
std::vector<std::string> paths_from(const py::handle& object)
{
  const auto is_path = [](const py::handle& o) {
    return py::isinstance<py::str>(o) || py::isinstance<py::bytes>(o) || py::hasattr(o, "__fspath__");
  };
  std::vector<std::string> out;
  if(is_path(object)) out.push_back(object.cast<std::filesystem::path>().string());
  else
    for(const py::handle& item : py::iter(object)) {
      if(!is_path(item)) throw py::type_error("read_pc2: expected a path or a sequence of paths");
      out.push_back(item.cast<std::filesystem::path>().string());
    }
  return out;
}

py::array_t<float> read_pc2(const py::handle& paths)
{
  const std::vector<std::string> files = paths_from(paths);
  MSC::Mesh_sequence seq;
  {
    py::gil_scoped_release release;
    if(files.empty()) throw MSC::Invalid_input_error("read_pc2: no PC2 file given");
    // the first header gives V; read_PC2 checks every file against it
    seq = MSC::Mesh_sequence(std::size_t(MSC::IO::read_PC2_header(files.front()).number_of_points), {});
    MSC::IO::read_PC2(files, seq);
  }
  return frames_to_float32(seq);
}

void write_pc2(const std::filesystem::path& path, const py::handle& frames, float start_frame, float sample_rate)
{
  const Frames_array a = frames_from(frames, "frames");
  py::gil_scoped_release release;
  MSC::IO::write_PC2(path.string(), sequence_from(a), start_frame, sample_rate);
}

py::tuple read_mesh(const std::filesystem::path& path)
{
  MSC::Mesh_sequence seq;
  {
    py::gil_scoped_release release;
    seq = MSC::IO::read_mesh_sequence(path.string());
  }
  py::array_t<double> vertices({py::ssize_t(seq.number_of_vertices()), py::ssize_t(3)});
  std::copy(seq.coordinates().begin(), seq.coordinates().end(), vertices.mutable_data());
  return py::make_tuple(vertices, triangles_to_array(seq.triangles()));
}

} // namespace

PYBIND11_MODULE(mesh_sequence_compression, m)
{
  m.doc() = "Compression of animated triangle meshes (the Mesh_sequence_compression C++ package).\n\n"
            "Frames are (F, V, 3) numpy arrays (float32 or float64), triangles (T, 3) integer arrays of vertex\n"
            "indices; vertex i stays vertex i through encoding and decoding. Errors: ValueError for unusable\n"
            "input (CorruptedStreamError, a subclass, for a damaged or foreign stream), OSError for files.";
  m.attr("__version__") = MSC_PYTHON_VERSION;
  // Every docstring starts with its Python signature; pybind11's, with C++ types, would repeat it.
  py::options options;
  options.disable_function_signatures();

  // Most derived first: a Corrupted_stream_error is also a Mesh_sequence_error.
  static py::exception<MSC::Corrupted_stream_error> corrupted_stream(m, "CorruptedStreamError", PyExc_ValueError);
  corrupted_stream.doc() = "Raised when a compressed stream is truncated, corrupted or not a stream of this package.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if(p) std::rethrow_exception(p);
    } catch(const MSC::Corrupted_stream_error& e) {
      corrupted_stream(e.what());
    } catch(const MSC::Invalid_input_error& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch(const MSC::IO_error& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch(const MSC::Mesh_sequence_error& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });

  static const std::string encode_doc = encode_docstring();
  m.def(
    "encode",
    [](const py::handle& triangles, const py::handle& frames, double bpvf,
#define MSC_PYTHON_PARAMETER(name, type, default_value, doc) type name,
       MSC_PYTHON_ENCODE_KEYWORDS(MSC_PYTHON_PARAMETER)
#undef MSC_PYTHON_PARAMETER
       bool return_statistics) -> py::object {
      Encode_options o;
      o.bpvf = bpvf;
#define MSC_PYTHON_ASSIGN(name, type, default_value, doc) o.name = name;
      MSC_PYTHON_ENCODE_KEYWORDS(MSC_PYTHON_ASSIGN)
#undef MSC_PYTHON_ASSIGN
      if(o.threads && *o.threads == 0) throw py::value_error("encode: threads must be at least 1 (or None)");
      if(o.kg && o.max_error) throw py::value_error("encode: kg and max_error are exclusive: give one");
      if(o.relative && !o.max_error) throw py::value_error("encode: relative=True needs max_error");
      if(o.frame_times && (o.start_frame || o.sample_rate))
        throw py::value_error("encode: frame_times and start_frame, sample_rate are exclusive: give one timing");
      Triangles t = triangles_from(triangles);
      const Frames_array f = frames_from(frames, "frames");
      Encoded encoded;
      {
        py::gil_scoped_release release;
        encoded = encode_sequence(sequence_from(f, std::move(t)), o);
      }
      py::bytes bytes(encoded.bytes);
      if(return_statistics) return py::make_tuple(bytes, statistics_dict(encoded.statistics, o));
      return std::move(bytes);
    },
    py::arg("triangles"), py::arg("frames"), py::arg("bpvf") = Encode_options().bpvf, py::kw_only(),
#define MSC_PYTHON_ARG(name, type, default_value, doc) py::arg(#name) = type(default_value),
    MSC_PYTHON_ENCODE_KEYWORDS(MSC_PYTHON_ARG)
#undef MSC_PYTHON_ARG
    py::arg("return_statistics") = false, encode_doc.c_str());

  m.def("decode", &decode, py::arg("data"), py::arg("first") = py::none(), py::arg("last") = py::none(), py::kw_only(),
        py::arg("triangles") = py::none(), py::arg("return_triangles") = false,
        "decode(data, first=None, last=None, *, triangles=None, return_triangles=False) -> numpy.ndarray\n\n"
        "Decompresses frames first to last - 1 (default: all) of a stream of encode() into a float64 array of\n"
        "shape (last - first, V, 3), decoded straight into its buffer; only the residual chunks of these frames\n"
        "are read, so decode(data, a, b) equals decode(data)[a:b].\n\n"
        "data: bytes-like (bytes, bytearray, memoryview).\n"
        "triangles: for a stream encoded with omit_connectivity=True, the receiver's (T, 3) triangles, those given to\n"
        "    encode (checked against the hash in the stream).\n"
        "return_triangles: if True, returns (frames, triangles), the decoded connectivity (the encoded triangles\n"
        "    with their orientation, possibly in another order).\n\n"
        "Raises CorruptedStreamError (a ValueError) if the stream is damaged, ValueError on a bad range or\n"
        "connectivity. The GIL is released while decoding.");

  m.def("decode_to_pc2", &decode_to_pc2, py::arg("data"), py::arg("path"), py::kw_only(),
        py::arg("triangles") = py::none(),
        "decode_to_pc2(data, path, *, triangles=None)\n\n"
        "Decompresses every frame of a stream of encode() into the PC2 point cache `path`, a frame at a time (in\n"
        "memory proportional to the number of vertices, whatever the number of frames), atomically (a temporary\n"
        "file renamed when complete; on an error the previous file is left as it was). The stream's frame timing\n"
        "is written (start frame and sample rate; times evenly spaced at 30 frames per second).\n\n"
        "triangles: as for decode(), for a stream encoded with omit_connectivity=True.\n\n"
        "Raises CorruptedStreamError (a ValueError) if the stream is damaged, ValueError if its frame times are not\n"
        "evenly spaced (PC2 cannot hold them), OSError if the file cannot be written. The GIL is released.");

  m.def("info", &info, py::arg("data"),
        "info(data) -> dict\n\n"
        "The header of a compressed stream, what `mesh_sequence_codec info --json` reports: format_version, bytes,\n"
        "vertices, frames, triangles, clusters, reference_bits, side_information_bits, residual_coder, lossless,\n"
        "trajectory_basis, principal_axes, connectivity (connectivity_hash, an int, when it is not in the stream),\n"
        "target_bpvf, bpvf, sections (name -> bytes, in stream order) and frame_timing (default, and start_frame and\n"
        "sample_rate, or frame_times: what encode() was given, float32 values).\n\n"
        "Raises CorruptedStreamError if the header is damaged or the data is not a stream of this package.");

  // The measures of metrics.h on two frame arrays.
  struct Metric
  {
    const char* name;
    double (*measure)(const MSC::Mesh_sequence&, const MSC::Mesh_sequence&);
    const char* doc;
  };
  for(const Metric& metric : {
        Metric{"kg_error", &MSC::kg_error,
               "kg_error(original, decoded) -> float\n\n"
               "The KG error (Karni and Gotsman) of decoded against original, two (F, V, 3) arrays, in percent:\n"
               "100 ||A - A'|| / ||A - E(A)||, E(A) holding each frame's centroid; one ratio over the whole sequence.\n"
               "Raises ValueError if the shapes differ or the original never moves away from its centroids."},
        Metric{"rmse", &MSC::rmse,
               "rmse(original, decoded) -> float\n\n"
               "The root mean square vertex error over all vertices and frames of two (F, V, 3) arrays."},
        Metric{"max_vertex_error", &MSC::max_vertex_error,
               "max_vertex_error(original, decoded) -> float\n\n"
               "The largest distance between a vertex and its decoded position, over all vertices and frames."}})
    m.def(
      metric.name,
      [measure = metric.measure](const py::handle& a, const py::handle& b) { return compare(a, b, measure); },
      py::arg("original"), py::arg("decoded"), metric.doc);

  m.def("read_pc2", &read_pc2, py::arg("path"),
        "read_pc2(path) -> numpy.ndarray\n\n"
        "Reads a PC2 point cache (Maya, 3ds Max, Blender) as a float32 array of shape (F, V, 3); a list of\n"
        "paths is read as one sequence, the files concatenated in order (all of one vertex count).\n"
        "Raises OSError if a file cannot be read or is not a well-formed PC2 file (the message names it),\n"
        "ValueError on a NaN or infinite coordinate or a file of no frame.");
  m.def("write_pc2", &write_pc2, py::arg("path"), py::arg("frames"), py::kw_only(), py::arg("start_frame") = 0.f,
        py::arg("sample_rate") = 1.f,
        "write_pc2(path, frames, *, start_frame=0.0, sample_rate=1.0)\n\n"
        "Writes (F, V, 3) frames as a PC2 point cache, atomically (a temporary file renamed when complete).\n"
        "PC2 holds float32: float32 frames are written bit for bit, float64 ones rounded to nearest.\n"
        "Raises ValueError on a coordinate outside the float32 range, OSError if the file cannot be written.");
  m.def("read_mesh", &read_mesh, py::arg("path"),
        "read_mesh(path) -> (vertices, triangles)\n\n"
        "Reads an OBJ, OFF or PLY triangle mesh without reordering it: vertices a float64 (V, 3) array, triangles\n"
        "an int64 (T, 3) array. Raises OSError if the file cannot be read, ValueError if the mesh is not an\n"
        "oriented 2-manifold of triangles.");
}
