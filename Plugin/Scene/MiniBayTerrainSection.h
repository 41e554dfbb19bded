// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayTerrainSection.h
 * @brief The scene file's `terrain` section: USGS DEMs, hillshaded, with water.
 */
#ifndef MiniBayTerrainSection_h
#define MiniBayTerrainSection_h

#include "MiniBayScene.h"
#include "MiniBayStyle.h"

#include <vtkActor.h>
#include <vtkMiniBayTerrainSource.h>
#include <vtkStaticCellLocator.h>
#include <vtkSmartPointer.h>


namespace minibay
{
class TerrainSection : public SceneSection
{
public:
  const char* Key() const override { return "terrain"; }
  int Order() const override { return 10; }
  void Parse(const nlohmann::json& value, const JsonReader& reader) override;
  void Build(SceneContext& context) override;

  /// The terrain actor (null when no DEM was found).
  vtkActor* GetActor() const { return this->Actor; }
  vtkMiniBayTerrainSource* GetSource() const { return this->Source; }
  /// Names of the USGS quads the default scene uses, for the "not found" hint.
  static const char* QuadHint();
  /// The terrain's id in the scene catalog.
  static const char* const TerrainId;

private:
  std::vector<std::string> Dems{ "sf_north.dem", "sf_south.dem" };
  long long Triangles = 0;
  double SeaLevel = 0.0;
  bool WaterPlane = true;
  double WaterExtent = 400000.0;
  double Specular = 0.0;
  std::string File;
  std::optional<StyleSettings> Style; ///< the land's own style; the water plane takes the default
  vtkSmartPointer<vtkMiniBayTerrainSource> Source;
  vtkSmartPointer<vtkActor> Actor;
  vtkSmartPointer<vtkActor> Water;
  vtkSmartPointer<vtkStaticCellLocator> Locator;
};
}

#endif
