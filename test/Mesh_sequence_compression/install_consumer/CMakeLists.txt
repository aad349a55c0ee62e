# SPDX-License-Identifier: GPL-3.0-or-later
# A tiny project using the installed package through find_package, as a user's would.
cmake_minimum_required(VERSION 3.14)
project(Mesh_sequence_compression_consumer LANGUAGES CXX)
find_package(Mesh_sequence_compression 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE CGAL::Mesh_sequence_compression)
