// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayBake.h
 * @brief `minibay bake`: clouds of a scene file, or one cloud from parameters, to a .vdb.
 */
#ifndef MiniBayBake_h
#define MiniBayBake_h

#include <MiniBayCloudNoiseSettings.h>

#include <limits>
#include <string>
#include <vector>

namespace minibay
{
/// `minibay bake`'s options; the noise and shape ones are the scene file's (CloudNoiseSettings).
struct BakeOptions : CloudNoiseSettings
{
  std::string Scene;                ///< scene file with a `clouds` section, or empty
  std::string Output = "clouds.vdb";
  double Time = 0.0;                ///< seconds; the scene's time.start when not given
  bool TimeGiven = false;
  // One cloud from parameters (without a scene): vtkMiniBayCloudSource's
  // defaults (MiniBayCloudParameters.h), the noise in CloudNoiseSettings.
  double Lon = std::numeric_limits<double>::quiet_NaN();
  double Lat = std::numeric_limits<double>::quiet_NaN();
  double Alt = 1500.0;
  double Radius = CloudSourceParameters::Radius.Default;
  std::vector<double> Origin; ///< lon, lat, alt; empty for vtkMiniBayFrame's default
  int Threads = CloudSourceParameters::NumberOfThreads.IntDefault();
};

/**
 * Bake and write the .vdb atomically (vtkMiniBayVDBWriter: every write
 * checked, the previous file kept on any failure). The output is checked
 * before the bake: it must be creatable (minibay::CheckWritableFile: not a
 * folder, FIFO or device, in a writable folder) and not one of the bake's
 * inputs (the scene file). Returns a one-line summary; throws SceneError
 * with a one-line reason naming the file or option.
 */
std::string Bake(const BakeOptions& options);
}

#endif
