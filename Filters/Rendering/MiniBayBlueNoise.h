// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayBlueNoise.h
 * @brief Blue-noise dither masks by void-and-cluster (Ulichney 1993), plain C++.
 *
 * The cloud mapper offsets each ray's first sample by a per-pixel value from a
 * tileable blue-noise mask: neighboring pixels get very different offsets, so
 * the banding of a coarse march turns into fine, high-frequency noise that the
 * eye (and temporal accumulation) averages away. The mask is a permutation of
 * the ranks 0 .. size²−1 placed by void-and-cluster with a toroidal Gaussian
 * energy (sigma 1.5 pixels), so it tiles without seams.
 */
#ifndef MiniBayBlueNoise_h
#define MiniBayBlueNoise_h

#include "MiniBayRenderingModule.h" // For export macro

#include <vector>

namespace minibay
{
/**
 * A size × size blue-noise mask, row-major, each value (rank + 0.5) / size² in
 * (0, 1), every rank used once. `size` is clamped to [4, 256]; the result is
 * deterministic for a given seed. Cost: O(size⁴) (64: a few tens of ms).
 */
MINIBAYRENDERING_EXPORT std::vector<float> GenerateBlueNoise(int size, unsigned int seed = 1);

/// Side of the mask the cloud mapper uses.
constexpr int BlueNoiseSize = 64;

/// The mapper's BlueNoiseSize² mask, generated once per process (thread-safe).
MINIBAYRENDERING_EXPORT const std::vector<float>& CloudBlueNoise();
}

#endif
