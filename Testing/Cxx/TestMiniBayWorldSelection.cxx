// SPDX-License-Identifier: BSD-3-Clause
// vtkMiniBayWorld's tiles in a real renderer, attached to its StartEvent:
// - a camera 400 m above the ridge draws deeper tiles than one 15 km above;
// - every drawn tile errs by at most MaxScreenError pixels, by the
//   screen-space error computed here from the camera (error * H / (2 d
//   tan(fov/2)), d to the nearest point of the tile's box), or is a leaf;
// - still frames draw exactly the selected tiles, none inside another, and
//   the renderer shows exactly their actors;
// - GetGround() covers the world and carries the frame and the model.
#include "TestMiniBayWorldUtilities.h"

#include "vtkActor.h"
#include "MiniBayElevationModel.h"
#include "vtkNew.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkPolyData.h"
#include "vtkPropCollection.h"

namespace
{
/// Whether every drawn tile satisfies the error rule (see the file's description).
bool ErrorRuleHolds(vtkMiniBayWorld* world, vtkRenderer* renderer)
{
  const minibay::TileErrorModel* model = world->GetErrorModel();
  vtkCamera* camera = renderer->GetActiveCamera();
  const double* eye = camera->GetPosition();
  const double height = renderer->GetSize()[1];
  const double tanHalf = std::tan(camera->GetViewAngle() * M_PI / 360.0);
  for (const minibay::TileKey& key : world->GetDrawnTiles())
  {
    double b[6];
    model->Bounds(key, b);
    double d2 = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      const double gap = std::max({ b[2 * a] - eye[a], 0.0, eye[a] - b[2 * a + 1] });
      d2 += gap * gap;
    }
    const double sse = model->GeometricError(key) * height / (2.0 * std::sqrt(d2) * tanHalf);
    if (sse > world->GetMaxScreenError() && model->CanRefine(key))
    {
      std::cerr << "tile " << key.Z << "/" << key.X << "/" << key.Y << " errs " << sse
                << " px and is not a leaf\n";
      return false;
    }
  }
  return true;
}

/// Whether the renderer's visible actors are exactly the world's shown ones.
bool ShowsExactlyDrawn(vtkMiniBayWorld* world, vtkRenderer* renderer)
{
  vtkNew<vtkPropCollection> shown;
  world->GetShownActors(shown);
  int visible = 0;
  vtkActorCollection* actors = renderer->GetActors();
  actors->InitTraversal();
  while (vtkActor* actor = actors->GetNextActor())
  {
    if (actor->GetVisibility())
    {
      ++visible;
      if (!shown->IsItemPresent(actor))
      {
        return false;
      }
    }
  }
  return visible == shown->GetNumberOfItems() && visible >= world->GetNumberOfDrawnTiles();
}
}

int TestMiniBayWorldSelection(int, char*[])
{
  const std::string file = minibay_world_test::RidgeFile();
  MINIBAY_CHECK(!file.empty());
  vtkSmartPointer<vtkMiniBayWorld> world = minibay_world_test::MakeWorld(file, true);
  MINIBAY_CHECK(world);
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  minibay_world_test::SetUpWindow(window, renderer);
  world->AttachTo(renderer);

  double eye[3], target[3];
  minibay_world_test::Scene(-122.4375, 37.75, 15000.0, eye);
  minibay_world_test::Scene(-122.4375, 37.75, 0.0, target);
  minibay_world_test::Look(renderer, eye, target);
  window->Render();
  const std::vector<minibay::TileKey> far = world->GetDrawnTiles();
  std::cout << "far: " << far.size() << " tiles, deepest z" << minibay_world_test::MaxZoom(far)
            << ", " << world->GetNumberOfDrawnTriangles() << " triangles\n";
  MINIBAY_CHECK(!far.empty());
  MINIBAY_CHECK(minibay_world_test::SameTiles(far, world->GetSelectedTiles()));
  MINIBAY_CHECK(minibay_world_test::Disjoint(far));
  MINIBAY_CHECK(ErrorRuleHolds(world, renderer));
  MINIBAY_CHECK(ShowsExactlyDrawn(world, renderer));

  minibay_world_test::Scene(-122.4450, 37.7400, 400.0, eye);
  minibay_world_test::Scene(-122.4300, 37.7520, 150.0, target);
  minibay_world_test::Look(renderer, eye, target);
  window->Render();
  const std::vector<minibay::TileKey> near = world->GetDrawnTiles();
  std::cout << "near: " << near.size() << " tiles, deepest z" << minibay_world_test::MaxZoom(near)
            << ", " << world->GetNumberOfDrawnTriangles() << " triangles\n";
  MINIBAY_CHECK(minibay_world_test::MaxZoom(near) > minibay_world_test::MaxZoom(far));
  MINIBAY_CHECK(minibay_world_test::SameTiles(near, world->GetSelectedTiles()));
  MINIBAY_CHECK(minibay_world_test::Disjoint(near));
  MINIBAY_CHECK(ErrorRuleHolds(world, renderer));
  MINIBAY_CHECK(ShowsExactlyDrawn(world, renderer));

  vtkPolyData* ground = world->GetGround();
  MINIBAY_CHECK(ground && ground->GetNumberOfCells() > 0);
  MINIBAY_CHECK(minibay::ElevationModel::FromFieldData(ground) == world->GetElevationModel());
  // The tiles' sea level travels with it (the probe clamps to it, as on the tiles).
  vtkDataArray* sea = ground->GetFieldData()->GetArray("SeaLevel");
  MINIBAY_CHECK(sea && sea->GetNumberOfTuples() == 1 && sea->GetTuple1(0) == 0.0);
  double origin[3], defaultOrigin[3], gb[6], sw[3], ne[3];
  vtkMiniBayFrame::GetDefaultOrigin(defaultOrigin);
  MINIBAY_CHECK(vtkMiniBayFrame::ReadFieldData(ground, origin) &&
    vtkMiniBayFrame::SameOrigin(origin, defaultOrigin));
  ground->GetBounds(gb);
  minibay_world_test::Scene(minibay_world_test::Box[0], minibay_world_test::Box[1], 0.0, sw);
  minibay_world_test::Scene(minibay_world_test::Box[2], minibay_world_test::Box[3], 0.0, ne);
  MINIBAY_CHECK(gb[0] <= sw[0] && gb[1] >= ne[0] && gb[2] <= sw[1] && gb[3] >= ne[1]);

  // Detached, a render leaves the shown tiles as they were.
  world->Detach();
  minibay_world_test::Scene(-122.4375, 37.75, 15000.0, eye);
  minibay_world_test::Scene(-122.4375, 37.75, 0.0, target);
  minibay_world_test::Look(renderer, eye, target);
  window->Render();
  MINIBAY_CHECK(minibay_world_test::SameTiles(world->GetDrawnTiles(), near));
  return EXIT_SUCCESS;
}
