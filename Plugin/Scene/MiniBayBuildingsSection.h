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

#include <vtkActor.h>
#include <vtkMiniBayBuildings.h>
#include <vtkMiniBayBuildingsLOD.h>
#include <vtkSmartPointer.h>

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
  double MinPixels = 1.5;
  std::optional<StyleSettings> Style;
  vtkSmartPointer<vtkMiniBayBuildings> Filter;
  vtkSmartPointer<vtkMiniBayBuildingsLOD> LOD;
  vtkSmartPointer<vtkActor> Actor;
};
}

#endif
