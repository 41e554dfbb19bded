// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayWorldTileBuilder.h"

#include "vtkMiniBayCityTileSource.h"
#include "vtkMiniBayTerrainTileSource.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <stdexcept>

namespace minibay
{
namespace
{
/// The message of vtkErrorMacro / vtkWarningMacro text ("ERROR: In file, line
/// n\nclass (address): message"), one line.
std::string MessageText(std::string text)
{
  if (text.compare(0, 10, "ERROR: In ") == 0 || text.compare(0, 12, "Warning: In ") == 0)
  {
    const std::size_t newline = text.find('\n');
    text = newline == std::string::npos ? std::string() : text.substr(newline + 1);
    const std::size_t tag = text.find("): ");
    if (tag != std::string::npos && tag < text.find('\n'))
    {
      text = text.substr(tag + 3);
    }
  }
  return text.substr(0, text.find('\n'));
}

/// The first error and warning an algorithm reports, kept from the output
/// window (it runs on a worker; the cache names the tile).
class MessageCatcher
{
public:
  explicit MessageCatcher(vtkAlgorithm* algorithm)
  {
    this->OnError->SetCallback(&MessageCatcher::Keep);
    this->OnError->SetClientData(&this->Error);
    this->OnWarning->SetCallback(&MessageCatcher::Keep);
    this->OnWarning->SetClientData(&this->Warning);
    algorithm->AddObserver(vtkCommand::ErrorEvent, this->OnError);
    algorithm->AddObserver(vtkCommand::WarningEvent, this->OnWarning);
    // The executive reports the failed request again, after the algorithm.
    algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this->OnError);
  }
  /// Throws the first error when the run failed.
  void Check(vtkAlgorithm* algorithm, const char* what) const
  {
    if (!this->Error.empty() || algorithm->GetErrorCode() != 0)
    {
      throw std::runtime_error(std::string(what) + ": " + (this->Error.empty() ? "failed" : this->Error));
    }
  }
  const std::string& GetWarning() const { return this->Warning; }

private:
  static void Keep(vtkObject*, unsigned long, void* clientData, void* callData)
  {
    auto* message = static_cast<std::string*>(clientData);
    if (message->empty() && callData)
    {
      *message = MessageText(static_cast<const char*>(callData));
    }
  }
  vtkNew<vtkCallbackCommand> OnError;
  vtkNew<vtkCallbackCommand> OnWarning;
  std::string Error;
  std::string Warning;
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
  MessageCatcher messages(terrain);
  terrain->SetElevationModel(sources.Model);
  terrain->SetTile(key.Z, key.X, key.Y);
  terrain->SetOrigin(sources.Origin);
  terrain->SetGridSize(sources.GridSize);
  terrain->Update();
  messages.Check(terrain, "terrain");
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(terrain->GetOutput());
  return out;
}

//------------------------------------------------------------------------------
namespace
{
/// The city's layers of a tile over its terrain (ground, buildings, roads). Throws std::runtime_error.
void AddCity(const WorldTileSources& sources, const TileKey& key, vtkPolyData* terrain, TileContent& content)
{
  vtkNew<vtkMiniBayCityTileSource> city;
  MessageCatcher messages(city);
  city->SetInputData(terrain);
  city->SetTileZ(key.Z);
  city->SetTileX(key.X);
  city->SetTileY(key.Y);
  city->SetTileFolder(sources.TileFolder.c_str());
  city->SetLandFile(sources.LandFile.c_str());
  city->SetOrigin(sources.Origin);
  city->Update();
  messages.Check(city, "city");
  for (int port = 0; port < 3; ++port)
  {
    content.Layers[port] = NonEmpty(city->GetOutput(port));
  }
  if (!content.Layers[0])
  {
    content.Layers[0] = terrain;
  }
  vtkNew<vtkStringArray> notes;
  city->GetWarnings(notes);
  content.Warning = messages.GetWarning();
  if (content.Warning.empty() && notes->GetNumberOfValues() > 0)
  {
    content.Warning = notes->GetValue(0);
  }
}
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
    try
    {
      AddCity(sources, key, terrain, *content);
    }
    catch (const std::exception& e)
    {
      // The city failed: the tile keeps its terrain, with the warning.
      content->Layers = { terrain, nullptr, nullptr };
      content->Warning = e.what();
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
