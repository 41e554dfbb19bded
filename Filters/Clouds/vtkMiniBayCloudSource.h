// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayCloudSource
 * @brief   a procedural cumulus cloud baked to a density volume and a sparse OpenVDB grid
 *
 * Bakes the density of one cloud (see MiniBayCloudModel.h for the exact
 * function: a sphere's signed distance, plus seeded fractal gradient noise,
 * times a smoothstep soft edge, scaled and clamped to [0, 1]) onto a lattice
 * anchored at the scene origin, point (i, j, k) at (i, j, k) * VoxelSize
 * meters. The output is vtkImageData in the scene frame (vtkMiniBayFrame,
 * stamped in field data) cropped to the cloud's falloff sphere, with float
 * point scalars `density`; the cloud's parameters travel as field data
 * (`MiniBayCloud*` arrays) so vtkMiniBayVDBWriter can store them.
 *
 * The same bake is kept as a sparse `openvdb::FloatGrid` (name `density`,
 * fog volume, background 0, linear transform of VoxelSize meters, zero tiles
 * pruned), from C++ through GetGrid().
 *
 * Pipeline: the source advertises TIME_STEPS / TIME_RANGE (NumberOfTimeSteps
 * steps over TimeRange) and bakes for UPDATE_TIME_STEP when the request has
 * one, else for Time; asking again for the last baked time and extent reuses
 * it (GetBakeCount() counts real bakes). It sets CAN_PRODUCE_SUB_EXTENT and
 * bakes only the UPDATE_EXTENT, indexed globally, so the union of pieces is
 * bit-identical to the whole. The bake runs on NumberOfThreads TBB threads,
 * skips every voxel outside the falloff sphere, and gives the same bits for
 * any thread count.
 *
 * Requirements, checked before anything is allocated (the request fails
 * with an error naming the parameter): the dense output fits MemoryBudget,
 * and twice its size (the dense image and the sparse grid made from it,
 * held at once) fits this process's memory (minibay::MemoryLimit():
 * physical memory or ulimit -v), so a documented budget never meets a
 * failed or overcommitted allocation; the bake's work, at most
 * minibay::CloudModel::MaxWork (cloud, voxel) evaluations counted over each
 * cloud's box within the extent, so any field finishes in bounded time. An
 * allocation that fails anyway fails the request. Only clouds that meet the
 * requested extent are baked.
 *
 * Field data carries every cloud's center, radius and phase for the first
 * MaxStampedClouds (1000) clouds, and MiniBayCloudCount for all: more
 * one-value arrays (and .vdb metadata entries) than that would cost more
 * than the bake.
 *
 * Every numeric parameter's unit, default and range is one entry of
 * MiniBayCloudParameters.h (CloudSourceParameters), which the scene file's
 * checks and the ParaView XML follow.
 *
 * @warning Radius and VoxelSize must be positive and finite, FalloffStart
 * below FalloffEnd: otherwise the request fails with an error naming the
 * parameter.
 *
 * @sa vtkMiniBayCloudFieldSource vtkMiniBayVDBWriter vtkMiniBayVDBReader vtkMiniBayFrame
 */
#ifndef vtkMiniBayCloudSource_h
#define vtkMiniBayCloudSource_h

#include "MiniBayCloudsModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include "MiniBayCloudParameters.h" // For the parameters' defaults and ranges

#include <memory> // For std::unique_ptr
#include <string> // For BuildClouds
#include <vector> // For BuildClouds

#ifndef __VTK_WRAP__
#include <openvdb/openvdb.h> // For GetGrid (C++ only)
namespace minibay
{
struct CloudSphere;
struct CloudNoiseParameters;
}
#endif

class MINIBAYCLOUDS_EXPORT vtkMiniBayCloudSource : public vtkImageAlgorithm
{
public:
  static vtkMiniBayCloudSource* New();
  vtkTypeMacro(vtkMiniBayCloudSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Scene frame origin (lon, lat in degrees, alt in meters). Default vtkMiniBayFrame's default.
  vtkSetVector3Macro(Origin, double);
  vtkGetVector3Macro(Origin, double);
  ///@}

  ///@{
  /// Cloud center: longitude, latitude (degrees), altitude (meters). Default (-122.45, 37.77, 1500).
  vtkSetVector3Macro(Center, double);
  vtkGetVector3Macro(Center, double);
  ///@}

  ///@{
  /// Cloud radius in meters, > 0. Default 1000.
  vtkSetClampMacro(Radius, double, minibay::CloudSourceParameters::Radius.Min,
    minibay::CloudSourceParameters::Radius.Max);
  vtkGetMacro(Radius, double);
  ///@}

  ///@{
  /// Lattice spacing in meters, > 0. Default 25.
  vtkSetClampMacro(VoxelSize, double, minibay::CloudSourceParameters::VoxelSize.Min,
    minibay::CloudSourceParameters::VoxelSize.Max);
  vtkGetMacro(VoxelSize, double);
  ///@}

  ///@{
  /// Octaves of the fractal noise, 1-12. Default 4.
  vtkSetClampMacro(Octaves, int, minibay::CloudSourceParameters::Octaves.IntMin(),
    minibay::CloudSourceParameters::Octaves.IntMax());
  vtkGetMacro(Octaves, int);
  ///@}

  ///@{
  /// Amplitude ratio between octaves, 0-1. Default 0.5.
  vtkSetClampMacro(Persistence, double, minibay::CloudSourceParameters::Persistence.Min,
    minibay::CloudSourceParameters::Persistence.Max);
  vtkGetMacro(Persistence, double);
  ///@}

  ///@{
  /// Frequency ratio between octaves, 1-8. Default 2.
  vtkSetClampMacro(Lacunarity, double, minibay::CloudSourceParameters::Lacunarity.Min,
    minibay::CloudSourceParameters::Lacunarity.Max);
  vtkGetMacro(Lacunarity, double);
  ///@}

  ///@{
  /// Base noise frequency in cycles per meter, 0-1. Default 1/400 (features of about 400 m).
  vtkSetClampMacro(Frequency, double, minibay::CloudSourceParameters::Frequency.Min,
    minibay::CloudSourceParameters::Frequency.Max);
  vtkGetMacro(Frequency, double);
  ///@}

  ///@{
  /// Noise amplitude added to the distance (in radii), 0-10. Default 0.6.
  vtkSetClampMacro(NoiseStrength, double, minibay::CloudSourceParameters::NoiseStrength.Min,
    minibay::CloudSourceParameters::NoiseStrength.Max);
  vtkGetMacro(NoiseStrength, double);
  ///@}

  ///@{
  /**
   * Soft edge, in radii: the density fades from FalloffStart * Radius to
   * exactly 0 at FalloffEnd * Radius; 0-10, start < end. Default 0.8 and 1.2.
   */
  vtkSetClampMacro(FalloffStart, double, minibay::CloudSourceParameters::FalloffStart.Min,
    minibay::CloudSourceParameters::FalloffStart.Max);
  vtkGetMacro(FalloffStart, double);
  vtkSetClampMacro(FalloffEnd, double, minibay::CloudSourceParameters::FalloffEnd.Min,
    minibay::CloudSourceParameters::FalloffEnd.Max);
  vtkGetMacro(FalloffEnd, double);
  ///@}

  ///@{
  /// Density multiplier before the clamp to [0, 1], 0-1000. Default 1.
  vtkSetClampMacro(DensityScale, double, minibay::CloudSourceParameters::DensityScale.Min,
    minibay::CloudSourceParameters::DensityScale.Max);
  vtkGetMacro(DensityScale, double);
  ///@}

  ///@{
  /// Wind direction in the scene frame (normalized when used; zero: no drift). Default (1, 0, 0).
  vtkSetVector3Macro(Wind, double);
  vtkGetVector3Macro(Wind, double);
  ///@}

  ///@{
  /**
   * Drift speed along the wind, in noise-space units per second (a speed s
   * moves the pattern s / Frequency meters per second), 0-1000. Default 0.005.
   */
  vtkSetClampMacro(WindSpeed, double, minibay::CloudSourceParameters::WindSpeed.Min,
    minibay::CloudSourceParameters::WindSpeed.Max);
  vtkGetMacro(WindSpeed, double);
  ///@}

  ///@{
  /// Seed of the gradient noise (and of the scatter of a field), >= 0. Default 1.
  vtkSetClampMacro(Seed, int, minibay::CloudSourceParameters::Seed.IntMin(),
    minibay::CloudSourceParameters::Seed.IntMax());
  vtkGetMacro(Seed, int);
  ///@}

  ///@{
  /// Time in seconds baked when the request carries no UPDATE_TIME_STEP. Default 0.
  vtkSetMacro(Time, double);
  vtkGetMacro(Time, double);
  ///@}

  ///@{
  /**
   * Advertised animation: NumberOfTimeSteps evenly spaced TIME_STEPS over
   * TimeRange (seconds). 0 steps advertises none. Default 61 steps over [0, 60].
   */
  vtkSetVector2Macro(TimeRange, double);
  vtkGetVector2Macro(TimeRange, double);
  vtkSetClampMacro(NumberOfTimeSteps, int,
    minibay::CloudSourceParameters::NumberOfTimeSteps.IntMin(),
    minibay::CloudSourceParameters::NumberOfTimeSteps.IntMax());
  vtkGetMacro(NumberOfTimeSteps, int);
  ///@}

  ///@{
  /// Largest dense output allowed, in MiB (checked before allocating), 1-1e7. Default 4096.
  vtkSetClampMacro(MemoryBudget, double, minibay::CloudSourceParameters::MemoryBudget.Min,
    minibay::CloudSourceParameters::MemoryBudget.Max);
  vtkGetMacro(MemoryBudget, double);
  ///@}

  ///@{
  /// Threads of the bake, 0 (default) for all cores.
  vtkSetClampMacro(NumberOfThreads, int, minibay::CloudSourceParameters::NumberOfThreads.IntMin(),
    minibay::CloudSourceParameters::NumberOfThreads.IntMax());
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  /// Number of real bakes so far (a repeated request served from the cache does not count).
  vtkGetMacro(BakeCount, int);

  /// The time (seconds) of the last bake.
  vtkGetMacro(BakedTime, double);

  /// Number of clouds of the last RequestInformation.
  int GetCloudCount() const;

#ifndef __VTK_WRAP__
  /// Clouds whose parameters are stamped one by one as field data (see above).
  static constexpr int MaxStampedClouds = 1000;
#endif

  /// Name of the density array (and of the grid): `density`.
  static const char* DensityArrayName() { return "density"; }

#ifndef __VTK_WRAP__
  /**
   * The sparse grid of the last bake (the requested extent), or null. The
   * grid is shared, not copied: deep-copy it before changing it. Virtual:
   * a subclass that bakes its own grid returns it through a base pointer.
   */
  virtual openvdb::FloatGrid::Ptr GetGrid() const;

  /// The clouds and noise parameters of the last RequestInformation.
  const std::vector<minibay::CloudSphere>& GetClouds() const;
  minibay::CloudNoiseParameters GetNoiseParameters() const;
#endif

protected:
  vtkMiniBayCloudSource();
  ~vtkMiniBayCloudSource() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /**
   * The time a request bakes: the pipeline's UPDATE_TIME_STEP, else Time.
   * False (with an error) when it is not finite.
   */
  bool RequestedTime(vtkInformation* outInfo, double& t);

#ifndef __VTK_WRAP__
  /**
   * The clouds to bake, in the scene frame of `origin`. The base class makes
   * one cloud from Center and Radius; vtkMiniBayCloudFieldSource scatters
   * many. On failure, returns false with a one-line reason naming the
   * parameter.
   */
  virtual bool BuildClouds(
    const double origin[3], std::vector<minibay::CloudSphere>& clouds, std::string& error);

  /// The requirements on a request of `extent` (see above); false with a one-line reason.
  bool CheckRequest(const int extent[6], std::string& error) const;
#endif

  double Origin[3];
  double Center[3] = { -122.45, 37.77, 1500.0 };
  double Radius = minibay::CloudSourceParameters::Radius.Default;
  double VoxelSize = minibay::CloudSourceParameters::VoxelSize.Default;
  int Octaves = minibay::CloudSourceParameters::Octaves.IntDefault();
  double Persistence = minibay::CloudSourceParameters::Persistence.Default;
  double Lacunarity = minibay::CloudSourceParameters::Lacunarity.Default;
  double Frequency = minibay::CloudSourceParameters::Frequency.Default;
  double NoiseStrength = minibay::CloudSourceParameters::NoiseStrength.Default;
  double FalloffStart = minibay::CloudSourceParameters::FalloffStart.Default;
  double FalloffEnd = minibay::CloudSourceParameters::FalloffEnd.Default;
  double DensityScale = minibay::CloudSourceParameters::DensityScale.Default;
  double Wind[3] = { 1.0, 0.0, 0.0 };
  double WindSpeed = minibay::CloudSourceParameters::WindSpeed.Default;
  int Seed = minibay::CloudSourceParameters::Seed.IntDefault();
  double Time = 0.0;
  double TimeRange[2] = { 0.0, 60.0 };
  int NumberOfTimeSteps = minibay::CloudSourceParameters::NumberOfTimeSteps.IntDefault();
  double MemoryBudget = minibay::CloudSourceParameters::MemoryBudget.Default;
  int NumberOfThreads = minibay::CloudSourceParameters::NumberOfThreads.IntDefault();
  int BakeCount = 0;
  double BakedTime = 0.0;

private:
  vtkMiniBayCloudSource(const vtkMiniBayCloudSource&) = delete;
  void operator=(const vtkMiniBayCloudSource&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
