// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The glTF options that `import` and `encode --gltf` share, and the sequence they give. The
// tool reads glTF only when built with tinygltf (MSC_HAVE_TINYGLTF, set by CMake when
// find_package(TinyGLTF) succeeds); without it, asking for glTF is an error (exit code 1).

#ifndef MESH_SEQUENCE_CODEC_GLTF_INPUT_H
#define MESH_SEQUENCE_CODEC_GLTF_INPUT_H

#include "common.h"

#ifdef MSC_HAVE_TINYGLTF
#include <CGAL/Mesh_sequence_compression/IO/glTF_reader.h>
#endif

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

namespace mesh_sequence_codec {

/// The glTF options as given on the command line.
struct Gltf_arguments
{
  std::string animation; // a name, or an index when it is all digits; empty: the first
  std::string node;      // the same for the mesh node; empty: every mesh node, merged
  int primitive = -1;    // the primitive of each chosen node; -1: all, merged
  double fps = 30;
  bool weld = false;
};

/// Adds --animation, --fps, --weld and, if `with_node`, --node to `app`; each needs `needs`
/// when given (encode: --gltf).
inline void add_gltf_options(CLI::App& app, Gltf_arguments& a, bool with_node, CLI::Option* needs = nullptr)
{
  std::vector<CLI::Option*> options;
  options.push_back(app.add_option("--animation", a.animation,
                                   "the animation to sample, by name or index (default: the first; a file without "
                                   "animation gives its static pose as one frame)"));
  options.push_back(app.add_option("--fps", a.fps, "frames per second of the sampling (default 30)")
                      ->check(CLI::PositiveNumber));
  if(with_node)
    options.push_back(app.add_option("--node", a.node,
                                     "the mesh node to import, by name or node index (default: every mesh node "
                                     "of the scene, merged)"));
  if(with_node)
    options.push_back(app.add_option("--primitive", a.primitive,
                                     "import only this primitive of each chosen node (its index in the node's mesh; "
                                     "default: every primitive, merged)")
                        ->check(CLI::NonNegativeNumber));
  options.push_back(app.add_flag("--weld", a.weld,
                                 "merge the vertices of a node with bit-identical positions (glTF splits them at UV "
                                 "and normal seams) and drop the degenerate and duplicate triangles this makes"));
  if(needs)
    for(CLI::Option* o : options) o->needs(needs);
}

inline bool all_digits(const std::string& s)
{
  return !s.empty() && s.size() <= 9 && s.find_first_not_of("0123456789") == std::string::npos;
}

#ifdef MSC_HAVE_TINYGLTF
constexpr bool has_gltf_support = true;

/// The import options of the arguments: an all-digit --animation or --node is an index.
inline MSC::IO::glTF_import_options import_options(const Gltf_arguments& a)
{
  MSC::IO::glTF_import_options o;
  if(all_digits(a.animation)) o.animation_index = std::stoul(a.animation);
  else o.animation_name = a.animation;
  if(all_digits(a.node)) o.node_index = std::stoi(a.node);
  else o.node_name = a.node;
  o.frames_per_second = a.fps;
  o.primitive_index = a.primitive;
  o.weld = a.weld;
  return o;
}

/// The animation of `file` sampled as the arguments say.
inline MSC::IO::glTF_import_result import_gltf(const std::string& file, const Gltf_arguments& a,
                                               std::function<void(const char*, double)> progress = {})
{
  MSC::IO::glTF_import_options o = import_options(a);
  o.progress = std::move(progress);
  return MSC::IO::read_glTF_animation(file, o);
}

/// The timing of an imported animation: frame k at its sampling time, in seconds
/// (start_time + min(k / fps, duration)); the default for an animation from time 0 at 30 fps.
inline MSC::Frame_timing gltf_timing(const MSC::IO::glTF_import_result& r)
{
  std::vector<float> times(r.sequence.number_of_frames());
  for(std::size_t k = 0; k < times.size(); ++k)
    times[k] = static_cast<float>(r.start_time + (std::min)(double(k) / r.frames_per_second, r.duration));
  return times.empty() ? MSC::Frame_timing() : MSC::Frame_timing(std::move(times));
}

/// Lists the contents of `file` as JSON.
inline json gltf_contents_json(const std::string& file)
{
  const MSC::IO::glTF_contents c = MSC::IO::list_glTF_contents(file);
  json out;
  out["input"] = file;
  json meshes = json::array();
  for(const auto& m : c.meshes) {
    json prims = json::array();
    for(const auto& p : m.primitives)
      prims.push_back({{"mode", p.mode}, {"vertices", p.number_of_vertices}, {"triangles", p.number_of_triangles},
                       {"morph_targets", p.number_of_morph_targets}});
    meshes.push_back({{"name", m.name}, {"primitives", prims}});
  }
  out["meshes"] = meshes;
  json nodes = json::array();
  for(const auto& n : c.mesh_nodes)
    nodes.push_back({{"node", n.node}, {"name", n.name}, {"mesh", n.mesh},
                     {"skin", n.skin < 0 ? json(nullptr) : json(n.skin)}, {"in_scene", n.in_scene}});
  out["mesh_nodes"] = nodes;
  json skins = json::array();
  for(const auto& s : c.skins) skins.push_back({{"name", s.name}, {"joints", s.number_of_joints}});
  out["skins"] = skins;
  json animations = json::array();
  for(const auto& a : c.animations) {
    json channels = json::array();
    for(const auto& ch : a.channels)
      channels.push_back({{"node", ch.node}, {"path", ch.target_path}, {"interpolation", ch.interpolation}});
    animations.push_back({{"index", a.index}, {"name", a.name}, {"start_time", a.start_time},
                          {"duration", a.duration}, {"channels", channels}});
  }
  out["animations"] = animations;
  out["warnings"] = c.warnings;
  return out;
}

/// What an import did, for --json.
inline void report_import(const MSC::IO::glTF_import_result& r, json& out)
{
  out["vertices"] = r.sequence.number_of_vertices();
  out["triangles"] = r.sequence.number_of_triangles();
  out["frames"] = r.sequence.number_of_frames();
  out["fps"] = r.frames_per_second;
  out["animation"] = r.animation_index < 0 ? json(nullptr) : json(r.animation_index);
  out["animation_name"] = r.animation_name;
  out["start_time"] = r.start_time;
  out["duration"] = r.duration;
  out["primitives"] = r.parts.size();
  out["degenerate_triangles_dropped"] = r.degenerate_triangles_dropped;
  out["duplicate_triangles_dropped"] = r.duplicate_triangles_dropped;
  out["weld_max_deviation"] = r.weld_max_deviation;
  out["notes"] = r.notes;
}
#else
constexpr bool has_gltf_support = false;
#endif

[[noreturn]] inline void no_gltf_support()
{
  throw MSC::Invalid_input_error("this mesh_sequence_codec was built without glTF support (tinygltf was not found "
                                 "when it was configured: install libtinygltf-dev and rebuild)");
}

/// The reference mesh of a sequence (its connectivity and frame 0), for the encoder; the
/// vertex order is the sequence's. The encoder needs an oriented 2-manifold, which an
/// unwelded glTF mesh often is not (`welded`: whether --weld was given, for the message).
template <typename Mesh>
void mesh_of_sequence(const MSC::Mesh_sequence& seq, const std::string& what, bool welded, Mesh& sm)
{
  typedef typename boost::property_traits<typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type Point;
  std::vector<Point> points;
  for(std::size_t v = 0; v < seq.number_of_vertices(); ++v) {
    const auto p = seq.position(0, v);
    points.emplace_back(p[0], p[1], p[2]);
  }
  const std::vector<MSC::Mesh_sequence::Triangle>& triangles = seq.triangles();
  if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(triangles))
    throw MSC::Invalid_input_error(what + ": the imported mesh is non-manifold or inconsistently oriented ("
                                   + MSC::IO::internal::non_manifold_reason(triangles)
                                   + "); the encoder needs an oriented 2-manifold"
                                   + std::string(welded ? "" : ": try --weld, which merges the vertices glTF splits at "
                                                               "UV and normal seams"));
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, sm);
  if(num_vertices(sm) != points.size() || num_faces(sm) != triangles.size())
    throw MSC::Invalid_input_error(what + ": the mesh built from the import has other vertex or face counts");
}

} // namespace mesh_sequence_codec

#endif // MESH_SEQUENCE_CODEC_GLTF_INPUT_H
