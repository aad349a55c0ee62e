# SPDX-License-Identifier: GPL-3.0-or-later
# Mesh_sequence_compression: header-only CGAL-style package.
cmake_minimum_required(VERSION 3.14)
# The version is written once, in version.h.
file(STRINGS include/CGAL/Mesh_sequence_compression/version.h MSC_VERSION_LINE
     REGEX "^#define CGAL_MESH_SEQUENCE_COMPRESSION_VERSION \"[0-9]+\\.[0-9]+\\.[0-9]+\"")
string(REGEX MATCH "[0-9]+\\.[0-9]+\\.[0-9]+" MSC_VERSION "${MSC_VERSION_LINE}")
project(Mesh_sequence_compression VERSION ${MSC_VERSION} LANGUAGES CXX)

option(MSC_BUILD_EXAMPLES   "Build the examples and the mesh_sequence_codec tool" ON)
option(MSC_BUILD_TESTS      "Build the test suite (CTest)" ON)
option(MSC_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(MSC_BUILD_PYTHON     "Build the Python module (when Python 3 and pybind11 are found)" ON)
option(MSC_SANITIZE "Build everything (tests, examples, benchmarks) with ASan and UBSan" OFF)
option(MSC_FUZZ "Build the decoder fuzzer (libFuzzer; needs clang++)" OFF)
if(MSC_SANITIZE)
  # Any undefined behaviour aborts the test that hit it, so CTest reports it as a failure.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
set(MSC_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder of real animated meshes used by optional tests and benchmarks (overridden at run time by MESH_SEQUENCE_DATA_DIR)")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# CTest before CGAL, as CGAL's macros look at BUILD_TESTING.
include(CTest)

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
include(CGAL_Eigen3_support)
find_package(Spectra 1.0 CONFIG REQUIRED)
find_package(Threads REQUIRED)

add_library(Mesh_sequence_compression INTERFACE)
add_library(CGAL::Mesh_sequence_compression ALIAS Mesh_sequence_compression)
target_include_directories(Mesh_sequence_compression INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(Mesh_sequence_compression INTERFACE
  CGAL::CGAL CGAL::Eigen3_support Spectra::Spectra Threads::Threads)
target_compile_features(Mesh_sequence_compression INTERFACE cxx_std_17)
# The codec is bit-exact whatever its consumer's flags: no product of its prediction and
# reconstruction paths can be fused into a multiply-add (internal/support/rounded_arithmetic.h;
# the test decoder_under_consumer_flags builds the decoder with GCC and Clang at -O0 and at
# -O3 -ffp-contract=fast -march=native), so the target imposes no option on its consumers.
# The package's own programs are built without contraction all the same: the encoder's other
# floating-point decisions (segmentation, rate control) then round alike on every machine, which
# keeps the golden streams' re-encoding check (test/.../golden/README.md) meaningful.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  add_compile_options($<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off>)
endif()

# ---------------------------------------------------------------- install
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(MSC_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/Mesh_sequence_compression")
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS Mesh_sequence_compression EXPORT Mesh_sequence_compression_targets)
install(EXPORT Mesh_sequence_compression_targets NAMESPACE CGAL::
        FILE Mesh_sequence_compressionTargets.cmake DESTINATION ${MSC_CMAKE_DIR})
configure_package_config_file(cmake/Mesh_sequence_compressionConfig.cmake.in
  "${PROJECT_BINARY_DIR}/Mesh_sequence_compressionConfig.cmake"
  INSTALL_DESTINATION ${MSC_CMAKE_DIR})
write_basic_package_version_file("${PROJECT_BINARY_DIR}/Mesh_sequence_compressionConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES "${PROJECT_BINARY_DIR}/Mesh_sequence_compressionConfig.cmake"
              "${PROJECT_BINARY_DIR}/Mesh_sequence_compressionConfigVersion.cmake"
        DESTINATION ${MSC_CMAKE_DIR})

# ---------------------------------------------------------------- sub-projects
if(MSC_BUILD_EXAMPLES)
  add_subdirectory(examples/Mesh_sequence_compression)
endif()
if(MSC_BUILD_TESTS AND BUILD_TESTING)
  add_subdirectory(test/Mesh_sequence_compression)
  add_subdirectory(doc/Mesh_sequence_compression)
endif()
if(MSC_BUILD_BENCHMARKS)
  add_subdirectory(benchmark/Mesh_sequence_compression)
endif()
if(MSC_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(MSC_FUZZ)
  add_subdirectory(test/Mesh_sequence_compression/fuzz)
endif()
