// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayWeatherCloudSource
 * @brief   a stratus layer (the marine layer) baked from a forecast's cloud cover
 *
 * Turns a 2-D cloud cover grid (vtkMiniBayWeatherReader's output, input
 * port 0, in percent unless CoverScale says otherwise) into the density
 * that vtkMiniBayCloudSource bakes: the same output (vtkImageData in the
 * scene frame, float point scalars `density` in [0, 1], a sparse OpenVDB
 * grid from GetGrid()), so vtkMiniBayCloudMapper, the cloud shadows and
 * vtkMiniBayVDBWriter take it unchanged. The rule is MiniBayWeatherLayer.h's:
 * a flat-topped layer from BaseAltitude to TopAltitude whose liquid water
 * rises with height; the cover, interpolated by a cubic B-spline, decides
 * each column through the project's fractal noise turned into uniform ranks,
 * so the edges of the forecast's 2.5 km cells are eroded at the noise's
 * scale while the covered fraction stays the cover (as Nubis does with its
 * weather maps). The wind (Wind, WindSpeed: the noise's drift, as
 * vtkMiniBayCloudSource's) moves the pattern with Time.
 *
 * A 3-D input (z extent of more than one point) is a condensate field
 * instead (cloud water mixing ratio, kg/kg, as vtkMiniBayWeatherReader gives
 * GFS's CLWMR or WRF's QCLOUD on levels): it is sampled trilinearly and its
 * density is the liquid water content q · ρ_air(altitude) over
 * ReferenceWaterContent (MiniBayWeatherLayer.h), over the input's own
 * altitudes; the layer's altitudes, cover and noise are not used.
 *
 * Optional input port 1 takes the terrain (vtkPolyData in the same frame,
 * vtkMiniBayTerrainSource's): the density is 0 at and below the ground, so
 * ridges above TopAltitude stand out of the layer. SetGroundFunction() does
 * the same from C++ with any height lookup.
 *
 * The lattice: VoxelSize meters across (superclass property; 100 here by
 * default), VerticalVoxelSize meters up, point (i, j, k) at (i·VoxelSize,
 * j·VoxelSize, k·VerticalVoxelSize), over the cover grid's box and the
 * layer's altitudes. Sub-extents (CAN_PRODUCE_SUB_EXTENT) bake only their
 * voxels, indexed globally. The dense output must fit MemoryBudget and,
 * twice over, this process's memory: checked before allocating.
 *
 * Superclass properties used: Origin (must equal the cover's frame),
 * VoxelSize, Octaves, Persistence, Lacunarity, Frequency (default 1/1500
 * here), DensityScale, Wind, WindSpeed, Seed, Time, TimeRange,
 * NumberOfTimeSteps, MemoryBudget, NumberOfThreads. Center, Radius,
 * NoiseStrength and the falloff are not used.
 *
 * @sa vtkMiniBayWeatherReader vtkMiniBayCloudSource vtkMiniBayCloudMapper
 */
#ifndef vtkMiniBayWeatherCloudSource_h
#define vtkMiniBayWeatherCloudSource_h

#include "MiniBayWeatherModule.h" // For export macro
#include "vtkMiniBayCloudSource.h"

#ifndef __VTK_WRAP__
#include <functional> // For SetGroundFunction
namespace minibay
{
class CoverGrid;
struct WeatherLayerParameters;
}
#endif

class vtkImageData;
class vtkPolyData;

class MINIBAYWEATHER_EXPORT vtkMiniBayWeatherCloudSource : public vtkMiniBayCloudSource
{
public:
  static vtkMiniBayWeatherCloudSource* New();
  vtkTypeMacro(vtkMiniBayWeatherCloudSource, vtkMiniBayCloudSource);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The layer's base altitude in meters, -500-20000. Default 50.
  vtkSetClampMacro(BaseAltitude, double, -500.0, 20000.0);
  vtkGetMacro(BaseAltitude, double);
  ///@}

  ///@{
  /// The layer's flat top in meters, above BaseAltitude, -500-20000. Default 450.
  vtkSetClampMacro(TopAltitude, double, -500.0, 20000.0);
  vtkGetMacro(TopAltitude, double);
  ///@}

  ///@{
  /// Vertical lattice spacing in meters, 1-1000. Default 25.
  vtkSetClampMacro(VerticalVoxelSize, double, 1.0, 1000.0);
  vtkGetMacro(VerticalVoxelSize, double);
  ///@}

  ///@{
  /// Width of the columns' soft edge, in noise ranks, 0.001-1. Default 0.15.
  vtkSetClampMacro(EdgeWidth, double, 0.001, 1.0);
  vtkGetMacro(EdgeWidth, double);
  ///@}

  ///@{
  /// Density at the base relative to the top's (liquid water rises with height), 0-1. Default 0.3.
  vtkSetClampMacro(BaseDensity, double, 0.0, 1.0);
  vtkGetMacro(BaseDensity, double);
  ///@}

  ///@{
  /// Factor from the cover's unit to a fraction, 0-1e6: 0.01 for percent (default), 1 for fractions.
  vtkSetClampMacro(CoverScale, double, 0.0, 1.0e6);
  vtkGetMacro(CoverScale, double);
  ///@}

  ///@{
  /**
   * 3-D input (a condensate mixing ratio in kg/kg on levels, e.g.
   * vtkMiniBayWeatherReader with HeightVariable): the liquid water content,
   * kg/m³, that density 1 stands for, 1e-6-0.01. Default 3e-4 (0.3 g/m³).
   */
  vtkSetClampMacro(ReferenceWaterContent, double, 1.0e-6, 0.01);
  vtkGetMacro(ReferenceWaterContent, double);
  ///@}

  ///@{
  /// The cover's point array; empty (default): the active scalars.
  vtkSetStringMacro(CoverArrayName);
  vtkGetStringMacro(CoverArrayName);
  ///@}

  /// The terrain (vtkPolyData, scene frame) on port 1; null removes it.
  void SetTerrainConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

#ifndef __VTK_WRAP__
  /// Ground height under scene (x, y), false where none; empty (default): only port 1's terrain.
  void SetGroundFunction(std::function<bool(double, double, double&)> ground);

  /// The sparse grid of the last bake, or null (shared: deep-copy before changing it).
  openvdb::FloatGrid::Ptr GetGrid() const override;
#endif

  /// Voxels of the last bake (nx · ny · nz) and those with density > 0.
  vtkGetMacro(VoxelCount, double);
  vtkGetMacro(CloudyVoxelCount, double);

protected:
  vtkMiniBayWeatherCloudSource();
  ~vtkMiniBayWeatherCloudSource() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double BaseAltitude = 50.0;
  double TopAltitude = 450.0;
  double VerticalVoxelSize = 25.0;
  double EdgeWidth = 0.15;
  double BaseDensity = 0.3;
  double CoverScale = 0.01;
  double ReferenceWaterContent = 3.0e-4;
  char* CoverArrayName = nullptr;
  double VoxelCount = 0.0;
  double CloudyVoxelCount = 0.0;

private:
  vtkMiniBayWeatherCloudSource(const vtkMiniBayWeatherCloudSource&) = delete;
  void operator=(const vtkMiniBayWeatherCloudSource&) = delete;

#ifndef __VTK_WRAP__
  /// Terrain heights per column of `extent` (port 1, else the ground function), empty for
  /// none; the last bake's when nothing they depend on changed.
  void Ground(vtkPolyData* terrain, const int extent[6], std::vector<float>& ground);
  /// The heights themselves, probed column by column.
  void ProbeColumns(vtkPolyData* terrain, const int extent[6], std::vector<float>& ground) const;
  minibay::CloudNoiseParameters NoiseParameters() const;
  minibay::WeatherLayerParameters LayerParameters() const;
  /// The 2-D cover's layer into `out` over `extent` at time t.
  void BakeLayer(const minibay::CoverGrid& cover, double t, const int extent[6],
    const std::vector<float>& ground, float* out) const;
  /// The 3-D input's bake into `out` over `extent`.
  void BakeCondensate(vtkImageData* input, const int extent[6], const std::vector<float>& ground,
    float* out) const;
  /// The frame and the layer's parameters as field data.
  void Stamp(vtkImageData* output, double t, double coverMean) const;
#endif

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
