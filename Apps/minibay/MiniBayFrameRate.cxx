// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayFrameRate.h"

namespace minibay
{
void FrameRate::AddFrame(double seconds)
{
  if (!this->Times.empty() &&
    (seconds < this->Times.back() || seconds - this->Times.back() > MaxGap))
  {
    this->Times.clear();
  }
  this->Times.push_back(seconds);
  while (this->Times.size() > MaxFrames)
  {
    this->Times.pop_front();
  }
}

double FrameRate::GetRate() const
{
  if (this->Times.size() < 2)
  {
    return 0.0;
  }
  const double span = this->Times.back() - this->Times.front();
  return span > 0.0 ? static_cast<double>(this->Times.size() - 1) / span : 0.0;
}
}
