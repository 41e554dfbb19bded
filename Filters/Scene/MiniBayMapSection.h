// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayMapSection.h
 * @brief The scene file's `map` section: OpenStreetMap land and water, land
 * cover, draped roads and rail, and labels on the terrain.
 *
 * Reads `sf/land.geojson`, `sf/landcover.geojson`, `sf/transportation.geojson.gz`
 * and the label layers from the OSM folder (`map.dir`, else
 * $MINIBAY_OSM_DIR, else the build's default `../shared/data/osm`). Without
 * the data the scene renders with a warning. Every scene that draws map or
 * building data carries the credit "© OpenStreetMap contributors".
 */
#ifndef MiniBayMapSection_h
#define MiniBayMapSection_h

#include "MiniBayScene.h"
#include "MiniBayStyle.h"

#include <vtkActor.h>
#include <MiniBayMapParameters.h>
#include <vtkActor2D.h>
#include <vtkMiniBayLabels.h>
#include <vtkMiniBayMapLayerReader.h>
#include <vtkSmartPointer.h>

#include <optional>
#include <string>
#include <vector>

namespace minibay
{
/// The OSM folder: `explicitDir` (relative to the scene file's folder) if
/// given, else $MINIBAY_OSM_DIR, else the build's default.
std::string ResolveOsmDir(const std::string& explicitDir, const SceneContext& context);

/// Adds the "© OpenStreetMap contributors" credit to the scene once.
void AddMapAttribution(SceneContext& context);

/// Parses a [west, south, east, north] lon/lat box at `key` of `obj` (kept if absent).
void ParseLonLatBox(const nlohmann::json& obj, const char* key, const std::string& path,
  const JsonReader& reader, double box[4]);

class MapSection : public SceneSection
{
public:
  const char* Key() const override { return "map"; }
  int Order() const override { return 20; } // after the terrain, before buildings and models
  void Parse(const nlohmann::json& value, const JsonReader& reader) override;
  void Build(SceneContext& context) override;
  /// Moving: only the roads at least InteractiveRoadWidth wide are drawn.
  void SetInteracting(SceneContext& context, bool interacting) override;
  /// The roads' actor (null without roads) and its stand-in while interacting (null until then).
  vtkActor* GetRoadActor() const { return this->RoadActor; }
  vtkActor* GetInteractiveRoadActor() const { return this->MajorRoadActor; }
  ///@{
  /// Narrowest road (ribbon width, m) drawn while interacting (vtkMiniBayRoadsLOD's
  /// MinimumWidth). Default 12: motorway, trunk and primary (vtkMiniBayDrape's
  /// class widths); the secondary, tertiary and minor streets are most of the
  /// triangles, and the software renderer's vertex work grows with them.
  void SetInteractiveRoadWidth(double w) { this->InteractiveRoadWidth = w; }
  double GetInteractiveRoadWidth() const { return this->InteractiveRoadWidth; }
  ///@}

  /// The default box: San Francisco (lon/lat, degrees).
  static constexpr double DefaultBox[4] = { -122.52, 37.70, -122.35, 37.84 };

private:
  bool Present = false; ///< built only when the scene file has the section
  std::string File;
  std::string Dir;
  double Box[4] = { DefaultBox[0], DefaultBox[1], DefaultBox[2], DefaultBox[3] };
  bool Ground = true;
  bool Roads = true;
  std::vector<std::string> RoadClasses; ///< empty: every class
  double WidthScale = DrapeParameters::WidthScale.Default;
  bool Labels = true;
  std::vector<std::string> LabelLayers{ "place", "mountain_peak" };
  int LabelSize = MapLabelsParameters::FontSize.IntDefault();
  int MaxLabels = MapLabelsParameters::MaximumNumberOfLabels.IntDefault();
  std::optional<StyleSettings> Style;
  vtkSmartPointer<vtkActor> RoadActor;
  vtkSmartPointer<vtkActor> MajorRoadActor;
  double InteractiveRoadWidth = RoadsLODParameters::MinimumWidth.Default;
  vtkSmartPointer<vtkMiniBayLabels> LabelActor;

  /// One layer of the OSM folder in the scene frame, inside Box (updated; a failure throws).
  vtkSmartPointer<vtkMiniBayMapLayerReader> ReadLayer(SceneContext& context,
    const std::string& dir, const std::string& file, const std::string& filter) const;
  /// Build's phases: the painted terrain, the draped roads, the labels.
  void BuildGround(SceneContext& context, const std::string& dir);
  void BuildRoads(SceneContext& context, const std::string& dir);
  void BuildLabels(SceneContext& context, const std::string& dir, vtkPolyData* terrain);
};
}

#endif
