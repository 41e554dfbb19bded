// SPDX-License-Identifier: BSD-3-Clause
// City tiles on the world's terrain tiles (vtkMiniBayTerrainTileSource over
// the USGS DEMs of San Francisco) with the GSHHG land polygons, as the
// world builds them: the downtown tile 14/2621/6331 has more than 1,000
// buildings, every one standing on the terrain (its base within 0.5 m of
// the terrain height at one of its footprint's corners or below all of
// them), and both water (the Bay east of the Embarcadero) and land posts;
// the coarse tiles 12/655/1582 and 10/163/395 build. Prints each tile's
// city build time (terrain apart) and triangle counts (docs/city-tiles.md).
#include "TestMiniBayCityTileCommon.h"

#include "MiniBayTerrainProbe.h"
#include "vtkMiniBayTerrainTileSource.h"
#include "vtkTimerLog.h"

int TestMiniBayCityTileOnTerrain(int argc, char* argv[])
{
  const std::string north = minibay_test::Dem(argc, argv, "sf_north.dem");
  const std::string south = minibay_test::Dem(argc, argv, "sf_south.dem");
  const std::string folder = minibay_test::TileFolder();
  const std::string coast = minibay_test::Env("MINIBAY_COAST_DIR") + "/gshhg_land_bayarea.geojson";
  if (north.empty() || south.empty() || folder.empty() || !minibay_test::FileExists(coast))
  {
    return minibay_test::Skip;
  }
  const int keys[][3] = { { 14, 2621, 6331 }, { 12, 655, 1582 }, { 10, 163, 395 } };
  for (const auto& k : keys)
  {
    vtkNew<vtkMiniBayTerrainTileSource> terrain;
    terrain->AddFileName(north.c_str());
    terrain->AddFileName(south.c_str());
    terrain->SetTile(k[0], k[1], k[2]);
    terrain->Update();
    vtkNew<vtkMiniBayCityTileSource> city;
    city->SetInputConnection(terrain->GetOutputPort());
    city->SetTileFolder(folder.c_str());
    city->SetLandFile(coast.c_str());
    city->SetTileZ(k[0]);
    city->SetTileX(k[1]);
    city->SetTileY(k[2]);
    vtkNew<vtkTimerLog> timer;
    timer->StartTimer();
    city->Update();
    timer->StopTimer();
    vtkPolyData* ground = city->GetOutput(vtkMiniBayCityTileSource::GroundPort);
    vtkDataArray* mapClass = ground->GetPointData()->GetArray("MapClass");
    MINIBAY_CHECK(mapClass != nullptr);
    vtkIdType water = 0;
    for (vtkIdType i = 0; i < mapClass->GetNumberOfTuples(); ++i)
    {
      water += mapClass->GetTuple1(i) == 0 ? 1 : 0;
    }
    std::cout << k[0] << "/" << k[1] << "/" << k[2] << ": city " << timer->GetElapsedTime() << " s, "
              << city->GetNumberOfDataTiles() << " data tiles, rule " << city->GetUsedMinimumBuildingHeight()
              << " m: " << city->GetNumberOfBuildings() << " buildings ("
              << city->GetOutput(1)->GetNumberOfCells() << " faces), " << city->GetNumberOfRoads()
              << " roads (" << city->GetOutput(2)->GetNumberOfCells() << " triangles), ground "
              << ground->GetNumberOfCells() << " triangles, " << water << " of "
              << ground->GetNumberOfPoints() << " posts water\n";
    MINIBAY_CHECK(water > 0 && water < ground->GetNumberOfPoints());
    if (k[0] != 14)
    {
      continue;
    }
    MINIBAY_CHECK(city->GetNumberOfBuildings() > 1000);
    // Each building on the ground: its base at most 0.5 m above the lowest
    // terrain height under its faces' corners.
    vtkPolyData* b = city->GetOutput(vtkMiniBayCityTileSource::BuildingsPort);
    auto probe = minibay::TerrainProbe::For(terrain->GetOutput());
    vtkDataArray* ids = b->GetCellData()->GetArray("BuildingId");
    vtkDataArray* base = b->GetCellData()->GetArray("Base");
    std::map<vtkIdType, std::pair<double, double>> lowest; // id: (base, lowest ground)
    vtkCellArray* polys = b->GetPolys();
    const vtkIdType* pts;
    vtkIdType npts, cell = 0;
    for (polys->InitTraversal(); polys->GetNextCell(npts, pts); ++cell)
    {
      auto& l = lowest.emplace(static_cast<vtkIdType>(ids->GetTuple1(cell)), std::make_pair(1e30, 1e30)).first->second;
      l.first = std::min(l.first, base->GetTuple1(cell));
      for (vtkIdType p = 0; p < npts; ++p)
      {
        double x[3], z;
        b->GetPoint(pts[p], x);
        if (probe->Height(x[0], x[1], z))
        {
          l.second = std::min(l.second, z);
        }
      }
    }
    double worst = -1e30;
    for (const auto& l : lowest)
    {
      worst = std::max(worst, l.second.first - l.second.second);
    }
    std::cout << "largest base above the lowest corner ground: " << worst << " m\n";
    MINIBAY_CHECK(worst <= 0.5);
  }
  return EXIT_SUCCESS;
}
