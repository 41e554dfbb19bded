// SPDX-License-Identifier: BSD-3-Clause
// A still frame of the world is the same on every run: bay.json built twice
// (tiles built by worker threads in whatever order they finish) gives the
// same image, pixel for pixel. Prints, without asserting them, the first
// complete frame's time from a cold start (load, build, every tile, the
// render) and the same view again in the same process after the camera has
// looked elsewhere (its tiles from the cache). The size is 320x180, or
// $MINIBAY_WORLD_BENCH_SIZE (e.g. 1280x720) for docs/world.md's figures.
#include "TestMiniBayWorldSceneUtilities.h"

#include <vtkTimerLog.h>

#include <cstdio>

int TestMiniBayWorldSceneDeterminism(int, char*[])
{
  using namespace minibay_test;
  if (!HaveWorldData())
  {
    return Skip;
  }
  int w = 320, h = 180;
  const std::string size = Env("MINIBAY_WORLD_BENCH_SIZE");
  if (!size.empty() && (std::sscanf(size.c_str(), "%dx%d", &w, &h) != 2 || w < 16 || h < 16))
  {
    std::cerr << "MINIBAY_WORLD_BENCH_SIZE: expected WxH, got '" << size << "'\n";
    return EXIT_FAILURE;
  }
  vtkSmartPointer<vtkImageData> images[2];
  for (int run = 0; run < 2; ++run)
  {
    const double start = vtkTimerLog::GetUniversalTime();
    auto scene = BuildWorldScene(SceneFile("bay.json"), w, h);
    if (!scene)
    {
      return EXIT_FAILURE;
    }
    images[run] = GrabWindow(scene->GetRenderWindow());
    const double cold = vtkTimerLog::GetUniversalTime() - start;
    // Away (other tiles) and back: the view's tiles come from the cache.
    vtkCamera* camera = scene->GetRenderer()->GetActiveCamera();
    camera->Azimuth(90.0);
    scene->GetRenderWindow()->Render();
    camera->Azimuth(-90.0);
    const double back = vtkTimerLog::GetUniversalTime();
    scene->GetRenderWindow()->Render();
    const double warm = vtkTimerLog::GetUniversalTime() - back;
    vtkMiniBayWorld* world = scene->FindSection<minibay::WorldSection>()->GetWorld();
    std::printf("run %d at %dx%d: first complete frame from a cold start %.2f s; the same view "
                "again (warm cache) %.3f s; %d tiles, %lld triangles, cache %.0f MiB (peak %.0f)\n",
      run + 1, w, h, cold, warm, world->GetNumberOfDrawnTiles(), world->GetNumberOfDrawnTriangles(),
      world->GetCacheMiB(), world->GetPeakCacheMiB());
  }
  const int differing = CountDifferentPixels(images[0], images[1], 0);
  std::cout << "bay.json twice: " << differing << " pixels differ\n";
  return differing == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
