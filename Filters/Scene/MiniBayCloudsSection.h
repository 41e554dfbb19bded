// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayCloudsSection.h
 * @brief The scene file's `clouds` section: one cloud or a cloud field, baked and volume rendered.
 *
 * Holds exactly one of `cloud` (a single vtkMiniBayCloudSource), `field` (a
 * vtkMiniBayCloudFieldSource) or `weather` (a marine layer baked from a
 * forecast's cloud cover: vtkMiniBayWeatherReader into
 * vtkMiniBayWeatherCloudSource, clipped by the terrain; docs/weather.md),
 * with the shared noise parameters beside them.
 * Build() bakes it and adds a volume drawn by vtkMiniBayCloudMapper (settings
 * from the `rendering` object); SetTime() re-bakes for the scene time, or,
 * with SetDriftMode(MoveGrid) (`minibay view`), moves the baked grid with the
 * noise's drift instead (no bake in the frame path; see docs/interactive.md).
 * `minibay bake` uses MakeSource() without rendering.
 */
#ifndef MiniBayCloudsSection_h
#define MiniBayCloudsSection_h

#include "MiniBayCloudRendering.h"
#include "MiniBayScene.h"

#include <MiniBayCloudMapperParameters.h>
#include <MiniBayCloudNoiseSettings.h>
#include <MiniBayCloudParameters.h>

#include <vtkMiniBayCloudSource.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>

namespace minibay
{
class CloudsSection : public SceneSection
{
public:
  const char* Key() const override { return "clouds"; }
  int Order() const override { return 60; }
  void Parse(const nlohmann::json& value, const JsonReader& reader) override;
  void Build(SceneContext& context) override;
  void SetTime(SceneContext& context, double t) override;

  /// How SetTime() animates the clouds.
  enum DriftModes
  {
    Rebake = 0,  ///< bake the field again for each time (default; `minibay render`)
    MoveGrid = 1 ///< translate the grid baked at Build by the noise's drift velocity
  };
  void SetDriftMode(int mode) { this->DriftMode = mode; }
  int GetDriftMode() const { return this->DriftMode; }
  /**
   * The drift of the noise pattern in scene meters per second: the noise is
   * sampled at frequency × x + ŵ × windSpeed × t, so its features move by
   * −ŵ × windSpeed / frequency (zero without wind or frequency).
   */
  void GetDriftVelocity(double velocity[3]) const;

  /// Whether the scene file has a `clouds` section.
  bool IsPresent() const { return this->Present; }
  /// A configured, not yet updated source for the scene frame `frame`.
  vtkSmartPointer<vtkMiniBayCloudSource> MakeSource(vtkMiniBayFrame* frame) const;

  vtkMiniBayCloudSource* GetSource() const { return this->Source; }
  vtkVolume* GetVolume() const { return this->Volume; }

private:
  /// The weather form's source: the reader of `file` into the layer.
  vtkSmartPointer<vtkMiniBayCloudSource> MakeWeatherSource(const double origin[3]) const;
  /// The section's form: exactly one of `cloud`, `field`, `weather`.
  void ParseForm(const nlohmann::json& v, const JsonReader& reader);
  void ParseWeather(const nlohmann::json& w, const JsonReader& reader);

  bool Present = false;
  bool IsField = false;
  bool IsWeather = false;
  std::string File;
  // Shared noise and shape parameters (vtkMiniBayCloudSource's defaults).
  CloudNoiseSettings Noise;
  // Single cloud.
  double Center[3] = { -122.45, 37.77, 1500.0 };
  double Radius = CloudSourceParameters::Radius.Default;
  // Field.
  int Count = CloudFieldParameters::NumberOfClouds.IntDefault();
  double Lon[2] = { -122.52, -122.36 }, Lat[2] = { 37.70, 37.82 };
  double Alt[2] = { 1200.0, 1800.0 }, Radii[2] = { 300.0, 700.0 };
  // Weather (clouds.weather): the file (resolved), the field and the layer.
  struct WeatherSettings
  {
    std::string File, Variable = "TCDC";
    int Level = 0;
    double Base = 50.0, Top = 450.0;
    double Box[4] = { -123.0, 37.0, -121.5, 38.5 };
    double Spacing = 500.0, VerticalVoxelSize = 25.0, EdgeWidth = 0.15, BaseDensity = 0.3;
    double CoverScale = 0.01;
    bool Terrain = true;
    // A 3-D condensate on levels (empty heightVariable: the 2-D cover).
    std::string HeightVariable;
    double HeightScale = 1.0, VerticalSpacing = 250.0, ReferenceWaterContent = 3.0e-4;
    double Altitudes[2] = { 0.0, 12000.0 };
  } Weather;
  // Rendering: opacity per voxel (vtkMiniBayCloudMapper's OpacityPerVoxel).
  double Opacity = CloudMapperParameters::OpacityPerVoxel.Default;
  double Color[3] = { 1.0, 1.0, 1.0 };
  CloudRenderSettings Render;
  // Shadows on the ground (clouds.shadows).
  bool Shadows = true;
  double ShadowStrength = CloudShadowParameters::ShadowStrength.Default;
  int ShadowResolution = CloudShadowParameters::ShadowResolution.IntDefault();

  int DriftMode = Rebake;
  double BuildTime = 0.0; ///< the time baked at Build (MoveGrid)
  bool Baked = false;

  vtkSmartPointer<vtkMiniBayCloudSource> Source;
  vtkSmartPointer<vtkVolume> Volume;
};
}

#endif
