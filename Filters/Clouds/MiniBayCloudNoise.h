// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayCloudNoise.h
 * @brief Seeded 3D gradient noise (improved Perlin noise) and its fractal sum.
 *
 * Plain C++, no VTK: the cloud source, the benchmarks and the tests share it.
 * The noise is Ken Perlin's "improved noise" (SIGGRAPH 2002): a lattice of
 * pseudo-random gradients chosen by a permutation table, blended with the
 * quintic fade 6t^5 - 15t^4 + 10t^3, so it is C2 continuous, zero at every
 * lattice point and within about [-1, 1]. The permutation is a Fisher-Yates
 * shuffle driven by std::mt19937 (whose output the standard fixes), so a seed
 * gives the same noise on every platform and compiler.
 */
#ifndef MiniBayCloudNoise_h
#define MiniBayCloudNoise_h

#include <cmath>
#include <cstdint>
#include <random>

namespace minibay
{
class GradientNoise
{
public:
  explicit GradientNoise(std::uint32_t seed = 0) { this->Reseed(seed); }

  void Reseed(std::uint32_t seed)
  {
    for (int i = 0; i < 256; ++i)
    {
      this->Perm[i] = static_cast<std::uint8_t>(i);
    }
    std::mt19937 rng(seed);
    for (int i = 255; i > 0; --i)
    {
      // The modulo bias (< 2^-24) does not matter for a shuffle of 256.
      const int j = static_cast<int>(rng() % static_cast<std::uint32_t>(i + 1));
      const std::uint8_t t = this->Perm[i];
      this->Perm[i] = this->Perm[j];
      this->Perm[j] = t;
    }
    for (int i = 0; i < 256; ++i)
    {
      this->Perm[i + 256] = this->Perm[i];
    }
    this->Seed = seed;
  }

  std::uint32_t GetSeed() const { return this->Seed; }

  /// Noise at (x, y, z), about [-1, 1], exactly 0 on integer lattice points.
  double operator()(double x, double y, double z) const
  {
    const double fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
    const int X = static_cast<int>(static_cast<long long>(fx) & 255);
    const int Y = static_cast<int>(static_cast<long long>(fy) & 255);
    const int Z = static_cast<int>(static_cast<long long>(fz) & 255);
    x -= fx;
    y -= fy;
    z -= fz;
    const double u = Fade(x), v = Fade(y), w = Fade(z);
    const std::uint8_t* p = this->Perm;
    const int A = p[X] + Y, AA = p[A] + Z, AB = p[A + 1] + Z;
    const int B = p[X + 1] + Y, BA = p[B] + Z, BB = p[B + 1] + Z;
    return Lerp(w,
      Lerp(v, Lerp(u, Grad(p[AA], x, y, z), Grad(p[BA], x - 1, y, z)),
        Lerp(u, Grad(p[AB], x, y - 1, z), Grad(p[BB], x - 1, y - 1, z))),
      Lerp(v, Lerp(u, Grad(p[AA + 1], x, y, z - 1), Grad(p[BA + 1], x - 1, y, z - 1)),
        Lerp(u, Grad(p[AB + 1], x, y - 1, z - 1), Grad(p[BB + 1], x - 1, y - 1, z - 1))));
  }

  /**
   * Fractal sum: sum over i in [0, octaves) of persistence^i *
   * noise(lacunarity^i * p).
   */
  double Fbm(double x, double y, double z, int octaves, double persistence,
    double lacunarity) const
  {
    double sum = 0.0, amplitude = 1.0, scale = 1.0;
    for (int i = 0; i < octaves; ++i)
    {
      sum += amplitude * (*this)(scale * x, scale * y, scale * z);
      amplitude *= persistence;
      scale *= lacunarity;
    }
    return sum;
  }

  /// Largest |Fbm| can reach (noise is within [-1, 1] per octave).
  static double FbmBound(int octaves, double persistence)
  {
    double sum = 0.0, amplitude = 1.0;
    for (int i = 0; i < octaves; ++i)
    {
      sum += amplitude;
      amplitude *= persistence;
    }
    return sum;
  }

  static double Fade(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }
  static double Lerp(double t, double a, double b) { return a + t * (b - a); }

private:
  /// One of the 12 cube-edge gradients (4 repeated), dotted with (x, y, z).
  static double Grad(int hash, double x, double y, double z)
  {
    const int h = hash & 15;
    const double u = h < 8 ? x : y;
    const double v = h < 4 ? y : (h == 12 || h == 14 ? x : z);
    return ((h & 1) == 0 ? u : -u) + ((h & 2) == 0 ? v : -v);
  }

  std::uint8_t Perm[512];
  std::uint32_t Seed = 0;
};

/// Hermite smoothstep: 0 at or below e0, 1 at or above e1 (requires e0 < e1).
inline double SmoothStep(double e0, double e1, double x)
{
  if (x <= e0)
  {
    return 0.0;
  }
  if (x >= e1)
  {
    return 1.0;
  }
  const double t = (x - e0) / (e1 - e0);
  return t * t * (3.0 - 2.0 * t);
}
}

#endif
