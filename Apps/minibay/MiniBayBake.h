// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayBake.h
 * @brief `minibay bake`: clouds of a scene file, or one cloud from parameters, to a .vdb.
 */
#ifndef MiniBayBake_h
#define MiniBayBake_h

#include <MiniBayCloudParameters.h>

#include <limits>
#include <string>
#include <vector>

namespace minibay
{
struct BakeOptions
{
  std::string Scene;                ///< scene file with a `clouds` section, or empty
  std::string Output = "clouds.vdb";
  double Time = 0.0;                ///< seconds; the scene's time.start when not given
  bool TimeGiven = false;
  // One cloud from parameters (without a scene): vtkMiniBayCloudSource's
  // defaults (MiniBayCloudParameters.h).
  double Lon = std::numeric_limits<double>::quiet_NaN();
  double Lat = std::numeric_limits<double>::quiet_NaN();
  double Alt = 1500.0;
  double Radius = CloudSourceParameters::Radius.Default;
  double VoxelSize = CloudSourceParameters::VoxelSize.Default;
  int Octaves = CloudSourceParameters::Octaves.IntDefault();
  double Persistence = CloudSourceParameters::Persistence.Default;
  double Lacunarity = CloudSourceParameters::Lacunarity.Default;
  double Frequency = CloudSourceParameters::Frequency.Default;
  double NoiseStrength = CloudSourceParameters::NoiseStrength.Default;
  double FalloffStart = CloudSourceParameters::FalloffStart.Default;
  double FalloffEnd = CloudSourceParameters::FalloffEnd.Default;
  double DensityScale = CloudSourceParameters::DensityScale.Default;
  double WindSpeed = CloudSourceParameters::WindSpeed.Default;
  double Wind[3] = { 1.0, 0.0, 0.0 };
  int Seed = CloudSourceParameters::Seed.IntDefault();
  std::vector<double> Origin; ///< lon, lat, alt; empty for vtkMiniBayFrame's default
  double MemoryBudget = CloudSourceParameters::MemoryBudget.Default;
  int Threads = CloudSourceParameters::NumberOfThreads.IntDefault();
};

/**
 * Bake and write the .vdb atomically. Returns a one-line summary; throws
 * SceneError with a one-line reason naming the file or option.
 */
std::string Bake(const BakeOptions& options);
}

#endif
