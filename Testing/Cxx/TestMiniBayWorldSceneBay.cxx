// SPDX-License-Identifier: BSD-3-Clause
// Data/scenes/bay.json, the whole Bay from high above: the still frame is
// complete (no tile left queued), the land of Oakland, Berkeley, Marin and
// San Jose is drawn as land and the Pacific west of the Peninsula and the Bay
// as water (each place's lon/lat projected through the scene's camera onto
// its ground), the OpenStreetMap credit is drawn; then the baseline.
#include "TestMiniBayWorldSceneUtilities.h"

#include <vtkRegressionTestImage.h>

namespace
{
struct Place
{
  const char* Name;
  double Lon, Lat;
  bool Water;
};
}

int TestMiniBayWorldSceneBay(int argc, char* argv[])
{
  using namespace minibay_test;
  if (!HaveWorldData())
  {
    return Skip;
  }
  auto scene = BuildWorldScene(SceneFile("bay.json"), 320, 180);
  auto* section = scene ? scene->FindSection<minibay::WorldSection>() : nullptr;
  vtkMiniBayWorld* world = section ? section->GetWorld() : nullptr;
  if (!world)
  {
    std::cerr << "bay.json: no world built\n";
    return EXIT_FAILURE;
  }
  vtkSmartPointer<vtkImageData> image = GrabWindow(scene->GetRenderWindow());
  std::cout << "tiles: " << world->GetNumberOfDrawnTiles() << " drawn, "
            << world->GetNumberOfQueuedTiles() << " queued, " << world->GetNumberOfDrawnTriangles()
            << " triangles\n";
  bool ok = world->GetNumberOfDrawnTiles() > 0 && world->GetNumberOfQueuedTiles() == 0;
  const Place places[] = { { "Oakland", -122.272, 37.804, false },
    { "Berkeley", -122.268, 37.872, false }, { "San Rafael (Marin)", -122.531, 37.974, false },
    { "Mill Valley (Marin)", -122.545, 37.906, false }, { "San Jose", -121.890, 37.335, false },
    { "the Pacific off Pacifica", -122.62, 37.62, true },
    { "the Bay off Hunters Point", -122.34, 37.70, true } };
  for (const Place& place : places)
  {
    int x = 0, y = 0, rgb[3] = { 0, 0, 0 };
    const bool inView = ProjectGround(*scene, place.Lon, place.Lat, x, y);
    if (inView)
    {
      Pixel(image, x, y, rgb);
    }
    const bool right = inView && IsWater(rgb) == place.Water;
    std::cout << place.Name << ": pixel (" << x << ", " << y << ") rgb " << rgb[0] << " " << rgb[1]
              << " " << rgb[2] << (right ? "" : place.Water ? "  NOT WATER" : "  NOT LAND")
              << (inView ? "" : " (off the picture)") << "\n";
    ok = ok && right;
  }
  vtkTextActor* credit = FindCredit(scene->GetRenderer());
  int creditPixels = 0;
  if (credit)
  {
    credit->VisibilityOff();
    creditPixels = CountDifferentPixels(image, GrabWindow(scene->GetRenderWindow()), 24);
    credit->VisibilityOn();
  }
  std::cout << "the OpenStreetMap credit changes " << creditPixels << " pixels\n";
  if (!ok || creditPixels < 100)
  {
    std::cerr << "bay.json: a check failed\n";
    return EXIT_FAILURE;
  }
  scene->GetRenderWindow()->Render();
  return !vtkRegressionTestImage(scene->GetRenderWindow());
}
