// SPDX-License-Identifier: BSD-3-Clause
// `minibay view`'s interaction level of detail on a city (city_downtown.json:
// terrain, draped roads, buildings; skipped without the DEMs and OSM data).
// While an orbit drag moves the camera the scene draws its stand-ins: a
// coarse terrain instead of the full mesh, only the wide roads, and the
// buildings' culling frozen at the interaction's start camera with its
// threshold raised; a quarter second after the last move (Idle) the full
// scene is back and, at the home camera, gives the same pixels as before the
// interaction (R is a move too: the camera goes home, the frame follows).
#include "MiniBayBuildingsSection.h"
#include "MiniBayMapSection.h"
#include "MiniBayMapTestUtilities.h"
#include "MiniBayScene.h"
#include "MiniBayTerrainSection.h"
#include "MiniBayTestUtilities.h"
#include "MiniBayViewer.h"

#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTimerLog.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <string>
#include <vector>

namespace
{
vtkPolyData* Drawn(vtkActor* actor)
{
  actor->GetMapper()->Update();
  return vtkPolyData::SafeDownCast(actor->GetMapper()->GetInputDataObject(0, 0));
}

/// The window's pixels above the status line (whose fps changes from frame to frame).
std::vector<unsigned char> Pixels(vtkRenderWindow* win)
{
  vtkNew<vtkUnsignedCharArray> data;
  const int* size = win->GetSize();
  win->GetPixelData(0, 40, size[0] - 1, size[1] - 1, 0, data);
  return std::vector<unsigned char>(
    data->GetPointer(0), data->GetPointer(0) + data->GetNumberOfValues());
}
}

int TestMiniBayViewCity(int argc, char* argv[])
{
  using namespace minibay_test;
  if (Dem(argc, argv, "sf_north.dem").empty() || Dem(argc, argv, "sf_south.dem").empty() ||
    OsmDir().empty())
  {
    return Skip;
  }
  minibay::Scene scene;
  scene.Load(Env("MINIBAY_TEST_INPUT_DIR") + "/map/city_downtown.json");
  scene.SetInteractive(true);
  scene.Build(320, 240, DemDir(argc, argv));
  minibay::Viewer viewer(scene);
  MINIBAY_CHECK(viewer.GetInteractionLOD());
  auto* terrain = scene.FindSection<minibay::TerrainSection>();
  auto* map = scene.FindSection<minibay::MapSection>();
  auto* buildings = scene.FindSection<minibay::BuildingsSection>();
  MINIBAY_CHECK(terrain && terrain->GetActor() && map && map->GetRoadActor() && buildings &&
    buildings->GetLOD());
  vtkRenderWindow* win = scene.GetRenderWindow();
  vtkCamera* cam = scene.GetRenderer()->GetActiveCamera();
  win->Render();
  MINIBAY_CHECK(!scene.GetInteracting() && terrain->GetInteractiveActor() == nullptr);
  // The home frame as a still frame after a move (R), for the end.
  const std::string reset = "# StreamVersion 1\nCharEvent 160 120 0 0 114 1 r\n";
  viewer.PlayEvents(reset);
  viewer.Idle(vtkTimerLog::GetUniversalTime() + 1.0);
  win->Render();
  const std::vector<unsigned char> still = Pixels(win);
  const vtkIdType stillBuildings = Drawn(buildings->GetActor())->GetNumberOfPolys();
  double home[3];
  cam->GetPosition(home);

  // An orbit drag: the stand-ins while it lasts.
  viewer.PlayEvents("# StreamVersion 1\n"
                    "LeftButtonPressEvent 160 120 0 0 0 0 0\n"
                    "MouseMoveEvent 170 120 0 0 0 0 0\n"
                    "MouseMoveEvent 180 120 0 0 0 0 0\n");
  MINIBAY_CHECK(scene.GetInteracting());
  vtkActor* coarse = terrain->GetInteractiveActor();
  MINIBAY_CHECK(coarse && coarse->GetVisibility() && !terrain->GetActor()->GetVisibility());
  MINIBAY_CHECK(!coarse->GetPickable());
  MINIBAY_CHECK(Drawn(coarse)->GetNumberOfPolys() < Drawn(terrain->GetActor())->GetNumberOfPolys() / 2);
  vtkActor* major = map->GetInteractiveRoadActor();
  MINIBAY_CHECK(major && major->GetVisibility() && !map->GetRoadActor()->GetVisibility());
  vtkPolyData* majorRoads = Drawn(major);
  MINIBAY_CHECK(majorRoads->GetNumberOfPolys() > 0 &&
    majorRoads->GetNumberOfPolys() < Drawn(map->GetRoadActor())->GetNumberOfPolys());
  vtkDataArray* width = majorRoads->GetCellData()->GetArray("Width");
  MINIBAY_CHECK_NEAR(map->GetInteractiveRoadWidth(), 12.0, 0.0);
  MINIBAY_CHECK(width && width->GetRange()[0] >= map->GetInteractiveRoadWidth());
  // The buildings' culling keeps the start camera (the camera itself moved) at 4 px.
  double moved[3];
  cam->GetPosition(moved);
  MINIBAY_CHECK(std::abs(moved[0] - home[0]) + std::abs(moved[1] - home[1]) > 1.0);
  for (int i = 0; i < 3; ++i)
  {
    MINIBAY_CHECK_NEAR(buildings->GetLOD()->GetCameraPosition()[i], home[i], 1e-9);
  }
  MINIBAY_CHECK_NEAR(buildings->GetLOD()->GetMinPixels(), 4.0, 0.0);
  MINIBAY_CHECK(Drawn(buildings->GetActor())->GetNumberOfPolys() < stillBuildings);

  // Released: still the stand-ins until a quarter second has passed.
  viewer.PlayEvents("# StreamVersion 1\nLeftButtonReleaseEvent 180 120 0 0 0 0 0\n");
  viewer.Idle(vtkTimerLog::GetUniversalTime());
  MINIBAY_CHECK(scene.GetInteracting());
  viewer.Idle(vtkTimerLog::GetUniversalTime() + 1.0);
  MINIBAY_CHECK(!scene.GetInteracting());
  MINIBAY_CHECK(!coarse->GetVisibility() && terrain->GetActor()->GetVisibility());
  MINIBAY_CHECK(!major->GetVisibility() && map->GetRoadActor()->GetVisibility());
  MINIBAY_CHECK_NEAR(buildings->GetLOD()->GetMinPixels(), 0.0, 0.0);
  for (int i = 0; i < 3; ++i)
  {
    MINIBAY_CHECK_NEAR(buildings->GetLOD()->GetCameraPosition()[i], moved[i], 1e-9);
  }

  // R (a camera move too), then still: the home frame's pixels exactly.
  viewer.PlayEvents(reset);
  MINIBAY_CHECK(scene.GetInteracting());
  viewer.Idle(vtkTimerLog::GetUniversalTime() + 1.0);
  MINIBAY_CHECK(!scene.GetInteracting());
  win->Render();
  MINIBAY_CHECK(Pixels(win) == still);
  MINIBAY_CHECK(Drawn(buildings->GetActor())->GetNumberOfPolys() == stillBuildings);
  return EXIT_SUCCESS;
}
