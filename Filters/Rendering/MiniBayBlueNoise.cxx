// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayBlueNoise.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace
{
// Toroidal Gaussian energy of a binary pattern, updated incrementally.
class EnergyField
{
public:
  explicit EnergyField(int n)
    : N(n)
    , Kernel(static_cast<size_t>(n) * n)
    , Energy(static_cast<size_t>(n) * n, 0.0)
  {
    const double sigma = 1.5;
    for (int dy = 0; dy < n; ++dy)
    {
      for (int dx = 0; dx < n; ++dx)
      {
        const int wx = std::min(dx, n - dx);
        const int wy = std::min(dy, n - dy);
        this->Kernel[dy * n + dx] = std::exp(-(wx * wx + wy * wy) / (2.0 * sigma * sigma));
      }
    }
  }

  void Splat(int index, double sign)
  {
    const int n = this->N;
    const int px = index % n;
    const int py = index / n;
    for (int y = 0; y < n; ++y)
    {
      const int dy = (y - py + n) % n;
      for (int x = 0; x < n; ++x)
      {
        const int dx = (x - px + n) % n;
        this->Energy[y * n + x] += sign * this->Kernel[dy * n + dx];
      }
    }
  }

  // Tightest cluster: the set pixel of highest energy; largest void: the unset
  // pixel of lowest energy. Ties go to the lowest index (deterministic).
  int Find(const std::vector<char>& pattern, bool set) const
  {
    int best = -1;
    double bestEnergy = 0.0;
    for (size_t i = 0; i < pattern.size(); ++i)
    {
      if ((pattern[i] != 0) != set)
      {
        continue;
      }
      const double e = this->Energy[i];
      if (best < 0 || (set ? e > bestEnergy : e < bestEnergy))
      {
        best = static_cast<int>(i);
        bestEnergy = e;
      }
    }
    return best;
  }

private:
  int N;
  std::vector<double> Kernel;
  std::vector<double> Energy;
};
}

namespace minibay
{
std::vector<float> GenerateBlueNoise(int size, unsigned int seed)
{
  const int n = std::clamp(size, 4, 256);
  const int total = n * n;

  // Initial binary pattern: about 10 % of the pixels, at random.
  std::vector<char> initial(total, 0);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> pick(0, total - 1);
  const int ones = std::max(1, total / 10);
  for (int placed = 0; placed < ones;)
  {
    const int i = pick(rng);
    if (!initial[i])
    {
      initial[i] = 1;
      ++placed;
    }
  }

  // Spread it: move the tightest cluster into the largest void until stable
  // (bounded: a move never repeats in practice; cap at `total` moves).
  {
    EnergyField field(n);
    for (int i = 0; i < total; ++i)
    {
      if (initial[i])
      {
        field.Splat(i, 1.0);
      }
    }
    for (int iteration = 0; iteration < total; ++iteration)
    {
      const int cluster = field.Find(initial, true);
      initial[cluster] = 0;
      field.Splat(cluster, -1.0);
      const int gap = field.Find(initial, false);
      initial[gap] = 1;
      field.Splat(gap, 1.0);
      if (gap == cluster)
      {
        break;
      }
    }
  }

  std::vector<int> rank(total, -1);

  // Phase 1: rank the initial pattern's pixels by removing tightest clusters.
  {
    std::vector<char> pattern = initial;
    EnergyField field(n);
    for (int i = 0; i < total; ++i)
    {
      if (pattern[i])
      {
        field.Splat(i, 1.0);
      }
    }
    for (int r = ones - 1; r >= 0; --r)
    {
      const int cluster = field.Find(pattern, true);
      pattern[cluster] = 0;
      field.Splat(cluster, -1.0);
      rank[cluster] = r;
    }
  }

  // Phase 2 and 3: fill the largest voids, in order, until every pixel is set.
  {
    std::vector<char> pattern = initial;
    EnergyField field(n);
    for (int i = 0; i < total; ++i)
    {
      if (pattern[i])
      {
        field.Splat(i, 1.0);
      }
    }
    for (int r = ones; r < total; ++r)
    {
      const int gap = field.Find(pattern, false);
      pattern[gap] = 1;
      field.Splat(gap, 1.0);
      rank[gap] = r;
    }
  }

  std::vector<float> mask(total);
  for (int i = 0; i < total; ++i)
  {
    mask[i] = static_cast<float>((rank[i] + 0.5) / total);
  }
  return mask;
}

const std::vector<float>& CloudBlueNoise()
{
  static const std::vector<float> mask = GenerateBlueNoise(BlueNoiseSize, 1);
  return mask;
}
}
