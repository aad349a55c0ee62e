# SPDX-License-Identifier: GPL-3.0-or-later
# The golden streams: one per variant of the format, encoded from the shipped sample (level 2:
# 162 vertices, 320 triangles; 10 frames) by mesh_sequence_codec encode with the arguments below.
# Included by make_golden_streams.cmake (which writes them) and by the cli_golden test (which
# decodes them and encodes them again). Every name <N> is golden/<N>.msc; its expected format
# version is msc_golden_version_<N>.
set(msc_golden_sample_level 2)
set(msc_golden_sample_frames 10)
set(msc_golden_names v2_paper_scheme v3_input_axes v4_default v5_kg_target lossless no_connectivity v6_pc2_timing
    v6_mdd_times)
set(msc_golden_args_v2_paper_scheme --bpvf 12 --clusters 2 --paper-scheme)
set(msc_golden_args_v3_input_axes --bpvf 12 --clusters 2 --input-axes)
set(msc_golden_args_v4_default --bpvf 12 --clusters 2)
set(msc_golden_args_v5_kg_target --kg 1 --clusters 2)
set(msc_golden_args_lossless --lossless --clusters 2)
set(msc_golden_args_no_connectivity --bpvf 12 --clusters 2 --no-connectivity)
set(msc_golden_args_v6_pc2_timing --bpvf 12 --clusters 2)
set(msc_golden_args_v6_mdd_times --bpvf 12 --clusters 2)
set(msc_golden_version_v2_paper_scheme 2)
set(msc_golden_version_v3_input_axes 3)
set(msc_golden_version_v4_default 4)
set(msc_golden_version_v5_kg_target 5)
set(msc_golden_version_lossless 2)
set(msc_golden_version_no_connectivity 4)
set(msc_golden_version_v6_pc2_timing 6)
set(msc_golden_version_v6_mdd_times 6)
# The input of each stream, in the sample's folder: creature.pc2 unless given here. The v6
# streams have a frame timing (the frame_timing section): timed_24fps.mdd holds the times k/24
# (MDD frame times, form 2), timed.pc2 the same timing as a PC2 at 30 fps (start frame 0, sample
# rate 1.25, form 1); msc_golden_make_inputs() makes them from creature.pc2 with the tool's convert.
set(msc_golden_input_v6_pc2_timing timed.pc2)
set(msc_golden_input_v6_mdd_times timed_24fps.mdd)
function(msc_golden_make_inputs tool sample_dir)
  set(sample_mesh "${sample_dir}/creature.obj")
  foreach(conversion "creature.pc2 timed_24fps.mdd --fps 24" "timed_24fps.mdd timed.pc2")
    separate_arguments(args UNIX_COMMAND "${conversion}")
    list(GET args 0 from)
    list(GET args 1 to)
    list(REMOVE_AT args 0 1)
    execute_process(COMMAND "${tool}" convert --mesh "${sample_mesh}" --frames "${sample_dir}/${from}"
                            -o "${sample_dir}/${to}" ${args} --quiet RESULT_VARIABLE rc ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "making the golden input ${to} failed (${rc}): ${err}")
    endif()
  endforeach()
endfunction()
# Streams kept from an older encoder or format (with their digest and expected version): only
# decoded, never encoded again, nor written by make_golden_streams.cmake (which keeps their
# digests). *_fixed_reference_bits: the encoder before frame 0's precision was chosen by rate
# (12 bits; same format).
set(msc_golden_decode_only_names v4_default_fixed_reference_bits v5_kg_target_fixed_reference_bits)
set(msc_golden_version_v4_default_fixed_reference_bits 4)
set(msc_golden_version_v5_kg_target_fixed_reference_bits 5)
# the file of digests: one line "<SHA-256 of the decoded PC2>  <name>.msc" per stream
set(msc_golden_digest_file decoded_sha256.txt)
