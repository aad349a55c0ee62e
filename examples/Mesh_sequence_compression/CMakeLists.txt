# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.14)
project(Mesh_sequence_compression_Examples LANGUAGES CXX)

find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3.2 REQUIRED)

function(msc_add_example name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::Mesh_sequence_compression ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endfunction()

# The command-line tool; one header per sub-command under mesh_sequence_codec/.
msc_add_example(mesh_sequence_codec CLI11::CLI11 nlohmann_json::nlohmann_json)
# Writes the shipped sample: an articulated, animated shape.
msc_add_example(make_sample_sequence)
# Loads a mesh and writes the diffusion distance from a vertex as per-vertex colours (PLY).
msc_add_example(diffusion_distance_example)
# Encoding and decoding: Surface_mesh frames; Polyhedron_3 with another kernel and a caller's segmentation.
msc_add_example(encode_decode_surface_mesh)
msc_add_example(encode_decode_polyhedron)
