// SPDX-License-Identifier: BSD-3-Clause
// minibay::FrameRate: the status line's rate is frames presented over wall
// time, averaged over the last 30 frames; an idle pause starts anew. Frame
// instants are given, so the arithmetic is checked exactly, without timing.
#include <MiniBayFrameRate.h>

#include <cmath>
#include <iostream>

namespace
{
bool Near(double got, double want, const char* what)
{
  if (std::abs(got - want) > 1e-9 * std::max(1.0, want))
  {
    std::cerr << what << ": " << got << ", expected " << want << "\n";
    return false;
  }
  return true;
}
}

int TestMiniBayFrameRate(int, char*[])
{
  bool ok = true;
  minibay::FrameRate rate;
  ok = Near(rate.GetRate(), 0.0, "no frame") && ok;
  rate.AddFrame(10.0);
  ok = Near(rate.GetRate(), 0.0, "one frame") && ok;
  // 5.6 frames a second, as `minibay view` really drew sf.json while its
  // renderer's draw time said 23-27 fps: the rate is the presented frames'.
  for (int i = 1; i <= 10; ++i)
  {
    rate.AddFrame(10.0 + i / 5.6);
  }
  ok = Near(rate.GetRate(), 5.6, "10 intervals at 5.6 fps") && ok;
  // Only the last 30 frames count: a slow start is forgotten.
  for (int i = 1; i <= 40; ++i)
  {
    rate.AddFrame(20.0 + i * 0.05);
  }
  ok = Near(rate.GetRate(), 20.0, "the last 30 frames at 20 fps") && ok;
  // An idle window (no frame for 5 s) is no slow frame: the average restarts.
  rate.AddFrame(30.0);
  ok = Near(rate.GetRate(), 0.0, "after an idle pause") && ok;
  rate.AddFrame(30.5);
  ok = Near(rate.GetRate(), 2.0, "two frames half a second apart") && ok;
  // A clock that steps back restarts too, never a negative rate.
  rate.AddFrame(29.0);
  ok = Near(rate.GetRate(), 0.0, "a clock stepping back") && ok;
  rate.Reset();
  ok = Near(rate.GetRate(), 0.0, "reset") && ok;
  return ok ? 0 : 1;
}
