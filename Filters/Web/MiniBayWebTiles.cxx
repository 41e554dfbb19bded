// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayWebTiles.h"

#include "vtkMiniBayCityTileSource.h"
#include "vtkMiniBayFrame.h"
#include "vtkMiniBayTerrainTileSource.h"

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyDataNormals.h>
#include <vtkStringArray.h>
#include <vtkTriangleFilter.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <unordered_map>

namespace minibay
{
namespace
{
constexpr int CityZoom = 14;
/// Most z14 files listed (as vtkMiniBayWorld lists them).
constexpr std::size_t MaxCityTiles = std::size_t(1) << 20;

std::string TileName(const TileKey& key)
{
  return "tile " + std::to_string(key.Z) + "/" + std::to_string(key.X) + "/" + std::to_string(key.Y);
}

/// The first error an algorithm reports (an observer keeps it off the output window).
class ErrorCatcher
{
public:
  explicit ErrorCatcher(vtkAlgorithm* algorithm)
  {
    this->Command->SetCallback(&ErrorCatcher::OnError);
    this->Command->SetClientData(&this->Message);
    algorithm->AddObserver(vtkCommand::ErrorEvent, this->Command);
    algorithm->AddObserver(vtkCommand::WarningEvent, this->Command);
  }
  void Check(vtkAlgorithm* algorithm, const TileKey& key, const char* what) const
  {
    if (algorithm->GetErrorCode() != 0 || (!this->Message.empty() && this->Failed(algorithm)))
    {
      const std::string line = this->Message.empty() ? "failed" : this->Message;
      throw std::runtime_error(TileName(key) + ": " + what + ": " + line.substr(0, line.find('\n')));
    }
  }

private:
  bool Failed(vtkAlgorithm* algorithm) const
  {
    auto* out = vtkPolyData::SafeDownCast(algorithm->GetOutputDataObject(0));
    return !out || out->GetNumberOfPoints() == 0;
  }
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

/// Triangles with point normals (the layer's own, else computed with sharp edges split).
vtkSmartPointer<vtkPolyData> Triangulate(vtkPolyData* data)
{
  vtkNew<vtkTriangleFilter> tri;
  tri->SetInputData(data);
  tri->PassVertsOff();
  tri->PassLinesOff();
  tri->Update();
  vtkSmartPointer<vtkPolyData> out = tri->GetOutput();
  if (!out->GetPointData()->GetNormals() && !out->GetPointData()->GetArray("Normals"))
  {
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputData(out);
    normals->SplittingOn();
    normals->SetFeatureAngle(30.0);
    normals->ConsistencyOff();
    normals->AutoOrientNormalsOff();
    normals->Update();
    out = normals->GetOutput();
  }
  return out;
}

/// The layer's direct colors (RGB or RGBA bytes, sRGB) and whether they are per cell.
vtkDataArray* FindColors(vtkPolyData* data, int layer, const char* colorArray, bool& perCell)
{
  const char* names[] = { colorArray ? colorArray : layer == 0 ? "TerrainColors" : "Colors", "Colors" };
  for (const char* name : names)
  {
    vtkDataArray* a = data->GetPointData()->GetArray(name);
    perCell = false;
    if (!a)
    {
      a = data->GetCellData()->GetArray(name);
      perCell = true;
    }
    if (a && a->GetNumberOfComponents() >= 3 && a->GetDataTypeSize() == 1)
    {
      return a;
    }
  }
  return nullptr;
}

void AddColor(EnuMesh& mesh, vtkDataArray* colors, vtkIdType id)
{
  for (int c = 0; c < 3; ++c)
  {
    mesh.Colors.push_back(static_cast<std::uint16_t>(
      std::lround(65535.0 * SrgbToLinear(colors->GetComponent(id, c) / 255.0))));
  }
  mesh.Colors.push_back(65535);
}

/// Appends point `id` of `data` (scene frame) to the mesh in ENU.
void AddPoint(EnuMesh& mesh, vtkPolyData* data, vtkDataArray* normals, vtkIdType id,
  const double origin[3], const WebFrame& frame)
{
  double xyz[3], lla[3], enu[3], r[9];
  data->GetPoint(id, xyz);
  vtkMiniBayFrame::SceneToGeographic(origin, xyz, lla);
  frame.ToLocal(lla[0], lla[1], lla[2], enu, r);
  mesh.Points.insert(mesh.Points.end(), enu, enu + 3);
  double n[3] = { 0, 0, 1 };
  if (normals)
  {
    normals->GetTuple(id, n);
  }
  double m[3] = { r[0] * n[0] + r[1] * n[1] + r[2] * n[2], r[3] * n[0] + r[4] * n[1] + r[5] * n[2],
    r[6] * n[0] + r[7] * n[1] + r[8] * n[2] };
  const double len = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
  if (!(len > 1e-9))
  {
    m[0] = m[1] = 0.0;
    m[2] = 1.0;
  }
  for (double v : m)
  {
    mesh.Normals.push_back(static_cast<float>(len > 1e-9 ? v / len : v));
  }
}

/**
 * Vertices of a layer colored per cell: a point keeps one vertex per color
 * of the cells around it (a ribbon's points one, where two ribbons of other
 * colors meet one each), so the colors stay exact without a vertex per corner.
 */
class CellColoredVertices
{
public:
  explicit CellColoredVertices(vtkIdType points)
    : First(points, -1)
    , FirstColor(points, 0)
  {
  }
  std::uint32_t Index(EnuMesh& mesh, vtkPolyData* data, vtkDataArray* normals, vtkDataArray* colors,
    vtkIdType point, vtkIdType cell, const double origin[3], const WebFrame& frame)
  {
    std::uint32_t rgb = 0;
    for (int c = 0; c < 3; ++c)
    {
      rgb = (rgb << 8) | static_cast<std::uint32_t>(colors->GetComponent(cell, c));
    }
    if (this->First[point] >= 0 && this->FirstColor[point] == rgb)
    {
      return static_cast<std::uint32_t>(this->First[point]);
    }
    const std::uint64_t key = (static_cast<std::uint64_t>(point) << 24) | rgb;
    if (this->First[point] >= 0)
    {
      auto found = this->Others.find(key);
      if (found != this->Others.end())
      {
        return found->second;
      }
    }
    const auto index = static_cast<std::uint32_t>(mesh.Points.size() / 3);
    AddPoint(mesh, data, normals, point, origin, frame);
    AddColor(mesh, colors, cell);
    if (this->First[point] < 0)
    {
      this->First[point] = index;
      this->FirstColor[point] = rgb;
    }
    else
    {
      this->Others[key] = index;
    }
    return index;
  }

private:
  std::vector<std::int64_t> First;
  std::vector<std::uint32_t> FirstColor;
  std::unordered_map<std::uint64_t, std::uint32_t> Others;
};
}

//------------------------------------------------------------------------------
bool WebTileSources::HasCity(const TileKey& key) const
{
  if (this->TileFolder.empty())
  {
    return false;
  }
  TileKey k = key;
  while (k.Z > CityZoom)
  {
    k = k.Parent();
  }
  return this->CityCodes.count(k.Code()) > 0;
}

std::unordered_set<std::uint64_t> ListCityCodes(const std::string& folder)
{
  namespace fs = std::filesystem;
  std::unordered_set<std::uint64_t> codes;
  std::error_code ec;
  const fs::path level = fs::path(folder) / std::to_string(CityZoom);
  std::size_t count = 0;
  for (fs::directory_iterator xi(level, ec), end; !ec && xi != end && count < MaxCityTiles; xi.increment(ec))
  {
    const std::string xs = xi->path().filename().string();
    char* stop = nullptr;
    const long x = std::strtol(xs.c_str(), &stop, 10);
    if (*stop || xs.empty() || !xi->is_directory(ec))
    {
      continue;
    }
    for (fs::directory_iterator yi(xi->path(), ec); !ec && yi != end && count < MaxCityTiles; yi.increment(ec))
    {
      const std::string ys = yi->path().stem().string();
      const long y = std::strtol(ys.c_str(), &stop, 10);
      TileKey key{ CityZoom, static_cast<int>(x), static_cast<int>(y) };
      if (yi->path().extension() != ".pbf" || *stop || ys.empty() || !key.IsValid())
      {
        continue;
      }
      ++count;
      for (; key.Z >= 0 && codes.insert(key.Code()).second; key = key.Parent())
      {
      }
    }
  }
  return codes;
}

std::array<vtkSmartPointer<vtkPolyData>, 3> BuildTileLayers(
  const WebTileSources& sources, const TileKey& key, std::string& warning)
{
  std::array<vtkSmartPointer<vtkPolyData>, 3> layers;
  double origin[3] = { sources.Origin[0], sources.Origin[1], sources.Origin[2] };
  vtkNew<vtkMiniBayTerrainTileSource> terrain;
  ErrorCatcher terrainErrors(terrain);
  terrain->SetElevationModel(sources.Model);
  terrain->SetTile(key.Z, key.X, key.Y);
  terrain->SetOrigin(origin);
  terrain->SetGridSize(sources.GridSize);
  terrain->Update();
  terrainErrors.Check(terrain, key, "terrain");
  layers[0] = NonEmpty(terrain->GetOutput());
  if (!sources.HasCity(key) || !layers[0])
  {
    return layers;
  }
  vtkNew<vtkMiniBayCityTileSource> city;
  ErrorCatcher cityErrors(city);
  city->SetInputData(layers[0]);
  city->SetTileZ(key.Z);
  city->SetTileX(key.X);
  city->SetTileY(key.Y);
  city->SetTileFolder(sources.TileFolder.c_str());
  city->SetLandFile(sources.LandFile.empty() ? nullptr : sources.LandFile.c_str());
  city->SetOrigin(origin);
  city->Update();
  cityErrors.Check(city, key, "city");
  for (int port = 0; port < 3; ++port)
  {
    layers[port] = NonEmpty(city->GetOutput(port));
  }
  vtkNew<vtkStringArray> notes;
  city->GetWarnings(notes);
  if (notes->GetNumberOfValues() > 0)
  {
    warning = TileName(key) + ": " + notes->GetValue(0);
  }
  return layers;
}

EnuMesh ConvertLayer(
  vtkPolyData* input, int layer, const double origin[3], const WebFrame& frame, const char* colorArray)
{
  static const char* names[] = { "ground", "buildings", "roads", "transit" };
  EnuMesh mesh;
  mesh.Name = names[std::min(3, std::max(0, layer))];
  if (layer == 1)
  {
    // vtkMiniBayWorld's building color, sRGB to linear.
    const double srgb[3] = { 0.86, 0.84, 0.80 };
    for (int c = 0; c < 3; ++c)
    {
      mesh.BaseColor[c] = static_cast<float>(SrgbToLinear(srgb[c]));
    }
  }
  vtkSmartPointer<vtkPolyData> data = Triangulate(input);
  vtkDataArray* normals = data->GetPointData()->GetNormals();
  normals = normals ? normals : data->GetPointData()->GetArray("Normals");
  bool perCell = false;
  vtkDataArray* colors = FindColors(data, layer, colorArray, perCell);
  if (colors && !perCell)
  {
    for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
    {
      AddPoint(mesh, data, normals, i, origin, frame);
      AddColor(mesh, colors, i);
    }
  }
  else if (!colors)
  {
    for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
    {
      AddPoint(mesh, data, normals, i, origin, frame);
    }
  }
  CellColoredVertices cellVertices(data->GetNumberOfPoints());
  auto it = vtk::TakeSmartPointer(data->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    if (n != 3)
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      if (colors && perCell)
      {
        mesh.Indices.push_back(
          cellVertices.Index(mesh, data, normals, colors, ids[k], it->GetCurrentCellId(), origin, frame));
      }
      else
      {
        mesh.Indices.push_back(static_cast<std::uint32_t>(ids[k]));
      }
    }
  }
  return mesh;
}

void GrowBounds(const EnuMesh& mesh, double bounds[6])
{
  for (std::size_t i = 0; i < mesh.Points.size(); i += 3)
  {
    for (int c = 0; c < 3; ++c)
    {
      bounds[2 * c] = std::min(bounds[2 * c], mesh.Points[i + c]);
      bounds[2 * c + 1] = std::max(bounds[2 * c + 1], mesh.Points[i + c]);
    }
  }
}

WebPrimitive ToPrimitive(const EnuMesh& mesh, const double centre[3])
{
  WebPrimitive p;
  p.Name = mesh.Name;
  std::copy(mesh.BaseColor, mesh.BaseColor + 4, p.BaseColor);
  p.Positions.reserve(mesh.Points.size());
  p.Normals.reserve(mesh.Normals.size());
  for (std::size_t i = 0; i < mesh.Points.size(); i += 3)
  {
    p.Positions.push_back(static_cast<float>(mesh.Points[i] - centre[0]));
    p.Positions.push_back(static_cast<float>(mesh.Points[i + 2] - centre[2]));
    p.Positions.push_back(static_cast<float>(-(mesh.Points[i + 1] - centre[1])));
    p.Normals.push_back(mesh.Normals[i]);
    p.Normals.push_back(mesh.Normals[i + 2]);
    p.Normals.push_back(-mesh.Normals[i + 1]);
  }
  p.Colors = mesh.Colors;
  p.Indices = mesh.Indices;
  return p;
}
}
