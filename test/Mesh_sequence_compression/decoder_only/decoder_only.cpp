// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A decoder-only program: it includes the decoder and nothing else of the package. The test
// decoder_needs_no_encoder lists the headers this file pulls in (the compiler's dependency
// output) and fails if any belongs to the encoder side (segmentation, spectral analysis,
// Spectra, the encoder stage, the Reeb graph, the heat kernel).

#include <CGAL/Mesh_sequence_decoder.h>

#include <cstddef>
#include <vector>

std::size_t decoded_frames(const std::vector<std::uint8_t>& stream)
{
  return CGAL::Mesh_sequence_decoder(stream).number_of_frames();
}
