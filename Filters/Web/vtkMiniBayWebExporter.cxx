// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayWebExporter.h"

#include "MiniBayScene.h"
#include "MiniBayCloudsSection.h"
#include "MiniBayTileSelection.h"
#include "MiniBayTransitSection.h"
#include "MiniBayWebFrame.h"
#include "MiniBayWebGLB.h"
#include "MiniBayWebTiles.h"
#include "MiniBayWorldSection.h"
#include "vtkMiniBayWorld.h"

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkAbstractVolumeMapper.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMapper.h>
#include <vtkPointData.h>
#include <vtkVolume.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkMiniBayWebExporter);

namespace fs = std::filesystem;
using minibay::TileKey;

namespace
{
/// One tile of the tileset: its key, error, children and box (ENU of the root).
struct WebTile
{
  TileKey Key;
  double Error = 0.0;
  std::vector<int> Children;
  double Bounds[6] = { std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest(),
    std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest(),
    std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest() };
  bool HasContent = false;
};

bool ValidBounds(const double b[6])
{
  return b[0] <= b[1] && b[2] <= b[3] && b[4] <= b[5];
}

void Merge(double into[6], const double b[6])
{
  for (int c = 0; c < 3; ++c)
  {
    into[2 * c] = std::min(into[2 * c], b[2 * c]);
    into[2 * c + 1] = std::max(into[2 * c + 1], b[2 * c + 1]);
  }
}

/// Mapbox's Mercator x and y (y south) of a longitude and latitude.
void LonLatToMercator(double lon, double lat, double& x, double& y)
{
  const double pi = 3.14159265358979323846;
  x = (180.0 + lon) / 360.0;
  y = (180.0 - (180.0 / pi) * std::log(std::tan(pi / 4.0 + lat * pi / 360.0))) / 360.0;
}

/// Whether a tile overlaps a lon/lat box (all zero: every tile does).
bool InBox(const TileKey& key, const double box[4])
{
  if (box[0] == 0 && box[1] == 0 && box[2] == 0 && box[3] == 0)
  {
    return true;
  }
  double b[4], west, north, east, south;
  key.MercatorBounds(b);
  LonLatToMercator(box[0], box[3], west, north);
  LonLatToMercator(box[2], box[1], east, south);
  return b[0] < east && b[2] > west && b[1] < south && b[3] > north;
}

/// An oriented 3D Tiles box (centre, three half axes) of an axis-aligned one.
nlohmann::json Box(const double b[6])
{
  const double pad = 0.5; // meters: keeps flat tiles from having a zero axis
  nlohmann::json box = nlohmann::json::array();
  for (int c = 0; c < 3; ++c)
  {
    box.push_back(0.5 * (b[2 * c] + b[2 * c + 1]));
  }
  for (int c = 0; c < 3; ++c)
  {
    for (int k = 0; k < 3; ++k)
    {
      box.push_back(c == k ? 0.5 * (b[2 * c + 1] - b[2 * c]) + pad : 0.0);
    }
  }
  return { { "box", box } };
}

std::string ContentUri(const TileKey& k)
{
  return "tiles/" + std::to_string(k.Z) + "/" + std::to_string(k.X) + "/" + std::to_string(k.Y) + ".glb";
}

/// A geographic point of a scene file, its ENU coordinates beside it.
nlohmann::json Place(const nlohmann::json& given, const double fallback[3], const minibay::WebFrame& frame)
{
  const double lon = given.is_object() ? given.value("lon", fallback[0]) : fallback[0];
  const double lat = given.is_object() ? given.value("lat", fallback[1]) : fallback[1];
  const double alt = given.is_object() ? given.value("alt", fallback[2]) : fallback[2];
  double enu[3];
  frame.ToLocal(lon, lat, alt, enu);
  return { { "lon", lon }, { "lat", lat }, { "alt", alt }, { "enu", { enu[0], enu[1], enu[2] } } };
}
}

struct vtkMiniBayWebExporter::Internals
{
  std::vector<std::string> Warnings;
};

//------------------------------------------------------------------------------
vtkMiniBayWebExporter::vtkMiniBayWebExporter()
  : Impl(new Internals)
{
}

vtkMiniBayWebExporter::~vtkMiniBayWebExporter()
{
  this->SetSceneFile(nullptr);
  this->SetOutputDirectory(nullptr);
  delete this->Impl;
}

int vtkMiniBayWebExporter::GetNumberOfWarnings() const
{
  return static_cast<int>(this->Impl->Warnings.size());
}

const char* vtkMiniBayWebExporter::GetWarning(int i) const
{
  return i >= 0 && i < this->GetNumberOfWarnings() ? this->Impl->Warnings[i].c_str() : nullptr;
}

//------------------------------------------------------------------------------
namespace
{
/// Throws unless `dir` can be replaced by an export: absent, empty, or an earlier export.
void CheckOutputDirectory(const fs::path& dir)
{
  std::error_code ec;
  const fs::path parent = dir.has_parent_path() ? dir.parent_path() : fs::path(".");
  if (!fs::is_directory(parent, ec))
  {
    throw std::runtime_error(dir.string() + ": OutputDirectory: its parent folder does not exist");
  }
  if (!fs::exists(dir, ec))
  {
    return;
  }
  if (!fs::is_directory(dir, ec))
  {
    throw std::runtime_error(dir.string() + ": OutputDirectory: exists and is not a folder");
  }
  if (!fs::is_empty(dir, ec) && !fs::is_regular_file(dir / "tileset.json", ec))
  {
    throw std::runtime_error(dir.string() +
      ": OutputDirectory: not empty and holds no tileset.json; refusing to replace it");
  }
}

/// A new folder beside `dir` (same file system, for the rename).
fs::path MakeTemporaryBeside(const fs::path& dir, const char* tag)
{
  const fs::path parent = dir.has_parent_path() ? dir.parent_path() : fs::path(".");
  std::string pattern = (parent / ("." + dir.filename().string() + tag + "XXXXXX")).string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  if (!mkdtemp(name.data()))
  {
    throw std::runtime_error(dir.string() + ": OutputDirectory: cannot create a folder beside it (" +
      std::strerror(errno) + ")");
  }
  // mkdtemp's 0700 would keep a web server out: the folder is for serving.
  std::error_code ec;
  fs::permissions(name.data(), fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
    fs::perms::others_read | fs::perms::others_exec, ec);
  return fs::path(name.data());
}

/// Moves the finished `temp` to `dir`, replacing an earlier export there.
void Publish(const fs::path& temp, const fs::path& dir)
{
  std::error_code ec;
  fs::path old;
  if (fs::exists(dir, ec))
  {
    old = MakeTemporaryBeside(dir, ".old");
    fs::remove(old, ec);
    fs::rename(dir, old, ec);
    if (ec)
    {
      throw std::runtime_error(dir.string() + ": OutputDirectory: cannot move the earlier export aside (" +
        ec.message() + ")");
    }
  }
  fs::rename(temp, dir, ec);
  if (ec)
  {
    if (!old.empty())
    {
      std::error_code ignored;
      fs::rename(old, dir, ignored);
    }
    throw std::runtime_error(dir.string() + ": OutputDirectory: cannot rename the export into place (" +
      ec.message() + ")");
  }
  if (!old.empty())
  {
    fs::remove_all(old, ec);
  }
}

void WriteFile(const fs::path& file, const std::string& bytes)
{
  std::ofstream out(file, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out)
  {
    throw std::runtime_error(file.string() + ": cannot write");
  }
}
}

//------------------------------------------------------------------------------
namespace
{
/// What an export works on: the tile sources, the tileset's tiles, the root's frame.
struct ExportJob
{
  minibay::WebTileSources Sources;
  std::vector<WebTile> Tiles;
  std::unique_ptr<minibay::WebFrame> Frame;
  std::vector<std::string> Warnings;
  double Bytes = 0;
  /// The transit lines (scene frame) and the color array each is drawn with.
  std::vector<std::pair<vtkSmartPointer<vtkPolyData>, std::string>> Transit;
  WebTile TransitTile;
  /// The clouds' baked density (scene frame), null without clouds.
  vtkSmartPointer<vtkImageData> Clouds;
};

/// Most voxels written for the clouds (64 MiB as bytes).
constexpr vtkIdType MaxCloudVoxels = vtkIdType(1) << 26;

/// The scene's clouds baked as the section bakes them for `minibay render`.
void CollectClouds(minibay::Scene& scene, ExportJob& job)
{
  auto* clouds = scene.FindSection<minibay::CloudsSection>();
  minibay::SceneContext& ctx = scene.GetContext();
  if (!clouds || !ctx.Renderer)
  {
    return;
  }
  clouds->Build(ctx);
  vtkVolume* volume = clouds->GetVolume();
  if (!volume || !volume->GetMapper())
  {
    return;
  }
  volume->GetMapper()->Update();
  auto* image = vtkImageData::SafeDownCast(volume->GetMapper()->GetInputDataObject(0, 0));
  if (!image || image->GetNumberOfPoints() == 0 || !image->GetPointData()->GetScalars())
  {
    return;
  }
  if (image->GetNumberOfPoints() > MaxCloudVoxels)
  {
    job.Warnings.push_back("clouds: " + std::to_string(image->GetNumberOfPoints()) +
      " voxels, more than the page's 2^26; not exported");
    return;
  }
  job.Clouds = image;
}

/// clouds.bin (density as bytes, x fastest) and its place for scene.json.
nlohmann::json WriteClouds(const ExportJob& job, const fs::path& temp)
{
  vtkImageData* image = job.Clouds;
  vtkDataArray* density = image->GetPointData()->GetScalars();
  std::string bytes(static_cast<std::size_t>(image->GetNumberOfPoints()), '\0');
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    const double d = std::min(1.0, std::max(0.0, density->GetComponent(i, 0)));
    bytes[i] = static_cast<char>(static_cast<unsigned char>(std::lround(255.0 * d)));
  }
  WriteFile(temp / "clouds.bin", bytes);
  // The lattice's corners in ENU (the Mercator box is within 0.1 degree of
  // axis-aligned there over a few tens of kilometres).
  double b[6], corner[2][3];
  image->GetBounds(b);
  for (int k = 0; k < 2; ++k)
  {
    const double xyz[3] = { b[k], b[2 + k], b[4 + k] };
    double lla[3];
    vtkMiniBayFrame::SceneToGeographic(job.Sources.Origin, xyz, lla);
    job.Frame->ToLocal(lla[0], lla[1], lla[2], corner[k]);
  }
  int dims[3];
  image->GetDimensions(dims);
  double spacing[3];
  image->GetSpacing(spacing);
  return { { "uri", "clouds.bin" }, { "dimensions", { dims[0], dims[1], dims[2] } },
    { "min", { corner[0][0], corner[0][1], corner[0][2] } },
    { "max", { corner[1][0], corner[1][1], corner[1][2] } },
    { "voxelSize", spacing[0] } };
}

/// The scene's `transit` lines (ribbons or tubes on the world's ground) as the section builds them.
void CollectTransit(minibay::Scene& scene, ExportJob& job)
{
  auto* transit = scene.FindSection<minibay::TransitSection>();
  minibay::SceneContext& ctx = scene.GetContext();
  if (!transit || !ctx.Renderer)
  {
    return;
  }
  const int before = ctx.Renderer->GetActors()->GetNumberOfItems();
  transit->Build(ctx);
  vtkActorCollection* actors = ctx.Renderer->GetActors();
  for (int i = before; i < actors->GetNumberOfItems(); ++i)
  {
    auto* actor = vtkActor::SafeDownCast(actors->GetItemAsObject(i));
    vtkMapper* mapper = actor ? actor->GetMapper() : nullptr;
    if (mapper)
    {
      mapper->Update(); // the section's pipelines run when drawn
    }
    auto* data = mapper ? vtkPolyData::SafeDownCast(mapper->GetInputDataObject(0, 0)) : nullptr;
    const std::string colors = mapper && mapper->GetArrayName() ? mapper->GetArrayName() : "";
    // The trains move (cars, tinted per car): only the fixed network is exported.
    if (data && data->GetNumberOfPolys() + data->GetNumberOfStrips() > 0 && colors.rfind("Tint", 0) != 0)
    {
      job.Transit.emplace_back(data, colors);
    }
  }
}

/// The scene's world built as `minibay render` builds it (without a window), its sources in `job`.
vtkMiniBayWorld* OpenWorld(const std::string& file, minibay::Scene& scene, ExportJob& job)
{
  try
  {
    scene.Load(file);
    auto* section = scene.FindSection<minibay::WorldSection>();
    if (!section || !section->IsPresent())
    {
      throw std::runtime_error(file + ": no world section: only a scene with a tiled world exports");
    }
    minibay::SceneContext& ctx = scene.GetContext();
    ctx.DemDir = minibay::ResolveDemDir("");
    ctx.Windowed = false;
    section->Build(ctx);
    if (!section->GetWorld())
    {
      throw std::runtime_error(file + ": world: no terrain file found");
    }
    CollectTransit(scene, job);
    CollectClouds(scene, job);
    job.Warnings.insert(job.Warnings.begin(), ctx.Warnings.begin(), ctx.Warnings.end());
  }
  catch (const minibay::SceneError& e)
  {
    throw std::runtime_error(e.what());
  }
  vtkMiniBayWorld* world = scene.FindSection<minibay::WorldSection>()->GetWorld();
  job.Sources.Model = world->GetElevationModel();
  world->GetOrigin(job.Sources.Origin);
  job.Sources.TileFolder = world->GetTileFolder() ? world->GetTileFolder() : "";
  job.Sources.LandFile = world->GetLandFile() ? world->GetLandFile() : "";
  if (!job.Sources.TileFolder.empty())
  {
    job.Sources.CityCodes = minibay::ListCityCodes(job.Sources.TileFolder);
  }
  const double* o = job.Sources.Origin;
  job.Frame.reset(new minibay::WebFrame(o[0], o[1], o[2]));
  return world;
}

/// The world's quadtree down to maxZoom over `box`, parents before children.
std::vector<WebTile> ListTiles(const minibay::TileErrorModel& model, int maxZoom, const double box[4],
  int maxTiles)
{
  std::vector<WebTile> tiles;
  std::vector<int> roots;
  auto add = [&](const TileKey& key) {
    if (static_cast<int>(tiles.size()) >= maxTiles)
    {
      throw std::runtime_error("MaxTiles: the export needs more than " + std::to_string(maxTiles) +
        " tiles; lower MaxZoom or set a smaller box");
    }
    WebTile tile;
    tile.Key = key;
    tile.Error = model.GeometricError(key);
    tiles.push_back(tile);
    return static_cast<int>(tiles.size() - 1);
  };
  for (const TileKey& root : model.Roots)
  {
    if (root.Z <= maxZoom && InBox(root, box))
    {
      add(root);
    }
  }
  for (std::size_t i = 0; i < tiles.size(); ++i)
  {
    const TileKey key = tiles[i].Key;
    if (key.Z >= maxZoom || !model.CanRefine(key))
    {
      continue;
    }
    for (int c = 0; c < 4; ++c)
    {
      if (InBox(key.Child(c), box))
      {
        const int child = add(key.Child(c));
        tiles[i].Children.push_back(child);
      }
    }
  }
  if (tiles.empty() && !model.Roots.empty() &&
    std::all_of(model.Roots.begin(), model.Roots.end(), [&](const TileKey& k) { return k.Z > maxZoom; }))
  {
    throw std::runtime_error("MaxZoom: " + std::to_string(maxZoom) + " is coarser than the world's root tiles (zoom " +
      std::to_string(model.Roots.front().Z) + ")");
  }
  if (tiles.empty())
  {
    throw std::runtime_error("LonLatBox: no tile of the world lies in the box");
  }
  return tiles;
}

/// Builds one tile and writes its GLB under `temp`; returns the file's size.
double WriteTile(const ExportJob& job, WebTile& tile, const fs::path& temp, std::string& warning)
{
  const auto layers = minibay::BuildTileLayers(job.Sources, tile.Key, warning);
  std::vector<minibay::EnuMesh> meshes;
  for (int layer = 0; layer < 3; ++layer)
  {
    if (layers[layer])
    {
      meshes.push_back(minibay::ConvertLayer(layers[layer], layer, job.Sources.Origin, *job.Frame));
      minibay::GrowBounds(meshes.back(), tile.Bounds);
    }
  }
  if (!ValidBounds(tile.Bounds))
  {
    return 0;
  }
  const double centre[3] = { 0.5 * (tile.Bounds[0] + tile.Bounds[1]),
    0.5 * (tile.Bounds[2] + tile.Bounds[3]), 0.5 * (tile.Bounds[4] + tile.Bounds[5]) };
  std::vector<minibay::WebPrimitive> primitives;
  for (const auto& mesh : meshes)
  {
    primitives.push_back(minibay::ToPrimitive(mesh, centre));
  }
  const double translation[3] = { centre[0], centre[2], -centre[1] };
  const std::vector<char> glb = minibay::MakeGLB(primitives, translation, "MiniBay " MINIBAY_VERSION_STRING);
  const fs::path file = temp / ContentUri(tile.Key);
  fs::create_directories(file.parent_path());
  WriteFile(file, std::string(glb.begin(), glb.end()));
  tile.HasContent = true;
  return static_cast<double>(glb.size());
}

/// transit.glb: the network in one content, a leaf beside the world's roots.
void WriteTransit(ExportJob& job, const fs::path& temp)
{
  std::vector<minibay::EnuMesh> meshes;
  WebTile& tile = job.TransitTile;
  for (const auto& part : job.Transit)
  {
    meshes.push_back(minibay::ConvertLayer(part.first, 3, job.Sources.Origin, *job.Frame,
      part.second.empty() ? nullptr : part.second.c_str()));
    minibay::GrowBounds(meshes.back(), tile.Bounds);
  }
  if (!ValidBounds(tile.Bounds))
  {
    return;
  }
  const double centre[3] = { 0.5 * (tile.Bounds[0] + tile.Bounds[1]),
    0.5 * (tile.Bounds[2] + tile.Bounds[3]), 0.5 * (tile.Bounds[4] + tile.Bounds[5]) };
  std::vector<minibay::WebPrimitive> primitives;
  for (const auto& mesh : meshes)
  {
    primitives.push_back(minibay::ToPrimitive(mesh, centre));
  }
  const double translation[3] = { centre[0], centre[2], -centre[1] };
  const std::vector<char> glb = minibay::MakeGLB(primitives, translation, "MiniBay " MINIBAY_VERSION_STRING);
  WriteFile(temp / "transit.glb", std::string(glb.begin(), glb.end()));
  tile.HasContent = true;
}

/// Every tile built and written on `threads` workers; the first failure is thrown.
void BuildTiles(ExportJob& job, const fs::path& temp, int threads)
{
  std::atomic<std::size_t> next(0);
  std::atomic<bool> failed(false);
  std::mutex mutex;
  std::string error;
  auto work = [&]() {
    for (std::size_t i = next++; i < job.Tiles.size() && !failed; i = next++)
    {
      std::string warning;
      try
      {
        const double bytes = WriteTile(job, job.Tiles[i], temp, warning);
        std::lock_guard<std::mutex> lock(mutex);
        job.Bytes += bytes;
        if (!warning.empty())
        {
          job.Warnings.push_back(warning);
        }
      }
      catch (const std::exception& e)
      {
        std::lock_guard<std::mutex> lock(mutex);
        error = error.empty() ? e.what() : error;
        failed = true;
      }
    }
  };
  const int n = std::max(1, threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency()));
  std::vector<std::thread> workers;
  for (int t = 1; t < n; ++t)
  {
    workers.emplace_back(work);
  }
  work();
  for (auto& w : workers)
  {
    w.join();
  }
  if (failed)
  {
    throw std::runtime_error(error);
  }
}

/// A tile's JSON (its box grown by its children's, children first).
nlohmann::json TileJson(std::vector<WebTile>& tiles, int i)
{
  WebTile& tile = tiles[i];
  nlohmann::json children = nlohmann::json::array();
  for (int c : tile.Children)
  {
    nlohmann::json child = TileJson(tiles, c);
    if (ValidBounds(tiles[c].Bounds))
    {
      Merge(tile.Bounds, tiles[c].Bounds);
      children.push_back(child);
    }
  }
  nlohmann::json json = { { "boundingVolume", ValidBounds(tile.Bounds) ? Box(tile.Bounds) : nullptr },
    { "geometricError", tile.Error } };
  if (tile.HasContent)
  {
    json["content"] = { { "uri", ContentUri(tile.Key) } };
  }
  if (!children.empty())
  {
    json["children"] = children;
  }
  return json;
}

/// tileset.json: a root in the scene origin's ENU frame over the world's root tiles.
void WriteTileset(ExportJob& job, const fs::path& temp)
{
  // One empty tile's bounds (two temporaries would make a range across two objects).
  const WebTile empty;
  double bounds[6];
  std::copy(empty.Bounds, empty.Bounds + 6, bounds);
  nlohmann::json children = nlohmann::json::array();
  for (std::size_t i = 0; i < job.Tiles.size(); ++i)
  {
    if (job.Tiles[i].Key.Z == job.Tiles.front().Key.Z)
    {
      nlohmann::json child = TileJson(job.Tiles, static_cast<int>(i));
      if (ValidBounds(job.Tiles[i].Bounds))
      {
        Merge(bounds, job.Tiles[i].Bounds);
        children.push_back(child);
      }
    }
  }
  if (children.empty())
  {
    throw std::runtime_error("the world has no geometry in the exported tiles");
  }
  if (job.TransitTile.HasContent)
  {
    // Drawn at every distance (no finer level): error 0, the root's child.
    Merge(bounds, job.TransitTile.Bounds);
    children.push_back({ { "boundingVolume", Box(job.TransitTile.Bounds) }, { "geometricError", 0.0 },
      { "content", { { "uri", "transit.glb" } } } });
  }
  // The root draws nothing: its error (the box's diagonal) always refines it.
  const double diagonal = std::sqrt(std::pow(bounds[1] - bounds[0], 2) +
    std::pow(bounds[3] - bounds[2], 2) + std::pow(bounds[5] - bounds[4], 2));
  const auto transform = job.Frame->Transform();
  nlohmann::json root = { { "transform", transform }, { "boundingVolume", Box(bounds) },
    { "geometricError", diagonal }, { "refine", "REPLACE" }, { "children", children } };
  nlohmann::json tileset = { { "asset", { { "version", "1.1" },
    { "generator", "MiniBay " MINIBAY_VERSION_STRING } } },
    { "geometricError", diagonal }, { "root", root } };
  WriteFile(temp / "tileset.json", tileset.dump(1));
}
}

//------------------------------------------------------------------------------
bool vtkMiniBayWebExporter::Write()
{
  this->ErrorMessage.clear();
  this->Impl->Warnings.clear();
  this->NumberOfTiles = 0;
  this->NumberOfBytes = 0;
  try
  {
    this->Export();
    return true;
  }
  catch (const std::exception& e)
  {
    this->ErrorMessage = e.what();
  }
  vtkErrorMacro(<< this->ErrorMessage);
  return false;
}

//------------------------------------------------------------------------------
namespace
{
/// scene.json: what the page needs of the scene, geographic and in the root's ENU frame.
void WriteSceneJson(const std::string& sceneFile, const ExportJob& job, const int size[2],
  int tiles, const fs::path& temp)
{
  const nlohmann::json clouds = job.Clouds ? WriteClouds(job, temp) : nlohmann::json();
  std::ifstream in(sceneFile, std::ios::binary);
  const nlohmann::json doc = nlohmann::json::parse(in, nullptr, false);
  if (doc.is_discarded() || !doc.is_object())
  {
    throw std::runtime_error(sceneFile + ": cannot be read again");
  }
  const nlohmann::json none;
  const nlohmann::json camera = doc.value("camera", nlohmann::json::object());
  const nlohmann::json sun = doc.value("sun", nlohmann::json::object());
  // Scene's defaults (MiniBayScene.h) where the file gives none.
  const double eye[3] = { -122.39, 37.715, 2600.0 }, lookAt[3] = { -122.47, 37.805, 0.0 };
  const double azimuth = sun.value("azimuth", 225.0), elevation = sun.value("elevation", 35.0);
  const double deg = 3.14159265358979323846 / 180.0;
  const double* o = job.Sources.Origin;
  nlohmann::json out = {
    { "origin", { { "lon", o[0] }, { "lat", o[1] }, { "alt", o[2] } } },
    { "transform", job.Frame->Transform() },
    { "size", { size[0], size[1] } },
    { "tiles", tiles },
    { "camera",
      { { "eye", Place(camera.contains("eye") ? camera["eye"] : none, eye, *job.Frame) },
        { "lookAt", Place(camera.contains("lookAt") ? camera["lookAt"] : none, lookAt, *job.Frame) },
        { "fov", camera.value("fov", 40.0) }, { "up", { 0, 0, 1 } } } },
    { "sun",
      { { "azimuth", azimuth }, { "elevation", elevation },
        { "direction",
          { std::sin(azimuth * deg) * std::cos(elevation * deg),
            std::cos(azimuth * deg) * std::cos(elevation * deg), std::sin(elevation * deg) } },
        { "color", sun.value("color", std::vector<double>{ 1.0, 0.97, 0.9 }) },
        { "intensity", sun.value("intensity", 1.0) }, { "ambient", sun.value("ambient", 0.25) } } },
    { "background",
      doc.value("background",
        nlohmann::json{ { "top", { 0.38, 0.6, 0.86 } }, { "bottom", { 0.85, 0.9, 0.95 } } }) }
  };
  for (const char* key : { "time", "style", "description" })
  {
    if (doc.contains(key))
    {
      out[key] = doc[key];
    }
  }
  const nlohmann::json world = doc.value("world", nlohmann::json::object());
  if (world.contains("style"))
  {
    out["worldStyle"] = world["style"];
  }
  if (!clouds.is_null())
  {
    out["clouds"] = clouds;
    const nlohmann::json given = doc.value("clouds", nlohmann::json::object());
    out["clouds"]["opacity"] = given.value("opacity", 0.8); // the scene format's default
  }
  // The renderer's screen-space error rule, for the page's tile selection.
  out["maxScreenError"] = world.value("maxScreenError", 2.0);
  WriteFile(temp / "scene.json", out.dump(1));
}

double FolderBytes(const fs::path& dir)
{
  double bytes = 0;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
  {
    if (it->is_regular_file(ec))
    {
      bytes += static_cast<double>(it->file_size(ec));
    }
  }
  return bytes;
}
}

//------------------------------------------------------------------------------
void vtkMiniBayWebExporter::Export()
{
  if (!this->SceneFile || !*this->SceneFile)
  {
    throw std::runtime_error("SceneFile: not set");
  }
  if (!this->OutputDirectory || !*this->OutputDirectory)
  {
    throw std::runtime_error("OutputDirectory: not set");
  }
  if (this->MaxZoom < 0 || this->MaxZoom > MaximumZoom)
  {
    throw std::runtime_error("MaxZoom: " + std::to_string(this->MaxZoom) + " is outside [0, " +
      std::to_string(MaximumZoom) + "]");
  }
  const double* b = this->LonLatBox;
  const bool box = b[0] != 0 || b[1] != 0 || b[2] != 0 || b[3] != 0;
  if (box && !(b[0] < b[2] && b[1] < b[3] && b[0] >= -180 && b[2] <= 180 && b[1] > -85 && b[3] < 85))
  {
    throw std::runtime_error("LonLatBox: expected west < east and south < north, in degrees");
  }
  const fs::path dir = fs::absolute(fs::path(this->OutputDirectory)).lexically_normal();
  const fs::path target = dir.filename().empty() ? dir.parent_path() : dir;
  CheckOutputDirectory(target);

  minibay::Scene scene;
  ExportJob job;
  vtkMiniBayWorld* world = OpenWorld(this->SceneFile, scene, job);
  job.Tiles = ListTiles(*world->GetErrorModel(), this->MaxZoom, this->LonLatBox, this->MaxTiles);
  const fs::path temp = MakeTemporaryBeside(target, ".tmp");
  try
  {
    BuildTiles(job, temp, this->NumberOfThreads);
    WriteTransit(job, temp);
    WriteTileset(job, temp);
    int written = job.TransitTile.HasContent ? 1 : 0;
    for (const WebTile& t : job.Tiles)
    {
      written += t.HasContent ? 1 : 0;
    }
    WriteSceneJson(this->SceneFile, job, this->ImageSize, written, temp);
    this->NumberOfTiles = written;
    this->NumberOfBytes = FolderBytes(temp);
    Publish(temp, target);
  }
  catch (...)
  {
    std::error_code ec;
    fs::remove_all(temp, ec);
    throw;
  }
  this->Impl->Warnings = job.Warnings;
}

//------------------------------------------------------------------------------
void vtkMiniBayWebExporter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SceneFile: " << (this->SceneFile ? this->SceneFile : "(none)") << "\n";
  os << indent << "OutputDirectory: " << (this->OutputDirectory ? this->OutputDirectory : "(none)") << "\n";
  os << indent << "MaxZoom: " << this->MaxZoom << "\n";
  os << indent << "MaxTiles: " << this->MaxTiles << "\n";
  os << indent << "LonLatBox: " << this->LonLatBox[0] << " " << this->LonLatBox[1] << " "
     << this->LonLatBox[2] << " " << this->LonLatBox[3] << "\n";
  os << indent << "ImageSize: " << this->ImageSize[0] << " x " << this->ImageSize[1] << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "NumberOfTiles: " << this->NumberOfTiles << "\n";
}
