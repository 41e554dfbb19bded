// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayCloudMapperParameters.h
 * @brief One table of the cloud mapper's and cloud shadows' numeric parameters.
 *
 * As MiniBayCloudParameters.h does for the cloud sources (minibay::Parameter,
 * MiniBayParameter.h): each numeric
 * parameter of vtkMiniBayCloudMapper (and the shadow strength and resolution
 * of vtkMiniBayAtmosphere / vtkMiniBayCloudShadowMap) is one entry, name,
 * scene-file key, unit, default and range, read by the set-clamps, the
 * scene file's `clouds` checks and the Cloud Volume representation.
 * TestMiniBayCloudParameters checks the ParaView XML
 * (Plugin/MiniBayRepresentations.xml, properties named `Cloud` + Name)
 * against it. L is the mapper's reference length.
 *
 * The scene file keeps its own default for `maxSteps` (8192: a field's rays
 * cross many clouds); every other default is the table's.
 */
#ifndef MiniBayCloudMapperParameters_h
#define MiniBayCloudMapperParameters_h

#include "MiniBayParameter.h" // For minibay::Parameter

#include <limits> // For the reference length's range

namespace minibay
{
/// vtkMiniBayCloudMapper's numeric parameters.
namespace CloudMapperParameters
{
constexpr Parameter ReferenceLength{ "ReferenceLength", nullptr, "world units (0: R)", 0.0, 0.0,
  std::numeric_limits<double>::max(), false, false };
constexpr Parameter Steps{ "Steps", "steps", "per 2 L", 100, 1, 65536, true, false };
constexpr Parameter MaximumNumberOfSteps{ "MaximumNumberOfSteps", "maxSteps", "", 1024, 1, 65536,
  true, false };
constexpr Parameter OpacityThreshold{ "OpacityThreshold", nullptr, "", 0.99, 0.0, 1.0, false,
  false };
constexpr Parameter Extinction{ "Extinction", nullptr, "1/L", 10.0, 0.0, 1.0e6, false, false };
constexpr Parameter OpacityPerVoxel{ "OpacityPerVoxel", "opacity", "per voxel", 0.8, 0.0, 1.0,
  false, false };
constexpr Parameter Ambient{ "Ambient", nullptr, "", 0.5, 0.0, 100.0, false, false };
constexpr Parameter LightOffset{ "LightOffset", nullptr, "L", 0.1, 1.0e-6, 1.0, false, false };
constexpr Parameter ShadowDensityRange{ "ShadowDensityRange", nullptr, "", 0.25, 1.0e-6, 1.0,
  false, false };
constexpr Parameter LightSteps{ "LightSteps", nullptr, "", 6, 1, 64, true, false };
constexpr Parameter LightMarchLength{ "LightMarchLength", nullptr, "L", 1.0, 1.0e-6, 4.0, false,
  false };
constexpr Parameter ForwardG{ "ForwardG", nullptr, "", 0.7, 0.0, 0.99, false, false };
constexpr Parameter BackwardG{ "BackwardG", nullptr, "", -0.3, -0.99, 0.0, false, false };
constexpr Parameter ForwardWeight{ "ForwardWeight", nullptr, "", 0.7, 0.0, 1.0, false, false };
constexpr Parameter ScatterOctaves{ "ScatterOctaves", nullptr, "", 4, 1, 8, true, false };
constexpr Parameter ReductionFactor{ "ReductionFactor", nullptr, "", 1, 1, 8, true, false };
constexpr Parameter MaximumAccumulatedFrames{ "MaximumAccumulatedFrames", nullptr, "", 64, 1,
  65536, true, false };

constexpr const Parameter* All[] = { &ReferenceLength, &Steps, &MaximumNumberOfSteps,
  &OpacityThreshold, &Extinction, &OpacityPerVoxel, &Ambient, &LightOffset, &ShadowDensityRange,
  &LightSteps, &LightMarchLength, &ForwardG, &BackwardG, &ForwardWeight, &ScatterOctaves,
  &ReductionFactor, &MaximumAccumulatedFrames };
}

/// The cloud shadows on surfaces: vtkMiniBayAtmosphere's strength and
/// vtkMiniBayCloudShadowMap's resolution.
namespace CloudShadowParameters
{
constexpr Parameter ShadowStrength{ "ShadowStrength", "strength", "", 1.0, 0.0, 1.0, false,
  false };
constexpr Parameter ShadowResolution{ "ShadowResolution", "resolution", "texels", 256, 16, 4096,
  true, false };

constexpr const Parameter* All[] = { &ShadowStrength, &ShadowResolution };
}
}

#endif
