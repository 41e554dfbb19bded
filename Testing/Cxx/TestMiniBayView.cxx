// SPDX-License-Identifier: BSD-3-Clause
// `minibay view` driven by a recorded session (Testing/Data/Input/view/flight.log,
// vtkInteractorEventRecorder format) on the small scene: the orbit turns the
// camera by the drag times OrbitRate about the focal point, each W flies by
// FlightSpeed x the height above the terrain, E climbs; the click picks the
// terrain and two N presses give it the cel style; the clock is 08:30 + 3 x 1 s
// + 1 x 2 s, paused; P writes a PNG atomically. Then: Q pressed 60 times never
// takes the eye below the terrain, M gives every object one style, R resets.
#include "MiniBayScene.h"
#include "MiniBayTerrainSection.h"
#include "MiniBayTestUtilities.h"
#include "MiniBayViewer.h"
#include "vtkMiniBayFlightStyle.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMiniBaySceneCatalog.h"
#include "vtkMiniBayStylizedMapper.h"
#include "vtkMiniBayStylizedShading.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTimerLog.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace
{
struct View
{
  double Eye[3], Focal[3];
  double Azimuth, Elevation, Distance;
};

View GetView(vtkRenderer* ren)
{
  View v;
  ren->GetActiveCamera()->GetPosition(v.Eye);
  ren->GetActiveCamera()->GetFocalPoint(v.Focal);
  const double d[3] = { v.Eye[0] - v.Focal[0], v.Eye[1] - v.Focal[1], v.Eye[2] - v.Focal[2] };
  v.Distance = vtkMath::Norm(d);
  v.Azimuth = vtkMath::DegreesFromRadians(std::atan2(d[1], d[0]));
  v.Elevation = vtkMath::DegreesFromRadians(std::asin(d[2] / v.Distance));
  return v;
}

std::string Key(char c, const char* sym)
{
  std::ostringstream s;
  s << "CharEvent 160 120 0 0 " << static_cast<int>(c) << " 1 " << sym << "\n";
  return s.str();
}
}

int TestMiniBayView(int argc, char* argv[])
{
  using namespace minibay_test;
  if (Dem(argc, argv, "sf_north.dem").empty())
  {
    return Skip;
  }
  std::ifstream in(Env("MINIBAY_TEST_INPUT_DIR") + "/view/flight.log");
  MINIBAY_CHECK(in.good());
  std::stringstream events;
  events << in.rdbuf();

  minibay::Scene scene;
  scene.Load(Env("MINIBAY_TEST_INPUT_DIR") + "/scenes/small.json");
  scene.SetInteractive(true);
  scene.Build(320, 240, DemDir(argc, argv));
  MINIBAY_CHECK(!scene.GetRenderWindow()->GetOffScreenRendering());
  minibay::Viewer viewer(scene);
  const std::string shot = Temp("TestMiniBayView.png");
  const std::string shotName = Temp("TestMiniBayView_0000.png");
  std::remove(shotName.c_str());
  viewer.SetScreenshotPattern(shot);
  vtkRenderer* ren = scene.GetRenderer();
  vtkMiniBayFlightStyle* style = viewer.GetStyle();
  scene.GetRenderWindow()->Render();
  const View home = GetView(ren);

  viewer.PlayEvents(events.str());

  // Camera: orbit by -40 px x 0.3 deg/px about Z, same elevation and distance;
  // the flight moved eye and focal point together (three steps forward, one up).
  const View after = GetView(ren);
  double dAz = after.Azimuth - home.Azimuth;
  dAz -= 360.0 * std::round(dAz / 360.0);
  MINIBAY_CHECK_NEAR(dAz, -40.0 * style->GetOrbitRate(), 1e-6);
  MINIBAY_CHECK_NEAR(after.Distance, home.Distance, 1e-6 * home.Distance);
  // Expected flight: replay the steps with the terrain probe.
  {
    const double az = vtkMath::RadiansFromDegrees(home.Azimuth - 12.0);
    const double r = home.Distance, el = vtkMath::RadiansFromDegrees(home.Elevation);
    double eye[3] = { home.Focal[0] + r * std::cos(el) * std::cos(az),
      home.Focal[1] + r * std::cos(el) * std::sin(az), home.Focal[2] + r * std::sin(el) };
    const double forward[2] = { -std::cos(az), -std::sin(az) };
    for (int i = 0; i < 3; ++i)
    {
      const double step = std::max(style->GetMinimumStep(),
        style->GetFlightSpeed() * (eye[2] - style->GroundHeight(eye[0], eye[1])));
      eye[0] += step * forward[0];
      eye[1] += step * forward[1];
    }
    eye[2] += std::max(style->GetMinimumStep(),
      style->GetFlightSpeed() * (eye[2] - style->GroundHeight(eye[0], eye[1])));
    for (int i = 0; i < 3; ++i)
    {
      MINIBAY_CHECK_NEAR(after.Eye[i], eye[i], 1e-6 * home.Distance);
    }
    MINIBAY_CHECK(after.Eye[2] > home.Eye[2]);
  }

  // Pick and style.
  MINIBAY_CHECK(viewer.GetPickedId() == "terrain");
  MINIBAY_CHECK(viewer.GetPickedStyle() == "cel");
  MINIBAY_CHECK(scene.GetContext().Catalog->GetShading("terrain") == "cel");

  // Clock: 08:30:00 + 3 + 2 s, paused, rate 2.
  MINIBAY_CHECK_NEAR(viewer.GetTime(), 8.5 * 3600.0 + 5.0, 1e-9);
  MINIBAY_CHECK(!viewer.IsPlaying());
  MINIBAY_CHECK_NEAR(viewer.GetRate(), 2.0, 0.0);
  MINIBAY_CHECK(viewer.GetStatusText().find("08:30:05") == 0);
  MINIBAY_CHECK(viewer.GetStatusText().find("picked terrain [cel]") != std::string::npos);

  // Screenshot: one valid PNG of the window's size, no temporary left.
  MINIBAY_CHECK(viewer.GetScreenshots().size() == 1 && viewer.GetScreenshots()[0] == shotName);
  vtkNew<vtkPNGReader> png;
  MINIBAY_CHECK(png->CanReadFile(shotName.c_str()));
  png->SetFileName(shotName.c_str());
  png->Update();
  int dims[3];
  png->GetOutput()->GetDimensions(dims);
  MINIBAY_CHECK(dims[0] == 320 && dims[1] == 240);

  // Down 60 times: the eye stays Clearance above the terrain.
  std::string down = "# StreamVersion 1\n";
  for (int i = 0; i < 60; ++i)
  {
    down += Key('q', "q");
  }
  viewer.PlayEvents(down);
  const View low = GetView(ren);
  const double ground = style->GroundHeight(low.Eye[0], low.Eye[1]);
  MINIBAY_CHECK(low.Eye[2] >= ground + style->GetClearance() - 1e-9);
  MINIBAY_CHECK_NEAR(low.Eye[2], ground + style->GetClearance(), 1e-6);

  // M: every stylable object takes the next style (cel -> edge).
  viewer.PlayEvents("# StreamVersion 1\n" + Key('m', "m"));
  vtkActorCollection* actors = ren->GetActors();
  actors->InitTraversal();
  int styled = 0;
  while (vtkActor* a = actors->GetNextActor())
  {
    if (auto* m = vtkMiniBayStylizedMapper::SafeDownCast(a->GetMapper()))
    {
      MINIBAY_CHECK(m->GetStyle() == vtkMiniBayStylizedShading::EDGE);
      ++styled;
    }
  }
  MINIBAY_CHECK(styled >= 1);

  // Interaction level of detail: a drag draws the coarse terrain (the small
  // scene's is already coarse, so ask for fewer triangles), released and a
  // quarter second later the full terrain again.
  viewer.Idle(vtkTimerLog::GetUniversalTime() + 1.0); // the flight above was a move too
  MINIBAY_CHECK(!scene.GetInteracting());
  auto* terrain = scene.FindSection<minibay::TerrainSection>();
  terrain->SetInteractiveTriangles(2000);
  viewer.PlayEvents("# StreamVersion 1\n"
                    "LeftButtonPressEvent 160 120 0 0 0 0 0\n"
                    "MouseMoveEvent 165 120 0 0 0 0 0\n");
  vtkActor* coarse = terrain->GetInteractiveActor();
  MINIBAY_CHECK(scene.GetInteracting() && coarse && coarse->GetVisibility());
  MINIBAY_CHECK(!terrain->GetActor()->GetVisibility());
  viewer.PlayEvents("# StreamVersion 1\nLeftButtonReleaseEvent 165 120 0 0 0 0 0\n");
  viewer.Idle(vtkTimerLog::GetUniversalTime() + 1.0);
  MINIBAY_CHECK(!scene.GetInteracting() && !coarse->GetVisibility());
  MINIBAY_CHECK(terrain->GetActor()->GetVisibility());
  // A flight key is a move too; a click goes back to the full scene (to pick it).
  viewer.PlayEvents("# StreamVersion 1\n" + Key('w', "w"));
  MINIBAY_CHECK(scene.GetInteracting() && coarse->GetVisibility());
  viewer.PlayEvents("# StreamVersion 1\n"
                    "LeftButtonPressEvent 160 120 0 0 0 0 0\n"
                    "LeftButtonReleaseEvent 160 120 0 0 0 0 0\n");
  MINIBAY_CHECK(!scene.GetInteracting() && terrain->GetActor()->GetVisibility());

  // C hides the clouds (none here: the flag still toggles); R resets the camera.
  viewer.PlayEvents("# StreamVersion 1\n" + Key('c', "c") + Key('r', "r"));
  MINIBAY_CHECK(!viewer.GetCloudsVisible());
  const View reset = GetView(ren);
  for (int i = 0; i < 3; ++i)
  {
    MINIBAY_CHECK_NEAR(reset.Eye[i], home.Eye[i], 1e-9);
    MINIBAY_CHECK_NEAR(reset.Focal[i], home.Focal[i], 1e-9);
  }
  return EXIT_SUCCESS;
}
