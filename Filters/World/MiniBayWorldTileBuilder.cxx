// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayWorldTileBuilder.h"

#include "vtkMiniBayCityTileSource.h"
#include "vtkMiniBayTerrainTileSource.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <stdexcept>

namespace minibay
{
namespace
{
std::string TileName(const TileKey& key)
{
  return "tile " + std::to_string(key.Z) + "/" + std::to_string(key.X) + "/" + std::to_string(key.Y);
}

/// The first error an algorithm reports, kept from the output window (it runs on a worker).
class ErrorCatcher
{
public:
  explicit ErrorCatcher(vtkAlgorithm* algorithm)
  {
    this->Command->SetCallback(&ErrorCatcher::OnError);
    this->Command->SetClientData(&this->Message);
    algorithm->AddObserver(vtkCommand::ErrorEvent, this->Command);
  }
  /// Throws, naming the tile and the first error, when the run failed.
  void Check(vtkAlgorithm* algorithm, const TileKey& key, const char* what) const
  {
    if (!this->Message.empty() || algorithm->GetErrorCode() != 0)
    {
      std::string line = this->Message.empty() ? std::string("failed") : this->Message;
      line = line.substr(0, line.find('\n'));
      throw std::runtime_error(TileName(key) + ": " + what + ": " + line);
    }
  }

private:
  static void OnError(vtkObject*, unsigned long, void* clientData, void* callData)
  {
    auto* message = static_cast<std::string*>(clientData);
    if (message->empty() && callData)
    {
      *message = static_cast<const char*>(callData);
    }
  }
  vtkNew<vtkCallbackCommand> Command;
  std::string Message;
};

void GrowZRange(vtkPolyData* data, double range[2], bool& first)
{
  if (!data || data->GetNumberOfPoints() == 0)
  {
    return;
  }
  double b[6];
  data->GetBounds(b);
  range[0] = first ? b[4] : std::min(range[0], b[4]);
  range[1] = first ? b[5] : std::max(range[1], b[5]);
  first = false;
}

vtkSmartPointer<vtkPolyData> NonEmpty(vtkPolyData* data)
{
  if (!data || data->GetNumberOfCells() == 0)
  {
    return nullptr;
  }
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(data);
  return copy;
}
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> BuildTerrainTile(const WorldTileSources& sources, const TileKey& key)
{
  vtkNew<vtkMiniBayTerrainTileSource> terrain;
  ErrorCatcher errors(terrain);
  terrain->SetElevationModel(sources.Model);
  terrain->SetTile(key.Z, key.X, key.Y);
  terrain->SetOrigin(sources.Origin);
  terrain->SetGridSize(sources.GridSize);
  terrain->Update();
  errors.Check(terrain, key, "terrain");
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(terrain->GetOutput());
  return out;
}

//------------------------------------------------------------------------------
std::shared_ptr<TileContent> BuildWorldTile(const WorldTileSources& sources, const TileKey& key)
{
  auto content = std::make_shared<TileContent>();
  content->Layers.resize(3);
  vtkSmartPointer<vtkPolyData> terrain = BuildTerrainTile(sources, key);
  content->Layers[0] = terrain;
  if (vtkDataArray* error = terrain->GetFieldData()->GetArray("GeometricError"))
  {
    content->GeometricError = error->GetTuple1(0);
  }
  if (!sources.TileFolder.empty() && sources.HasCity && sources.HasCity(key))
  {
    vtkNew<vtkMiniBayCityTileSource> city;
    ErrorCatcher errors(city);
    city->SetInputData(terrain);
    city->SetTileZ(key.Z);
    city->SetTileX(key.X);
    city->SetTileY(key.Y);
    city->SetTileFolder(sources.TileFolder.c_str());
    city->SetLandFile(sources.LandFile.c_str());
    city->SetOrigin(sources.Origin);
    city->Update();
    errors.Check(city, key, "city");
    for (int port = 0; port < 3; ++port)
    {
      content->Layers[port] = NonEmpty(city->GetOutput(port));
    }
    vtkNew<vtkStringArray> notes;
    city->GetWarnings(notes);
    if (notes->GetNumberOfValues() > 0)
    {
      content->Warning = TileName(key) + ": " + notes->GetValue(0);
    }
  }
  bool first = true;
  for (const auto& layer : content->Layers)
  {
    GrowZRange(layer, content->ZRange, first);
  }
  return content;
}
}
