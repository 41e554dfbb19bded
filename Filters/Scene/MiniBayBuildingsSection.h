// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayBuildingsSection.h
 * @brief The scene file's `buildings` section: OpenStreetMap footprints
 * extruded on the terrain, one merged polydata drawn by one actor.
 */
#ifndef MiniBayBuildingsSection_h
#define MiniBayBuildingsSection_h

#include "MiniBayScene.h"
#include "MiniBayStyle.h"

#include <MiniBayMapParameters.h>
#include <vtkActor.h>
#include <vtkMiniBayBuildings.h>
#include <vtkMiniBayBuildingsLOD.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <optional>
#include <string>

namespace minibay
{
class BuildingsSection : public SceneSection
{
public:
  const char* Key() const override { return "buildings"; }
  int Order() const override { return 30; }
  void Parse(const nlohmann::json& value, const JsonReader& reader) override;
  void Build(SceneContext& context) override;
  /**
   * Moving: the culling keeps the camera of the interaction's start (no
   * re-cull and re-upload per frame) and culls at InteractiveMinPixels;
   * still again, MinPixels for the camera of each render.
   */
  void SetInteracting(SceneContext& context, bool interacting) override;
  bool GetInteracting() const { return this->Interacting; }
  /// The on-screen height (pixels) below which buildings are culled while interacting. Default 4.
  void SetInteractiveMinPixels(double px) { this->InteractiveMinPixels = std::max(0.0, px); }

  vtkMiniBayBuildings* GetFilter() const { return this->Filter; }
  vtkMiniBayBuildingsLOD* GetLOD() const { return this->LOD; }
  vtkActor* GetActor() const { return this->Actor; }

private:
  bool Present = false; ///< built only when the scene file has the section
  std::string File;
  std::string Dir;
  std::string Source = "sf/building.geojson.gz";
  double Box[4] = { -122.52, 37.70, -122.35, 37.84 };
  double Color[3] = { 0.84, 0.81, 0.76 };
  double MinPixels = BuildingsLODParameters::MinPixels.Default;
  double InteractiveMinPixels = 4.0;
  bool Interacting = false;
  std::optional<StyleSettings> Style;
  vtkSmartPointer<vtkMiniBayBuildings> Filter;
  vtkSmartPointer<vtkMiniBayBuildingsLOD> LOD;
  vtkSmartPointer<vtkActor> Actor;
};
}

#endif
