// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayWorldSection.h"

#include "MiniBayMapSection.h"
#include "MiniBayTerrainSection.h"

#include <MiniBayElevationModel.h>
#include <vtkAppendPolyData.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkMatrix4x4.h>
#include <vtkMiniBayFrame.h>
#include <vtkMiniBayModelPlacement.h>
#include <vtkMiniBaySceneCatalog.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPropCollection.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <utility>

#ifndef MINIBAY_DEFAULT_SRTM_DIR
#define MINIBAY_DEFAULT_SRTM_DIR "../shared/data/srtm3"
#endif
#ifndef MINIBAY_DEFAULT_COAST_DIR
#define MINIBAY_DEFAULT_COAST_DIR "../shared/data/coast"
#endif

namespace minibay
{
namespace
{
/// $name if set and not empty, else `fallback`.
std::string EnvOr(const char* name, const std::string& fallback)
{
  const char* env = std::getenv(name);
  return env && *env ? std::string(env) : fallback;
}

bool EndsWith(const std::string& s, const std::string& tail)
{
  return s.size() >= tail.size() &&
    vtksys::SystemTools::LowerCase(s.substr(s.size() - tail.size())) == tail;
}

/**
 * Color `mapper` by the first of `names` the data carries as direct colors
 * (point data first, then cell data); scalars off when it has none.
 */
void ColorBy(vtkPolyDataMapper* mapper, vtkPolyData* data, std::initializer_list<const char*> names)
{
  for (const char* name : names)
  {
    if (data && data->GetPointData()->GetArray(name))
    {
      mapper->SetScalarModeToUsePointFieldData();
    }
    else if (data && data->GetCellData()->GetArray(name))
    {
      mapper->SetScalarModeToUseCellFieldData();
    }
    else
    {
      continue;
    }
    mapper->SelectColorArray(name);
    mapper->SetColorModeToDirectScalars();
    mapper->ScalarVisibilityOn();
    return;
  }
  mapper->ScalarVisibilityOff();
}

/// The coloring of a layer's data: the ground's terrain colors, the roads' class colors.
void ColorLayer(vtkPolyDataMapper* mapper, int layer, vtkPolyData* data)
{
  if (layer == vtkMiniBayWorld::GroundLayer)
  {
    ColorBy(mapper, data, { "TerrainColors", "Colors" });
  }
  else if (layer == vtkMiniBayWorld::RoadsLayer)
  {
    ColorBy(mapper, data, { "Colors" });
  }
  else
  {
    ColorBy(mapper, data, {});
  }
}

/// The polydata an actor draws, in the scene frame (its matrix applied).
vtkSmartPointer<vtkPolyData> DrawnData(vtkActor* actor)
{
  auto* mapper = actor->GetMapper();
  auto* data = mapper ? vtkPolyData::SafeDownCast(mapper->GetInputDataObject(0, 0)) : nullptr;
  if (!data)
  {
    return nullptr;
  }
  auto result = vtkSmartPointer<vtkPolyData>::New();
  vtkMatrix4x4* m = actor->GetMatrix();
  if (m->IsIdentity())
  {
    result->ShallowCopy(data);
    return result;
  }
  vtkNew<vtkTransform> t;
  t->SetMatrix(m);
  vtkNew<vtkTransformPolyDataFilter> tf;
  tf->SetInputData(data);
  tf->SetTransform(t);
  tf->Update();
  result->ShallowCopy(tf->GetOutput());
  return result;
}
}

std::vector<std::string> WorldSection::DefaultTerrain()
{
  return { "N37W123.hgt", "N37W122.hgt", "N38W123.hgt", "N38W122.hgt", "sf_north.dem",
    "sf_south.dem" };
}

void WorldSection::Parse(const nlohmann::json& v, const JsonReader& reader)
{
  const std::string key = "world";
  this->File = reader.GetFile();
  this->Present = true;
  reader.RequireObject(v, key);
  reader.CheckKeys(v, key,
    { "terrain", "tiles", "land", "box", "maxScreenError", "memoryBudget", "threads", "style" });
  if (v.contains("terrain"))
  {
    const auto& files = v.at("terrain");
    if (!files.is_array() || files.empty())
    {
      reader.Fail("world.terrain", "expected a non-empty array of raster or DEM file names");
    }
    this->Terrain.clear();
    for (size_t i = 0; i < files.size(); ++i)
    {
      if (!files[i].is_string() || files[i].get<std::string>().empty())
      {
        reader.Fail(JsonReader::Index("world.terrain", i), "expected a file name");
      }
      if (files[i].get<std::string>().find('\0') != std::string::npos)
      {
        reader.Fail(JsonReader::Index("world.terrain", i), "holds a NUL character (\\u0000)");
      }
      this->Terrain.push_back(files[i].get<std::string>());
    }
  }
  this->Tiles = reader.String(v, "tiles", key, "");
  this->Land = reader.String(v, "land", key, "");
  ParseLonLatBox(v, "box", key, reader, this->Box);
  // The ranges of vtkMiniBayWorld's clamps, as errors here.
  this->MaxScreenError = reader.Number(v, "maxScreenError", key, 2.0, 0.25, 1000.0);
  this->MemoryBudget = reader.Number(v, "memoryBudget", key, 768.0, 16.0, 1048576.0);
  this->Threads = reader.Integer(v, "threads", key, 0, 0, 64);
  this->Style = ParseOptionalStyle(v, "style", key, reader);
}

std::vector<std::string> WorldSection::FindTerrain(SceneContext& ctx) const
{
  // Relative names: .hgt in the SRTM folder, the rest in the DEM folder.
  std::vector<std::string> found;
  std::vector<std::pair<std::string, std::string>> missing; // folder, names (in the file's order)
  for (const std::string& name : this->Terrain)
  {
    std::string path = name;
    if (!vtksys::SystemTools::FileIsFullPath(name))
    {
      const std::string dir =
        EndsWith(name, ".hgt") ? EnvOr("MINIBAY_SRTM_DIR", MINIBAY_DEFAULT_SRTM_DIR) : ctx.DemDir;
      path = dir + "/" + name;
    }
    if (vtksys::SystemTools::FileExists(path, true))
    {
      found.push_back(path);
      continue;
    }
    const std::string folder = vtksys::SystemTools::GetFilenamePath(path);
    const std::string file = vtksys::SystemTools::GetFilenameName(path);
    auto it = std::find_if(missing.begin(), missing.end(),
      [&folder](const std::pair<std::string, std::string>& m) { return m.first == folder; });
    if (it == missing.end())
    {
      missing.emplace_back(folder, file);
    }
    else
    {
      it->second += ", " + file;
    }
  }
  for (const auto& m : missing)
  {
    ctx.Warnings.push_back("world.terrain: not found in " + m.first + ": " + m.second +
      " (set MINIBAY_SRTM_DIR for .hgt, MINIBAY_DEM_DIR for .dem, or give full "
      "paths). Drawing the rest of the world.");
  }
  return found;
}

std::string WorldSection::FindFolder(SceneContext& ctx, const std::string& given,
  const std::string& fallback, const char* key, bool folder) const
{
  std::string path = given.empty() ? fallback : given;
  if (!given.empty() && !vtksys::SystemTools::FileIsFullPath(given))
  {
    path = ctx.SceneDir + "/" + given;
  }
  const bool exists = folder ? vtksys::SystemTools::FileIsDirectory(path)
                             : vtksys::SystemTools::FileExists(path, true);
  if (exists)
  {
    return path;
  }
  const std::string what = folder ? "folder " + path + " not found"
                                  : "not found in " + vtksys::SystemTools::GetFilenamePath(path) +
      ": " + vtksys::SystemTools::GetFilenameName(path);
  const std::string hint = folder ? " (set MINIBAY_OSM_DIR or world.tiles); the world has no "
                                    "buildings or roads."
                                  : " (set MINIBAY_COAST_DIR or world.land); water from the "
                                    "terrain's sea level alone.";
  ctx.Warnings.push_back(std::string("world.") + key + ": " + what + hint);
  return std::string();
}

void WorldSection::Build(SceneContext& ctx)
{
  if (!this->Present)
  {
    return;
  }
  ctx.HasWorld = true; // the terrain section stands aside
  this->Snapshot = !ctx.Windowed;
  this->MakeMaterials();
  const std::vector<std::string> terrain = this->FindTerrain(ctx);
  const std::string tiles =
    this->FindFolder(ctx, this->Tiles, ResolveOsmDir("", ctx) + "/tiles", "tiles", true);
  const std::string land = this->FindFolder(ctx, this->Land,
    EnvOr("MINIBAY_COAST_DIR", MINIBAY_DEFAULT_COAST_DIR) + "/gshhg_land_bayarea.geojson", "land",
    false);
  if (terrain.empty())
  {
    ctx.Warnings.push_back("world: no terrain file found; the world is not drawn.");
    return;
  }
  this->World = vtkSmartPointer<vtkMiniBayWorld>::New();
  for (const std::string& f : terrain)
  {
    this->World->AddTerrainFile(f.c_str());
  }
  this->World->SetTileFolder(tiles.empty() ? nullptr : tiles.c_str());
  this->World->SetLandFile(land.empty() ? nullptr : land.c_str());
  this->World->SetOrigin(ctx.Frame->GetOrigin());
  this->World->SetLonLatBox(this->Box);
  this->World->SetMaxScreenError(this->MaxScreenError);
  this->World->SetMemoryBudget(this->MemoryBudget);
  this->World->SetNumberOfThreads(this->Threads);
  this->World->SetWaitForTiles(this->WaitForTiles || this->Snapshot);
  SceneContext* context = &ctx; // the scene owns both the context and this section
  this->World->SetActorFactory(
    [this, context](int layer, vtkPolyData* data) { return this->MakeActor(*context, layer, data); });
  std::string error;
  if (!this->World->Initialize(&error))
  {
    throw SceneError(this->File + ": world: " + error);
  }
  this->RegisterGround(ctx);
  if (this->Snapshot)
  {
    for (int layer = 0; layer < vtkMiniBayWorld::NumberOfLayers; ++layer)
    {
      vtkNew<vtkPolyData> empty;
      this->SnapshotActors[layer] = this->MakeActor(ctx, layer, empty);
      ctx.Renderer->AddActor(this->SnapshotActors[layer]);
    }
  }
  else
  {
    this->World->AttachTo(ctx.Renderer);
  }
  if (!tiles.empty())
  {
    AddMapAttribution(ctx);
  }
}

void WorldSection::MakeMaterials()
{
  // The terrain section's ground, the buildings section's walls, the map's roads.
  for (auto& m : this->Materials)
  {
    m = vtkSmartPointer<vtkProperty>::New();
  }
  vtkProperty* ground = this->Materials[vtkMiniBayWorld::GroundLayer];
  ground->SetAmbient(1.0);
  ground->SetDiffuse(0.72);
  ground->SetSpecular(0.0);
  vtkProperty* buildings = this->Materials[vtkMiniBayWorld::BuildingsLayer];
  buildings->SetColor(0.84, 0.81, 0.76);
  buildings->SetAmbient(0.55);
  buildings->SetDiffuse(0.75);
  buildings->SetSpecular(0.05);
  vtkProperty* roads = this->Materials[vtkMiniBayWorld::RoadsLayer];
  roads->SetAmbient(0.9);
  roads->SetDiffuse(0.5);
}

vtkSmartPointer<vtkActor> WorldSection::MakeActor(
  const SceneContext& ctx, int layer, vtkPolyData* data) const
{
  vtkSmartPointer<vtkPolyDataMapper> mapper = MakeStyledMapper(this->Style, ctx);
  mapper->SetInputData(data);
  ColorLayer(mapper, layer, data);
  if (layer == vtkMiniBayWorld::RoadsLayer)
  {
    // The ribbons lie on the ground: pulled toward the eye (as the transit
    // lines), not left to depth precision, so every door draws them on top.
    mapper->SetResolveCoincidentTopologyToPolygonOffset();
    mapper->SetRelativeCoincidentTopologyPolygonOffsetParameters(-1.0, -8.0);
  }
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  if (layer >= 0 && layer < vtkMiniBayWorld::NumberOfLayers)
  {
    actor->SetProperty(this->Materials[layer]);
  }
  return actor;
}

void WorldSection::RegisterGround(SceneContext& ctx)
{
  // The coarse ground carrying the elevation model is the catalog's "terrain":
  // what clamps to the ground clamps to the whole Bay's.
  vtkMiniBaySceneCatalog* catalog = ctx.Catalog;
  catalog->SetOrigin(ctx.Frame->GetOrigin());
  if (!catalog->AddEntry(TerrainSection::TerrainId, this->World->GetGround()))
  {
    throw SceneError(this->File + ": world: the id '" + std::string(TerrainSection::TerrainId) +
      "' is already used in the scene catalog");
  }
  const double* origin = ctx.Frame->GetOrigin();
  catalog->SetModelAxes(TerrainSection::TerrainId, vtkMiniBayModelPlacement::Z_UP);
  catalog->SetPosition(TerrainSection::TerrainId, origin[0], origin[1], 0.0);
  catalog->SetShading(TerrainSection::TerrainId, ResolveStyle(this->Style, ctx).Name);
  UpdateOrThrow(catalog->GetPlacement(TerrainSection::TerrainId), this->File + ": world");

  // The scene's own ground lookups (labels, the viewer's clearance): the model itself.
  std::shared_ptr<const ElevationModel> model = this->World->GetElevationModel();
  const std::array<double, 3> o{ origin[0], origin[1], origin[2] };
  ctx.TerrainHeight = [model, o](double x, double y, double& z) {
    const double xyz[3] = { x, y, 0.0 };
    double lla[3], p[3];
    if (!model || !vtkMiniBayFrame::SceneToGeographic(o.data(), xyz, lla) ||
      !model->Height(lla[0], lla[1], lla[2]) || !vtkMiniBayFrame::GeographicToScene(o.data(), lla, p))
    {
      return false;
    }
    z = p[2];
    return true;
  };
}

void WorldSection::CameraPlaced(SceneContext& ctx)
{
  if (!this->World)
  {
    return;
  }
  if (this->Snapshot)
  {
    this->TakeSnapshot(ctx);
  }
  else
  {
    // The first view's tiles, and the clipping range that holds them.
    this->World->Update(ctx.Renderer);
    ctx.Renderer->ResetCameraClippingRange();
  }
  for (const std::string& w : this->World->TakeWarnings())
  {
    ctx.Warnings.push_back("world: " + w);
  }
  if (this->Snapshot)
  {
    // The snapshot is all there is to draw: the tile cache and its workers
    // go (the ground and the elevation model stay with the catalog).
    this->World = nullptr;
  }
}

void WorldSection::TakeSnapshot(SceneContext& ctx)
{
  // The scene's camera at the scene's size, in a renderer of its own (the
  // window is never drawn: it only gives the view its size).
  vtkNew<vtkRenderer> renderer;
  renderer->SetActiveCamera(ctx.Renderer->GetActiveCamera());
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(ctx.WindowSize[0], ctx.WindowSize[1]);
  window->AddRenderer(renderer);
  this->World->Update(renderer);
  vtkNew<vtkPropCollection> shown;
  this->World->GetShownActors(shown);
  vtkNew<vtkAppendPolyData> merged[vtkMiniBayWorld::NumberOfLayers];
  int count[vtkMiniBayWorld::NumberOfLayers] = { 0, 0, 0 };
  shown->InitTraversal();
  while (vtkProp* prop = shown->GetNextProp())
  {
    auto* actor = vtkActor::SafeDownCast(prop);
    for (int layer = 0; actor && layer < vtkMiniBayWorld::NumberOfLayers; ++layer)
    {
      vtkSmartPointer<vtkPolyData> data =
        actor->GetProperty() == this->Materials[layer] ? DrawnData(actor) : nullptr;
      if (data && data->GetNumberOfCells() > 0)
      {
        merged[layer]->AddInputData(data);
        ++count[layer];
      }
    }
  }
  this->World->Detach();
  window->RemoveRenderer(renderer);
  for (int layer = 0; layer < vtkMiniBayWorld::NumberOfLayers; ++layer)
  {
    vtkActor* actor = this->SnapshotActors[layer];
    vtkNew<vtkPolyData> data;
    if (count[layer] > 0)
    {
      merged[layer]->Update();
      data->ShallowCopy(merged[layer]->GetOutput());
    }
    auto* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
    mapper->SetInputData(data);
    ColorLayer(mapper, layer, data);
    actor->SetVisibility(count[layer] > 0);
  }
}

vtkActor* WorldSection::GetSnapshotActor(int layer) const
{
  return layer >= 0 && layer < vtkMiniBayWorld::NumberOfLayers ? this->SnapshotActors[layer].Get()
                                                                 : nullptr;
}
}
