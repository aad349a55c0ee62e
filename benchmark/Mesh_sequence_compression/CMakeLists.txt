# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.14)
project(Mesh_sequence_compression_Benchmarks LANGUAGES CXX)

function(msc_add_benchmark name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::Mesh_sequence_compression ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                             ${PROJECT_SOURCE_DIR}/../../examples/Mesh_sequence_compression)
  target_compile_definitions(${name} PRIVATE MSC_DATA_DIR="${MSC_DATA_DIR}")
endfunction()
msc_add_benchmark(benchmark_static_mesh_coder)
msc_add_benchmark(benchmark_diffusion_distance)
msc_add_benchmark(benchmark_segmentation)
