// SPDX-License-Identifier: BSD-3-Clause
// Helpers of the city tile tests: the tile folder, a synthetic terrain over a
// tile (a plane with a 5 % slope east, posts every Spacing m), one tile built.
#ifndef TestMiniBayCityTileCommon_h
#define TestMiniBayCityTileCommon_h

#include "MiniBayMapTestUtilities.h"
#include "MiniBayTiles.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkMiniBayCityTileSource.h"
#include "vtkMiniBayFrame.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace minibay_test
{
/// $MINIBAY_OSM_DIR/tiles with its zoom-14 folder, or empty (with a message).
inline std::string TileFolder()
{
  const std::string dir = Env("MINIBAY_OSM_DIR") + "/tiles";
  if (Env("MINIBAY_OSM_DIR").empty() || !FileExists(dir + "/14/2620/6333.pbf"))
  {
    std::cerr << "OSM vector tiles not found in '" << dir << "' (set MINIBAY_OSM_DIR); skipping\n";
    return std::string();
  }
  return dir;
}

/// The slope of the synthetic terrain (m per m, east) and its height at x = 0 (m).
constexpr double TerrainSlope = 0.05;
constexpr double TerrainBase = 20.0;

/// A terrain over tile (z, x, y) in the default frame: a sloped plane, posts every `spacing` m.
inline vtkSmartPointer<vtkPolyData> TileTerrain(int z, int x, int y, double spacing)
{
  double box[4], origin[3], lo[3], hi[3];
  minibay::TileBounds(x, y, z, box);
  vtkMiniBayFrame::GetDefaultOrigin(origin);
  const double sw[3] = { box[0], box[1], 0 }, ne[3] = { box[2], box[3], 0 };
  vtkMiniBayFrame::GeographicToScene(origin, sw, lo);
  vtkMiniBayFrame::GeographicToScene(origin, ne, hi);
  const int nx = std::max(2, static_cast<int>(std::ceil((hi[0] - lo[0]) / spacing)) + 1);
  const int ny = std::max(2, static_cast<int>(std::ceil((hi[1] - lo[1]) / spacing)) + 1);
  vtkNew<vtkPoints> points;
  vtkNew<vtkFloatArray> elevation, normals;
  vtkNew<vtkUnsignedCharArray> water, colors;
  elevation->SetName("Elevation");
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  water->SetName("Water");
  colors->SetName("TerrainColors");
  colors->SetNumberOfComponents(3);
  const double nlen = std::sqrt(1 + TerrainSlope * TerrainSlope);
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      const double px = lo[0] + (hi[0] - lo[0]) * i / (nx - 1), py = lo[1] + (hi[1] - lo[1]) * j / (ny - 1);
      const double pz = TerrainBase + TerrainSlope * px;
      points->InsertNextPoint(px, py, pz);
      elevation->InsertNextValue(static_cast<float>(pz));
      normals->InsertNextTuple3(-TerrainSlope / nlen, 0, 1 / nlen);
      water->InsertNextValue(0);
      colors->InsertNextTuple3(200, 190, 180);
    }
  }
  vtkNew<vtkCellArray> tris;
  for (int j = 0; j + 1 < ny; ++j)
  {
    for (int i = 0; i + 1 < nx; ++i)
    {
      const vtkIdType a = j * nx + i, b = a + 1, c = a + nx, d = c + 1;
      const vtkIdType t1[3] = { a, b, d }, t2[3] = { a, d, c };
      tris->InsertNextCell(3, t1);
      tris->InsertNextCell(3, t2);
    }
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetPolys(tris);
  pd->GetPointData()->AddArray(elevation);
  pd->GetPointData()->SetNormals(normals);
  pd->GetPointData()->AddArray(water);
  pd->GetPointData()->AddArray(colors);
  vtkMiniBayFrame::StampFieldData(pd, origin);
  return pd;
}

/// A city tile source over tile (z, x, y) on its synthetic terrain, updated.
inline vtkSmartPointer<vtkMiniBayCityTileSource> BuildTile(
  const std::string& folder, int z, int x, int y, double spacing = 30.0)
{
  auto city = vtkSmartPointer<vtkMiniBayCityTileSource>::New();
  city->SetInputData(TileTerrain(z, x, y, spacing));
  city->SetTileFolder(folder.c_str());
  city->SetTileZ(z);
  city->SetTileX(x);
  city->SetTileY(y);
  city->Update();
  return city;
}

/// Per BuildingId of a buildings output: its cells' largest Height (m).
inline std::map<vtkIdType, double> BuildingHeights(vtkPolyData* buildings)
{
  std::map<vtkIdType, double> heights;
  vtkDataArray* ids = buildings->GetCellData()->GetArray("BuildingId");
  vtkDataArray* h = buildings->GetCellData()->GetArray("Height");
  for (vtkIdType c = 0; ids && h && c < ids->GetNumberOfTuples(); ++c)
  {
    double& v = heights[static_cast<vtkIdType>(ids->GetTuple1(c))];
    v = std::max(v, h->GetTuple1(c));
  }
  return heights;
}
}

#endif
