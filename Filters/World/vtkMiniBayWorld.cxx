// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayWorld.h"

#include "MiniBayElevationModel.h"
#include "MiniBayMercator.h"
#include "MiniBayTileCache.h"
#include "MiniBayTileSelection.h"
#include "MiniBayWorldLayout.h"
#include "MiniBayWorldTileBuilder.h"
#include "vtkMiniBayFrame.h"

#include <vtkActor.h>
#include <vtkAppendPolyData.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkWeakPointer.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <thread>
#include <unordered_map>

vtkStandardNewMacro(vtkMiniBayWorld);

namespace
{
using minibay::TileKey;

/// Cells per tile side of a drawn tile, and of the coarse ground's root tiles.
constexpr int TileGridSize = 64;
constexpr int GroundGridSize = 32;
/// Most entries of a tile folder's z14 level listed (a folder beyond it is cut there).
constexpr std::size_t MaxCityEntries = std::size_t(1) << 21;

/// The city's z14 tiles present in `folder` (folder/14/x/y.pbf).
std::vector<TileKey> ListCityTiles(const std::string& folder, std::vector<std::string>& warnings)
{
  namespace fs = std::filesystem;
  std::vector<TileKey> keys;
  std::error_code ec;
  const fs::path level = fs::path(folder) / std::to_string(minibay::WorldLayout::CityZoom);
  if (!fs::is_directory(folder, ec) || !fs::is_directory(level, ec))
  {
    warnings.push_back("TileFolder: " + level.string() + " is not a folder; the world is drawn without the city");
    return keys;
  }
  std::size_t visited = 0; // entries looked at, tiles or not: a bounded listing
  for (fs::directory_iterator xi(level, ec), end; !ec && xi != end && visited < MaxCityEntries; xi.increment(ec))
  {
    char* stop = nullptr;
    const std::string xs = xi->path().filename().string();
    const long x = std::strtol(xs.c_str(), &stop, 10);
    ++visited;
    if (*stop || xs.empty() || !xi->is_directory(ec))
    {
      continue;
    }
    for (fs::directory_iterator yi(xi->path(), ec); !ec && yi != end && visited < MaxCityEntries; yi.increment(ec))
    {
      const std::string ys = yi->path().stem().string();
      const long y = std::strtol(ys.c_str(), &stop, 10);
      const TileKey key{ minibay::WorldLayout::CityZoom, static_cast<int>(x), static_cast<int>(y) };
      ++visited;
      if (yi->path().extension() == ".pbf" && !*stop && !ys.empty() && key.IsValid())
      {
        keys.push_back(key);
      }
    }
  }
  if (keys.empty())
  {
    warnings.push_back("TileFolder: no z14 tile (14/x/y.pbf) in " + folder + "; the world is drawn without the city");
  }
  return keys;
}

vtkSmartPointer<vtkActor> DefaultActor(int layer, vtkPolyData* data)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  if (layer == vtkMiniBayWorld::GroundLayer && data->GetPointData()->GetArray("TerrainColors"))
  {
    mapper->ScalarVisibilityOn();
    mapper->SetScalarModeToUsePointFieldData();
    mapper->SelectColorArray("TerrainColors");
    mapper->SetColorModeToDirectScalars();
  }
  else if (layer == vtkMiniBayWorld::BuildingsLayer)
  {
    actor->GetProperty()->SetColor(0.86, 0.84, 0.80);
  }
  else if (layer == vtkMiniBayWorld::RoadsLayer)
  {
    actor->GetProperty()->SetColor(0.35, 0.35, 0.38);
    mapper->SetRelativeCoincidentTopologyPolygonOffsetParameters(-2.0, -2.0);
  }
  return actor;
}

bool ValidBox(const double box[4])
{
  return std::isfinite(box[0]) && std::isfinite(box[2]) && box[0] >= -180.0 && box[2] <= 180.0 &&
    box[0] < box[2] && minibay::mercator::ValidLatitude(box[1]) &&
    minibay::mercator::ValidLatitude(box[3]) && box[1] < box[3];
}

long long CountTriangles(vtkPolyData* data)
{
  return data ? static_cast<long long>(data->GetNumberOfPolys() + data->GetNumberOfStrips()) : 0;
}
}

struct vtkMiniBayWorld::Internals
{
  struct TileActors
  {
    vtkSmartPointer<vtkActor> Layers[vtkMiniBayWorld::NumberOfLayers];
  };

  std::vector<std::string> TerrainFiles;
  ActorFactory Factory = DefaultActor;
  std::shared_ptr<minibay::ElevationModel> Model;
  std::unique_ptr<minibay::WorldLayout> Layout;
  minibay::TileErrorModel ErrorModel;
  minibay::WorldTileSources Sources;
  vtkSmartPointer<vtkPolyData> Ground;
  std::vector<std::string> Warnings;
  std::string InitializeError;

  std::unordered_map<TileKey, TileActors, minibay::TileKeyHash> Actors;
  std::vector<vtkActor*> Shown;
  vtkWeakPointer<vtkRenderer> ActorRenderer;
  vtkWeakPointer<vtkRenderer> Attached;
  unsigned long ObserverTag = 0;
  bool Updating = false;
  bool ReportedUninitialized = false;

  std::vector<TileKey> SelectedKeys;
  std::vector<TileKey> DrawnKeys;
  long long Triangles = 0;
  std::size_t FrameBytes = 0;

  /// Last: destroyed first, so no worker outlives what it builds from.
  std::unique_ptr<minibay::TileCache> Cache;

  void RemoveAllActors();
  void PruneDroppedActors();
  const TileActors& ActorsFor(const TileKey& key, const minibay::TileContent& content);
};

//------------------------------------------------------------------------------
void vtkMiniBayWorld::Internals::RemoveAllActors()
{
  for (auto& entry : this->Actors)
  {
    for (auto& actor : entry.second.Layers)
    {
      if (actor && this->ActorRenderer)
      {
        this->ActorRenderer->RemoveActor(actor);
      }
    }
  }
  this->Actors.clear();
  this->Shown.clear();
}

//------------------------------------------------------------------------------
void vtkMiniBayWorld::Internals::PruneDroppedActors()
{
  for (auto it = this->Actors.begin(); it != this->Actors.end();)
  {
    if (this->Cache->IsReady(it->first))
    {
      ++it;
      continue;
    }
    for (auto& actor : it->second.Layers)
    {
      if (actor && this->ActorRenderer)
      {
        this->ActorRenderer->RemoveActor(actor);
      }
    }
    it = this->Actors.erase(it);
  }
}

//------------------------------------------------------------------------------
const vtkMiniBayWorld::Internals::TileActors& vtkMiniBayWorld::Internals::ActorsFor(
  const TileKey& key, const minibay::TileContent& content)
{
  auto it = this->Actors.find(key);
  if (it != this->Actors.end())
  {
    return it->second;
  }
  TileActors& actors = this->Actors[key];
  for (int layer = 0; layer < NumberOfLayers && layer < static_cast<int>(content.Layers.size()); ++layer)
  {
    vtkPolyData* data = content.Layers[layer];
    if (!data || data->GetNumberOfCells() == 0)
    {
      continue;
    }
    actors.Layers[layer] = this->Factory(layer, data);
    if (actors.Layers[layer])
    {
      actors.Layers[layer]->VisibilityOff();
      this->ActorRenderer->AddActor(actors.Layers[layer]);
    }
  }
  return actors;
}

//------------------------------------------------------------------------------
vtkMiniBayWorld::vtkMiniBayWorld()
  : Impl(new Internals)
{
  vtkMiniBayFrame::GetDefaultOrigin(this->Origin);
}

//------------------------------------------------------------------------------
vtkMiniBayWorld::~vtkMiniBayWorld()
{
  this->Detach();
  this->Impl->Cache.reset();
  this->Impl->RemoveAllActors();
  this->SetTileFolder(nullptr);
  this->SetLandFile(nullptr);
}

//------------------------------------------------------------------------------
void vtkMiniBayWorld::AddTerrainFile(const char* fileName)
{
  if (fileName)
  {
    this->Impl->TerrainFiles.emplace_back(fileName);
    this->Modified();
  }
}

void vtkMiniBayWorld::RemoveAllTerrainFiles()
{
  this->Impl->TerrainFiles.clear();
  this->Modified();
}

int vtkMiniBayWorld::GetNumberOfTerrainFiles() const
{
  return static_cast<int>(this->Impl->TerrainFiles.size());
}

const char* vtkMiniBayWorld::GetTerrainFile(int i) const
{
  const auto& files = this->Impl->TerrainFiles;
  return (i >= 0 && i < static_cast<int>(files.size())) ? files[i].c_str() : nullptr;
}

//------------------------------------------------------------------------------
void vtkMiniBayWorld::SetActorFactory(ActorFactory factory)
{
  this->Impl->Factory = factory ? std::move(factory) : ActorFactory(DefaultActor);
  this->Impl->RemoveAllActors();
  this->Modified();
}

//------------------------------------------------------------------------------
bool vtkMiniBayWorld::Initialize(std::string* error)
{
  std::string& message = this->Impl->InitializeError;
  message.clear();
  const bool ok = this->Open(message);
  if (!ok)
  {
    vtkErrorMacro(<< message);
    if (error)
    {
      *error = message;
    }
  }
  return ok;
}

bool vtkMiniBayWorld::Initialize()
{
  return this->Initialize(nullptr);
}

const char* vtkMiniBayWorld::GetInitializeError() const
{
  return this->Impl->InitializeError.c_str();
}

//------------------------------------------------------------------------------
bool vtkMiniBayWorld::Open(std::string& message)
{
  Internals& impl = *this->Impl;
  impl.Cache.reset();
  impl.RemoveAllActors();
  impl.SelectedKeys.clear();
  impl.DrawnKeys.clear();
  impl.Layout.reset();
  impl.Ground = nullptr;
  impl.Model.reset();
  if (!vtkMiniBayFrame::CheckValidOrigin(this->Origin, &message))
  {
    return false;
  }
  if (impl.TerrainFiles.empty())
  {
    message = "vtkMiniBayWorld: no terrain file (AddTerrainFile)";
    return false;
  }
  auto model = std::make_shared<minibay::ElevationModel>();
  try
  {
    for (const std::string& file : impl.TerrainFiles)
    {
      model->AddFile(file);
    }
  }
  catch (const std::exception& e)
  {
    message = e.what();
    return false;
  }
  double box[4];
  std::copy(this->LonLatBox, this->LonLatBox + 4, box);
  if (box[0] == 0.0 && box[1] == 0.0 && box[2] == 0.0 && box[3] == 0.0)
  {
    model->GetBox(box);
  }
  if (!ValidBox(box))
  {
    message = "LonLatBox: (" + std::to_string(box[0]) + ", " + std::to_string(box[1]) + ", " +
      std::to_string(box[2]) + ", " + std::to_string(box[3]) +
      ") is not west < east, south < north within Web Mercator's range";
    return false;
  }
  this->OpenTiles(model, box);
  return true;
}

//------------------------------------------------------------------------------
void vtkMiniBayWorld::OpenTiles(const std::shared_ptr<minibay::ElevationModel>& model, const double box[4])
{
  Internals& impl = *this->Impl;
  std::vector<TileKey> city;
  impl.Sources = minibay::WorldTileSources();
  if (this->TileFolder && *this->TileFolder)
  {
    city = ListCityTiles(this->TileFolder, impl.Warnings);
    if (!city.empty())
    {
      impl.Sources.TileFolder = this->TileFolder;
    }
  }
  if (this->LandFile && *this->LandFile)
  {
    std::error_code ec;
    if (std::filesystem::is_regular_file(this->LandFile, ec))
    {
      impl.Sources.LandFile = this->LandFile;
    }
    else
    {
      impl.Warnings.push_back(std::string("LandFile: ") + this->LandFile +
        " not found; the terrain's own water is drawn");
    }
  }
  impl.Model = model;
  impl.Sources.Model = model;
  std::copy(this->Origin, this->Origin + 3, impl.Sources.Origin);
  impl.Sources.GridSize = TileGridSize;
  impl.Layout.reset(new minibay::WorldLayout(model, box, this->Origin, city, TileGridSize));
  impl.ErrorModel = impl.Layout->ErrorModel();
  const minibay::WorldLayout* layout = impl.Layout.get();
  impl.Sources.HasCity = [layout](const TileKey& key) { return layout->HasCity(key); };
  const minibay::WorldTileSources sources = impl.Sources;
  auto builder = [sources](const TileKey& key) { return minibay::BuildWorldTile(sources, key); };
  int threads = this->NumberOfThreads;
  if (threads <= 0)
  {
    threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  }
  impl.Cache.reset(new minibay::TileCache(builder, threads));
  impl.Cache->SetBudget(static_cast<std::size_t>(this->MemoryBudget * 1048576.0));
  // The roots are built now: every later frame has a stand-in everywhere.
  impl.Cache->Wait(impl.Layout->GetRoots());
  impl.Cache->EndFrame();
}

//------------------------------------------------------------------------------
void vtkMiniBayWorld::Update(vtkRenderer* renderer)
{
  Internals& impl = *this->Impl;
  if (!renderer || impl.Updating)
  {
    return;
  }
  if (!impl.Cache)
  {
    if (!impl.ReportedUninitialized)
    {
      vtkErrorMacro("Update: Initialize() has not succeeded");
    }
    impl.ReportedUninitialized = true;
    return;
  }
  impl.Updating = true;
  if (impl.ActorRenderer != renderer)
  {
    impl.RemoveAllActors();
    impl.ActorRenderer = renderer;
  }
  impl.Cache->SetBudget(static_cast<std::size_t>(this->MemoryBudget * 1048576.0));
  const minibay::TileView view = this->MakeView(renderer);
  impl.SelectedKeys = minibay::SelectTiles(view, impl.ErrorModel, this->MaxScreenError);
  const std::vector<TileKey>& selected = impl.SelectedKeys;
  // A still frame waits for the selected tiles and needs no stand-ins; an
  // interactive one asks for every ancestor too (coarsest first), so a
  // stand-in is on its way wherever a tile is missing.
  const std::vector<TileKey> asked = this->WaitForTiles
    ? selected
    : minibay::WithAncestors(selected, impl.Layout->GetRootZoom());
  for (const TileKey& key : asked)
  {
    impl.Cache->Get(key, this->Priority(view, key));
  }
  if (this->WaitForTiles)
  {
    impl.Cache->Wait(selected);
  }
  minibay::TileCache* cache = impl.Cache.get();
  impl.DrawnKeys =
    minibay::ChooseDrawn(selected, [cache](const TileKey& k) { return cache->IsReady(k); });
  this->ShowTiles(impl.DrawnKeys);
  impl.FrameBytes = 0;
  for (const TileKey& key : asked)
  {
    if (auto content = impl.Cache->Get(key, this->Priority(view, key)))
    {
      impl.FrameBytes += content->Bytes;
    }
  }
  impl.Cache->EndFrame();
  impl.PruneDroppedActors();
  for (std::string& w : impl.Cache->TakeWarnings())
  {
    impl.Warnings.push_back(std::move(w));
  }
  impl.Updating = false;
}

//------------------------------------------------------------------------------
minibay::TileView vtkMiniBayWorld::MakeView(vtkRenderer* renderer) const
{
  minibay::TileView view;
  vtkCamera* camera = renderer->GetActiveCamera();
  const int* size = renderer->GetSize();
  const int width = std::max(size[0], 1);
  const int height = std::max(size[1], 1);
  const double aspect = static_cast<double>(width) / height;
  camera->GetFrustumPlanes(aspect, view.Planes);
  // The near and far planes are left open: the clipping range is reset after
  // the tiles are shown, so last frame's range must not cull them.
  for (int p = 4; p < 6; ++p)
  {
    view.Planes[4 * p + 0] = view.Planes[4 * p + 1] = view.Planes[4 * p + 2] = 0.0;
    view.Planes[4 * p + 3] = 1.0;
  }
  camera->GetPosition(view.Eye);
  double angle = camera->GetViewAngle();
  if (camera->GetUseHorizontalViewAngle())
  {
    const double half = std::tan(angle * minibay::mercator::Pi / 360.0) / aspect;
    angle = 2.0 * std::atan(half) * 180.0 / minibay::mercator::Pi;
  }
  view.ViewAngle = angle;
  view.Parallel = camera->GetParallelProjection() != 0;
  view.ParallelScale = camera->GetParallelScale();
  view.Height = height;
  return view;
}

//------------------------------------------------------------------------------
double vtkMiniBayWorld::Priority(const minibay::TileView& view, const TileKey& key) const
{
  // Coarser levels first (a stand-in for everything), nearest first within a level.
  double bounds[6];
  this->Impl->Layout->Bounds(key, bounds);
  const double level = key.Z - this->Impl->Layout->GetRootZoom();
  return level * 1e9 + minibay::DistanceToBox(view.Eye, bounds);
}

//------------------------------------------------------------------------------
void vtkMiniBayWorld::ShowTiles(const std::vector<TileKey>& drawn)
{
  Internals& impl = *this->Impl;
  std::vector<vtkActor*> shown;
  long long triangles = 0;
  for (const TileKey& key : drawn)
  {
    auto content = impl.Cache->Get(key, 0.0);
    if (!content)
    {
      continue;
    }
    const Internals::TileActors& actors = impl.ActorsFor(key, *content);
    for (int layer = 0; layer < NumberOfLayers; ++layer)
    {
      if (actors.Layers[layer])
      {
        shown.push_back(actors.Layers[layer]);
        triangles += CountTriangles(content->Layers[layer]);
      }
    }
  }
  for (vtkActor* actor : impl.Shown)
  {
    actor->VisibilityOff();
  }
  for (vtkActor* actor : shown)
  {
    actor->VisibilityOn();
  }
  impl.Shown = std::move(shown);
  impl.Triangles = triangles;
}

//------------------------------------------------------------------------------
namespace
{
void OnStartRender(vtkObject* caller, unsigned long, void* clientData, void*)
{
  static_cast<vtkMiniBayWorld*>(clientData)->Update(vtkRenderer::SafeDownCast(caller));
}
}

void vtkMiniBayWorld::AttachTo(vtkRenderer* renderer)
{
  this->Detach();
  if (!renderer)
  {
    return;
  }
  vtkNew<vtkCallbackCommand> command;
  command->SetCallback(OnStartRender);
  command->SetClientData(this);
  this->Impl->ObserverTag = renderer->AddObserver(vtkCommand::StartEvent, command);
  this->Impl->Attached = renderer;
}

void vtkMiniBayWorld::Detach()
{
  if (this->Impl->Attached)
  {
    this->Impl->Attached->RemoveObserver(this->Impl->ObserverTag);
  }
  this->Impl->Attached = nullptr;
  this->Impl->ObserverTag = 0;
}

//------------------------------------------------------------------------------
bool vtkMiniBayWorld::TakeNewTiles()
{
  return this->Impl->Cache && this->Impl->Cache->TakeNewTiles();
}

std::vector<std::string> vtkMiniBayWorld::TakeWarnings()
{
  std::vector<std::string> out;
  out.swap(this->Impl->Warnings);
  if (this->Impl->Cache)
  {
    for (std::string& w : this->Impl->Cache->TakeWarnings())
    {
      out.push_back(std::move(w));
    }
  }
  return out;
}

//------------------------------------------------------------------------------
vtkPolyData* vtkMiniBayWorld::GetGround()
{
  Internals& impl = *this->Impl;
  if (impl.Ground || !impl.Layout)
  {
    return impl.Ground;
  }
  minibay::WorldTileSources sources = impl.Sources;
  sources.GridSize = GroundGridSize;
  vtkNew<vtkAppendPolyData> append;
  try
  {
    for (const TileKey& root : impl.Layout->GetRoots())
    {
      append->AddInputData(minibay::BuildTerrainTile(sources, root));
    }
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("GetGround: " << e.what());
    return nullptr;
  }
  append->Update();
  // The tiles' sea level travels with the ground, so that its probe clamps
  // to the sea and answers where no source has data, as the tiles do.
  vtkPolyData* first = append->GetNumberOfInputConnections(0) > 0
    ? vtkPolyData::SafeDownCast(append->GetInputDataObject(0, 0))
    : nullptr;
  vtkSmartPointer<vtkDataArray> sea = first ? first->GetFieldData()->GetArray("SeaLevel") : nullptr;
  impl.Ground = append->GetOutput();
  impl.Ground->GetFieldData()->Initialize();
  vtkMiniBayFrame::StampFieldData(impl.Ground, this->Origin);
  minibay::ElevationModel::StampFieldData(impl.Ground, impl.Model);
  if (sea)
  {
    impl.Ground->GetFieldData()->AddArray(sea);
  }
  return impl.Ground;
}

std::shared_ptr<const minibay::ElevationModel> vtkMiniBayWorld::GetElevationModel() const
{
  return this->Impl->Model;
}

//------------------------------------------------------------------------------
void vtkMiniBayWorld::GetShownActors(vtkPropCollection* props) const
{
  for (vtkActor* actor : this->Impl->Shown)
  {
    if (props)
    {
      props->AddItem(actor);
    }
  }
}

int vtkMiniBayWorld::GetNumberOfSelectedTiles() const
{
  return static_cast<int>(this->Impl->SelectedKeys.size());
}

int vtkMiniBayWorld::GetNumberOfDrawnTiles() const
{
  return static_cast<int>(this->Impl->DrawnKeys.size());
}

long long vtkMiniBayWorld::GetNumberOfBuiltTiles() const
{
  return this->Impl->Cache ? static_cast<long long>(this->Impl->Cache->GetNumberOfBuilt()) : 0;
}

long long vtkMiniBayWorld::GetNumberOfDroppedTiles() const
{
  return this->Impl->Cache ? static_cast<long long>(this->Impl->Cache->GetNumberOfDropped()) : 0;
}

double vtkMiniBayWorld::GetFrameMiB() const
{
  return this->Impl->FrameBytes / 1048576.0;
}

std::vector<minibay::TileKey> vtkMiniBayWorld::GetSelectedTiles() const
{
  return this->Impl->SelectedKeys;
}

std::vector<minibay::TileKey> vtkMiniBayWorld::GetDrawnTiles() const
{
  return this->Impl->DrawnKeys;
}

const minibay::TileErrorModel* vtkMiniBayWorld::GetErrorModel() const
{
  return this->Impl->Layout ? &this->Impl->ErrorModel : nullptr;
}

long long vtkMiniBayWorld::GetNumberOfDrawnTriangles() const
{
  return this->Impl->Triangles;
}

double vtkMiniBayWorld::GetCacheMiB() const
{
  return this->Impl->Cache ? this->Impl->Cache->GetBytes() / 1048576.0 : 0.0;
}

double vtkMiniBayWorld::GetPeakCacheMiB() const
{
  return this->Impl->Cache ? this->Impl->Cache->GetPeakBytes() / 1048576.0 : 0.0;
}

int vtkMiniBayWorld::GetNumberOfQueuedTiles() const
{
  return this->Impl->Cache ? static_cast<int>(this->Impl->Cache->GetNumberOfQueued()) : 0;
}

//------------------------------------------------------------------------------
void vtkMiniBayWorld::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TerrainFiles: " << this->Impl->TerrainFiles.size() << "\n";
  os << indent << "TileFolder: " << (this->TileFolder ? this->TileFolder : "(none)") << "\n";
  os << indent << "LandFile: " << (this->LandFile ? this->LandFile : "(none)") << "\n";
  os << indent << "Origin: " << this->Origin[0] << ", " << this->Origin[1] << ", " << this->Origin[2]
     << "\n";
  os << indent << "LonLatBox: " << this->LonLatBox[0] << ", " << this->LonLatBox[1] << ", "
     << this->LonLatBox[2] << ", " << this->LonLatBox[3] << "\n";
  os << indent << "MaxScreenError: " << this->MaxScreenError << "\n";
  os << indent << "MemoryBudget: " << this->MemoryBudget << " MiB\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "WaitForTiles: " << this->WaitForTiles << "\n";
  os << indent << "DrawnTiles: " << this->Impl->DrawnKeys.size() << "\n";
}
