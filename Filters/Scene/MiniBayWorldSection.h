// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayWorldSection.h
 * @brief The scene file's `world` section: the whole Bay as streamed tiles
 * (vtkMiniBayWorld), terrain and city drawn at the level each view asks for.
 *
 * The world's coarse ground (vtkMiniBayWorld::GetGround, carrying the
 * elevation model) is the scene catalog's "terrain" entry, so models,
 * trains, transit and labels clamp to the whole Bay's ground; the scene's
 * TerrainHeight answers from the elevation model. The `terrain` section
 * builds nothing in a scene with a world (and the two keys together are an
 * error).
 *
 * Two ways to draw it:
 * - in a window (Scene::Build: `minibay render`, `minibay view`, the tests)
 *   the world is attached to the renderer and keeps its tile actors for
 *   every render's camera; WaitForTiles (default on) makes a still frame
 *   complete and the same on every run, `minibay view` turns it off and
 *   draws the tiles as they arrive;
 * - without one (Scene::BuildObjects alone: vtkMiniBaySceneReader, so
 *   pvpython and ParaView) the world is a snapshot: the tiles of the scene's
 *   own camera and size, all loaded, merged into one actor per layer
 *   (ground, buildings, roads), which are the scene's objects.
 *
 * Missing data is a warning naming the folder, and the rest is drawn.
 */
#ifndef MiniBayWorldSection_h
#define MiniBayWorldSection_h

#include "MiniBayScene.h"
#include "MiniBayStyle.h"

#include <vtkActor.h>
#include <vtkMiniBayWorld.h>
#include <vtkProperty.h>
#include <vtkSmartPointer.h>

#include <optional>
#include <string>
#include <vector>

namespace minibay
{
class WorldSection : public SceneSection
{
public:
  const char* Key() const override { return "world"; }
  /// After the style and haze, before the terrain (10), map (20), buildings (30) and models: the ground exists when they build.
  int Order() const override { return 8; }
  void Parse(const nlohmann::json& value, const JsonReader& reader) override;
  void Build(SceneContext& context) override;
  /// Loads the first view's tiles (windowed) or takes the snapshot (without a window).
  void CameraPlaced(SceneContext& context) override;

  /// Whether the scene file has the section.
  bool IsPresent() const { return this->Present; }
  /// Still frames wait for every tile they need (before Build). Default on; `minibay view` turns it off.
  void SetWaitForTiles(bool wait) { this->WaitForTiles = wait; }
  bool GetWaitForTiles() const { return this->WaitForTiles; }
  /// The world (null before Build, or when none of its terrain files was found).
  vtkMiniBayWorld* GetWorld() const { return this->World; }
  /// The snapshot's merged actors (ground, buildings, roads; null in a window).
  vtkActor* GetSnapshotActor(int layer) const;

  /// The default terrain: the four SRTM tiles of the Bay, then the two USGS quads of San Francisco.
  static std::vector<std::string> DefaultTerrain();

private:
  bool Present = false;
  bool WaitForTiles = true;
  bool Snapshot = false;
  std::string File;
  std::vector<std::string> Terrain = DefaultTerrain();
  std::string Tiles;
  std::string Land;
  double Box[4] = { 0, 0, 0, 0 };
  double MaxScreenError = 2.0;
  double MemoryBudget = 768.0;
  int Threads = 0;
  std::optional<StyleSettings> Style;
  vtkSmartPointer<vtkMiniBayWorld> World;
  /// One property per layer, shared by its tile actors (and the snapshot's).
  vtkSmartPointer<vtkProperty> Materials[vtkMiniBayWorld::NumberOfLayers];
  vtkSmartPointer<vtkActor> SnapshotActors[vtkMiniBayWorld::NumberOfLayers];

  /// Build's phases: the files found (warnings for the rest), the world, the ground.
  std::vector<std::string> FindTerrain(SceneContext& context) const;
  std::string FindFolder(SceneContext& context, const std::string& given, const std::string& fallback,
    const char* key, bool folder) const;
  void MakeMaterials();
  void RegisterGround(SceneContext& context);
  /// A tile layer's actor: the scene's style, the layer's material and coloring.
  vtkSmartPointer<vtkActor> MakeActor(const SceneContext& context, int layer, vtkPolyData* data) const;
  /// Without a window: the tiles of the scene's camera, merged per layer into SnapshotActors.
  void TakeSnapshot(SceneContext& context);
};
}

#endif
