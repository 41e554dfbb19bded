// SPDX-License-Identifier: BSD-3-Clause
// A still frame of the world is the same on every run: bay.json built twice
// (tiles built by worker threads in whatever order they finish) gives the
// same image, pixel for pixel.
#include "TestMiniBayWorldSceneUtilities.h"

int TestMiniBayWorldSceneDeterminism(int, char*[])
{
  using namespace minibay_test;
  if (!HaveWorldData())
  {
    return Skip;
  }
  vtkSmartPointer<vtkImageData> images[2];
  for (auto& image : images)
  {
    auto scene = BuildWorldScene(SceneFile("bay.json"), 320, 180);
    if (!scene)
    {
      return EXIT_FAILURE;
    }
    image = GrabWindow(scene->GetRenderWindow());
  }
  const int differing = CountDifferentPixels(images[0], images[1], 0);
  std::cout << "bay.json twice: " << differing << " pixels differ\n";
  return differing == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
