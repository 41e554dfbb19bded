// SPDX-License-Identifier: BSD-3-Clause
// No background through the seams of vtkMiniBayWorld's tiles: a camera
// 420 m up among the synthetic ridges (340 m crests every 400 m), looking
// along them and pitched down so that its whole view is ground, draws tiles
// of two levels side by side (checked); the background is magenta, a color
// the terrain never has, and not one pixel of it may show (the requirement
// is 0: a crack between tiles of different levels is a hole in the ground;
// the same view of tiles without skirts shows 4). A regression image guards
// the picture.
#include "TestMiniBayWorldUtilities.h"

#include "vtkLight.h"
#include "vtkRegressionTestImage.h"

#include <set>

int TestMiniBayWorldSeams(int argc, char* argv[])
{
  const std::string file = minibay_world_test::RidgeFile();
  MINIBAY_CHECK(!file.empty());
  vtkSmartPointer<vtkMiniBayWorld> world = minibay_world_test::MakeWorld(file, true);
  MINIBAY_CHECK(world);
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 0.0, 1.0);
  minibay_world_test::SetUpWindow(window, renderer);
  world->AttachTo(renderer);
  vtkNew<vtkLight> sun;
  sun->SetLightTypeToSceneLight();
  sun->SetPositional(false);
  sun->SetPosition(-0.866, -0.5, 1.0); // from behind the camera, along the ridges
  sun->SetFocalPoint(0.0, 0.0, 0.0);
  renderer->AddLight(sun);
  vtkNew<vtkLight> fill;
  fill->SetLightTypeToHeadlight();
  fill->SetIntensity(0.5);
  renderer->AddLight(fill);
  // Whole view below the horizon: 420 m up, 80 m over the crests, looking
  // north-east along the ridges, pitched 19 degrees down with a 30 degree
  // view (the top rows look 4 degrees down, at ground within the world).
  const double eye[3] = { -1200.0, -1400.0, 420.0 };
  const double target[3] = { -1200.0 + 1200.0 * 0.819, -1400.0 + 1200.0 * 0.574, 0.0 };
  minibay_world_test::Look(renderer, eye, target);
  window->Render();

  std::set<int> zooms;
  for (const minibay::TileKey& key : world->GetDrawnTiles())
  {
    zooms.insert(key.Z);
  }
  std::cout << world->GetNumberOfDrawnTiles() << " tiles drawn over " << zooms.size()
            << " levels, " << world->GetNumberOfDrawnTriangles() << " triangles\n";
  MINIBAY_CHECK(zooms.size() >= 2);

  const std::vector<unsigned char> px = minibay_world_test::ReadPixels(window);
  int background = 0;
  for (size_t i = 0; i + 2 < px.size(); i += 3)
  {
    if (px[i] > 200 && px[i + 1] < 60 && px[i + 2] > 200)
    {
      ++background;
    }
  }
  std::cout << "background pixels in the ground: " << background << " of " << px.size() / 3 << "\n";
  const int retVal = vtkRegressionTestImageThreshold(window, 0.15);
  MINIBAY_CHECK(background == 0);
  return !retVal;
}
