// SPDX-License-Identifier: BSD-3-Clause
// The parent drawn until its child is ready: with WaitForTiles off and one
// worker, the first Update() right after Initialize() draws the root tiles
// only (Initialize builds them), and the updates after it refine until the
// selection is drawn. In every frame, every selected tile lies inside a
// drawn one (nothing is missing where a stand-in was ready), every drawn
// tile is built, and none lies inside another.
#include "TestMiniBayWorldUtilities.h"

#include <chrono>
#include <thread>

namespace
{
bool Covered(const std::vector<minibay::TileKey>& selected, const std::vector<minibay::TileKey>& drawn)
{
  for (const minibay::TileKey& s : selected)
  {
    bool inside = false;
    for (const minibay::TileKey& d : drawn)
    {
      inside = inside || s.IsWithin(d);
    }
    if (!inside)
    {
      std::cerr << "tile " << s.Z << "/" << s.X << "/" << s.Y << " has no drawn stand-in\n";
      return false;
    }
  }
  return true;
}
}

int TestMiniBayWorldStandIn(int, char*[])
{
  const std::string file = minibay_world_test::RidgeFile();
  MINIBAY_CHECK(!file.empty());
  vtkSmartPointer<vtkMiniBayWorld> world = minibay_world_test::MakeWorld(file, false, 1);
  MINIBAY_CHECK(world);
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  minibay_world_test::SetUpWindow(window, renderer);
  const double eye[3] = { 0.0, -1500.0, 420.0 };
  const double target[3] = { 0.0, -300.0, 0.0 };
  minibay_world_test::Look(renderer, eye, target);

  const int rootZoom = world->GetErrorModel()->Roots.at(0).Z;
  world->Update(renderer);
  std::vector<minibay::TileKey> drawn = world->GetDrawnTiles();
  const std::vector<minibay::TileKey> selected = world->GetSelectedTiles();
  std::cout << "first frame: " << drawn.size() << " tiles drawn (z" << rootZoom << "), "
            << selected.size() << " selected down to z" << minibay_world_test::MaxZoom(selected)
            << "\n";
  MINIBAY_CHECK(!drawn.empty() && minibay_world_test::MaxZoom(drawn) == rootZoom);
  MINIBAY_CHECK(minibay_world_test::MaxZoom(selected) > rootZoom);
  MINIBAY_CHECK(Covered(selected, drawn));
  window->Render();

  // Refine; a bound on the frames only so that a broken cache fails instead of hanging.
  int frames = 1;
  for (; frames < 3000 && !minibay_world_test::SameTiles(drawn, selected); ++frames)
  {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    world->Update(renderer);
    drawn = world->GetDrawnTiles();
    MINIBAY_CHECK(minibay_world_test::SameTiles(world->GetSelectedTiles(), selected));
    MINIBAY_CHECK(Covered(selected, drawn));
    MINIBAY_CHECK(minibay_world_test::Disjoint(drawn));
  }
  std::cout << "selection drawn after " << frames << " frames\n";
  MINIBAY_CHECK(minibay_world_test::SameTiles(drawn, selected));
  return EXIT_SUCCESS;
}
