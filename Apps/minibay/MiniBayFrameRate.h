// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayFrameRate.h
 * @brief The rate of frames presented: wall time between frames, averaged.
 *
 * `minibay view` reports this rate in its status line and at the end of an
 * `--events` run. The renderer's own draw time (GetLastRenderTimeInSeconds)
 * leaves out what happens between draws (the interactor's event handling,
 * the status text, the buffer swap), so it overstated the rate several
 * times over. Here each presented frame's wall-clock instant is recorded,
 * and the rate is the number of intervals over their total time, for the
 * last MaxFrames frames. A pause longer than MaxGap (the window idle, no
 * frame asked for) starts a new average: an idle second is not a slow frame.
 */
#ifndef MiniBayFrameRate_h
#define MiniBayFrameRate_h

#include <deque>

namespace minibay
{
class FrameRate
{
public:
  /// Frames averaged over.
  static constexpr std::size_t MaxFrames = 30;
  /// Seconds between two frames beyond which the average starts anew.
  static constexpr double MaxGap = 1.0;

  /// A frame was presented at `seconds` (a monotonic clock).
  void AddFrame(double seconds);
  /// Frames per second over the frames recorded; 0 before two frames.
  double GetRate() const;
  /// Forget every frame.
  void Reset() { this->Times.clear(); }

private:
  std::deque<double> Times;
};
}

#endif
