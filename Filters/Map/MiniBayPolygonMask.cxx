// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayPolygonMask.h"

#include <algorithm>
#include <cmath>

namespace minibay
{
void PolygonMask::AddRing(const std::vector<double>& xy, int group)
{
  const size_t n = xy.size() / 2;
  if (n < 3)
  {
    return;
  }
  for (size_t i = 0; i < n; ++i)
  {
    const size_t j = (i + 1) % n;
    this->Edges.push_back(
      { xy[2 * i], xy[2 * i + 1], xy[2 * j], xy[2 * j + 1], std::min(std::max(group, 0), MaxGroups - 1) });
  }
  this->Groups = std::max(this->Groups, std::min(group, MaxGroups - 1) + 1);
}

void PolygonMask::Build(double bandHeight)
{
  this->Bands.clear();
  if (this->Edges.empty())
  {
    return;
  }
  double ymin = this->Edges[0].Y0, ymax = ymin;
  for (const Edge& e : this->Edges)
  {
    ymin = std::min({ ymin, e.Y0, e.Y1 });
    ymax = std::max({ ymax, e.Y0, e.Y1 });
  }
  this->YMin = ymin;
  this->BandHeight = bandHeight > 0.0 ? bandHeight : 1.0;
  const size_t bands = static_cast<size_t>(std::floor((ymax - ymin) / this->BandHeight)) + 1;
  this->Bands.assign(bands, {});
  for (size_t k = 0; k < this->Edges.size(); ++k)
  {
    const Edge& e = this->Edges[k];
    if (e.Y0 == e.Y1)
    {
      continue; // horizontal edges never cross a horizontal ray
    }
    const size_t b0 = static_cast<size_t>(std::floor((std::min(e.Y0, e.Y1) - ymin) / this->BandHeight));
    const size_t b1 = static_cast<size_t>(std::floor((std::max(e.Y0, e.Y1) - ymin) / this->BandHeight));
    for (size_t b = b0; b <= b1 && b < bands; ++b)
    {
      this->Bands[b].push_back(k);
    }
  }
}

bool PolygonMask::Inside(double x, double y, int* group) const
{
  if (this->Bands.empty() || y < this->YMin)
  {
    return false;
  }
  const size_t b = static_cast<size_t>(std::floor((y - this->YMin) / this->BandHeight));
  if (b >= this->Bands.size())
  {
    return false;
  }
  // Crossings of the ray toward +x, per group (few groups: a small vector).
  unsigned char parity[MaxGroups] = {};
  for (size_t k : this->Bands[b])
  {
    const Edge& e = this->Edges[k];
    if ((e.Y0 > y) != (e.Y1 > y) && x < (e.X1 - e.X0) * (y - e.Y0) / (e.Y1 - e.Y0) + e.X0)
    {
      parity[static_cast<size_t>(e.Group)] ^= 1;
    }
  }
  for (int g = this->Groups - 1; g >= 0; --g)
  {
    if (parity[static_cast<size_t>(g)])
    {
      if (group)
      {
        *group = g;
      }
      return true;
    }
  }
  return false;
}
}
