# SPDX-License-Identifier: GPL-3.0-or-later
# The examples, built by the top-level project or on their own against an installed package:
#   cmake -S examples/Mesh_sequence_compression -B build/examples -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.14)
project(Mesh_sequence_compression_Examples LANGUAGES CXX)

if(NOT TARGET CGAL::Mesh_sequence_compression)
  # CGAL, Eigen and Spectra come through the package's configuration file.
  find_package(Mesh_sequence_compression 0.1 REQUIRED)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
endif()

function(msc_add_example name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::Mesh_sequence_compression ${ARGN})
endfunction()

# Writes the shipped sample: an articulated, animated shape (sample_sequence.h, also used by
# the tests and benchmarks).
msc_add_example(make_sample_sequence)
# Loads a mesh and writes the diffusion distance from a vertex as per-vertex colours (PLY).
msc_add_example(diffusion_distance_example)
# Segments the sample (or a given sequence) into clusters of similar motion.
msc_add_example(segmentation_example)
# Encoding and decoding: Surface_mesh frames; Polyhedron_3 with another kernel and a caller's segmentation.
msc_add_example(encode_decode_surface_mesh)
msc_add_example(encode_decode_polyhedron)

# The command-line tool (needs CLI11 and nlohmann_json).
add_subdirectory(mesh_sequence_codec)
