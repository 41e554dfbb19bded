// SPDX-License-Identifier: BSD-3-Clause
// vtkMiniBayWorld's memory after a flight: 60 still frames along a zig-zag
// 200 m over a synthetic world of 0.2 x 0.16 degrees (the ridges), at half a pixel of error in a 400 x 300
// view, with a 16 MiB budget (the smallest). The cache may hold more than
// its budget only by the tiles the last frame asked for, so after every frame
//     cache MiB <= budget + the frame's tiles' MiB
// must hold. The flight must really push the cache (tiles dropped), and the
// peak is reported. A dropped tile's actors leave the renderer: of the tiles
// drawn during the flight (one actor each, terrain only), those dropped have
// none left, so the renderer holds fewer actors than tiles drawn and no more
// than tiles cached.
#include "TestMiniBayWorldUtilities.h"

#include <set>

int TestMiniBayWorldBudget(int, char*[])
{
  const std::string file = minibay_test::Temp("TestMiniBayWorldBudget.tif");
  const double box[4] = { -122.55, 37.67, -122.35, 37.83 };
  MINIBAY_CHECK(minibay_world_test::WriteGeoTIFF(file, box));
  vtkSmartPointer<vtkMiniBayWorld> world = minibay_world_test::MakeWorld(file, true);
  MINIBAY_CHECK(world);
  world->SetMemoryBudget(16.0);
  world->SetMaxScreenError(0.5);
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  minibay_world_test::SetUpWindow(window, renderer, 400, 300);

  constexpr int frames = 60;
  double worst = -1e9;
  std::set<minibay::TileKey> drawn;
  for (int f = 0; f < frames; ++f)
  {
    // South-west to north-east and back along a zig-zag, looking ahead and down.
    const double t = static_cast<double>(f) / (frames - 1);
    const double lon = -122.54 + 0.17 * t;
    const double lat = 37.68 + 0.13 * t + 0.02 * std::sin(6.0 * M_PI * t);
    double eye[3], target[3];
    minibay_world_test::Scene(lon, lat, 200.0, eye);
    minibay_world_test::Scene(lon + 0.006, lat + 0.004, 0.0, target);
    minibay_world_test::Look(renderer, eye, target);
    world->Update(renderer);
    for (const minibay::TileKey& key : world->GetDrawnTiles())
    {
      drawn.insert(key);
    }
    const double excess = world->GetCacheMiB() - world->GetMemoryBudget() - world->GetFrameMiB();
    worst = std::max(worst, excess);
    if (excess > 1e-9)
    {
      std::cerr << "frame " << f << ": cache " << world->GetCacheMiB() << " MiB > budget "
                << world->GetMemoryBudget() << " + frame " << world->GetFrameMiB() << " MiB\n";
      return EXIT_FAILURE;
    }
  }
  std::cout << "peak " << world->GetPeakCacheMiB() << " MiB, last frame " << world->GetFrameMiB()
            << " MiB, built " << world->GetNumberOfBuiltTiles() << ", dropped "
            << world->GetNumberOfDroppedTiles() << ", worst cache - budget - frame " << worst
            << " MiB\n";
  MINIBAY_CHECK(world->GetNumberOfDroppedTiles() > 0);
  const int actors = renderer->GetActors()->GetNumberOfItems();
  std::cout << actors << " actors in the renderer, " << drawn.size() << " tiles drawn\n";
  MINIBAY_CHECK(actors < static_cast<int>(drawn.size()));
  MINIBAY_CHECK(actors <= world->GetNumberOfBuiltTiles() - world->GetNumberOfDroppedTiles());
  MINIBAY_CHECK(world->GetPeakCacheMiB() > world->GetMemoryBudget() * 0.5);
  return EXIT_SUCCESS;
}
