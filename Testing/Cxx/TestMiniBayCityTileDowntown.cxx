// SPDX-License-Identifier: BSD-3-Clause
// The zoom-14 tile 14/2621/6331 (the Financial District and SoMa) from the
// vector-tile folder: more than 1,000 buildings, heights in (0, 1000] m with
// the tallest 300-340 m (Salesforce Tower, 326 m), every BuildingId a
// SourceId of this tile (no -1, each id one footprint: its faces share one
// base), roads draped and the ground's Water and MapClass arrays present.
#include "TestMiniBayCityTileCommon.h"

#include "vtkTimerLog.h"

int TestMiniBayCityTileDowntown(int, char*[])
{
  const std::string folder = minibay_test::TileFolder();
  if (folder.empty())
  {
    return minibay_test::Skip;
  }
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  auto city = minibay_test::BuildTile(folder, 14, 2621, 6331);
  timer->StopTimer();
  vtkPolyData* buildings = city->GetOutput(vtkMiniBayCityTileSource::BuildingsPort);
  vtkPolyData* roads = city->GetOutput(vtkMiniBayCityTileSource::RoadsPort);
  vtkPolyData* ground = city->GetOutput(vtkMiniBayCityTileSource::GroundPort);
  std::cout << "14/2621/6331: " << city->GetNumberOfBuildings() << " buildings, "
            << buildings->GetNumberOfCells() << " building faces, " << city->GetNumberOfRoads()
            << " road ribbons (" << roads->GetNumberOfCells() << " triangles), "
            << city->GetNumberOfCutWalls() << " cut walls removed, in " << timer->GetElapsedTime() << " s\n";
  MINIBAY_CHECK(city->GetNumberOfDataTiles() == 1);
  MINIBAY_CHECK(city->GetNumberOfBuildings() > 1000);
  MINIBAY_CHECK(city->GetNumberOfRoads() > 100);
  MINIBAY_CHECK(ground->GetPointData()->GetArray("MapClass") != nullptr);
  MINIBAY_CHECK(city->GetUsedMinimumBuildingHeight() == 0.0);

  const std::map<vtkIdType, double> heights = minibay_test::BuildingHeights(buildings);
  double tallest = 0;
  for (const auto& h : heights)
  {
    MINIBAY_CHECK(h.first >= 0);
    MINIBAY_CHECK(h.second > 0 && h.second <= 1000);
    // The tile's own SourceIds: (x * 2^14 + y) * 2^24 + index.
    MINIBAY_CHECK((h.first >> 24) == 2621LL * 16384 + 6331);
    tallest = std::max(tallest, h.second);
  }
  std::cout << heights.size() << " building ids, tallest " << tallest << " m\n";
  MINIBAY_CHECK(tallest >= 300 && tallest <= 340);
  // Each id one footprint: a footprint's faces share one base; multipolygon
  // parts (one id, several bases) are rare.
  std::map<vtkIdType, std::set<float>> bases;
  vtkDataArray* ids = buildings->GetCellData()->GetArray("BuildingId");
  vtkDataArray* base = buildings->GetCellData()->GetArray("Base");
  MINIBAY_CHECK(ids && base);
  for (vtkIdType c = 0; c < ids->GetNumberOfTuples(); ++c)
  {
    bases[static_cast<vtkIdType>(ids->GetTuple1(c))].insert(static_cast<float>(base->GetTuple1(c)));
  }
  size_t multi = 0;
  for (const auto& b : bases)
  {
    multi += b.second.size() > 1 ? 1 : 0;
  }
  std::cout << multi << " ids with more than one base (multipolygon parts)\n";
  MINIBAY_CHECK(multi * 100 <= bases.size());
  MINIBAY_CHECK(static_cast<vtkIdType>(heights.size()) <= city->GetNumberOfBuildings());
  return EXIT_SUCCESS;
}
