// SPDX-License-Identifier: BSD-3-Clause
// vtkMiniBayWorld with the city's z14 vector tiles (MINIBAY_OSM_DIR/tiles)
// over the synthetic world (which lies over San Francisco):
// - tiles with data draw buildings and roads besides their ground, one actor
//   per non-empty layer;
// - a land file that cannot be read leaves every tile its terrain, with one
//   warning per tile naming the file.
#include "TestMiniBayWorldUtilities.h"

#include "vtkPropCollection.h"

#include <fstream>

namespace
{
vtkSmartPointer<vtkMiniBayWorld> CityWorld(const std::string& terrain, const std::string& tiles, const std::string& land)
{
  auto world = vtkSmartPointer<vtkMiniBayWorld>::New();
  world->AddTerrainFile(terrain.c_str());
  world->SetTileFolder(tiles.c_str());
  world->SetLandFile(land.c_str());
  world->WaitForTilesOn();
  world->SetNumberOfThreads(2);
  std::string error;
  return world->Initialize(&error) ? world : nullptr;
}
}

int TestMiniBayWorldCity(int, char*[])
{
  const std::string tiles = minibay_test::Env("MINIBAY_OSM_DIR") + "/tiles";
  if (!minibay_test::FileExists(tiles + "/14/2620/6333.pbf"))
  {
    std::cerr << "OSM tiles not found in " << tiles << " (set MINIBAY_OSM_DIR); skipping\n";
    return minibay_test::Skip;
  }
  const std::string file = minibay_world_test::RidgeFile();
  MINIBAY_CHECK(!file.empty());
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  minibay_world_test::SetUpWindow(window, renderer);
  double eye[3], target[3];
  minibay_world_test::Scene(-122.445, 37.745, 1500.0, eye);
  minibay_world_test::Scene(-122.435, 37.755, 0.0, target);
  minibay_world_test::Look(renderer, eye, target);

  vtkSmartPointer<vtkMiniBayWorld> world = CityWorld(file, tiles, "");
  MINIBAY_CHECK(world);
  world->Update(renderer);
  vtkNew<vtkPropCollection> shown;
  world->GetShownActors(shown);
  std::cout << world->GetNumberOfDrawnTiles() << " tiles, " << shown->GetNumberOfItems() << " actors, "
            << world->GetNumberOfDrawnTriangles() << " triangles\n";
  MINIBAY_CHECK(shown->GetNumberOfItems() > world->GetNumberOfDrawnTiles());
  for (const std::string& w : world->TakeWarnings())
  {
    std::cout << "warning: " << w << "\n";
  }

  const std::string land = minibay_test::Temp("TestMiniBayWorldCityBadLand.geojson");
  std::ofstream(land) << "{ this is not GeoJSON";
  vtkSmartPointer<vtkMiniBayWorld> broken = CityWorld(file, tiles, land);
  MINIBAY_CHECK(broken);
  broken->Update(renderer);
  vtkNew<vtkPropCollection> ground;
  broken->GetShownActors(ground);
  const std::vector<std::string> warnings = broken->TakeWarnings();
  std::cout << broken->GetNumberOfDrawnTiles() << " tiles, " << ground->GetNumberOfItems()
            << " actors, " << warnings.size() << " warnings"
            << (warnings.empty() ? std::string() : ", first: " + warnings[0]) << "\n";
  MINIBAY_CHECK(broken->GetNumberOfDrawnTiles() > 0);
  MINIBAY_CHECK(ground->GetNumberOfItems() == broken->GetNumberOfDrawnTiles());
  MINIBAY_CHECK(static_cast<int>(warnings.size()) >= broken->GetNumberOfDrawnTiles());
  for (const std::string& w : warnings)
  {
    MINIBAY_CHECK(w.find("TestMiniBayWorldCityBadLand.geojson") != std::string::npos);
    MINIBAY_CHECK(w.find('\n') == std::string::npos);
  }
  return EXIT_SUCCESS;
}
