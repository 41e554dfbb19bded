// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayWeatherLayer.h
 * @brief The cover-to-density rule of a stratus layer (the marine layer) and its parallel bake.
 *
 * Plain C++ (TBB for threads), used by vtkMiniBayWeatherCloudSource and the
 * tests. At scene point (x, y, z), time t:
 *
 *     c    = cover(x, y)                     cubic B-spline of the forecast grid, in [0, 1]
 *     u    = F(fbm(f·x + w_x, f·y + w_y, z0 + w_z))   the noise through its own CDF F: uniform in [0, 1]
 *     m    = smoothstep(1 − c, 1 − c + edge, u)      the column's cloud mask
 *     p(z) = (b + (1 − b)·(z − base)/(top − base))   liquid water rising with height (sub-adiabatic)
 *            · smoothstep(base − hz, base + hz, z) · (1 − smoothstep(top − hz, top, z))
 *            · smoothstep(ground, ground + hz, z)   (0 below the terrain)
 *     density = min(1, scale · m · p(z))
 *
 * with w = ŵ·speed·t the noise's drift (the wind). The mask is positive
 * exactly where u > 1 − c, and u is uniform, so the expected fraction of
 * columns holding cloud is the cover itself (total cloud cover is the
 * fraction of the sky covered): eroding the 2.5 km cells' edges with noise
 * keeps each cell's cover. The B-spline's weights are positive and sum to
 * 1, so the interpolated cover stays within the cells' range and keeps
 * their mean away from the grid's border; it is C2, so no cell edge shows.
 *
 * The lattice is anchored at the scene origin: point (i, j, k) is at
 * (i·h, j·h, k·hz), so pieces of a bake agree with the whole.
 */
#ifndef MiniBayWeatherLayer_h
#define MiniBayWeatherLayer_h

#include "MiniBayCloudModel.h"   // For CloudNoiseParameters
#include "MiniBayCloudNoise.h"   // For GradientNoise
#include "MiniBayWeatherModule.h" // For export macro

#include <vector>

namespace minibay
{
/// A 2-D cover grid on the scene lattice, sampled by a uniform cubic B-spline.
class MINIBAYWEATHER_EXPORT CoverGrid
{
public:
  /**
   * `values` (x fastest, nx × ny) at points (x0 + i·h, y0 + j·h), times
   * `scale` (0.01 for percent), clamped to [0, 1]; NaN (no data) reads 0.
   */
  CoverGrid(const float* values, int nx, int ny, double x0, double y0, double h, double scale);

  /// The smooth cover at scene (x, y); the border cells extend outward.
  double Sample(double x, double y) const;
  /// The plain mean of the grid's cells.
  double Mean() const;

private:
  double At(long long i, long long j) const;

  std::vector<float> Values;
  int Nx = 0, Ny = 0;
  double X0 = 0.0, Y0 = 0.0, H = 1.0;
};

/**
 * A 3-D condensate grid (mixing ratio, kg/kg) on a regular scene lattice,
 * sampled trilinearly; NaN (no data, outside the levels) reads 0. Its
 * density is the liquid water content over a reference:
 *
 *     density = min(1, q · ρ_air(alt) / referenceLWC),  ρ_air = 1.225 · exp(−alt / 8500 m) kg/m³
 *
 * (the scale-height atmosphere; 0.3 g/m³, marine stratus's liquid water,
 * stands for density 1, as for the 2-D layer).
 */
class MINIBAYWEATHER_EXPORT CondensateGrid
{
public:
  CondensateGrid(const float* values, const int dims[3], const double origin[3],
    const double spacing[3]);
  /// q at scene (x, y, z); 0 outside the grid.
  double Sample(double x, double y, double z) const;
  /// density at scene (x, y, z) of altitude `alt`, for a reference LWC in kg/m³.
  double Density(double x, double y, double z, double alt, double referenceLWC) const;

private:
  double At(long long i, long long j, long long k) const;

  std::vector<float> Values;
  int Dims[3] = { 0, 0, 0 };
  double Origin[3] = { 0, 0, 0 }, Spacing[3] = { 1, 1, 1 };
};

/**
 * Bakes a condensate grid's density over `extent` (x fastest, lattice
 * (i·h, j·h, k·hz)) into `out`: 0 at and below `ground` (per column, may be
 * null, NaN none); row j's altitude is (z − rowZ0[j']) / rowDz[j'] with
 * j' = j − extent[2]. Rows run on `threads` TBB threads (0: all).
 */
MINIBAYWEATHER_EXPORT void BakeCondensate(const CondensateGrid& grid, double h, double hz,
  const int extent[6], const float* ground, const std::vector<double>& rowZ0,
  const std::vector<double>& rowDz, double referenceLWC, float* out, int threads = 0);

/// The distribution of a fractal noise, to turn its values into uniform ranks.
class MINIBAYWEATHER_EXPORT NoiseQuantiles
{
public:
  /// Samples the noise's fbm over a fixed plane of 65,536 points (deterministic).
  NoiseQuantiles(const GradientNoise& noise, int octaves, double persistence, double lacunarity,
    double z0);
  /// F(v): the fraction of samples below v, piecewise linear in [0, 1].
  double operator()(double v) const;

private:
  std::vector<double> Q; ///< 1025 quantiles, Q[k] at rank k / 1024
};

/// The layer's shape: every altitude in scene meters.
struct WeatherLayerParameters
{
  double Base = 50.0;        ///< the layer's base altitude
  double Top = 450.0;        ///< the layer's flat top
  double EdgeWidth = 0.15;   ///< width of the mask's soft edge, in noise ranks (0-1]
  double BaseDensity = 0.3;  ///< density at the base relative to the top's, 0-1
  double DensityScale = 1.0; ///< density at the top of a fully covered column, before the clamp
};

class MINIBAYWEATHER_EXPORT WeatherLayer
{
public:
  WeatherLayer(const CoverGrid& cover, const CloudNoiseParameters& noise,
    const WeatherLayerParameters& shape);

  /// The noise plane's z (noise units), off the lattice's integer planes.
  static constexpr double NoisePlane = 0.37;

  /// The column's mask m at (x, y) for the wind offset of a time.
  double Mask(double x, double y, const double windOffset[3]) const;
  /// The vertical profile p(z) over ground `ground` (NaN: no terrain) for vertical voxel hz.
  double Profile(double z, double ground, double hz, double base, double top) const;

  /**
   * Bakes over `extent` (x fastest) into `out`. `ground` (nx × ny of the
   * extent, may be null) holds the terrain's height per column, NaN where
   * there is none; rowBase[j − extent[2]] and rowTop[j − extent[2]] are
   * the layer's base and top in scene z on lattice row j (the frame scales
   * altitudes with latitude), Base and Top of the parameters are not used
   * here. Rows of columns run on `threads` TBB threads (0: all); the result
   * does not depend on them.
   */
  void Bake(double t, double h, double hz, const int extent[6], const float* ground,
    const std::vector<double>& rowBase, const std::vector<double>& rowTop, float* out,
    int threads = 0) const;

private:
  const CoverGrid& Cover;
  CloudNoiseParameters Noise;
  WeatherLayerParameters Shape;
  GradientNoise Noise3;
  NoiseQuantiles Ranks;
  double WindDirection[3] = { 0, 0, 0 };
};
}

#endif
