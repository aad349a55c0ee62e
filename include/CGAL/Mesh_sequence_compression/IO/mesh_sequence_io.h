// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Mesh files (OBJ, OFF, PLY) for animated meshes: the reference mesh, checked and built
// without any repair or reordering, sequences given as one mesh file per frame, a mesh file
// plus PC2 caches, and OBJ output of frames.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_IO_MESH_SEQUENCE_IO_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_IO_MESH_SEQUENCE_IO_H

#include <CGAL/Mesh_sequence_compression/IO/MDD.h>
#include <CGAL/Mesh_sequence_compression/IO/PC2.h>
#include <CGAL/Mesh_sequence_compression/Mesh_sequence.h>
#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/internal/support/atomic_file.h>
#include <CGAL/Mesh_sequence_compression/parameters.h>

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <limits>
#include <locale>
#include <map>
#include <ostream>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
namespace IO {

/// \cond SKIP_IN_MANUAL
namespace internal {

// A polygon soup as read from a file: points and polygons in file order, and for OBJ the line
// of each face (for messages; empty for OFF and PLY).
struct Polygon_soup
{
  std::vector<std::array<double, 3> > points;
  std::vector<std::vector<std::size_t> > polygons;
  std::vector<std::size_t> face_lines;
};

// A checked triangle soup, as read from a file: points in file order, triangles in file order
// (or, triangulated, in the order of the polygons they come from), and the polygons of the file
// with their lines, against which the other frames of a sequence are checked.
struct Triangle_soup
{
  std::vector<std::array<double, 3> > points;
  std::vector<Mesh_sequence::Triangle> triangles;
  std::vector<std::vector<std::size_t> > polygons;
  std::vector<std::size_t> face_lines;
};

inline std::string lower_extension(const std::string& filename)
{
  std::string ext = std::filesystem::path(filename).extension().string();
  for(char& c : ext)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

inline bool is_mesh_extension(const std::string& ext)
{
  return ext == ".obj" || ext == ".off" || ext == ".ply";
}

// Appends to `seq` the frames of the point caches `files`, each read as MDD if its extension
// is .mdd and as PC2 otherwise (the format of each file is chosen alone, so lists may mix
// them); all are read before `seq` is modified.
inline void read_point_caches(const std::vector<std::string>& files, Mesh_sequence& seq)
{
  if(files.empty())
    throw Invalid_input_error("read_mesh_sequence: no PC2 or MDD file given");
  Mesh_sequence parts(seq.number_of_vertices(), {});
  for(const std::string& f : files) {
    if(lower_extension(f) == ".mdd")
      read_MDD(f, parts);
    else
      read_PC2(f, parts);
  }
  seq.reserve_frames(seq.number_of_frames() + parts.number_of_frames());
  for(std::size_t f = 0; f < parts.number_of_frames(); ++f)
    seq.append_frame(parts.frame(f));
}

// Explains why `triangles` is not a polygon mesh, naming a culprit when one is simple to find.
inline std::string non_manifold_reason(const std::vector<Mesh_sequence::Triangle>& triangles)
{
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> directed; // edge -> first face
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> undirected_count;
  for(std::size_t t = 0; t < triangles.size(); ++t)
    for(std::size_t i = 0; i < 3; ++i) {
      const std::size_t a = triangles[t][i], b = triangles[t][(i + 1) % 3];
      auto ins = directed.emplace(std::make_pair(a, b), t);
      if(!ins.second)
        return "edge (" + std::to_string(a) + ", " + std::to_string(b) + ") is used in the same direction by faces "
               + std::to_string(ins.first->second) + " and " + std::to_string(t)
               + " (a non-manifold edge or inconsistently oriented faces)";
      if(++undirected_count[std::make_pair(std::min(a, b), std::max(a, b))] > 2)
        return "edge (" + std::to_string(std::min(a, b)) + ", " + std::to_string(std::max(a, b))
               + ") has more than two incident faces (non-manifold edge)";
    }
  return "a vertex is non-manifold (its incident faces do not form one fan)";
}

// ---- strict OBJ reading (CGAL's reader takes `f 10.9 9xyz 2` as `f 10 9 2`)

// The location of a message: "FILE:LINE: ".
inline std::string at_line(const std::string& filename, std::size_t line)
{
  return filename + ":" + std::to_string(line) + ": ";
}

// Parses `token`, all of it, as a decimal floating-point number (an optional sign, digits, a
// point, an exponent). Returns an empty string on success, else why it is not a number. A
// value below the smallest subnormal reads as a signed zero, as it would in any C library.
inline std::string parse_OBJ_coordinate(std::string_view token, double& value)
{
  std::string_view digits = token;
  if(digits.size() > 1 && digits[0] == '+' && digits[1] != '-' && digits[1] != '+')
    digits.remove_prefix(1); // from_chars takes no '+'
  const bool numeric = !digits.empty() && digits.find_first_not_of("0123456789+-.eE") == std::string_view::npos;
  if(!numeric) // refuses "nan", "inf", hexadecimal, "1.0abc" before any conversion
    return "'" + std::string(token) + "' is not a number";
#if defined(__cpp_lib_to_chars) && __cpp_lib_to_chars >= 201611L
  const std::from_chars_result r = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if(r.ptr != digits.data() + digits.size() || (r.ec != std::errc() && r.ec != std::errc::result_out_of_range))
    return "'" + std::string(token) + "' is not a number";
  const bool out_of_range = r.ec == std::errc::result_out_of_range;
#else
  std::istringstream is{std::string(digits)};
  is.imbue(std::locale::classic());
  is >> value;
  if(is.fail() && !(value == HUGE_VAL || value == -HUGE_VAL || value == 0.))
    return "'" + std::string(token) + "' is not a number";
  if(!is.fail() && is.peek() != std::char_traits<char>::eof())
    return "'" + std::string(token) + "' is not a number";
  const bool out_of_range = is.fail();
#endif
  if(out_of_range) {
    const std::size_t e = digits.find_first_of("eE");
    if(e == std::string_view::npos || e + 1 >= digits.size() || digits[e + 1] != '-')
      return "'" + std::string(token) + "' is out of the range of double";
    value = digits[0] == '-' ? -0. : 0.; // underflow
  }
  return {};
}

// Parses an OBJ index (an optional '-' and decimal digits, nothing else) into `value`. Returns
// 0 on success, 1 if `token` is no index, 2 if it overflows 64 bits.
inline int parse_OBJ_index(std::string_view token, long long& value)
{
  const std::size_t first_digit = (!token.empty() && token[0] == '-') ? 1 : 0;
  if(token.size() == first_digit || token.find_first_not_of("0123456789", first_digit) != std::string_view::npos)
    return 1;
  const std::from_chars_result r = std::from_chars(token.data(), token.data() + token.size(), value);
  if(r.ec == std::errc::result_out_of_range) return 2;
  return (r.ec == std::errc() && r.ptr == token.data() + token.size()) ? 0 : 1;
}

// The whitespace-separated tokens of `text`.
inline std::vector<std::string_view> OBJ_tokens(std::string_view text)
{
  std::vector<std::string_view> tokens;
  const char* space = " \t\v\f\r";
  std::size_t i = text.find_first_not_of(space);
  while(i != std::string_view::npos) {
    const std::size_t j = text.find_first_of(space, i);
    tokens.push_back(text.substr(i, j == std::string_view::npos ? std::string_view::npos : j - i));
    i = j == std::string_view::npos ? j : text.find_first_not_of(space, j);
  }
  return tokens;
}

// Reads the OBJ file `filename` strictly: `v x y z [w]` (up to 7 numbers, for the common
// `v x y z r g b` colours; the first three are the position), faces `f` of indices `i`, `i/t`,
// `i/t/n` or `i//n` (negative indices count back from the last vertex read so far), comments
// (from `#` to the end of the line), `\` line continuations, CRLF line ends. Texture
// coordinates, normals, groups, objects, smoothing groups, materials and display attributes
// are ignored; points, lines and free-form geometry are refused, and so is any other
// statement. Every error names the file and the line.
inline Polygon_soup read_OBJ_soup(const std::string& filename)
{
  std::ifstream is(filename, std::ios::binary);
  if(!is) throw IO_error(filename + ": cannot open the file for reading");
  static const char* const ignored[] = {"vt", "vn", "vp", "g", "o", "s", "mg", "usemtl", "mtllib", "usemap",
                                        "maplib", "lod", "bevel", "c_interp", "d_interp", "shadow_obj",
                                        "trace_obj", "ctech", "stech"};
  static const char* const free_form[] = {"cstype", "deg", "bmat", "step", "curv", "curv2", "surf", "parm",
                                          "trim", "hole", "scrv", "sp", "end", "con"};
  Polygon_soup soup;
  std::string line, statement;
  std::size_t line_number = 0, statement_line = 0;
  bool continued = false;
  while(std::getline(is, line)) {
    ++line_number;
    if(line_number == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3); // UTF-8 mark
    if(!line.empty() && line.back() == '\r') line.pop_back();
    if(!continued) {
      statement.clear();
      statement_line = line_number;
    }
    continued = !line.empty() && line.back() == '\\';
    if(continued) line.back() = ' ';
    statement += line;
    if(continued && is.peek() != std::char_traits<char>::eof()) continue;
    continued = false;
    const std::size_t hash = statement.find('#');
    const std::vector<std::string_view> tokens =
      OBJ_tokens(std::string_view(statement).substr(0, hash == std::string::npos ? statement.size() : hash));
    if(tokens.empty()) continue;
    const std::string_view keyword = tokens[0];
    const std::string where = at_line(filename, statement_line);
    if(keyword == "v") {
      const std::string vertex = "vertex " + std::to_string(soup.points.size());
      if(tokens.size() < 4 || tokens.size() > 8)
        throw IO_error(where + vertex + " has " + std::to_string(tokens.size() - 1)
                       + " coordinates (expected x y z, optionally followed by w or by a colour r g b)");
      double xyz[7];
      for(std::size_t k = 1; k < tokens.size(); ++k) {
        const std::string error = parse_OBJ_coordinate(tokens[k], xyz[k - 1]);
        if(!error.empty()) throw IO_error(where + vertex + ": " + error);
      }
      soup.points.push_back({{xyz[0], xyz[1], xyz[2]}});
    } else if(keyword == "f") {
      const std::string face = "face " + std::to_string(soup.polygons.size());
      if(tokens.size() < 4)
        throw IO_error(where + face + " has " + std::to_string(tokens.size() - 1) + " vertices (a face needs at least 3)");
      std::vector<std::size_t> polygon;
      polygon.reserve(tokens.size() - 1);
      for(std::size_t k = 1; k < tokens.size(); ++k) {
        const std::string_view token = tokens[k];
        // i, i/t, i/t/n or i//n: the vertex index, then the other parts, each a whole number
        const std::size_t slash = token.find('/');
        const std::string_view index_part = token.substr(0, slash);
        bool well_formed = true;
        if(slash != std::string_view::npos) {
          const std::string_view rest = token.substr(slash + 1);
          const std::size_t slash2 = rest.find('/');
          const std::string_view t = rest.substr(0, slash2);
          long long unused;
          if(slash2 == std::string_view::npos)
            well_formed = parse_OBJ_index(t, unused) != 1;
          else
            well_formed = (t.empty() || parse_OBJ_index(t, unused) != 1)
                          && parse_OBJ_index(rest.substr(slash2 + 1), unused) != 1;
        }
        long long index = 0;
        const int status = well_formed ? parse_OBJ_index(index_part, index) : 1;
        if(status == 1)
          throw IO_error(where + face + ": '" + std::string(token)
                         + "' is not a vertex index (expected i, i/t, i/t/n or i//n, whole numbers)");
        if(status == 2)
          throw Invalid_input_error(where + face + ": vertex index " + std::string(index_part)
                                    + " overflows (it does not fit in 64 bits)");
        if(index == 0)
          throw Invalid_input_error(where + face + ": vertex index 0 does not exist (OBJ indices start at 1; "
                                    "negative ones count back from the last vertex read)");
        if(index < 0) {
          const unsigned long long back = 0ull - static_cast<unsigned long long>(index);
          if(back > soup.points.size())
            throw Invalid_input_error(where + face + ": vertex index " + std::string(index_part)
                                      + " refers before the first vertex (" + std::to_string(soup.points.size())
                                      + " vertices precede this line)");
          polygon.push_back(soup.points.size() - static_cast<std::size_t>(back));
        } else {
          if(static_cast<unsigned long long>(index) > std::numeric_limits<std::size_t>::max())
            throw Invalid_input_error(where + face + ": vertex index " + std::string(index_part) + " overflows");
          polygon.push_back(static_cast<std::size_t>(index - 1)); // forward references are checked at the end
        }
      }
      soup.polygons.push_back(std::move(polygon));
      soup.face_lines.push_back(statement_line);
    } else if(keyword == "l" || keyword == "p") {
      throw IO_error(where + "'" + std::string(keyword) + "' statements (" + (keyword == "l" ? "line" : "point")
                     + " elements) are not supported: only faces are read");
    } else if(std::find(std::begin(free_form), std::end(free_form), keyword) != std::end(free_form)) {
      throw IO_error(where + "'" + std::string(keyword) + "': free-form geometry is not supported");
    } else if(std::find(std::begin(ignored), std::end(ignored), keyword) == std::end(ignored)) {
      throw IO_error(where + "unknown statement '" + std::string(keyword) + "' (not an OBJ file?)");
    }
  }
  if(is.bad()) throw IO_error(filename + ": read error");
  return soup;
}

// Where face `f` of `soup`, read from `filename`, is: "FILE:LINE: face F" for OBJ, "FILE: face F" otherwise.
inline std::string face_location(const std::string& filename, const Polygon_soup& soup, std::size_t f)
{
  return (f < soup.face_lines.size() ? at_line(filename, soup.face_lines[f]) : filename + ": ") + "face "
         + std::to_string(f);
}

inline std::string polygon_string(const std::vector<std::size_t>& polygon)
{
  std::string s = "(";
  for(std::size_t i = 0; i < polygon.size(); ++i)
    s += (i ? ", " : "") + std::to_string(polygon[i]);
  return s + ")";
}

// The refusal of face `f` of `soup`, a polygon, when triangulation was not asked for.
inline Invalid_input_error polygon_refused(const std::string& filename, const Polygon_soup& soup, std::size_t f)
{
  return Invalid_input_error(face_location(filename, soup, f) + " has " + std::to_string(soup.polygons[f].size())
                             + " vertices; only triangle meshes are supported: triangulate the faces "
                               "(mesh_sequence_codec --triangulate; in C++, the named parameter "
                               "triangulate_faces(true))");
}

// Checks the tokens of an ASCII OFF file before CGAL's reader, which takes the number part of
// a token (`2.9` or `2x` as the index 2, `1.0abc` as 1): the counts and the vertex indices of
// the faces must be whole numbers, every other value wholly a number. The variants with a
// dimension (`nOFF`, `4OFF`) and binary OFF are left to CGAL's reader alone.
inline void check_OFF_tokens(const std::string& filename)
{
  std::ifstream is(filename, std::ios::binary);
  std::string line;
  std::size_t line_number = 0, vertices = 0, faces = 0, seen = 0;
  bool header = false, counts = false;
  auto whole = [](std::string_view t) {
    long long unused;
    return parse_OBJ_index(t, unused) == 0;
  };
  auto number = [](std::string_view t) {
    double unused;
    return parse_OBJ_coordinate(t, unused).empty();
  };
  while(std::getline(is, line)) {
    ++line_number;
    const std::size_t hash = line.find('#');
    std::vector<std::string_view> tokens =
      OBJ_tokens(std::string_view(line).substr(0, hash == std::string::npos ? line.size() : hash));
    if(tokens.empty()) continue;
    const std::string where = at_line(filename, line_number);
    if(!header) {
      const std::string_view h = tokens[0];
      if(h.size() < 3 || h.substr(h.size() - 3) != "OFF" || h.find_first_of("n4") != std::string_view::npos
         || (tokens.size() > 1 && tokens[1] == "BINARY"))
        return; // not the ASCII OFF this checks: CGAL's reader decides
      header = true;
      tokens.erase(tokens.begin());
      if(tokens.empty()) continue;
    }
    if(!counts) {
      for(std::string_view t : tokens)
        if(!whole(t)) throw IO_error(where + "'" + std::string(t) + "' is not a whole number (the counts)");
      if(tokens.size() < 2) return; // malformed: CGAL's reader reports it
      vertices = std::size_t(std::stoull(std::string(tokens[0])));
      faces = std::size_t(std::stoull(std::string(tokens[1])));
      counts = true;
      continue;
    }
    if(seen < vertices) {
      for(std::string_view t : tokens)
        if(!number(t))
          throw IO_error(where + "vertex " + std::to_string(seen) + ": '" + std::string(t) + "' is not a number");
    } else if(seen < vertices + faces) {
      const std::string face = "face " + std::to_string(seen - vertices);
      std::size_t n = 0;
      for(std::size_t k = 0; k < tokens.size(); ++k) {
        const bool index = k == 0 || k <= n; // the count, then the n vertex indices
        if(index ? !whole(tokens[k]) : !number(tokens[k]))
          throw IO_error(where + face + ": '" + std::string(tokens[k]) + "' is not "
                         + (index ? "a vertex index" : "a number"));
        if(k == 0) n = std::size_t(std::stoull(std::string(tokens[0])));
      }
    } else {
      return; // past the elements: CGAL's reader decides
    }
    ++seen;
  }
}

// Reads `filename` (OBJ by our strict reader, OFF checked by check_OFF_tokens() then read by
// CGAL's reader, PLY by CGAL's) as a polygon soup and
// checks it: at least one point and one face, indices in range, no repeated vertex in a face,
// finite coordinates. Faces may be polygons.
inline Polygon_soup read_checked_polygon_soup(const std::string& filename)
{
  const std::string ext = lower_extension(filename);
  if(!is_mesh_extension(ext))
    throw IO_error(filename + ": unsupported mesh file extension '" + ext + "' (expected .obj, .off or .ply)");
  std::error_code ec;
  if(!std::filesystem::exists(filename, ec))
    throw IO_error(filename + ": no such file");
  if(std::filesystem::is_directory(filename, ec))
    throw IO_error(filename + ": is a folder, not a mesh file");
  if(!std::ifstream(filename, std::ios::binary))
    throw IO_error(filename + ": cannot open the file for reading");

  Polygon_soup soup;
  if(ext == ".obj") {
    soup = read_OBJ_soup(filename);
  } else {
    if(ext == ".off")
      check_OFF_tokens(filename);
    typedef CGAL::Simple_cartesian<double>::Point_3 Point;
    std::vector<Point> points;
    if(!CGAL::IO::read_polygon_soup(filename, points, soup.polygons))
      throw IO_error(filename + ": cannot be read as a " + ext.substr(1)
                     + " file (syntax error, unsupported content, or no vertex or no face)");
    soup.points.reserve(points.size());
    for(const Point& p : points)
      soup.points.push_back({{p.x(), p.y(), p.z()}});
  }
  if(soup.points.empty())
    throw IO_error(filename + ": the mesh has no vertex");
  if(soup.polygons.empty())
    throw IO_error(filename + ": the mesh has no face");
  for(std::size_t i = 0; i < soup.points.size(); ++i) {
    const std::array<double, 3>& p = soup.points[i];
    if(!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw Invalid_input_error(filename + ": vertex " + std::to_string(i) + " has a non-finite coordinate");
  }
  for(std::size_t f = 0; f < soup.polygons.size(); ++f) {
    const std::vector<std::size_t>& poly = soup.polygons[f];
    if(poly.size() < 3)
      throw Invalid_input_error(face_location(filename, soup, f) + " has " + std::to_string(poly.size())
                                + " vertices (a face needs at least 3)");
    for(std::size_t i : poly)
      if(i >= soup.points.size())
        throw Invalid_input_error(face_location(filename, soup, f) + " refers to vertex " + std::to_string(i + 1)
                                  + ", the file has " + std::to_string(soup.points.size()) + " vertices");
    std::vector<std::size_t> sorted = poly;
    std::sort(sorted.begin(), sorted.end());
    if(std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      throw Invalid_input_error(face_location(filename, soup, f) + " repeats a vertex " + polygon_string(poly));
  }
  return soup;
}

// Triangulates the polygons of `soup` with CGAL::Polygon_mesh_processing::triangulate_faces(),
// vertices kept: the triangles of each polygon in turn, in the order of the polygons.
inline std::vector<Mesh_sequence::Triangle> triangulate_polygon_soup(const std::string& filename,
                                                                      const Polygon_soup& soup)
{
  typedef CGAL::Simple_cartesian<double>::Point_3 Point;
  typedef CGAL::Surface_mesh<Point> Mesh;
  std::vector<Point> points;
  points.reserve(soup.points.size());
  for(const std::array<double, 3>& p : soup.points)
    points.emplace_back(p[0], p[1], p[2]);
  if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(soup.polygons))
    throw Invalid_input_error(filename + ": the mesh is non-manifold or inconsistently oriented, so its polygons "
                                         "cannot be triangulated");
  Mesh mesh;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, soup.polygons, mesh);
  // the faces of `mesh` are the polygons, in order; each remembers its polygon through the triangulation
  Mesh::Property_map<Mesh::Face_index, std::size_t> polygon_of =
    mesh.add_property_map<Mesh::Face_index, std::size_t>("f:msc_polygon", 0).first;
  for(Mesh::Face_index f : mesh.faces())
    polygon_of[f] = std::size_t(f);
  struct Keep_polygon : CGAL::Polygon_mesh_processing::Triangulate_faces::Default_visitor<Mesh>
  {
    Mesh::Property_map<Mesh::Face_index, std::size_t>* map = nullptr;
    std::size_t current = 0;
    void before_subface_creations(Mesh::Face_index f) { current = (*map)[f]; }
    void after_subface_created(Mesh::Face_index f) { (*map)[f] = current; }
  } visitor;
  visitor.map = &polygon_of;
  if(num_vertices(mesh) != soup.points.size() || num_faces(mesh) != soup.polygons.size()
     || !CGAL::Polygon_mesh_processing::triangulate_faces(mesh, CGAL::parameters::visitor(visitor)))
    throw Invalid_input_error(filename + ": CGAL::Polygon_mesh_processing::triangulate_faces() could not triangulate "
                                         "the polygons (degenerate or strongly non-planar faces?)");
  std::vector<std::vector<Mesh_sequence::Triangle> > by_polygon(soup.polygons.size());
  for(Mesh::Face_index f : mesh.faces()) {
    Mesh_sequence::Triangle t;
    std::size_t i = 0;
    for(Mesh::Vertex_index v : vertices_around_face(mesh.halfedge(f), mesh))
      t[i++] = std::size_t(v);
    by_polygon[polygon_of[f]].push_back(t);
  }
  std::vector<Mesh_sequence::Triangle> triangles;
  for(const std::vector<Mesh_sequence::Triangle>& ts : by_polygon)
    triangles.insert(triangles.end(), ts.begin(), ts.end());
  return triangles;
}

// Reads `filename` as a triangle soup (read_checked_polygon_soup()): only triangles, unless
// `triangulate`, which triangulates the polygons (triangulate_polygon_soup()); and, if
// `check_polygon_mesh`, checks that the soup is an oriented 2-manifold (possibly with
// boundaries). Points not used by any face are kept.
inline Triangle_soup read_triangle_soup(const std::string& filename, bool check_polygon_mesh, bool triangulate = false)
{
  Polygon_soup polygons = read_checked_polygon_soup(filename);
  Triangle_soup soup;
  bool all_triangles = true;
  for(std::size_t f = 0; f < polygons.polygons.size() && all_triangles; ++f)
    if(polygons.polygons[f].size() != 3) {
      if(!triangulate)
        throw polygon_refused(filename, polygons, f);
      all_triangles = false;
    }
  if(all_triangles) {
    soup.triangles.reserve(polygons.polygons.size());
    for(const std::vector<std::size_t>& p : polygons.polygons)
      soup.triangles.push_back({{p[0], p[1], p[2]}});
  } else {
    soup.triangles = triangulate_polygon_soup(filename, polygons);
  }
  if(check_polygon_mesh && !CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(soup.triangles))
    throw Invalid_input_error(filename + ": the mesh is non-manifold or inconsistently oriented: "
                              + non_manifold_reason(soup.triangles));
  soup.points = std::move(polygons.points);
  soup.polygons = std::move(polygons.polygons);
  soup.face_lines = std::move(polygons.face_lines);
  return soup;
}

inline std::vector<double> flatten(const std::vector<std::array<double, 3> >& points)
{
  std::vector<double> xyz;
  xyz.reserve(3 * points.size());
  for(const std::array<double, 3>& p : points)
    xyz.insert(xyz.end(), p.begin(), p.end());
  return xyz;
}

// Appends to `seq` the positions of the mesh file `filename`, whose faces must be exactly the
// polygons `reference_polygons` of the reference `reference` (named in messages), from which
// `seq`'s triangles come: so a triangulated reference gives every frame the same triangles.
// Polygons other than triangles are accepted only if `triangulate` (the reference's were
// triangulated).
inline void append_frame_from_mesh_file(const std::string& filename, const std::string& reference,
                                        const std::vector<std::vector<std::size_t> >& reference_polygons,
                                        bool triangulate, Mesh_sequence& seq)
{
  const Polygon_soup soup = read_checked_polygon_soup(filename);
  if(soup.points.size() != seq.number_of_vertices())
    throw Invalid_input_error(filename + ": has " + std::to_string(soup.points.size()) + " vertices but the reference "
                              + reference + " has " + std::to_string(seq.number_of_vertices()));
  const std::vector<std::vector<std::size_t> >& ref = reference_polygons;
  const std::size_t n = std::min(ref.size(), soup.polygons.size());
  for(std::size_t f = 0; f < n; ++f) {
    if(!triangulate && soup.polygons[f].size() != 3)
      throw polygon_refused(filename, soup, f);
    if(soup.polygons[f] != ref[f])
      throw Invalid_input_error((f < soup.face_lines.size() ? at_line(filename, soup.face_lines[f]) : filename + ": ")
                                + "connectivity differs from the reference " + reference + " at face "
                                + std::to_string(f) + ": " + polygon_string(soup.polygons[f]) + " instead of "
                                + polygon_string(ref[f]) + " (0-based vertex indices)");
  }
  if(soup.polygons.size() != ref.size())
    throw Invalid_input_error(filename + ": connectivity differs from the reference " + reference + ": "
                              + std::to_string(soup.polygons.size()) + " faces instead of "
                              + std::to_string(ref.size()) + " (first differing face: "
                              + std::to_string(n) + ")");
  seq.append_frame(flatten(soup.points).data());
}

// The value of the named parameter triangulate_faces (default false).
template <typename NamedParameters>
bool triangulate_faces_parameter(const NamedParameters& np)
{
  return parameters::choose_parameter(
    parameters::get_parameter(np, Mesh_sequence_compression::internal_np::triangulate_faces), false);
}

// Natural order of file names: digit runs compare as numbers, so "frame2" < "frame10".
inline bool natural_less(const std::string& a, const std::string& b)
{
  auto digit = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; };
  std::size_t i = 0, j = 0;
  while(i < a.size() && j < b.size()) {
    if(digit(a[i]) && digit(b[j])) {
      std::size_t ie = i, je = j;
      while(ie < a.size() && digit(a[ie])) ++ie;
      while(je < b.size() && digit(b[je])) ++je;
      std::size_t is = i, js = j; // skip leading zeros, keeping one digit
      while(is + 1 < ie && a[is] == '0') ++is;
      while(js + 1 < je && b[js] == '0') ++js;
      if(ie - is != je - js)
        return ie - is < je - js;
      const int c = a.compare(is, ie - is, b, js, je - js);
      if(c != 0)
        return c < 0;
      i = ie; j = je;
    } else {
      if(a[i] != b[j])
        return static_cast<unsigned char>(a[i]) < static_cast<unsigned char>(b[j]);
      ++i; ++j;
    }
  }
  if(i == a.size() && j == b.size())
    return a < b; // equal up to leading zeros: any fixed order
  return i == a.size();
}

// The mesh files (.obj, .off, .ply; not hidden) of `folder`, in natural order of their names.
inline std::vector<std::string> mesh_files_in_folder(const std::string& folder)
{
  std::error_code ec;
  if(!std::filesystem::is_directory(folder, ec))
    throw IO_error(folder + ": not a folder");
  std::vector<std::pair<std::string, std::string> > files; // (name, path)
  std::string first_ext;
  for(std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const std::string ext = lower_extension(name);
    if(name.empty() || name[0] == '.' || !is_mesh_extension(ext) || !it->is_regular_file())
      continue;
    if(first_ext.empty())
      first_ext = ext;
    else if(ext != first_ext)
      throw IO_error(folder + ": the folder mixes " + first_ext + " and " + ext
                     + " mesh files; put the frames of one sequence, in one format, in a folder");
    files.emplace_back(name, it->path().string());
  }
  if(ec)
    throw IO_error(folder + ": cannot list the folder (" + ec.message() + ")");
  if(files.empty())
    throw IO_error(folder + ": no .obj, .off or .ply file in this folder");
  std::sort(files.begin(), files.end(),
            [](const auto& x, const auto& y) { return natural_less(x.first, y.first); });
  std::vector<std::string> paths;
  for(auto& f : files)
    paths.push_back(std::move(f.second));
  return paths;
}

// Writes `x` with the fewest digits that read back to the same double.
inline void write_double(std::ostream& os, double x)
{
#if defined(__cpp_lib_to_chars) && __cpp_lib_to_chars >= 201611L
  char buf[32];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof(buf), x);
  os.write(buf, r.ptr - buf);
#else
  os << std::setprecision(17) << x; // the stream has the classic locale (write_file_atomically)
#endif
}

inline void write_OBJ_frame(std::ostream& os, const Mesh_sequence& seq, std::size_t frame)
{
  os << "# Mesh_sequence_compression: frame " << frame << " of " << seq.number_of_frames() << ", "
     << seq.number_of_vertices() << " vertices, " << seq.number_of_triangles() << " triangles\n";
  const double* xyz = seq.frame(frame);
  for(std::size_t v = 0; v < seq.number_of_vertices(); ++v) {
    os << "v ";
    write_double(os, xyz[3 * v]);
    os << ' ';
    write_double(os, xyz[3 * v + 1]);
    os << ' ';
    write_double(os, xyz[3 * v + 2]);
    os << '\n';
  }
  for(const Mesh_sequence::Triangle& t : seq.triangles())
    os << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
}

} // namespace internal
/// \endcond

/// \ingroup PkgMeshSequenceCompressionRef
///
/// reads the reference mesh `filename` (OBJ, OFF or PLY, chosen by the extension, letter
/// case ignored) into `tm`, keeping the file's vertex and face order and repairing nothing.
///
/// OBJ files are read by the package's own strict reader: `v x y z [w]` (up to seven numbers,
/// for the common `v x y z r g b`; the first three are the position), faces `f` of indices `i`,
/// `i/t`, `i/t/n` or `i//n` (negative indices count back from the last vertex read), comments,
/// `\` line continuations and CRLF line ends; `vt`, `vn`, `vp`, `g`, `o`, `s`, `mg`, `usemtl`,
/// `mtllib` and the display attributes are ignored; points (`p`), lines (`l`), free-form
/// geometry and any other statement are refused. Every token must be a number of the right kind
/// as a whole (`10.9` or `9xyz` is no index, `1.0abc` no coordinate), and every error names the
/// file and the line, `FILE:LINE: message`. OFF and PLY files are read by
/// `CGAL::IO::read_polygon_soup()`, an ASCII OFF file after a check of its tokens (the counts
/// and vertex indices whole numbers, every other value wholly a number; `FILE:LINE` errors).
///
/// The soup is then checked: at least one vertex and one face, vertex indices in range (an
/// index 0 and one that overflows are reported as such), no face repeating a vertex, finite
/// coordinates, every face a triangle (the message names the face and its line), and the soup
/// must be a consistently oriented 2-manifold, possibly with boundaries
/// (`CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh()`). With
/// `triangulate_faces(true)`, polygons are triangulated instead of refused
/// (`CGAL::Polygon_mesh_processing::triangulate_faces()`, on the mesh the polygons make, which
/// must then be a 2-manifold); the triangles of a polygon replace it in the face order. The mesh
/// is built with `CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh()`.
///
/// Vertex order: the `i`-th vertex of the file is the `i`-th vertex added to `tm`, hence the
/// vertex of index `i` in the vertex index map of `CGAL::Surface_mesh` and of
/// `CGAL::Polyhedron_3` (tested). Isolated vertices (used by no face) are kept, in their
/// place, so that vertex indices and PC2 point indices stay aligned (they are vertices
/// without incident faces in `tm`). A non-empty `tm` is cleared first with `CGAL::clear()`,
/// which for `CGAL::Surface_mesh` also removes its added property maps: give an empty mesh when
/// `vertex_point_map` is such a map.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph`
/// \tparam NamedParameters a sequence of named parameters
/// \param filename the mesh file
/// \param tm the mesh to fill
/// \param np optional named parameters among:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
///     \cgalParamType{a model of `WritablePropertyMap` whose value type is a point type constructible from three `double`s}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{triangulate_faces}
///     \cgalParamDescription{whether polygons are triangulated (`Mesh_sequence_compression::parameters::triangulate_faces()`) instead of refused}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \throws IO_error if the file cannot be read or parsed, or has no vertex or no face.
/// \throws Invalid_input_error if the mesh is not as required (the message names the file
/// and, for example, "face N has 4 vertices", or says "non-manifold or inconsistently oriented").
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
void read_reference_mesh(const std::string& filename, TriangleMesh& tm,
                         const NamedParameters& np = parameters::default_values())
{
  const internal::Triangle_soup soup =
    internal::read_triangle_soup(filename, true, internal::triangulate_faces_parameter(np));
  if(!CGAL::is_empty(tm)) // clear() would also remove the property maps of an empty Surface_mesh
    CGAL::clear(tm);
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(soup.points, soup.triangles, tm,
                                                              CGAL::parameters::default_values(), np);
  if(num_vertices(tm) != soup.points.size() || num_faces(tm) != soup.triangles.size())
    throw Invalid_input_error(filename + ": the mesh built has " + std::to_string(num_vertices(tm)) + " vertices and "
                              + std::to_string(num_faces(tm)) + " faces instead of "
                              + std::to_string(soup.points.size()) + " and " + std::to_string(soup.triangles.size()));
}

/// \ingroup PkgMeshSequenceCompressionRef
///
/// reads the mesh file `mesh_file` (OBJ, OFF or PLY) as a one-frame sequence: its
/// triangles, and its positions (read as `double`, exactly as written in a text file) as
/// frame 0. The reading and the checks are those of `read_reference_mesh()`; isolated vertices
/// are kept.
/// \param mesh_file the mesh file
/// \param np optional named parameters among: `triangulate_faces` (a `bool`, default `false`),
/// as for `read_reference_mesh()`
/// \throws IO_error, Invalid_input_error as `read_reference_mesh()`.
template <typename NamedParameters = parameters::Default_named_parameters>
Mesh_sequence read_mesh_sequence(const std::string& mesh_file, const NamedParameters& np = parameters::default_values())
{
  internal::Triangle_soup soup = internal::read_triangle_soup(mesh_file, true, internal::triangulate_faces_parameter(np));
  Mesh_sequence seq(soup.points.size(), std::move(soup.triangles));
  seq.append_frame(internal::flatten(soup.points).data());
  return seq;
}

/// \ingroup PkgMeshSequenceCompressionRef
///
/// reads a sequence stored as a mesh file and point caches: the connectivity comes from
/// `mesh_file` (OBJ, OFF or PLY, read and checked as by `read_reference_mesh()`), and the frames
/// from the caches `pc2_files`, concatenated in the given order: a file whose extension is `.mdd`
/// (letter case ignored) is read by `read_MDD()`, any other by `read_PC2()`, so the list may
/// mix both formats. Triangulating (`triangulate_faces(true)`) keeps the vertices, so the caches
/// still match.
///
/// The positions of `mesh_file` are *not* added as a frame: the caches hold every frame,
/// frame 0 included. For the shared data, whose PC2 values are float32, frame 0 is therefore
/// the float32 rounding of the OBJ's double positions.
/// \param mesh_file the mesh file
/// \param pc2_files the point caches, in frame order
/// \param np optional named parameters among: `triangulate_faces` (a `bool`, default `false`),
/// as for `read_reference_mesh()`
/// \throws IO_error, Invalid_input_error as `read_reference_mesh()`, `read_PC2()` and `read_MDD()`;
/// Invalid_input_error if `pc2_files` is empty.
template <typename NamedParameters = parameters::Default_named_parameters>
Mesh_sequence read_mesh_sequence(const std::string& mesh_file, const std::vector<std::string>& pc2_files,
                                 const NamedParameters& np = parameters::default_values())
{
  internal::Triangle_soup soup = internal::read_triangle_soup(mesh_file, true, internal::triangulate_faces_parameter(np));
  Mesh_sequence seq(soup.points.size(), std::move(soup.triangles));
  internal::read_point_caches(pc2_files, seq);
  return seq;
}

/// \ingroup PkgMeshSequenceCompressionRef
///
/// reads a sequence stored as one mesh file (OBJ, OFF or PLY) per frame, in the given order.
/// The first file is the reference: it is read and checked as by `read_reference_mesh()`, and
/// with `triangulate_faces(true)` triangulated, once: every frame gets its triangles. Every other
/// file must have the same vertex count and exactly the same faces (the same polygons, when
/// triangulating), in the same order and with the same first vertex; the message of a mismatch
/// names the file, the line and the first differing face. Positions are read as `double`.
/// \param mesh_files the mesh files, in frame order
/// \param np optional named parameters among: `triangulate_faces` (a `bool`, default `false`),
/// as for `read_reference_mesh()`
/// \throws IO_error, Invalid_input_error as `read_reference_mesh()`; Invalid_input_error on a
/// vertex count or connectivity mismatch, or if `mesh_files` is empty.
template <typename NamedParameters = parameters::Default_named_parameters>
Mesh_sequence read_mesh_frames(const std::vector<std::string>& mesh_files,
                               const NamedParameters& np = parameters::default_values())
{
  if(mesh_files.empty())
    throw Invalid_input_error("read_mesh_frames: no mesh file given");
  const bool triangulate = internal::triangulate_faces_parameter(np);
  internal::Triangle_soup soup = internal::read_triangle_soup(mesh_files.front(), true, triangulate);
  Mesh_sequence seq(soup.points.size(), std::move(soup.triangles));
  seq.reserve_frames(mesh_files.size());
  seq.append_frame(internal::flatten(soup.points).data());
  for(std::size_t i = 1; i < mesh_files.size(); ++i)
    internal::append_frame_from_mesh_file(mesh_files[i], mesh_files.front(), soup.polygons, triangulate, seq);
  return seq;
}

/// \ingroup PkgMeshSequenceCompressionRef
///
/// reads a sequence stored as a folder of mesh files, one per frame, as `read_mesh_frames()`.
/// The frames are the `.obj`, `.off` or `.ply` files of `folder` (letter case ignored; names
/// starting with a dot skipped), all of one format, in the natural order of their names: runs
/// of digits compare as numbers, so `frame2.obj` comes before `frame10.obj`.
/// \param folder the folder
/// \param np optional named parameters among: `triangulate_faces` (a `bool`, default `false`),
/// as for `read_mesh_frames()`
/// \throws IO_error if `folder` is not a folder, holds no mesh file or mixes formats; and as
/// `read_mesh_frames()`.
template <typename NamedParameters = parameters::Default_named_parameters>
Mesh_sequence read_mesh_frames_in_folder(const std::string& folder,
                                         const NamedParameters& np = parameters::default_values())
{
  return read_mesh_frames(internal::mesh_files_in_folder(folder), np);
}

/// \ingroup PkgMeshSequenceCompressionRef
///
/// writes frame `frame` of `seq` as the OBJ file `filename`, atomically: vertices in the order
/// of `seq`, then the triangles (1-based indices). Each coordinate is written with the fewest
/// digits that read back to the same `double`, so reading the file gives the frame bit-exactly.
/// \pre `frame < seq.number_of_frames()`
/// \throws Invalid_input_error if `frame` is not a frame of `seq`.
/// \throws IO_error if the file cannot be written.
inline void write_OBJ(const std::string& filename, const Mesh_sequence& seq, std::size_t frame = 0)
{
  if(frame >= seq.number_of_frames())
    throw Invalid_input_error(filename + ": cannot write frame " + std::to_string(frame) + ", the sequence has "
                              + std::to_string(seq.number_of_frames()) + " frames");
  Mesh_sequence_compression::internal::write_file_atomically(filename, [&](std::ostream& os) { internal::write_OBJ_frame(os, seq, frame); });
}

/// \ingroup PkgMeshSequenceCompressionRef
///
/// writes every frame of `seq` as an OBJ file (see `write_OBJ()`) in `folder`, created if
/// needed, named `basename` followed by the frame index on at least four digits:
/// `basename0000.obj`, `basename0001.obj`, ... (a folder `read_mesh_frames_in_folder()` reads
/// back in order).
/// \returns the paths of the files written, in frame order.
/// \throws IO_error if the folder cannot be created or a file cannot be written.
inline std::vector<std::string> write_OBJ_frames(const std::string& folder, const std::string& basename,
                                                 const Mesh_sequence& seq)
{
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if(ec || !std::filesystem::is_directory(folder))
    throw IO_error(folder + ": cannot create the folder" + (ec ? " (" + ec.message() + ")" : std::string()));
  const std::size_t F = seq.number_of_frames();
  std::size_t width = 4;
  for(std::size_t n = 10000; n < F; n *= 10)
    ++width;
  std::vector<std::string> files;
  for(std::size_t f = 0; f < F; ++f) {
    std::string index = std::to_string(f);
    index.insert(0, width - std::min(width, index.size()), '0');
    files.push_back((std::filesystem::path(folder) / (basename + index + ".obj")).string());
    write_OBJ(files.back(), seq, f);
  }
  return files;
}

} // namespace IO
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_IO_MESH_SEQUENCE_IO_H
