// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayWorldTileBuilder.h"

#include "MiniBayElevationModel.h"
#include "MiniBayMercator.h"
#include "vtkMiniBayFrame.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyDataNormals.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace minibay
{
namespace
{
/// A plain color ramp by height (water blue), as TerrainColors.
void RampColor(double h, bool water, unsigned char rgb[3])
{
  if (water)
  {
    rgb[0] = 40;
    rgb[1] = 80;
    rgb[2] = 140;
    return;
  }
  const double t = std::min(std::max(h / 800.0, 0.0), 1.0);
  rgb[0] = static_cast<unsigned char>(90 + 90 * t);
  rgb[1] = static_cast<unsigned char>(140 - 20 * t);
  rgb[2] = static_cast<unsigned char>(60 + 30 * t);
}

void AddGridTriangles(vtkCellArray* polys, int n)
{
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const vtkIdType a = j * (n + 1) + i;
      const vtkIdType b = a + 1;
      const vtkIdType c = a + n + 1;
      const vtkIdType d = c + 1;
      const vtkIdType t1[3] = { a, c, b };
      const vtkIdType t2[3] = { b, c, d };
      polys->InsertNextCell(3, t1);
      polys->InsertNextCell(3, t2);
    }
  }
}

/// The largest z of a layer's points, or the lowest when `low`.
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
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> BuildTerrainTile(const WorldTileSources& sources, const TileKey& key)
{
  if (!sources.Model || !key.IsValid())
  {
    throw std::runtime_error("tile " + std::to_string(key.Z) + "/" + std::to_string(key.X) + "/" +
      std::to_string(key.Y) + ": no elevation model");
  }
  const int n = std::max(sources.GridSize, 1);
  double mb[4];
  key.MercatorBounds(mb);
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints((n + 1) * (n + 1));
  vtkNew<vtkFloatArray> elevation;
  elevation->SetName("Elevation");
  elevation->SetNumberOfTuples((n + 1) * (n + 1));
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("TerrainColors");
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples((n + 1) * (n + 1));
  for (int j = 0; j <= n; ++j)
  {
    const double lat = mercator::LatFromY(mb[1] + (mb[3] - mb[1]) * j / n);
    for (int i = 0; i <= n; ++i)
    {
      const double lon = mercator::LngFromX(mb[0] + (mb[2] - mb[0]) * i / n);
      double h = 0.0;
      const bool known = sources.Model->Height(lon, lat, h);
      const double lla[3] = { lon, lat, known ? h : 0.0 };
      double xyz[3] = { 0, 0, 0 };
      vtkMiniBayFrame::GeographicToScene(sources.Origin, lla, xyz);
      const vtkIdType id = j * (n + 1) + i;
      points->SetPoint(id, xyz);
      elevation->SetValue(id, static_cast<float>(lla[2]));
      unsigned char rgb[3];
      RampColor(lla[2], !known || lla[2] <= 0.0, rgb);
      colors->SetTypedTuple(id, rgb);
    }
  }
  vtkNew<vtkCellArray> polys;
  AddGridTriangles(polys, n);
  vtkNew<vtkPolyData> grid;
  grid->SetPoints(points);
  grid->SetPolys(polys);
  grid->GetPointData()->AddArray(elevation);
  grid->GetPointData()->AddArray(colors);
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(grid);
  normals->SplittingOff();
  normals->ConsistencyOff();
  normals->Update();
  vtkSmartPointer<vtkPolyData> out = normals->GetOutput();
  vtkMiniBayFrame::StampFieldData(out, sources.Origin);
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
  bool first = true;
  for (const auto& layer : content->Layers)
  {
    GrowZRange(layer, content->ZRange, first);
  }
  return content;
}
}
