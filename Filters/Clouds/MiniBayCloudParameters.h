// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayCloudParameters.h
 * @brief One table of the cloud sources' numeric parameters: name, unit, default, range.
 *
 * Each parameter of vtkMiniBayCloudSource, vtkMiniBayCloudFieldSource and
 * vtkMiniBayVDBReader is one fact here, read by every place that needs it: the sources' defaults and
 * set-clamps (vtkSetClampMacro with the table's Min and Max), the scene
 * file's `clouds` checks (`key`, default, range), `minibay bake`'s defaults
 * and the documentation. The ParaView XML (Plugin/MiniBayClouds.xml) is
 * static; TestMiniBayCloudParameters parses it and checks that each
 * property's default and range domain equal the table.
 *
 * Radius and VoxelSize are Positive (minibay::Parameter): their set-clamps
 * keep [0, Max], so that a zero reaches the request, which fails with an
 * error naming it, and the scene file rejects zero.
 */
#ifndef MiniBayCloudParameters_h
#define MiniBayCloudParameters_h

#include "MiniBayParameter.h" // For minibay::Parameter

namespace minibay
{
/// vtkMiniBayCloudSource's (and so vtkMiniBayCloudFieldSource's) parameters.
namespace CloudSourceParameters
{
constexpr Parameter Radius{ "Radius", "radius", "m", 1000.0, 0.0, 1.0e6, false, true };
constexpr Parameter VoxelSize{ "VoxelSize", "voxelSize", "m", 25.0, 0.0, 1.0e5, false, true };
constexpr Parameter Octaves{ "Octaves", "octaves", "", 4, 1, 12, true, false };
constexpr Parameter Persistence{ "Persistence", "persistence", "", 0.5, 0.0, 1.0, false, false };
constexpr Parameter Lacunarity{ "Lacunarity", "lacunarity", "", 2.0, 1.0, 8.0, false, false };
constexpr Parameter Frequency{ "Frequency", "frequency", "1/m", 1.0 / 400.0, 0.0, 1.0, false,
  false };
constexpr Parameter NoiseStrength{ "NoiseStrength", "noiseStrength", "radii", 0.6, 0.0, 10.0,
  false, false };
constexpr Parameter FalloffStart{ "FalloffStart", "falloffStart", "radii", 0.8, 0.0, 10.0, false,
  false };
constexpr Parameter FalloffEnd{ "FalloffEnd", "falloffEnd", "radii", 1.2, 0.0, 10.0, false,
  false };
constexpr Parameter DensityScale{ "DensityScale", "densityScale", "", 1.0, 0.0, 1000.0, false,
  false };
constexpr Parameter WindSpeed{ "WindSpeed", "windSpeed", "noise units/s", 0.005, 0.0, 1000.0,
  false, false };
constexpr Parameter Seed{ "Seed", "seed", "", 1, 0, 2147483647, true, false };
constexpr Parameter NumberOfTimeSteps{ "NumberOfTimeSteps", nullptr, "", 61, 0, 1000000, true,
  false };
constexpr Parameter MemoryBudget{ "MemoryBudget", "memoryBudget", "MiB", 4096.0, 1.0, 1.0e7,
  false, false };
constexpr Parameter NumberOfThreads{ "NumberOfThreads", nullptr, "", 0, 0, 1024, true, false };

constexpr const Parameter* All[] = { &Radius, &VoxelSize, &Octaves, &Persistence, &Lacunarity,
  &Frequency, &NoiseStrength, &FalloffStart, &FalloffEnd, &DensityScale, &WindSpeed, &Seed,
  &NumberOfTimeSteps, &MemoryBudget, &NumberOfThreads };
}

/// vtkMiniBayCloudFieldSource's own parameters (beside CloudSourceParameters but Radius).
namespace CloudFieldParameters
{
constexpr Parameter NumberOfClouds{ "NumberOfClouds", "count", "", 20, 1, 100000, true, false };

constexpr const Parameter* All[] = { &NumberOfClouds };
}

/// vtkMiniBayVDBReader's parameters.
namespace VDBReaderParameters
{
constexpr Parameter MemoryBudget{ "MemoryBudget", nullptr, "MiB", 4096.0, 0.001, 1.0e7, false,
  false };

constexpr const Parameter* All[] = { &MemoryBudget };
}
}

#endif
