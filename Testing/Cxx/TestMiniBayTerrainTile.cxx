// SPDX-License-Identifier: BSD-3-Clause
// vtkMiniBayTerrainTileSource over the SRTM tiles and the USGS quads:
// - two neighbouring tiles of one level share their edge posts exactly
//   (positions, Elevation, Normals bitwise: the same Mercator expression
//   and the same ring of posts beyond the edge);
// - a tile and its four children: the children's posts on the parent's
//   edge that the parent also has are the same points, and every crack
//   between a child's edge and the parent's (the parent's edge drawn
//   linearly between its posts) is shallower than the skirts hanging
//   below both, so no crack shows background; the skirt posts lie their
//   depth below their edge posts;
// - GeometricError decreases with the level (levels 9 to 13 over San
//   Francisco), and the arrays and field data are vtkMiniBayTerrainSource's;
// - MiniBayTerrainProbe answers from the stamped model, and a tile with no
//   data under it is flat sea level, never NaN.
#include "MiniBayTestUtilities.h"

#include "MiniBayElevationModel.h"
#include "MiniBayMercator.h"
#include "MiniBayTerrainProbe.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkMiniBayFrame.h"
#include "vtkMiniBayTerrainSource.h"
#include "vtkMiniBayTerrainTileSource.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <memory>

namespace
{
namespace mm = minibay::mercator;

vtkSmartPointer<vtkPolyData> Tile(
  const std::shared_ptr<const minibay::ElevationModel>& model, int z, int x, int y, int grid = 64)
{
  vtkNew<vtkMiniBayTerrainTileSource> source;
  source->SetElevationModel(model);
  source->SetTile(z, x, y);
  source->SetGridSize(grid);
  source->Update();
  vtkSmartPointer<vtkPolyData> out = source->GetOutput();
  return out;
}

double Field(vtkPolyData* tile, const char* name, int component = 0)
{
  vtkDataArray* a = tile->GetFieldData()->GetArray(name);
  return a ? a->GetComponent(0, component) : std::nan("");
}

/// Post (i, j) of a tile of grid n (i east, j south).
vtkIdType Id(int n, int i, int j)
{
  return static_cast<vtkIdType>(j) * (n + 1) + i;
}

/// The east edge of `a` against the west edge of `b` (or south/north): bitwise equal.
bool SameEdge(vtkPolyData* a, vtkPolyData* b, int n, bool eastWest)
{
  vtkDataArray* na = a->GetPointData()->GetNormals();
  vtkDataArray* nb = b->GetPointData()->GetNormals();
  vtkDataArray* ea = a->GetPointData()->GetArray("Elevation");
  vtkDataArray* eb = b->GetPointData()->GetArray("Elevation");
  for (int k = 0; k <= n; ++k)
  {
    const vtkIdType ia = eastWest ? Id(n, n, k) : Id(n, k, n);
    const vtkIdType ib = eastWest ? Id(n, 0, k) : Id(n, k, 0);
    double pa[3], pb[3], ta[3], tb[3];
    a->GetPoint(ia, pa);
    b->GetPoint(ib, pb);
    na->GetTuple(ia, ta);
    nb->GetTuple(ib, tb);
    for (int c = 0; c < 3; ++c)
    {
      if (pa[c] != pb[c] || ta[c] != tb[c])
      {
        std::cerr << "edge post " << k << " differs\n";
        return false;
      }
    }
    if (ea->GetTuple1(ia) != eb->GetTuple1(ib))
    {
      return false;
    }
  }
  return true;
}

/// The deepest crack along the parent's west edge against its two western children.
double WestCrack(vtkPolyData* parent, const vtkSmartPointer<vtkPolyData> children[2], int n, bool& sharedOk)
{
  double crack = 0.0;
  sharedOk = true;
  for (int c = 0; c < 2; ++c)
  {
    for (int j = 0; j <= n; ++j)
    {
      // Child post j on the west edge sits at parent row (c * n + j) / 2.
      double p[3];
      children[c]->GetPoint(Id(n, 0, j), p);
      const int twice = c * n + j;
      double a[3], b[3];
      parent->GetPoint(Id(n, 0, twice / 2), a);
      parent->GetPoint(Id(n, 0, (twice + 1) / 2), b);
      if (twice % 2 == 0 && (a[0] != p[0] || a[1] != p[1] || a[2] != p[2]))
      {
        sharedOk = false;
      }
      crack = std::max(crack, std::abs(p[2] - 0.5 * (a[2] + b[2])));
    }
  }
  return crack;
}

/// The lowest (edge z - skirt z) over a tile's skirt posts; -1 if the count is wrong.
double SkirtClearance(vtkPolyData* tile, int n)
{
  const vtkIdType surface = static_cast<vtkIdType>(n + 1) * (n + 1);
  if (tile->GetNumberOfPoints() != surface + 4 * n)
  {
    return -1.0;
  }
  double low = 1e30;
  for (vtkIdType s = surface; s < tile->GetNumberOfPoints(); ++s)
  {
    double p[3];
    tile->GetPoint(s, p);
    // Its edge post: the surface post at the same (x, y).
    double best = 1e30, z = 0.0;
    for (int k = 0; k <= n; ++k)
    {
      for (vtkIdType id : { Id(n, k, 0), Id(n, k, n), Id(n, 0, k), Id(n, n, k) })
      {
        double q[3];
        tile->GetPoint(id, q);
        const double d = std::hypot(q[0] - p[0], q[1] - p[1]);
        if (d < best)
        {
          best = d;
          z = q[2];
        }
      }
    }
    if (best > 1e-6)
    {
      return -1.0;
    }
    low = std::min(low, z - p[2]);
  }
  return low;
}

int CheckArrays(vtkPolyData* tile, const std::shared_ptr<const minibay::ElevationModel>& model)
{
  vtkPointData* pd = tile->GetPointData();
  MINIBAY_CHECK(pd->GetArray("Elevation") && pd->GetArray("Water") && pd->GetNormals() &&
    pd->GetArray("TerrainColors"));
  MINIBAY_CHECK(minibay::ElevationModel::FromFieldData(tile) == model);
  double origin[3];
  MINIBAY_CHECK(vtkMiniBayFrame::ReadFieldData(tile, origin));
  MINIBAY_CHECK(Field(tile, "GeometricError") > 0.0);
  double range[2];
  pd->GetArray("Elevation")->GetRange(range);
  MINIBAY_CHECK(Field(tile, "ElevationRange", 0) == range[0]);
  MINIBAY_CHECK(Field(tile, "ElevationRange", 1) == range[1]);
  // The same color ramp as vtkMiniBayTerrainSource.
  vtkDataArray* colors = pd->GetArray("TerrainColors");
  for (vtkIdType i = 0; i < tile->GetNumberOfPoints(); i += 97)
  {
    double rgb[3];
    if (pd->GetArray("Water")->GetTuple1(i) > 0)
    {
      vtkMiniBayTerrainSource::GetWaterColor(rgb);
    }
    else
    {
      vtkMiniBayTerrainSource::GetLandTint(pd->GetArray("Elevation")->GetTuple1(i), rgb);
    }
    for (int c = 0; c < 3; ++c)
    {
      MINIBAY_CHECK(colors->GetComponent(i, c) == std::floor(rgb[c] * 255.0 + 0.5));
    }
  }
  return EXIT_SUCCESS;
}

/// The probe answers the model's height, placed as the tile places its posts.
int CheckProbe(vtkPolyData* tile, const minibay::ElevationModel& model)
{
  auto probe = minibay::TerrainProbe::For(tile);
  MINIBAY_CHECK(probe && probe->UsesElevationModel());
  double origin[3];
  vtkMiniBayFrame::ReadFieldData(tile, origin);
  // A post of the tile: the probe gives its z.
  double p[3], z = 0.0;
  tile->GetPoint(Id(64, 20, 30), p);
  MINIBAY_CHECK(probe->Height(p[0], p[1], z));
  MINIBAY_CHECK_NEAR(z, p[2], 1e-6);
  // Far off the tile (Mount Diablo): the model, placed in the frame.
  const double lla[3] = { -121.9142, 37.8817, 0.0 };
  double xyz[3];
  vtkMiniBayFrame::GeographicToScene(origin, lla, xyz);
  double h;
  MINIBAY_CHECK(model.Height(lla[0], lla[1], h));
  const double placed[3] = { lla[0], lla[1], h };
  vtkMiniBayFrame::GeographicToScene(origin, placed, xyz);
  MINIBAY_CHECK(probe->Height(xyz[0], xyz[1], z));
  MINIBAY_CHECK_NEAR(z, xyz[2], 1e-6);
  // Unstamped, the same mesh is probed as before: the mesh's own heights.
  vtkNew<vtkPolyData> plain;
  plain->DeepCopy(tile);
  plain->GetFieldData()->RemoveArray("MiniBayElevationModel");
  auto meshProbe = minibay::TerrainProbe::For(plain);
  MINIBAY_CHECK(meshProbe && !meshProbe->UsesElevationModel());
  MINIBAY_CHECK(meshProbe->Height(p[0], p[1], z));
  MINIBAY_CHECK_NEAR(z, p[2], 1e-6);
  MINIBAY_CHECK(!meshProbe->Height(xyz[0], xyz[1], z));
  return EXIT_SUCCESS;
}
}

int TestMiniBayTerrainTile(int argc, char* argv[])
{
  const std::string dir = minibay_test::Env("MINIBAY_SRTM_DIR");
  auto model = std::make_shared<minibay::ElevationModel>();
  for (const char* tile : { "N37W123.hgt", "N37W122.hgt", "N38W123.hgt", "N38W122.hgt" })
  {
    if (!minibay_test::FileExists(dir + "/" + tile))
    {
      std::cerr << dir << "/" << tile << " not found (set MINIBAY_SRTM_DIR); skipping\n";
      return minibay_test::Skip;
    }
    model->AddFile(dir + "/" + tile);
  }
  const std::string north = minibay_test::Dem(argc, argv, "sf_north.dem");
  const std::string south = minibay_test::Dem(argc, argv, "sf_south.dem");
  if (!north.empty() && !south.empty())
  {
    model->AddFile(north);
    model->AddFile(south);
  }
  // Twin Peaks' tile at level z.
  auto key = [](int z, int& x, int& y) {
    x = static_cast<int>(std::floor(mm::XFromLng(-122.4477) * (1 << z)));
    y = static_cast<int>(std::floor(mm::YFromLat(37.7516) * (1 << z)));
  };
  const int n = 64;
  int x, y;
  key(12, x, y);
  auto tile = Tile(model, 12, x, y);
  MINIBAY_CHECK(tile->GetNumberOfPoints() == (n + 1) * (n + 1) + 4 * n);
  MINIBAY_CHECK(tile->GetNumberOfPolys() == 2 * n * n + 8 * n);
  if (CheckArrays(tile, model) != EXIT_SUCCESS || CheckProbe(tile, *model) != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  // Neighbours at one level.
  MINIBAY_CHECK(SameEdge(tile, Tile(model, 12, x + 1, y), n, true));
  MINIBAY_CHECK(SameEdge(tile, Tile(model, 12, x, y + 1), n, false));

  // A tile and its children: cracks shallower than the skirts.
  key(11, x, y);
  auto parent = Tile(model, 11, x, y);
  vtkSmartPointer<vtkPolyData> west[2] = { Tile(model, 12, 2 * x, 2 * y), Tile(model, 12, 2 * x, 2 * y + 1) };
  bool shared = false;
  const double crack = WestCrack(parent, west, n, shared);
  const double skirtParent = SkirtClearance(parent, n);
  const double skirtChild = std::min(SkirtClearance(west[0], n), SkirtClearance(west[1], n));
  std::cout << "level 11 -> 12: deepest crack " << crack << " m, skirts " << skirtParent << " and "
            << skirtChild << " m deep (scene units)\n";
  MINIBAY_CHECK(shared);
  MINIBAY_CHECK(skirtParent >= 5.0 * 0.99 && skirtChild >= 5.0 * 0.99);
  for (int c = 0; c < 4; ++c)
  {
    // Every child has its skirt, hanging at least the 5 m minimum below its edge.
    MINIBAY_CHECK(SkirtClearance(Tile(model, 12, 2 * x + (c & 1), 2 * y + (c >> 1)), n) >= 5.0 * 0.99);
  }
  MINIBAY_CHECK(crack < std::min(skirtParent, skirtChild));

  // The error falls with the level.
  double previous = 1e30;
  for (int z = 9; z <= 13; ++z)
  {
    key(z, x, y);
    const double error = Field(Tile(model, z, x, y), "GeometricError");
    std::cout << "level " << z << " tile " << x << "/" << y << ": GeometricError " << error << " m\n";
    MINIBAY_CHECK(error < previous);
    previous = error;
  }

  // From FileNames: one model shared by the tile sources given the same files.
  {
    key(12, x, y);
    vtkNew<vtkMiniBayTerrainTileSource> a, b;
    for (vtkMiniBayTerrainTileSource* s : { a.Get(), b.Get() })
    {
      for (const char* f : { "N37W123.hgt", "N37W122.hgt", "N38W123.hgt", "N38W122.hgt" })
      {
        s->AddFileName((dir + "/" + f).c_str());
      }
      s->SetTile(12, x, y + 2);
      s->Update();
    }
    MINIBAY_CHECK(a->GetElevationModel() && a->GetElevationModel() == b->GetElevationModel());
    MINIBAY_CHECK(a->GetOutput()->GetNumberOfPoints() == (n + 1) * (n + 1) + 4 * n);
    MINIBAY_CHECK(a->GetGeometricError() > 0.0);
  }

  // Open sea west of the data (lon -124): flat sea level, no NaN.
  auto sea = Tile(model, 12, static_cast<int>(mm::XFromLng(-124.0) * 4096), y);
  vtkDataArray* e = sea->GetPointData()->GetArray("Elevation");
  double range[2];
  e->GetRange(range);
  MINIBAY_CHECK(range[0] == 0.0 && range[1] == 0.0);
  MINIBAY_CHECK(sea->GetPointData()->GetArray("Water")->GetRange()[0] == 1.0);
  return EXIT_SUCCESS;
}
