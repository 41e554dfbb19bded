// SPDX-License-Identifier: BSD-3-Clause
// Tiles without good data: a missing data tile (14/2614/6333, the Pacific
// west of the city) is open water: with the GSHHG land polygons every
// ground post is water (MapClass 0), without them the terrain's own Water
// flag stays, and there are no buildings or roads, without a warning. A
// corrupt data tile (garbage bytes in a copy of the folder) gives exactly
// one warning naming its file (an empty, 0-byte, one none) and the rest of
// the zoom-13 tile is built
// (its good child's buildings, the same count as that child alone). A
// missing folder, or a missing land file, fails the request with one error
// naming it.
#include "TestMiniBayCityTileCommon.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkStringArray.h"

#include <fstream>
#include <sstream>

namespace
{
struct Log
{
  std::string Errors, Warnings;
  int NumberOfWarnings = 0, NumberOfErrors = 0;
};

void Watch(vtkObject* o, Log& log, vtkCallbackCommand* cb)
{
  cb->SetClientData(&log);
  cb->SetCallback([](vtkObject*, unsigned long event, void* client, void* data) {
    Log* l = static_cast<Log*>(client);
    const std::string text = data ? static_cast<const char*>(data) : "";
    if (event == vtkCommand::ErrorEvent)
    {
      l->Errors += text;
      ++l->NumberOfErrors;
    }
    else
    {
      l->Warnings += text;
      ++l->NumberOfWarnings;
    }
  });
  o->AddObserver(vtkCommand::ErrorEvent, cb);
  o->AddObserver(vtkCommand::WarningEvent, cb);
}

bool Copy(const std::string& from, const std::string& to)
{
  std::ifstream in(from, std::ios::binary);
  std::ofstream out(to, std::ios::binary);
  out << in.rdbuf();
  return in.good() && out.good();
}
}

int TestMiniBayCityTileBadData(int, char*[])
{
  const std::string folder = minibay_test::TileFolder();
  const std::string coast = minibay_test::Env("MINIBAY_COAST_DIR") + "/gshhg_land_bayarea.geojson";
  if (folder.empty() || !minibay_test::FileExists(coast))
  {
    std::cerr << "tiles or " << coast << " not found (MINIBAY_OSM_DIR, MINIBAY_COAST_DIR); skipping\n";
    return minibay_test::Skip;
  }
  // A missing data tile: open water.
  MINIBAY_CHECK(!minibay_test::FileExists(folder + "/14/2614/6333.pbf"));
  for (int withLand = 0; withLand < 2; ++withLand)
  {
    vtkNew<vtkMiniBayCityTileSource> city;
    Log log;
    vtkNew<vtkCallbackCommand> cb;
    Watch(city, log, cb);
    city->SetInputData(minibay_test::TileTerrain(14, 2614, 6333, 50));
    city->SetTileFolder(folder.c_str());
    city->SetTileX(2614);
    city->SetTileY(6333);
    city->SetLandFile(withLand ? coast.c_str() : "");
    city->Update();
    std::cout << log.Errors << log.Warnings;
    vtkPolyData* ground = city->GetOutput(vtkMiniBayCityTileSource::GroundPort);
    vtkDataArray* water = ground->GetPointData()->GetArray("Water");
    MINIBAY_CHECK(water && ground->GetNumberOfPoints() > 100);
    double range[2];
    water->GetRange(range);
    std::cout << (withLand ? "with" : "without") << " land polygons: Water in [" << range[0] << ", "
              << range[1] << "]\n";
    MINIBAY_CHECK(range[0] == (withLand ? 1 : 0) && range[1] == (withLand ? 1 : 0));
    MINIBAY_CHECK(city->GetOutput(vtkMiniBayCityTileSource::BuildingsPort)->GetNumberOfCells() == 0);
    MINIBAY_CHECK(city->GetOutput(vtkMiniBayCityTileSource::RoadsPort)->GetNumberOfCells() == 0);
    MINIBAY_CHECK(log.NumberOfErrors == 0 && log.NumberOfWarnings == 0);
    MINIBAY_CHECK(city->GetNumberOfDataTiles() == 0);
  }

  // A corrupt data tile among the four of 13/1310/3165: 2620/6331 garbage,
  // 2621/6331 a copy, 2621/6330 empty (0 bytes: a valid tile without layers),
  // 2620/6330 missing.
  const std::string copy = minibay_test::Temp("CityTileBadData");
  for (const std::string& d : { copy, copy + "/14", copy + "/14/2620", copy + "/14/2621" })
  {
    ::mkdir(d.c_str(), 0755);
  }
  MINIBAY_CHECK(Copy(folder + "/14/2621/6331.pbf", copy + "/14/2621/6331.pbf"));
  std::ofstream(copy + "/14/2621/6330.pbf", std::ios::binary).close(); // empty: a valid tile, no warning
  {
    std::ofstream garbage(copy + "/14/2620/6331.pbf", std::ios::binary);
    for (int i = 0; i < 5000; ++i)
    {
      garbage.put(static_cast<char>((i * 7919 + 13) % 251));
    }
  }
  vtkNew<vtkMiniBayCityTileSource> city;
  Log log;
  vtkNew<vtkCallbackCommand> cb;
  Watch(city, log, cb);
  city->SetInputData(minibay_test::TileTerrain(13, 1310, 3165, 50));
  city->SetTileFolder(copy.c_str());
  city->SetTileZ(13);
  city->SetTileX(1310);
  city->SetTileY(3165);
  city->Update();
  std::cout << "corrupt tile: " << log.NumberOfWarnings << " warning(s): " << log.Warnings;
  MINIBAY_CHECK(log.NumberOfErrors == 0);
  MINIBAY_CHECK(log.NumberOfWarnings == 1);
  MINIBAY_CHECK(minibay_test::Count(log.Warnings, "14/2620/6331.pbf") == 1);
  MINIBAY_CHECK(city->GetNumberOfBadTiles() == 1);
  vtkNew<vtkStringArray> warnings;
  city->GetWarnings(warnings);
  MINIBAY_CHECK(warnings->GetNumberOfValues() == 1);
  MINIBAY_CHECK(minibay_test::Count(warnings->GetValue(0), "14/2620/6331.pbf") == 1);
  auto good = minibay_test::BuildTile(folder, 13, 1310, 3165);
  vtkNew<vtkMiniBayCityTileSource> alone;
  alone->SetInputData(minibay_test::TileTerrain(14, 2621, 6331, 50));
  alone->SetTileFolder(folder.c_str());
  alone->SetTileX(2621);
  alone->SetTileY(6331);
  alone->SetMinimumBuildingHeight(city->GetUsedMinimumBuildingHeight());
  alone->Update();
  std::cout << city->GetNumberOfBuildings() << " buildings built, " << alone->GetNumberOfBuildings()
            << " in the good child alone\n";
  MINIBAY_CHECK(city->GetNumberOfBuildings() > 0);
  MINIBAY_CHECK(city->GetNumberOfBuildings() == alone->GetNumberOfBuildings());

  // A missing folder: one error naming it.
  vtkNew<vtkMiniBayCityTileSource> none;
  Log noneLog;
  vtkNew<vtkCallbackCommand> cb2;
  Watch(none, noneLog, cb2);
  none->SetInputData(minibay_test::TileTerrain(14, 2621, 6331, 100));
  none->SetTileFolder((copy + "/no_such_folder").c_str());
  none->SetTileX(2621);
  none->SetTileY(6331);
  none->Update();
  std::cout << "missing folder: " << noneLog.Errors;
  MINIBAY_CHECK(noneLog.NumberOfErrors == 1);
  MINIBAY_CHECK(minibay_test::Count(noneLog.Errors, "no_such_folder") == 1);

  // A missing land file: one error naming it.
  vtkNew<vtkMiniBayCityTileSource> noLand;
  Log landLog;
  vtkNew<vtkCallbackCommand> cb3;
  Watch(noLand, landLog, cb3);
  noLand->SetInputData(minibay_test::TileTerrain(14, 2621, 6331, 100));
  noLand->SetTileFolder(folder.c_str());
  noLand->SetLandFile((copy + "/no_such_land.geojson").c_str());
  noLand->SetTileX(2621);
  noLand->SetTileY(6331);
  noLand->Update();
  std::cout << "missing land file: " << landLog.Errors;
  MINIBAY_CHECK(landLog.NumberOfErrors == 1);
  MINIBAY_CHECK(minibay_test::Count(landLog.Errors, "LandFile: ") == 1);
  MINIBAY_CHECK(minibay_test::Count(landLog.Errors, "no_such_land.geojson") == 1);
  return EXIT_SUCCESS;
}
