// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayTerrainSection.h
 * @brief The scene file's `terrain` section: USGS DEMs, hillshaded, with water.
 *
 * The terrain is drawn in its own colors (vtkMiniBayTerrainSource's
 * `TerrainColors`, direct scalars) and is the scene catalog's "terrain"
 * entry, which the sections that clamp to the ground connect to their
 * filters' terrain ports (models, trains, transit, the city).
 */
#ifndef MiniBayTerrainSection_h
#define MiniBayTerrainSection_h

#include "MiniBayScene.h"
#include "MiniBayStyle.h"
#include "MiniBayTerrainParameters.h"
#include "MiniBayTerrainProbe.h"

#include <vtkActor.h>
#include <vtkMiniBayTerrainSource.h>
#include <vtkSmartPointer.h>

#include <algorithm>


namespace minibay
{
class TerrainSection : public SceneSection
{
public:
  const char* Key() const override { return "terrain"; }
  int Order() const override { return 10; }
  void Parse(const nlohmann::json& value, const JsonReader& reader) override;
  void Build(SceneContext& context) override;
  /// Moving: a coarse terrain (about InteractiveTriangles) stands in for the full mesh.
  void SetInteracting(SceneContext& context, bool interacting) override;

  /// The terrain actor (null when no DEM was found).
  vtkActor* GetActor() const { return this->Actor; }
  vtkMiniBayTerrainSource* GetSource() const { return this->Source; }
  /// The coarse terrain drawn while interacting (null until the first interaction).
  vtkActor* GetInteractiveActor() const { return this->CoarseActor; }
  /// Triangles of the coarse terrain (vtkMiniBayTerrainLOD's TargetTriangleCount). Default 150000.
  void SetInteractiveTriangles(long long n) { this->InteractiveTriangles = std::max(2LL, n); }
  /// Names of the USGS quads the default scene uses, for the "not found" hint.
  static const char* QuadHint();
  /// The terrain's id in the scene catalog.
  static const char* const TerrainId;

private:
  std::vector<std::string> Dems{ "sf_north.dem", "sf_south.dem" };
  // The terrain source's defaults (MiniBayTerrainParameters.h).
  long long Triangles = TerrainSourceParameters::TargetTriangleCount.IntDefault();
  double SeaLevel = TerrainSourceParameters::SeaLevel.Default;
  bool WaterPlane = true;
  double WaterExtent = 400000.0;
  double Specular = 0.0;
  std::string File;
  std::optional<StyleSettings> Style; ///< the land's own style; the water plane takes the default
  vtkSmartPointer<vtkMiniBayTerrainSource> Source;
  vtkSmartPointer<vtkActor> Actor;
  vtkSmartPointer<vtkActor> Water;
  std::shared_ptr<const TerrainProbe> Probe;
  vtkSmartPointer<vtkActor> CoarseActor;
  long long InteractiveTriangles = TerrainLODParameters::TargetTriangleCount.IntDefault();

  /// Build's phases: the DEMs' paths (a warning for each missing one), the
  /// terrain (source, catalog entry, actor, ground lookup), the water plane.
  std::vector<std::string> FindDems(SceneContext& context) const;
  void BuildTerrain(SceneContext& context, const std::vector<std::string>& dems);
  void BuildWater(SceneContext& context);
};
}

#endif
