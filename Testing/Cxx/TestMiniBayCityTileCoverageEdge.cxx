// SPDX-License-Identifier: BSD-3-Clause
// The city's ground joins the terrain at the edge of the vector tiles: two
// zoom-13 tiles that straddle the northern edge of the zoom-14 coverage
// (lat 38.0135, San Rafael's Terra Linda and Martinez), on the terrain
// tiles over the SRTM DEMs with the GSHHG land (which ends at lat 38.0002,
// inside both tiles), built as the world builds them. Along every row and
// column of posts, each pair of neighbouring posts that are both plain land
// (land in the terrain and in the ground, no land cover) differs in ground
// color by at most the terrain's own difference between them + 2/255 per
// channel, and at least 20 such pairs straddle each of the two edges (the
// coverage and the land polygons'). Beyond the land polygons the ground's
// water is the terrain's own flag on every post the map does not cover.
// Where land cover meets the coverage edge (at least 10 pairs across it),
// its tint fades out (CoverageFadeWidth 1000 m): the jump across the edge
// is at most the terrain's own + 8/255; without the fade it is more.
// With GroundColorMode LAND_COLOR (the flat map color) the plain-land
// check fails: the white square of the flat color against the terrain.
#include "TestMiniBayCityTileCommon.h"

#include "vtkMiniBayGroundMap.h"
#include "vtkMiniBayTerrainTileSource.h"

#include <array>
#include <utility>
#include <vector>

namespace
{
/// Allowed color jump (of 255, per channel) above the terrain's own between neighbouring posts.
constexpr double Bound = 2.0;
/// The northern edge of the zoom-14 tiles (the top of row 6319) and of the GSHHG land file.
constexpr double CoverageLat = 38.01347623104193;
constexpr double LandBoxLat = 38.00015;

/// Allowed jump (of 255) across the coverage edge where land cover meets it (its fade's first step).
constexpr double CoverBound = 8.0;

struct EdgeCount
{
  int Pairs = 0, Coverage = 0, LandBox = 0, Jumps = 0, WaterDisagree = 0;
  double Worst = 0.0; ///< largest ground jump above the terrain's (of 255)
  int CoverPairs = 0;     ///< land pairs with land cover across the coverage edge
  double CoverWorst = 0.0; ///< their largest jump above the terrain's
};

/// The posts of the ground as lines: rows (same y) and columns (same x), each sorted, one post per place.
std::vector<std::vector<vtkIdType>> Lines(vtkPolyData* ground)
{
  std::map<long long, std::map<long long, vtkIdType>> rows, cols;
  for (vtkIdType i = 0; i < ground->GetNumberOfPoints(); ++i)
  {
    double p[3];
    ground->GetPoint(i, p);
    const long long x = std::llround(p[0] * 1000.0), y = std::llround(p[1] * 1000.0);
    rows[y].emplace(x, i); // the skirt post repeats its edge post: one kept
    cols[x].emplace(y, i);
  }
  std::vector<std::vector<vtkIdType>> lines;
  for (auto* set : { &rows, &cols })
  {
    for (const auto& line : *set)
    {
      std::vector<vtkIdType> ids;
      for (const auto& post : line.second)
      {
        ids.push_back(post.second);
      }
      lines.push_back(ids);
    }
  }
  return lines;
}

double Jump(vtkDataArray* colors, vtkIdType a, vtkIdType b)
{
  double d = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    d = std::max(d, std::abs(colors->GetComponent(a, k) - colors->GetComponent(b, k)));
  }
  return d;
}

EdgeCount CheckEdge(vtkPolyData* terrain, vtkPolyData* ground)
{
  double origin[3];
  vtkMiniBayFrame::ReadFieldData(terrain, origin);
  double edges[2];
  for (int e = 0; e < 2; ++e)
  {
    const double lla[3] = { -122.4, e == 0 ? CoverageLat : LandBoxLat, 0.0 };
    double xyz[3];
    vtkMiniBayFrame::GeographicToScene(origin, lla, xyz);
    edges[e] = xyz[1];
  }
  vtkDataArray* inColors = terrain->GetPointData()->GetArray("TerrainColors");
  vtkDataArray* inWater = terrain->GetPointData()->GetArray("Water");
  vtkDataArray* colors = ground->GetPointData()->GetArray("TerrainColors");
  vtkDataArray* water = ground->GetPointData()->GetArray("Water");
  vtkDataArray* cls = ground->GetPointData()->GetArray("MapClass");
  auto plainLand = [&](vtkIdType i) {
    const int c = static_cast<int>(cls->GetTuple1(i));
    return water->GetTuple1(i) == 0 && inWater->GetTuple1(i) == 0 &&
      (c == vtkMiniBayGroundMap::LAND || c == vtkMiniBayGroundMap::BEYOND_MAP);
  };
  auto land = [&](vtkIdType i) { return water->GetTuple1(i) == 0 && inWater->GetTuple1(i) == 0; };
  auto covered = [&](vtkIdType i) {
    const int c = static_cast<int>(cls->GetTuple1(i));
    return c >= vtkMiniBayGroundMap::GRASS && c <= vtkMiniBayGroundMap::ROCK;
  };
  EdgeCount count;
  for (vtkIdType i = 0; i < ground->GetNumberOfPoints(); ++i)
  {
    const bool beyond = cls->GetTuple1(i) == vtkMiniBayGroundMap::BEYOND_MAP;
    count.WaterDisagree += beyond && water->GetTuple1(i) != inWater->GetTuple1(i) ? 1 : 0;
  }
  for (const auto& line : Lines(ground))
  {
    for (size_t k = 0; k + 1 < line.size(); ++k)
    {
      const vtkIdType a = line[k], b = line[k + 1];
      const double ya0 = ground->GetPoint(a)[1], yb0 = ground->GetPoint(b)[1];
      if (land(a) && land(b) && (covered(a) || covered(b)) && (ya0 - edges[0]) * (yb0 - edges[0]) < 0)
      {
        ++count.CoverPairs;
        count.CoverWorst = std::max(count.CoverWorst, Jump(colors, a, b) - Jump(inColors, a, b));
      }
      if (!plainLand(a) || !plainLand(b))
      {
        continue;
      }
      const double over = Jump(colors, a, b) - Jump(inColors, a, b);
      count.Worst = std::max(count.Worst, over);
      count.Jumps += over > Bound ? 1 : 0;
      ++count.Pairs;
      const double ya = ground->GetPoint(a)[1], yb = ground->GetPoint(b)[1];
      count.Coverage += (ya - edges[0]) * (yb - edges[0]) < 0 ? 1 : 0;
      count.LandBox += (ya - edges[1]) * (yb - edges[1]) < 0 ? 1 : 0;
    }
  }
  return count;
}
}

int TestMiniBayCityTileCoverageEdge(int, char*[])
{
  const std::string srtm = minibay_test::Env("MINIBAY_SRTM_DIR");
  const std::string folder = minibay_test::TileFolder();
  const std::string coast = minibay_test::Env("MINIBAY_COAST_DIR") + "/gshhg_land_bayarea.geojson";
  const char* hgt[] = { "N37W123.hgt", "N37W122.hgt", "N38W123.hgt", "N38W122.hgt" };
  bool haveSrtm = !srtm.empty();
  for (const char* f : hgt)
  {
    haveSrtm = haveSrtm && minibay_test::FileExists(srtm + "/" + f);
  }
  if (!haveSrtm || folder.empty() || !minibay_test::FileExists(coast))
  {
    std::cerr << "SRTM tiles (MINIBAY_SRTM_DIR) or GSHHG land (MINIBAY_COAST_DIR) not found; skipping\n";
    return minibay_test::Skip;
  }
  {
    vtkNew<vtkMiniBayCityTileSource> city;
    MINIBAY_CHECK(city->GetGroundColorMode() == vtkMiniBayGroundMap::TERRAIN_COLORS);
  }
  const int keys[][3] = { { 13, 1307, 3159 }, { 13, 1316, 3159 } };
  // (ground color mode, fade width): the default, without the fade, the flat color.
  const std::pair<int, double> runs[] = { { vtkMiniBayGroundMap::TERRAIN_COLORS, 1000.0 },
    { vtkMiniBayGroundMap::TERRAIN_COLORS, 0.0 }, { vtkMiniBayGroundMap::LAND_COLOR, 1000.0 } };
  int coverPairs = 0;
  double unfaded = 0.0;
  for (const auto& k : keys)
  {
    vtkNew<vtkMiniBayTerrainTileSource> terrain;
    for (const char* f : hgt)
    {
      terrain->AddFileName((srtm + "/" + f).c_str());
    }
    terrain->SetTile(k[0], k[1], k[2]);
    terrain->Update();
    for (const auto& run : runs)
    {
      vtkNew<vtkMiniBayCityTileSource> city;
      city->SetInputConnection(terrain->GetOutputPort());
      city->SetTileFolder(folder.c_str());
      city->SetLandFile(coast.c_str());
      city->SetTileZ(k[0]);
      city->SetTileX(k[1]);
      city->SetTileY(k[2]);
      city->SetGroundColorMode(run.first);
      city->SetCoverageFadeWidth(run.second);
      city->Update();
      const EdgeCount c = CheckEdge(terrain->GetOutput(), city->GetOutput(vtkMiniBayCityTileSource::GroundPort));
      const bool flat = run.first == vtkMiniBayGroundMap::LAND_COLOR;
      std::cout << k[0] << "/" << k[1] << "/" << k[2] << " " << (flat ? "LAND_COLOR" : "TERRAIN_COLORS")
                << ", fade " << run.second << " m: " << c.Pairs << " plain-land neighbour pairs ("
                << c.Coverage << " across the coverage edge, " << c.LandBox
                << " across the land polygons' edge), " << c.Jumps << " jump more than " << Bound
                << "/255 above the terrain's own (largest " << c.Worst << "); " << c.WaterDisagree
                << " posts beyond the map whose water differs from the terrain's; " << c.CoverPairs
                << " land pairs with land cover across the coverage edge, largest jump above the terrain's "
                << c.CoverWorst << "\n";
      MINIBAY_CHECK(c.Coverage >= 20 && c.LandBox >= 20);
      MINIBAY_CHECK(c.WaterDisagree == 0);
      MINIBAY_CHECK(flat ? c.Jumps > 0 : c.Jumps == 0);
      if (!flat && run.second > 0.0)
      {
        MINIBAY_CHECK(c.CoverWorst <= CoverBound);
        coverPairs += c.CoverPairs;
      }
      if (!flat && run.second == 0.0)
      {
        unfaded = std::max(unfaded, c.CoverWorst);
      }
    }
  }
  // Land cover meets the coverage edge, and without the fade it ends there in a step.
  MINIBAY_CHECK(coverPairs >= 10);
  MINIBAY_CHECK(unfaded > CoverBound);
  return EXIT_SUCCESS;
}
