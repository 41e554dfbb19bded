// SPDX-License-Identifier: BSD-3-Clause
// vtkMiniBayWorld's bad input: a missing terrain file and a raster without a
// coordinate system make Initialize() fail with one line naming the file; a
// bad LonLatBox names the parameter; a missing tile folder is a warning and
// the terrain is still drawn; Update() before Initialize() draws nothing.
#include "TestMiniBayWorldUtilities.h"

#include <cstdio>
#include "vtkOutputWindow.h"

namespace
{
/// Initialize()'s failure message for one terrain file ("" when it succeeds).
std::string Failure(const std::string& file, const double* box = nullptr)
{
  vtkNew<vtkMiniBayWorld> world;
  world->AddTerrainFile(file.c_str());
  if (box)
  {
    world->SetLonLatBox(box[0], box[1], box[2], box[3]);
  }
  std::string error;
  return world->Initialize(&error) ? std::string() : (error.empty() ? "(empty)" : error);
}

bool OneLineNaming(const std::string& message, const std::string& name)
{
  std::cout << "message: " << message << "\n";
  return message.find(name) != std::string::npos && message.find('\n') == std::string::npos;
}
}

int TestMiniBayWorldBadInput(int, char*[])
{
  // The expected errors would go to the output window; keep the log readable.
  vtkOutputWindow::GetInstance()->SetDisplayModeToNever();

  const std::string missing = minibay_test::Temp("TestMiniBayWorldNoSuchFile.tif");
  std::remove(missing.c_str());
  MINIBAY_CHECK(OneLineNaming(Failure(missing), "TestMiniBayWorldNoSuchFile.tif"));
  vtkNew<vtkMiniBayWorld> wrapped; // the wrappers' Initialize(): the message kept
  wrapped->AddTerrainFile(missing.c_str());
  MINIBAY_CHECK(!wrapped->Initialize());
  MINIBAY_CHECK(OneLineNaming(wrapped->GetInitializeError(), "TestMiniBayWorldNoSuchFile.tif"));

  const std::string noCrs = minibay_test::Temp("TestMiniBayWorldNoCrs.tif");
  MINIBAY_CHECK(minibay_world_test::WriteGeoTIFF(noCrs, minibay_world_test::Box, false));
  MINIBAY_CHECK(OneLineNaming(Failure(noCrs), "TestMiniBayWorldNoCrs.tif"));

  const std::string ridge = minibay_world_test::RidgeFile();
  MINIBAY_CHECK(!ridge.empty());
  const double inverted[4] = { -122.40, 37.71, -122.50, 37.79 };
  MINIBAY_CHECK(OneLineNaming(Failure(ridge, inverted), "LonLatBox"));

  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  minibay_world_test::SetUpWindow(window, renderer);
  double eye[3], target[3];
  minibay_world_test::Scene(-122.4375, 37.75, 15000.0, eye);
  minibay_world_test::Scene(-122.4375, 37.75, 0.0, target);
  minibay_world_test::Look(renderer, eye, target);

  vtkNew<vtkMiniBayWorld> early;
  early->Update(renderer);
  MINIBAY_CHECK(early->GetNumberOfDrawnTiles() == 0 && renderer->GetActors()->GetNumberOfItems() == 0);

  vtkNew<vtkMiniBayWorld> world;
  world->AddTerrainFile(ridge.c_str());
  const std::string folder = minibay_test::Temp("TestMiniBayWorldNoSuchTiles");
  world->SetTileFolder(folder.c_str());
  world->WaitForTilesOn();
  std::string error;
  MINIBAY_CHECK(world->Initialize(&error));
  MINIBAY_CHECK(std::string(world->GetInitializeError()).empty());
  const std::vector<std::string> warnings = world->TakeWarnings();
  MINIBAY_CHECK(warnings.size() == 1 && OneLineNaming(warnings[0], "TileFolder"));
  MINIBAY_CHECK(warnings[0].find("TestMiniBayWorldNoSuchTiles") != std::string::npos);
  world->Update(renderer);
  std::cout << world->GetNumberOfDrawnTiles() << " terrain tiles drawn without the city\n";
  MINIBAY_CHECK(world->GetNumberOfDrawnTiles() > 0 && world->GetNumberOfDrawnTriangles() > 0);
  MINIBAY_CHECK(world->TakeWarnings().empty());
  return EXIT_SUCCESS;
}
