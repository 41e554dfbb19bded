// SPDX-License-Identifier: BSD-3-Clause
// Buildings cut by the edge between tiles 14/2620/6331 and 14/2621/6331
// (lon -122.4096680, SoMa and the Tenderloin): for every footprint of the
// re-joined San Francisco GeoJSON that straddles the edge (at least 100 m²,
// at least 2 m on either side), the roofs of its two pieces (one per tile,
// each of the footprint's height) add up to its area within 1 % (the
// GeoJSON's coordinates are the tiles' rounded to 1e-6 degrees, about 0.1 m),
// and neither tile keeps a face on the edge line: the walls at the cut are
// removed (vtkMiniBayBuildings alone on the same data makes them, so the
// check can fail). The two pieces' roofs are level (within 1 cm) although
// their bases, each piece's lowest ground on the 5 % slope, differ.
#include "TestMiniBayCityTileCommon.h"

#include "vtkMiniBayBuildings.h"
#include "vtkMiniBayMapLayerReader.h"
#include "vtkPolygon.h"

namespace
{
/// Signed area of a ring (m², x-y plane).
double RingArea(vtkPolyData* pd, vtkIdType npts, const vtkIdType* pts)
{
  double a = 0;
  for (vtkIdType k = 0; k < npts; ++k)
  {
    double p[3], q[3];
    pd->GetPoint(pts[k], p);
    pd->GetPoint(pts[(k + 1) % npts], q);
    a += p[0] * q[1] - q[0] * p[1];
  }
  return 0.5 * a;
}

struct Footprint
{
  std::vector<double> Outer; // x, y, 0 triples for vtkPolygon
  double Bounds[6] = { 1e30, -1e30, 1e30, -1e30, 0, 0 };
  double Area = 0, Height = 0, Roofs = 0;
  double RoofZ[2] = { -1e30, -1e30 }, Base[2] = { 0, 0 }; ///< per tile (west, east)
};

/// Faces of pd lying on x = edge (all points within 1 cm).
int FacesOnEdge(vtkPolyData* pd, double edge)
{
  int n = 0;
  vtkCellArray* polys = pd->GetPolys();
  const vtkIdType* pts;
  vtkIdType npts;
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts);)
  {
    bool on = npts >= 3;
    for (vtkIdType k = 0; on && k < npts; ++k)
    {
      on = std::abs(pd->GetPoint(pts[k])[0] - edge) < 0.01;
    }
    n += on ? 1 : 0;
  }
  return n;
}

/// Adds the roof area of pd's faces inside each footprint of its height.
void AddRoofs(vtkPolyData* pd, int side, std::vector<Footprint>& footprints)
{
  vtkDataArray* bases = pd->GetCellData()->GetArray("Base");
  vtkDataArray* normals = pd->GetPointData()->GetNormals();
  vtkDataArray* heights = pd->GetCellData()->GetArray("Height");
  vtkCellArray* polys = pd->GetPolys();
  const vtkIdType* pts;
  vtkIdType npts;
  vtkIdType cell = pd->GetNumberOfVerts() + pd->GetNumberOfLines();
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts); ++cell)
  {
    if (normals->GetComponent(pts[0], 2) < 0.99)
    {
      continue; // walls and floors
    }
    double c[3] = { 0, 0, 0 };
    for (vtkIdType k = 0; k < npts; ++k)
    {
      const double* p = pd->GetPoint(pts[k]);
      c[0] += p[0] / npts;
      c[1] += p[1] / npts;
    }
    for (Footprint& f : footprints)
    {
      double n[3] = { 0, 0, 1 };
      if (c[0] >= f.Bounds[0] && c[0] <= f.Bounds[1] && c[1] >= f.Bounds[2] && c[1] <= f.Bounds[3] &&
        std::abs(heights->GetTuple1(cell) - f.Height) < 1e-3 &&
        vtkPolygon::PointInPolygon(c, static_cast<int>(f.Outer.size() / 3), f.Outer.data(), f.Bounds, n) == 1)
      {
        f.Roofs += std::abs(RingArea(pd, npts, pts));
        f.RoofZ[side] = std::max(f.RoofZ[side], pd->GetPoint(pts[0])[2]);
        f.Base[side] = bases->GetTuple1(cell);
      }
    }
  }
}

/// The GeoJSON footprints straddling x = edge (area >= 100 m², >= 2 m each side).
std::vector<Footprint> Straddling(vtkPolyData* pd, double edge)
{
  std::vector<Footprint> out;
  vtkDataArray* ring = pd->GetCellData()->GetArray("RingId");
  vtkDataArray* height = pd->GetCellData()->GetArray("render_height");
  vtkCellArray* polys = pd->GetPolys();
  const vtkIdType* pts;
  vtkIdType npts;
  vtkIdType cell = pd->GetNumberOfVerts() + pd->GetNumberOfLines();
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts); ++cell)
  {
    if (ring->GetTuple1(cell) > 0)
    {
      if (!out.empty())
      {
        out.back().Area -= std::abs(RingArea(pd, npts, pts)); // a hole of the last one
      }
      continue;
    }
    Footprint f;
    for (vtkIdType k = 0; k < npts; ++k)
    {
      const double* p = pd->GetPoint(pts[k]);
      f.Outer.insert(f.Outer.end(), { p[0], p[1], 0.0 });
      f.Bounds[0] = std::min(f.Bounds[0], p[0]);
      f.Bounds[1] = std::max(f.Bounds[1], p[0]);
      f.Bounds[2] = std::min(f.Bounds[2], p[1]);
      f.Bounds[3] = std::max(f.Bounds[3], p[1]);
    }
    f.Area = std::abs(RingArea(pd, npts, pts));
    f.Height = height->GetTuple1(cell);
    const bool straddles = f.Bounds[0] < edge - 2 && f.Bounds[1] > edge + 2;
    out.push_back(f);
    if (!(straddles && f.Area >= 100 && std::isfinite(f.Height)))
    {
      out.back().Area = -1e30; // not one of ours; holes still attach to it
    }
  }
  out.erase(std::remove_if(out.begin(), out.end(), [](const Footprint& f) { return f.Area < 0; }), out.end());
  return out;
}
}

int TestMiniBayCityTileCut(int, char*[])
{
  const std::string folder = minibay_test::TileFolder();
  const std::string osm = minibay_test::OsmDir();
  if (folder.empty() || osm.empty())
  {
    return minibay_test::Skip;
  }
  double west[4], east[4], origin[3], s[3];
  minibay::TileBounds(2620, 6331, 14, west);
  minibay::TileBounds(2621, 6331, 14, east);
  vtkMiniBayFrame::GetDefaultOrigin(origin);
  const double edgeLonLat[3] = { west[2], 0.5 * (west[1] + west[3]), 0 };
  vtkMiniBayFrame::GeographicToScene(origin, edgeLonLat, s);
  const double edge = s[0];

  vtkNew<vtkMiniBayMapLayerReader> geojson;
  geojson->SetFileName((osm + "/sf/building.geojson.gz").c_str());
  geojson->SetLonLatBox(west[2] - 1e-5, west[1] + 1e-4, west[2] + 1e-5, west[3] - 1e-4);
  geojson->Update();
  std::vector<Footprint> footprints = Straddling(geojson->GetOutput(), edge);
  std::cout << footprints.size() << " footprints straddle the edge at x = " << edge << " m\n";
  MINIBAY_CHECK(footprints.size() >= 10);

  auto left = minibay_test::BuildTile(folder, 14, 2620, 6331);
  auto right = minibay_test::BuildTile(folder, 14, 2621, 6331);
  vtkPolyData* lb = left->GetOutput(vtkMiniBayCityTileSource::BuildingsPort);
  vtkPolyData* rb = right->GetOutput(vtkMiniBayCityTileSource::BuildingsPort);
  AddRoofs(lb, 0, footprints);
  AddRoofs(rb, 1, footprints);
  double worst = 0, worstStep = 0, largestBaseStep = 0;
  for (const Footprint& f : footprints)
  {
    const double err = std::abs(f.Roofs - f.Area) / f.Area;
    worst = std::max(worst, err);
    worstStep = std::max(worstStep, std::abs(f.RoofZ[0] - f.RoofZ[1]));
    largestBaseStep = std::max(largestBaseStep, std::abs(f.Base[0] - f.Base[1]));
    if (err > 0.01)
    {
      std::cerr << "footprint at x " << f.Bounds[0] << ".." << f.Bounds[1] << ", y " << f.Bounds[2]
                << ": area " << f.Area << " m², pieces' roofs " << f.Roofs << " m²\n";
    }
  }
  std::cout << "largest roof area error " << 100 * worst << " %\n";
  MINIBAY_CHECK(worst <= 0.01);
  // The same roof both sides (within 1 cm), though the two pieces' bases
  // (each one's lowest ground on the sloped terrain) differ.
  std::cout << "largest roof step " << worstStep << " m, largest base step " << largestBaseStep << " m\n";
  MINIBAY_CHECK(worstStep <= 0.01);
  MINIBAY_CHECK(largestBaseStep > 1.0);

  // The cut: no face left on the edge; the plain extrusion of one tile has some.
  const int onEdge = FacesOnEdge(lb, edge) + FacesOnEdge(rb, edge);
  vtkNew<vtkMiniBayMapLayerReader> tile;
  tile->SetFileName(folder.c_str());
  tile->SetLayerName("building");
  tile->SetLonLatBox(east[0] + 1e-9, east[1] + 1e-9, east[2] - 1e-9, east[3] - 1e-9);
  vtkNew<vtkMiniBayBuildings> plain;
  plain->SetInputConnection(tile->GetOutputPort());
  plain->SetTerrainData(minibay_test::TileTerrain(14, 2621, 6331, 30));
  plain->Update();
  const int plainOnEdge = FacesOnEdge(plain->GetOutput(), edge);
  std::cout << onEdge << " faces on the edge in the tiles, " << plainOnEdge
            << " in the plain extrusion; " << left->GetNumberOfCutWalls() + right->GetNumberOfCutWalls()
            << " cut walls removed\n";
  MINIBAY_CHECK(plainOnEdge > 0);
  MINIBAY_CHECK(onEdge == 0);
  return EXIT_SUCCESS;
}
