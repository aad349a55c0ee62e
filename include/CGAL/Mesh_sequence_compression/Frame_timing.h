// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// When each frame of a sequence is shown, as point caches store it: a PC2 start frame and
// sample rate (in frame numbers), or an MDD time per frame (in seconds). Kept in a stream
// (section frame_timing, format version 6) when it is not the default, so that decoding gives
// the cache's timing back; the conversions between the two kinds need a frame rate.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_FRAME_TIMING_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_FRAME_TIMING_H

#include <CGAL/Mesh_sequence_compression/exceptions.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {

/// \ingroup PkgMeshSequenceCompressionRef
///
/// The timing of the frames of a sequence, in one of the two forms point caches store:
/// - a start frame and a sample rate (PC2): frame `k` is at frame number
///   `start_frame() + k * sample_rate()`;
/// - a time per frame (MDD): frame `k` is at `frame_times()[k]`, usually seconds.
///
/// The default, `Frame_timing()`, is frame `k` at frame number `k` (start frame 0, sample rate 1),
/// what PC2 files usually say; at `default_frames_per_second` that is the time `k / 30`, what
/// `IO::write_MDD()` writes by default. A stream keeps a timing that is not the default
/// (`Mesh_sequence_encoder`'s named parameter `frame_timing`) and `Mesh_sequence_decoder::frame_timing()`
/// gives it back, values bit for bit (float32, as the caches store them).
///
/// Converting between the forms needs a frame rate `fps` (frames per second):
/// `times_in_seconds()` gives the time of frame `k` as `(start_frame() + k * sample_rate()) / fps`,
/// and `start_frame_and_sample_rate()` fits a start frame and a sample rate to evenly spaced times.
class Frame_timing
{
public:
  /// the frame rate at which the default timing (frame `k` at frame number `k`) is at the times
  /// `k / 30`: that of `IO::write_MDD()` and of the command-line tool's `--fps` by default.
  static constexpr double default_frames_per_second = 30.0;

  /// creates the default timing: start frame 0, sample rate 1.
  Frame_timing() = default;

  /// creates the timing of a PC2 cache: frame `k` at frame number `start_frame + k * sample_rate`.
  /// \throws Invalid_input_error if `start_frame` or `sample_rate` is not finite.
  Frame_timing(float start_frame, float sample_rate) : start_(start_frame), rate_(sample_rate)
  {
    if(!std::isfinite(start_frame) || !std::isfinite(sample_rate))
      throw Invalid_input_error("Frame_timing: the start frame and the sample rate must be finite");
  }

  /// creates the timing of an MDD cache: frame `k` at time `frame_times[k]`, one value per frame.
  /// \throws Invalid_input_error if `frame_times` is empty or holds a value that is not finite.
  explicit Frame_timing(std::vector<float> frame_times) : times_(std::move(frame_times))
  {
    if(times_.empty()) throw Invalid_input_error("Frame_timing: no frame time given");
    for(std::size_t k = 0; k < times_.size(); ++k)
      if(!std::isfinite(times_[k]))
        throw Invalid_input_error("Frame_timing: the time of frame " + std::to_string(k) + " is not finite");
  }

  /// returns `true` if the timing is a time per frame (MDD), `false` if a start frame and a sample rate (PC2).
  bool has_frame_times() const { return !times_.empty(); }
  /// returns the start frame (0 when `has_frame_times()`).
  float start_frame() const { return start_; }
  /// returns the sample rate, in frames between two samples (1 when `has_frame_times()`).
  float sample_rate() const { return rate_; }
  /// returns the time of each frame (empty unless `has_frame_times()`).
  const std::vector<float>& frame_times() const { return times_; }

  /// returns `true` if the timing is the default: start frame 0 and sample rate 1, or times equal
  /// to `float(k / default_frames_per_second)` for every frame `k` (what that default gives as times).
  /// A stream holds no timing then, and its decoder returns `Frame_timing()`.
  bool is_default() const
  {
    if(!has_frame_times()) return start_ == 0.f && rate_ == 1.f;
    for(std::size_t k = 0; k < times_.size(); ++k)
      if(times_[k] != static_cast<float>(double(k) / default_frames_per_second)) return false;
    return true;
  }

  /// returns the timing of the frames `first` to `last - 1` alone (their first frame is frame
  /// `first`): the start frame moved by `first` samples, or those frames' times.
  /// \throws Invalid_input_error if the timing has frame times and `[first, last)` is not a
  /// non-empty range of them.
  Frame_timing frames(std::size_t first, std::size_t last) const
  {
    if(has_frame_times()) {
      if(!(first < last && last <= times_.size()))
        throw Invalid_input_error("Frame_timing::frames: frames " + std::to_string(first) + " to " + std::to_string(last)
                                  + " (excluded) are not within the " + std::to_string(times_.size()) + " frame times");
      return Frame_timing(std::vector<float>(times_.begin() + std::ptrdiff_t(first), times_.begin() + std::ptrdiff_t(last)));
    }
    return Frame_timing(static_cast<float>(double(start_) + double(first) * double(rate_)), rate_);
  }

  /// returns the times of `number_of_frames` frames, as MDD stores them: the frame times
  /// themselves, or `(start_frame() + k * sample_rate()) / frames_per_second` rounded to float.
  /// \throws Invalid_input_error if `frames_per_second` is not finite and positive, or if the
  /// timing holds frame times for another number of frames.
  std::vector<float> times_in_seconds(std::size_t number_of_frames, double frames_per_second) const
  {
    check_frames_per_second(frames_per_second);
    if(has_frame_times()) {
      if(times_.size() != number_of_frames)
        throw Invalid_input_error("Frame_timing: " + std::to_string(times_.size()) + " frame times for "
                                  + std::to_string(number_of_frames) + " frames");
      return times_;
    }
    std::vector<float> t(number_of_frames);
    for(std::size_t k = 0; k < number_of_frames; ++k)
      t[k] = static_cast<float>((double(start_) + double(k) * double(rate_)) / frames_per_second);
    return t;
  }

  /// returns the start frame and the sample rate of the timing, as PC2 stores them: its own, or,
  /// for frame times, those that give back every time to within a hundredth of the spacing
  /// between two frames at `frames_per_second` (the times themselves when that is exact, which
  /// it is for times that `times_in_seconds()` made).
  /// \throws Invalid_input_error if `frames_per_second` is not finite and positive, or if the
  /// frame times are not evenly spaced (the message names the first frame off).
  std::pair<float, float> start_frame_and_sample_rate(double frames_per_second) const
  {
    check_frames_per_second(frames_per_second);
    if(!has_frame_times()) return {start_, rate_};
    const std::size_t F = times_.size();
    const double fps = frames_per_second;
    const double spacing = F > 1 ? (double(times_[F - 1]) - double(times_[0])) / double(F - 1) : 0.0;
    // the fit rounded to float, and its neighbours: the one that gives the times back best
    const float s0 = static_cast<float>(double(times_[0]) * fps), r0 = static_cast<float>(F > 1 ? spacing * fps : 1.0);
    const float inf = std::numeric_limits<float>::infinity();
    std::pair<float, float> best(s0, r0);
    double best_error = std::numeric_limits<double>::infinity();
    std::size_t best_worst_frame = 0;
    for(float s : {s0, std::nextafter(s0, -inf), std::nextafter(s0, inf)})
      for(float r : {r0, std::nextafter(r0, -inf), std::nextafter(r0, inf)}) {
        double error = 0;
        std::size_t worst = 0;
        for(std::size_t k = 0; k < F; ++k) {
          const float t = static_cast<float>((double(s) + double(k) * double(r)) / fps);
          const double e = std::abs(double(t) - double(times_[k]));
          if(e > error) { error = e; worst = k; }
        }
        if(error < best_error) { best_error = error; best = {s, r}; best_worst_frame = worst; }
      }
    if(best_error > 0.01 * std::abs(spacing) || !std::isfinite(best.first) || !std::isfinite(best.second)) {
      std::ostringstream os;
      os.imbue(std::locale::classic());
      os.precision(9);
      os << "Frame_timing: the frame times are not evenly spaced (frame " << best_worst_frame << " at "
         << times_[best_worst_frame] << ", the even spacing of frames 0 to " << F - 1 << " puts it at "
         << double(times_[0]) + double(best_worst_frame) * spacing
         << "): a start frame and a sample rate (PC2) cannot hold them";
      throw Invalid_input_error(os.str());
    }
    return best;
  }

  /// returns `true` if `a` and `b` are of the same form with the same values (bit for bit).
  friend bool operator==(const Frame_timing& a, const Frame_timing& b)
  {
    return a.start_ == b.start_ && a.rate_ == b.rate_ && a.times_ == b.times_;
  }
  /// returns `!(a == b)`.
  friend bool operator!=(const Frame_timing& a, const Frame_timing& b) { return !(a == b); }

private:
  static void check_frames_per_second(double fps)
  {
    if(!std::isfinite(fps) || !(fps > 0))
      throw Invalid_input_error("Frame_timing: the frame rate must be finite and positive, got " + std::to_string(fps));
  }

  float start_ = 0.f, rate_ = 1.f;
  std::vector<float> times_;
};

} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_FRAME_TIMING_H
