// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayCloudFieldSource
 * @brief   a cumulus layer: many clouds scattered by a seed, baked into one sparse grid
 *
 * Scatters NumberOfClouds clouds uniformly over a longitude/latitude box
 * within an altitude band, each with a radius drawn from RadiusRange and its
 * own noise phase, and bakes them like vtkMiniBayCloudSource (same density
 * function, noise parameters, time, pieces, threads and budget; overlapping
 * clouds add, clamped to 1). The bake visits only voxels inside some cloud's
 * falloff sphere, so empty sky costs nothing, and the sparse grid stores
 * only the clouds.
 *
 * The scatter is a function of Seed alone (std::mt19937), the same on every
 * platform. Center and Radius of the superclass are not used.
 *
 * @sa vtkMiniBayCloudSource
 */
#ifndef vtkMiniBayCloudFieldSource_h
#define vtkMiniBayCloudFieldSource_h

#include "MiniBayCloudsModule.h" // For export macro
#include "vtkMiniBayCloudSource.h"

class MINIBAYCLOUDS_EXPORT vtkMiniBayCloudFieldSource : public vtkMiniBayCloudSource
{
public:
  static vtkMiniBayCloudFieldSource* New();
  vtkTypeMacro(vtkMiniBayCloudFieldSource, vtkMiniBayCloudSource);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Number of clouds, 1-100000. Default 20.
  vtkSetClampMacro(NumberOfClouds, int, minibay::CloudFieldParameters::NumberOfClouds.IntMin(),
    minibay::CloudFieldParameters::NumberOfClouds.IntMax());
  vtkGetMacro(NumberOfClouds, int);
  ///@}

  ///@{
  /// Longitude range of the cloud centers, degrees. Default [-122.52, -122.36].
  vtkSetVector2Macro(LongitudeRange, double);
  vtkGetVector2Macro(LongitudeRange, double);
  ///@}

  ///@{
  /// Latitude range of the cloud centers, degrees. Default [37.70, 37.82].
  vtkSetVector2Macro(LatitudeRange, double);
  vtkGetVector2Macro(LatitudeRange, double);
  ///@}

  ///@{
  /// Altitude band of the cloud centers, meters. Default [1200, 1800].
  vtkSetVector2Macro(AltitudeRange, double);
  vtkGetVector2Macro(AltitudeRange, double);
  ///@}

  ///@{
  /// Range of the cloud radii, meters (> 0). Default [300, 700].
  vtkSetVector2Macro(RadiusRange, double);
  vtkGetVector2Macro(RadiusRange, double);
  ///@}

protected:
  vtkMiniBayCloudFieldSource();
  ~vtkMiniBayCloudFieldSource() override;

#ifndef __VTK_WRAP__
  bool BuildClouds(const double origin[3], std::vector<minibay::CloudSphere>& clouds,
    std::string& error) override;
#endif

  int NumberOfClouds = minibay::CloudFieldParameters::NumberOfClouds.IntDefault();
  double LongitudeRange[2] = { -122.52, -122.36 };
  double LatitudeRange[2] = { 37.70, 37.82 };
  double AltitudeRange[2] = { 1200.0, 1800.0 };
  double RadiusRange[2] = { 300.0, 700.0 };

private:
  vtkMiniBayCloudFieldSource(const vtkMiniBayCloudFieldSource&) = delete;
  void operator=(const vtkMiniBayCloudFieldSource&) = delete;
};

#endif
