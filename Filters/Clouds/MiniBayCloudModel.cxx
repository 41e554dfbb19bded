// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayCloudModel.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace minibay
{
bool CloudNoiseParameters::operator==(const CloudNoiseParameters& o) const
{
  return this->Octaves == o.Octaves && this->Persistence == o.Persistence &&
    this->Lacunarity == o.Lacunarity && this->Frequency == o.Frequency &&
    this->NoiseStrength == o.NoiseStrength && this->FalloffStart == o.FalloffStart &&
    this->FalloffEnd == o.FalloffEnd && this->DensityScale == o.DensityScale &&
    std::equal(this->Wind, this->Wind + 3, o.Wind) && this->WindSpeed == o.WindSpeed &&
    this->Seed == o.Seed;
}

bool CloudSphere::operator==(const CloudSphere& o) const
{
  return std::equal(this->Center, this->Center + 3, o.Center) && this->Radius == o.Radius &&
    std::equal(this->Phase, this->Phase + 3, o.Phase) &&
    std::equal(this->LonLatAlt, this->LonLatAlt + 3, o.LonLatAlt);
}

CloudModel::CloudModel(const CloudNoiseParameters& noise, std::vector<CloudSphere> clouds)
  : Noise(noise)
  , Clouds(std::move(clouds))
  , Noise3(noise.Seed)
{
}

std::string CloudModel::Validate(double voxelSize) const
{
  std::ostringstream e;
  const CloudNoiseParameters& n = this->Noise;
  if (!std::isfinite(voxelSize) || voxelSize <= 0.0)
  {
    e << "VoxelSize: " << voxelSize << " m must be positive and finite";
  }
  else if (n.Octaves < 1 || n.Octaves > 12)
  {
    e << "Octaves: " << n.Octaves << " is outside 1-12";
  }
  else if (!(n.FalloffStart < n.FalloffEnd) || !std::isfinite(n.FalloffEnd) ||
    !(n.FalloffStart >= 0.0))
  {
    e << "FalloffStart/FalloffEnd: start " << n.FalloffStart << " must be >= 0 and below end "
      << n.FalloffEnd;
  }
  else if (!std::isfinite(n.Persistence) || !std::isfinite(n.Lacunarity) ||
    !std::isfinite(n.Frequency) || !std::isfinite(n.NoiseStrength) ||
    !std::isfinite(n.DensityScale) || !std::isfinite(n.WindSpeed) ||
    !std::isfinite(n.Wind[0]) || !std::isfinite(n.Wind[1]) || !std::isfinite(n.Wind[2]))
  {
    e << "noise parameters must be finite";
  }
  else
  {
    for (size_t i = 0; i < this->Clouds.size(); ++i)
    {
      const CloudSphere& c = this->Clouds[i];
      if (!std::isfinite(c.Radius) || c.Radius <= 0.0)
      {
        e << "Radius: " << c.Radius << " m (cloud " << i << ") must be positive and finite";
        break;
      }
      if (!std::isfinite(c.Center[0]) || !std::isfinite(c.Center[1]) ||
        !std::isfinite(c.Center[2]))
      {
        e << "Center: cloud " << i << " is not a finite position";
        break;
      }
    }
  }
  return e.str();
}

void CloudModel::WindOffset(double t, double offset[3]) const
{
  const double* w = this->Noise.Wind;
  const double len = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  for (int a = 0; a < 3; ++a)
  {
    offset[a] = len > 0.0 ? w[a] / len * this->Noise.WindSpeed * t : 0.0;
  }
}

bool CloudModel::WholeExtent(double voxelSize, int extent[6]) const
{
  if (this->Clouds.empty())
  {
    for (int a = 0; a < 3; ++a)
    {
      extent[2 * a] = 0;
      extent[2 * a + 1] = -1;
    }
    return true;
  }
  double lo[3] = { HUGE_VAL, HUGE_VAL, HUGE_VAL }, hi[3] = { -HUGE_VAL, -HUGE_VAL, -HUGE_VAL };
  for (const CloudSphere& c : this->Clouds)
  {
    const double r1 = this->Noise.FalloffEnd * c.Radius;
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], std::floor((c.Center[a] - r1) / voxelSize));
      hi[a] = std::max(hi[a], std::ceil((c.Center[a] + r1) / voxelSize));
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    if (!(lo[a] > -1e9 && hi[a] < 1e9))
    {
      return false;
    }
    extent[2 * a] = static_cast<int>(lo[a]);
    extent[2 * a + 1] = static_cast<int>(hi[a]);
  }
  return true;
}

void CloudModel::Bake(
  double t, double voxelSize, const int extent[6], float* out, int threads) const
{
  const long long nx = extent[1] - extent[0] + 1, ny = extent[3] - extent[2] + 1;
  const long long nz = extent[5] - extent[4] + 1;
  if (nx <= 0 || ny <= 0 || nz <= 0)
  {
    return;
  }
  double wind[3];
  this->WindOffset(t, wind);
  const long long rows = ny * nz;
  const double h = voxelSize;

  auto bakeRows = [&](const tbb::blocked_range<long long>& range) {
    std::vector<double> acc(static_cast<size_t>(nx));
    for (long long r = range.begin(); r != range.end(); ++r)
    {
      const int j = extent[2] + static_cast<int>(r % ny);
      const int k = extent[4] + static_cast<int>(r / ny);
      const double y = j * h, z = k * h;
      float* row = out + r * nx;
      bool any = false;
      for (const CloudSphere& c : this->Clouds)
      {
        const double r1 = this->Noise.FalloffEnd * c.Radius;
        const double dy = y - c.Center[1], dz = z - c.Center[2];
        const double rest = r1 * r1 * (1.0 + 1e-9) - (dy * dy + dz * dz);
        if (rest <= 0.0)
        {
          continue; // the row misses this cloud's falloff sphere
        }
        // Voxels whose x lies within the chord, one voxel of margin each side:
        // Contribution() itself decides the boundary, exactly as the naive loop.
        const double half = std::sqrt(rest);
        const double i0 = std::floor((c.Center[0] - half) / h) - 1.0;
        const double i1 = std::ceil((c.Center[0] + half) / h) + 1.0;
        const long long a = std::max<long long>(0, static_cast<long long>(i0) - extent[0]);
        const long long b = std::min<long long>(nx - 1, static_cast<long long>(i1) - extent[0]);
        if (a > b)
        {
          continue;
        }
        if (!any)
        {
          std::fill(acc.begin(), acc.end(), 0.0);
          any = true;
        }
        for (long long i = a; i <= b; ++i)
        {
          acc[i] += this->Contribution(c, (extent[0] + i) * h, y, z, wind);
        }
      }
      if (!any)
      {
        std::fill(row, row + nx, 0.0f);
        continue;
      }
      for (long long i = 0; i < nx; ++i)
      {
        row[i] = static_cast<float>(acc[i] < 1.0 ? acc[i] : 1.0);
      }
    }
  };

  const tbb::blocked_range<long long> all(0, rows, 4);
  if (threads == 1)
  {
    bakeRows(all);
  }
  else if (threads > 1)
  {
    tbb::task_arena arena(threads);
    arena.execute([&] { tbb::parallel_for(all, bakeRows); });
  }
  else
  {
    tbb::parallel_for(all, bakeRows);
  }
}

void CloudModel::BakeNaive(double t, double voxelSize, const int extent[6], float* out) const
{
  double wind[3];
  this->WindOffset(t, wind);
  const double h = voxelSize;
  size_t n = 0;
  for (int k = extent[4]; k <= extent[5]; ++k)
  {
    for (int j = extent[2]; j <= extent[3]; ++j)
    {
      for (int i = extent[0]; i <= extent[1]; ++i)
      {
        out[n++] = static_cast<float>(this->Density(i * h, j * h, k * h, wind));
      }
    }
  }
}
}
