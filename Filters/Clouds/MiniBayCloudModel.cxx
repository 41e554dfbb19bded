// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayCloudModel.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <utility>
#include <vector>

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

namespace
{
/**
 * The lattice box (global indices, one voxel of margin each side) of a
 * cloud's falloff sphere clipped to `extent`, in `box`; false when they do
 * not meet.
 */
bool ClippedBox(
  const CloudSphere& c, double falloffEnd, double h, const int extent[6], long long box[6])
{
  const double r1 = falloffEnd * c.Radius * (1.0 + 1e-9);
  for (int a = 0; a < 3; ++a)
  {
    const double lo = std::max(std::floor((c.Center[a] - r1) / h) - 1.0, double(extent[2 * a]));
    const double hi =
      std::min(std::ceil((c.Center[a] + r1) / h) + 1.0, double(extent[2 * a + 1]));
    if (!(lo <= hi))
    {
      return false;
    }
    box[2 * a] = static_cast<long long>(lo);
    box[2 * a + 1] = static_cast<long long>(hi);
  }
  return true;
}

/**
 * The clouds that meet the extent, binned by rows: the (j, k) rows are cut
 * into at most 64 x 64 cells, and each cell lists, in cloud order, the
 * clouds whose box meets it. Cells coarsen until the lists hold at most 16
 * entries per cloud (or 2^20), so the index stays small for any field.
 */
struct RowIndex
{
  long long Y0 = 0, Z0 = 0, By = 1, Bz = 1, Cy = 1;
  std::vector<std::size_t> Start; ///< per cell, into Clouds; one more at the end
  std::vector<std::uint32_t> Clouds;

  RowIndex(const std::vector<CloudSphere>& clouds, double falloffEnd, double h,
    const int extent[6])
  {
    const long long ny = extent[3] - extent[2] + 1, nz = extent[5] - extent[4] + 1;
    this->Y0 = extent[2];
    this->Z0 = extent[4];
    std::vector<std::uint32_t> kept;
    std::vector<long long> rows; // j0, j1, k0, k1 per kept cloud
    for (std::size_t i = 0; i < clouds.size(); ++i)
    {
      long long box[6];
      if (ClippedBox(clouds[i], falloffEnd, h, extent, box))
      {
        kept.push_back(static_cast<std::uint32_t>(i));
        rows.insert(rows.end(), { box[2], box[3], box[4], box[5] });
      }
    }
    const std::size_t most = std::max<std::size_t>(16 * kept.size(), std::size_t(1) << 20);
    long long cy = std::min<long long>(ny, 64), cz = std::min<long long>(nz, 64);
    for (;;)
    {
      this->By = (ny + cy - 1) / cy;
      this->Bz = (nz + cz - 1) / cz;
      std::size_t entries = 0;
      for (std::size_t c = 0; c < kept.size(); ++c)
      {
        const long long* r = &rows[4 * c];
        entries += static_cast<std::size_t>(((r[1] - this->Y0) / this->By - (r[0] - this->Y0) / this->By + 1) *
          ((r[3] - this->Z0) / this->Bz - (r[2] - this->Z0) / this->Bz + 1));
      }
      if (entries <= most || (cy == 1 && cz == 1))
      {
        break;
      }
      cy = (cy + 1) / 2;
      cz = (cz + 1) / 2;
    }
    this->Cy = (ny + this->By - 1) / this->By;
    const long long cells = this->Cy * ((nz + this->Bz - 1) / this->Bz);
    std::vector<std::size_t> count(static_cast<std::size_t>(cells) + 1, 0);
    auto forCells = [&](std::size_t c, auto&& f) {
      const long long* r = &rows[4 * c];
      for (long long b = (r[2] - this->Z0) / this->Bz; b <= (r[3] - this->Z0) / this->Bz; ++b)
      {
        for (long long a = (r[0] - this->Y0) / this->By; a <= (r[1] - this->Y0) / this->By; ++a)
        {
          f(static_cast<std::size_t>(b * this->Cy + a));
        }
      }
    };
    for (std::size_t c = 0; c < kept.size(); ++c)
    {
      forCells(c, [&](std::size_t cell) { ++count[cell + 1]; });
    }
    for (std::size_t cell = 0; cell < static_cast<std::size_t>(cells); ++cell)
    {
      count[cell + 1] += count[cell];
    }
    this->Start = count;
    this->Clouds.resize(count.back());
    for (std::size_t c = 0; c < kept.size(); ++c)
    {
      forCells(c, [&](std::size_t cell) { this->Clouds[count[cell]++] = kept[c]; });
    }
  }

  /// The clouds that may meet row (j, k): [begin, end) into Clouds.
  std::pair<std::size_t, std::size_t> Row(int j, int k) const
  {
    const std::size_t cell =
      static_cast<std::size_t>((k - this->Z0) / this->Bz * this->Cy + (j - this->Y0) / this->By);
    return { this->Start[cell], this->Start[cell + 1] };
  }
};
}

double CloudModel::Work(double voxelSize, const int extent[6]) const
{
  double work = 0.0;
  for (const CloudSphere& c : this->Clouds)
  {
    long long box[6];
    if (ClippedBox(c, this->Noise.FalloffEnd, voxelSize, extent, box))
    {
      work += double(box[1] - box[0] + 1) * double(box[3] - box[2] + 1) * double(box[5] - box[4] + 1);
    }
  }
  return work;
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
  // Only the clouds near a row are visited: a field of many small clouds
  // costs its clouds' voxels, not rows x clouds.
  const RowIndex index(this->Clouds, this->Noise.FalloffEnd, h, extent);

  auto bakeRows = [&](const tbb::blocked_range<long long>& range) {
    std::vector<double> acc(static_cast<size_t>(nx));
    for (long long r = range.begin(); r != range.end(); ++r)
    {
      const int j = extent[2] + static_cast<int>(r % ny);
      const int k = extent[4] + static_cast<int>(r / ny);
      const double y = j * h, z = k * h;
      float* row = out + r * nx;
      bool any = false;
      const auto near = index.Row(j, k);
      for (std::size_t n = near.first; n < near.second; ++n)
      {
        const CloudSphere& c = this->Clouds[index.Clouds[n]];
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
