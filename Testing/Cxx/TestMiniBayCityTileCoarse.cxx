// SPDX-License-Identifier: BSD-3-Clause
// The coarse levels over downtown San Francisco: tile 11/327/791 keeps only
// the buildings at least its geometric error tall (its ground width / 64,
// about 241 m: AutomaticMinimumBuildingHeight within 1e-6 relative) and
// every one it keeps is; Salesforce Tower (326 m) is among them; its roads
// are only the classes of AutomaticRoadClasses(11) (motorway, trunk,
// primary). Prints the build time and triangle counts of tiles at zoom 14,
// 12 and 10 (docs/city-tiles.md), without asserting times.
#include "TestMiniBayCityTileCommon.h"

#include "vtkStringArray.h"
#include "vtkTimerLog.h"

namespace
{
void Report(const char* key, vtkMiniBayCityTileSource* city, double seconds)
{
  std::cout << key << ": " << seconds << " s, " << city->GetNumberOfDataTiles() << " data tiles, rule "
            << city->GetUsedMinimumBuildingHeight() << " m, " << city->GetNumberOfBuildings()
            << " buildings (" << city->GetOutput(1)->GetNumberOfCells() << " faces), "
            << city->GetNumberOfRoads() << " roads (" << city->GetOutput(2)->GetNumberOfCells()
            << " triangles), ground " << city->GetOutput(0)->GetNumberOfCells() << " triangles\n";
}
}

int TestMiniBayCityTileCoarse(int, char*[])
{
  const std::string folder = minibay_test::TileFolder();
  if (folder.empty())
  {
    return minibay_test::Skip;
  }
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  auto city = minibay_test::BuildTile(folder, 11, 327, 791, 120.0);
  timer->StopTimer();
  Report("11/327/791", city, timer->GetElapsedTime());
  double box[4];
  minibay::TileBounds(327, 791, 11, box);
  const double expected = 2 * M_PI * 6371008.8 * std::cos(0.5 * (box[1] + box[3]) * M_PI / 180) / 2048 / 64;
  MINIBAY_CHECK_NEAR(city->GetUsedMinimumBuildingHeight(), expected, 1e-6 * expected);
  MINIBAY_CHECK_NEAR(
    vtkMiniBayCityTileSource::AutomaticMinimumBuildingHeight(11, 791, 14), expected, 1e-6 * expected);
  MINIBAY_CHECK(city->GetNumberOfDataTiles() > 16 && city->GetNumberOfDataTiles() <= 64);
  const auto heights = minibay_test::BuildingHeights(city->GetOutput(vtkMiniBayCityTileSource::BuildingsPort));
  double tallest = 0;
  for (const auto& h : heights)
  {
    MINIBAY_CHECK(h.second >= expected);
    tallest = std::max(tallest, h.second);
  }
  std::cout << heights.size() << " buildings kept, tallest " << tallest << " m\n";
  MINIBAY_CHECK(!heights.empty() && tallest >= 300);
  // Roads: no class beyond the level's.
  MINIBAY_CHECK(vtkMiniBayCityTileSource::AutomaticRoadClasses(11, 14) == "motorway,trunk,primary");
  MINIBAY_CHECK(vtkMiniBayCityTileSource::AutomaticRoadClasses(14, 14).empty());
  MINIBAY_CHECK(city->GetNumberOfRoads() > 0);
  vtkDataArray* width = city->GetOutput(vtkMiniBayCityTileSource::RoadsPort)->GetCellData()->GetArray("Width");
  MINIBAY_CHECK(width != nullptr);
  double wr[2];
  width->GetRange(wr);
  std::cout << "road widths " << wr[0] << ".." << wr[1] << " m\n";
  MINIBAY_CHECK(wr[0] >= 12 - 1e-6); // primary 12, trunk 15, motorway 18

  const int keys[][3] = { { 14, 2621, 6331 }, { 12, 655, 1582 }, { 10, 163, 395 } };
  for (const auto& k : keys)
  {
    timer->StartTimer();
    auto t = minibay_test::BuildTile(folder, k[0], k[1], k[2], k[0] >= 14 ? 30.0 : 120.0);
    timer->StopTimer();
    const std::string key = std::to_string(k[0]) + "/" + std::to_string(k[1]) + "/" + std::to_string(k[2]);
    Report(key.c_str(), t, timer->GetElapsedTime());
    MINIBAY_CHECK(t->GetNumberOfBadTiles() == 0); // the data's empty (0-byte) tiles are valid
  }
  return EXIT_SUCCESS;
}
