// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayWeatherLayer.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>

namespace minibay
{
namespace
{
/// Runs rows [0, n) of `body` on `threads` TBB threads (0: all, 1: this one).
template <class Body>
void ForRows(long long n, int threads, const Body& body)
{
  const tbb::blocked_range<long long> all(0, n, 1);
  if (threads == 1)
  {
    body(all);
  }
  else if (threads > 1)
  {
    tbb::task_arena arena(threads);
    arena.execute([&] { tbb::parallel_for(all, body); });
  }
  else
  {
    tbb::parallel_for(all, body);
  }
}

/// Uniform cubic B-spline weights at fraction s of the interval [1, 2] of four knots.
void BSplineWeights(double s, double w[4])
{
  const double s2 = s * s, s3 = s2 * s;
  w[0] = (1.0 - 3.0 * s + 3.0 * s2 - s3) / 6.0;
  w[1] = (4.0 - 6.0 * s2 + 3.0 * s3) / 6.0;
  w[2] = (1.0 + 3.0 * s + 3.0 * s2 - 3.0 * s3) / 6.0;
  w[3] = s3 / 6.0;
}
}

CoverGrid::CoverGrid(
  const float* values, int nx, int ny, double x0, double y0, double h, double scale)
  : Nx(std::max(nx, 0))
  , Ny(std::max(ny, 0))
  , X0(x0)
  , Y0(y0)
  , H(h)
{
  this->Values.resize(static_cast<size_t>(this->Nx) * this->Ny);
  for (size_t n = 0; n < this->Values.size(); ++n)
  {
    const double v = values[n] * scale;
    this->Values[n] = std::isnan(v) ? 0.0f : static_cast<float>(std::min(1.0, std::max(0.0, v)));
  }
}

double CoverGrid::At(long long i, long long j) const
{
  i = std::min<long long>(std::max<long long>(i, 0), this->Nx - 1);
  j = std::min<long long>(std::max<long long>(j, 0), this->Ny - 1);
  return this->Values[static_cast<size_t>(j * this->Nx + i)];
}

double CoverGrid::Sample(double x, double y) const
{
  if (this->Values.empty())
  {
    return 0.0;
  }
  const double gx = (x - this->X0) / this->H, gy = (y - this->Y0) / this->H;
  const double fx = std::floor(gx), fy = std::floor(gy);
  double wx[4], wy[4];
  BSplineWeights(gx - fx, wx);
  BSplineWeights(gy - fy, wy);
  const long long i0 = static_cast<long long>(fx) - 1, j0 = static_cast<long long>(fy) - 1;
  double sum = 0.0;
  for (int b = 0; b < 4; ++b)
  {
    double row = 0.0;
    for (int a = 0; a < 4; ++a)
    {
      row += wx[a] * this->At(i0 + a, j0 + b);
    }
    sum += wy[b] * row;
  }
  return std::min(1.0, std::max(0.0, sum));
}

double CoverGrid::Mean() const
{
  double sum = 0.0;
  for (float v : this->Values)
  {
    sum += v;
  }
  return this->Values.empty() ? 0.0 : sum / static_cast<double>(this->Values.size());
}

CondensateGrid::CondensateGrid(
  const float* values, const int dims[3], const double origin[3], const double spacing[3])
{
  for (int a = 0; a < 3; ++a)
  {
    this->Dims[a] = std::max(dims[a], 0);
    this->Origin[a] = origin[a];
    this->Spacing[a] = spacing[a];
  }
  this->Values.resize(size_t(this->Dims[0]) * this->Dims[1] * this->Dims[2]);
  for (size_t n = 0; n < this->Values.size(); ++n)
  {
    this->Values[n] = std::isnan(values[n]) || values[n] < 0.0f ? 0.0f : values[n];
  }
}

double CondensateGrid::At(long long i, long long j, long long k) const
{
  if (i < 0 || j < 0 || k < 0 || i >= this->Dims[0] || j >= this->Dims[1] || k >= this->Dims[2])
  {
    return 0.0;
  }
  return this->Values[size_t((k * this->Dims[1] + j) * this->Dims[0] + i)];
}

double CondensateGrid::Sample(double x, double y, double z) const
{
  const double g[3] = { (x - this->Origin[0]) / this->Spacing[0],
    (y - this->Origin[1]) / this->Spacing[1], (z - this->Origin[2]) / this->Spacing[2] };
  long long b[3];
  double f[3];
  for (int a = 0; a < 3; ++a)
  {
    const double fl = std::floor(g[a]);
    // A single layer (Dims 1) is sampled at its own height only.
    if (!(g[a] >= -1.0 && g[a] <= this->Dims[a]))
    {
      return 0.0;
    }
    b[a] = static_cast<long long>(fl);
    f[a] = g[a] - fl;
  }
  double sum = 0.0;
  for (int c = 0; c < 8; ++c)
  {
    const int dx = c & 1, dy = (c >> 1) & 1, dz = (c >> 2) & 1;
    const double w = (dx ? f[0] : 1.0 - f[0]) * (dy ? f[1] : 1.0 - f[1]) * (dz ? f[2] : 1.0 - f[2]);
    sum += w > 0.0 ? w * this->At(b[0] + dx, b[1] + dy, b[2] + dz) : 0.0;
  }
  return sum;
}

double CondensateGrid::Density(double x, double y, double z, double alt, double referenceLWC) const
{
  const double q = this->Sample(x, y, z);
  const double rho = 1.225 * std::exp(-alt / 8500.0);
  return q > 0.0 && referenceLWC > 0.0 ? std::min(1.0, q * rho / referenceLWC) : 0.0;
}

NoiseQuantiles::NoiseQuantiles(
  const GradientNoise& noise, int octaves, double persistence, double lacunarity, double z0)
{
  // 256 x 256 points 0.377 noise units apart: about 96 units across, far
  // more than the features of any octave, on a step that never meets the
  // lattice's integer points.
  constexpr int n = 256;
  std::vector<double> v;
  v.reserve(n * n);
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      v.push_back(noise.Fbm(0.377 * i + 0.13, 0.377 * j + 0.71, z0, octaves, persistence, lacunarity));
    }
  }
  std::sort(v.begin(), v.end());
  this->Q.resize(1025);
  for (size_t k = 0; k < this->Q.size(); ++k)
  {
    this->Q[k] = v[k * (v.size() - 1) / 1024];
  }
}

double NoiseQuantiles::operator()(double v) const
{
  if (v <= this->Q.front())
  {
    return 0.0;
  }
  if (v >= this->Q.back())
  {
    return 1.0;
  }
  const size_t k = static_cast<size_t>(std::upper_bound(this->Q.begin(), this->Q.end(), v) - this->Q.begin());
  const double lo = this->Q[k - 1], hi = this->Q[k];
  const double f = hi > lo ? (v - lo) / (hi - lo) : 0.5;
  return (static_cast<double>(k - 1) + f) / 1024.0;
}

WeatherLayer::WeatherLayer(
  const CoverGrid& cover, const CloudNoiseParameters& noise, const WeatherLayerParameters& shape)
  : Cover(cover)
  , Noise(noise)
  , Shape(shape)
  , Noise3(noise.Seed)
  , Ranks(Noise3, noise.Octaves, noise.Persistence, noise.Lacunarity, NoisePlane)
{
  const double* w = noise.Wind;
  const double len = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  for (int a = 0; a < 3; ++a)
  {
    this->WindDirection[a] = len > 0.0 ? w[a] / len : 0.0;
  }
}

double WeatherLayer::Mask(double x, double y, const double wind[3]) const
{
  const double c = this->Cover.Sample(x, y);
  if (c <= 0.0)
  {
    return 0.0;
  }
  const double f = this->Noise.Frequency;
  const double v = this->Noise3.Fbm(f * x + wind[0], f * y + wind[1], NoisePlane + wind[2],
    this->Noise.Octaves, this->Noise.Persistence, this->Noise.Lacunarity);
  const double u = this->Ranks(v);
  const double e0 = 1.0 - c;
  return SmoothStep(e0, e0 + this->Shape.EdgeWidth, u);
}

double WeatherLayer::Profile(double z, double ground, double hz, double base, double top) const
{
  if (z < base - hz || z >= top || (!std::isnan(ground) && z <= ground))
  {
    return 0.0;
  }
  const double rise = std::min(1.0, std::max(0.0, (z - base) / (top - base)));
  double p = this->Shape.BaseDensity + (1.0 - this->Shape.BaseDensity) * rise;
  p *= SmoothStep(base - hz, base + hz, z) * (1.0 - SmoothStep(top - hz, top, z));
  if (!std::isnan(ground))
  {
    p *= SmoothStep(ground, ground + hz, z);
  }
  return p;
}

void WeatherLayer::Bake(double t, double h, double hz, const int extent[6], const float* ground,
  const std::vector<double>& rowBase, const std::vector<double>& rowTop, float* out,
  int threads) const
{
  const long long nx = extent[1] - extent[0] + 1, ny = extent[3] - extent[2] + 1;
  const long long nz = extent[5] - extent[4] + 1;
  if (nx <= 0 || ny <= 0 || nz <= 0)
  {
    return;
  }
  const double wind[3] = { this->WindDirection[0] * this->Noise.WindSpeed * t,
    this->WindDirection[1] * this->Noise.WindSpeed * t,
    this->WindDirection[2] * this->Noise.WindSpeed * t };
  const long long slab = nx * ny;
  auto bakeRows = [&](const tbb::blocked_range<long long>& range) {
    for (long long r = range.begin(); r != range.end(); ++r)
    {
      const double y = (extent[2] + r) * h;
      const double base = rowBase[static_cast<size_t>(r)], top = rowTop[static_cast<size_t>(r)];
      for (long long i = 0; i < nx; ++i)
      {
        const long long column = r * nx + i;
        const double m = this->Mask((extent[0] + i) * h, y, wind);
        const double g = ground ? static_cast<double>(ground[column]) : std::nan("");
        for (long long k = 0; k < nz; ++k)
        {
          const double z = (extent[4] + k) * hz;
          const double d = m > 0.0 ? this->Shape.DensityScale * m * this->Profile(z, g, hz, base, top) : 0.0;
          out[k * slab + column] = static_cast<float>(std::min(1.0, d));
        }
      }
    }
  };
  ForRows(ny, threads, bakeRows);
}

void BakeCondensate(const CondensateGrid& grid, double h, double hz, const int extent[6],
  const float* ground, const std::vector<double>& rowZ0, const std::vector<double>& rowDz,
  double referenceLWC, float* out, int threads)
{
  const long long nx = extent[1] - extent[0] + 1, ny = extent[3] - extent[2] + 1;
  const long long nz = extent[5] - extent[4] + 1;
  if (nx <= 0 || ny <= 0 || nz <= 0)
  {
    return;
  }
  const long long slab = nx * ny;
  ForRows(ny, threads, [&](const tbb::blocked_range<long long>& range) {
    for (long long r = range.begin(); r != range.end(); ++r)
    {
      const double y = (extent[2] + r) * h;
      for (long long i = 0; i < nx; ++i)
      {
        const long long column = r * nx + i;
        const double g = ground ? static_cast<double>(ground[column]) : std::nan("");
        for (long long k = 0; k < nz; ++k)
        {
          const double z = (extent[4] + k) * hz;
          const double alt = (z - rowZ0[size_t(r)]) / rowDz[size_t(r)];
          const bool buried = !std::isnan(g) && z <= g;
          out[k * slab + column] = buried
            ? 0.0f
            : static_cast<float>(grid.Density((extent[0] + i) * h, y, z, alt, referenceLWC));
        }
      }
    }
  });
}
}
