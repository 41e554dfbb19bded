// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayCloudModel.h
 * @brief The cloud density function and its parallel bake onto a voxel lattice.
 *
 * Plain C++ (TBB for threads), shared by vtkMiniBayCloudSource,
 * vtkMiniBayCloudFieldSource, the benchmarks and the tests.
 *
 * Per cloud (center c, radius R, noise phase φ), at scene point p and time t:
 *
 *     d    = |p - c|
 *     base = (R - d) / R                      signed distance to the sphere, in radii
 *     q    = frequency * p + φ + ŵ * speed * t
 *     v    = base + noiseStrength * fbm(q)
 *     fall = 1 - smoothstep(falloffStart * R, falloffEnd * R, d)
 *     cloud(p) = max(0, densityScale * v * fall)
 *
 * and the density of several clouds is min(1, Σ cloud_i(p)), summed in cloud
 * order. It is exactly 0 wherever d >= falloffEnd * R for every cloud.
 *
 * The lattice is anchored at the scene origin: point (i, j, k) is at
 * (i, j, k) * voxelSize meters, so every piece of a bake indexes voxels
 * globally and pieces agree bit for bit with the whole.
 */
#ifndef MiniBayCloudModel_h
#define MiniBayCloudModel_h

#include "MiniBayCloudNoise.h"
#include "MiniBayCloudsModule.h" // For export macro

#include <cstdint>
#include <string>
#include <vector>

namespace minibay
{
/// Noise and shape parameters shared by every cloud of a bake.
struct CloudNoiseParameters
{
  int Octaves = 4;              ///< fbm octaves, 1-12
  double Persistence = 0.5;     ///< amplitude ratio between octaves
  double Lacunarity = 2.0;      ///< frequency ratio between octaves
  double Frequency = 1.0 / 400; ///< noise cycles per meter
  double NoiseStrength = 0.6;   ///< fbm amplitude added to the normalized distance
  double FalloffStart = 0.8;    ///< fraction of R where the soft edge begins
  double FalloffEnd = 1.2;      ///< fraction of R where density reaches 0
  double DensityScale = 1.0;    ///< multiplier before the clamp to [0, 1]
  double Wind[3] = { 1, 0, 0 }; ///< drift direction (normalized when used)
  double WindSpeed = 0.0;       ///< noise-space units per second along the wind
  std::uint32_t Seed = 1;       ///< permutation seed of the gradient noise

  bool operator==(const CloudNoiseParameters& o) const;
  bool operator!=(const CloudNoiseParameters& o) const { return !(*this == o); }
};

/// One cloud in the scene frame (meters) with its own noise phase.
struct CloudSphere
{
  double Center[3] = { 0, 0, 0 };
  double Radius = 1000.0;
  double Phase[3] = { 0, 0, 0 };
  /// The center as longitude, latitude, altitude (kept for metadata).
  double LonLatAlt[3] = { 0, 0, 0 };

  bool operator==(const CloudSphere& o) const;
};

class MINIBAYCLOUDS_EXPORT CloudModel
{
public:
  CloudModel(const CloudNoiseParameters& noise, std::vector<CloudSphere> clouds);

  const CloudNoiseParameters& GetNoise() const { return this->Noise; }
  const std::vector<CloudSphere>& GetClouds() const { return this->Clouds; }

  /**
   * Empty when the parameters are usable, else a one-line reason naming the
   * parameter (radius or voxel size <= 0 or non-finite, octaves outside
   * 1-12, falloff start >= end, ...).
   */
  std::string Validate(double voxelSize) const;

  /// One cloud's contribution at p (scene meters) with the time offset of WindOffset().
  double Contribution(const CloudSphere& c, double x, double y, double z,
    const double windOffset[3]) const
  {
    const double dx = x - c.Center[0], dy = y - c.Center[1], dz = z - c.Center[2];
    const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double r1 = this->Noise.FalloffEnd * c.Radius;
    if (d >= r1)
    {
      return 0.0;
    }
    const double fall = 1.0 - SmoothStep(this->Noise.FalloffStart * c.Radius, r1, d);
    const double base = (c.Radius - d) / c.Radius;
    const double f = this->Noise.Frequency;
    const double n = this->Noise3.Fbm(f * x + c.Phase[0] + windOffset[0],
      f * y + c.Phase[1] + windOffset[1], f * z + c.Phase[2] + windOffset[2],
      this->Noise.Octaves, this->Noise.Persistence, this->Noise.Lacunarity);
    const double v = this->Noise.DensityScale * (base + this->Noise.NoiseStrength * n) * fall;
    return v > 0.0 ? v : 0.0;
  }

  /// Density at p for the wind offset of a time: min(1, Σ contributions).
  double Density(double x, double y, double z, const double windOffset[3]) const
  {
    double sum = 0.0;
    for (const CloudSphere& c : this->Clouds)
    {
      sum += this->Contribution(c, x, y, z, windOffset);
    }
    return sum < 1.0 ? sum : 1.0;
  }

  /// ŵ * speed * t, the noise-space drift at time t (seconds).
  void WindOffset(double t, double offset[3]) const;

  /**
   * The smallest lattice extent (global point indices) holding every cloud's
   * falloff sphere. Returns false when it does not fit in 32-bit indices.
   */
  bool WholeExtent(double voxelSize, int extent[6]) const;

  /**
   * An upper bound of the bake's work over `extent`: the number of
   * (cloud, voxel) density evaluations, each cloud counted over its falloff
   * sphere's box clipped to the extent (clouds outside it cost nothing).
   */
  double Work(double voxelSize, const int extent[6]) const;

  /**
   * The most (cloud, voxel) evaluations one bake may do: 2^31, as many as
   * the voxels of an 8 GiB dense grid, so one cloud at any budget a
   * machine holds passes. At about 200 ns each (4 octaves, measured with
   * `minibay bake --threads 1`) that is 7 minutes on one core, under one
   * on 8. More fails the request before baking instead of running for
   * hours, e.g. 100,000 large clouds.
   */
  static constexpr double MaxWork = 2147483648.0;

  /**
   * Bake the density at time t over `extent` (global point indices, x
   * fastest) into `out`. Voxels outside every falloff sphere are skipped
   * (written 0); rows run in parallel on `threads` TBB threads (0: all). The
   * result does not depend on the thread count or the extent's split.
   */
  void Bake(double t, double voxelSize, const int extent[6], float* out, int threads = 0) const;

  /// The same density by a plain triple loop over every voxel (the reference).
  void BakeNaive(double t, double voxelSize, const int extent[6], float* out) const;

private:
  CloudNoiseParameters Noise;
  std::vector<CloudSphere> Clouds;
  GradientNoise Noise3;
};
}

#endif
