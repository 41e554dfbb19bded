// SPDX-License-Identifier: BSD-3-Clause
// `minibay view`'s frame budget on one cloud (clouds_single.json, no DEM
// needed): with the MoveGrid drift the clock moves the baked grid by the
// noise's drift velocity and bakes nothing (bake count unchanged), and the
// cloud shadow map follows without a rebuild; an orbit drag marches the
// clouds at 1/InteractiveReduction; a screenshot is a full-resolution frame;
// the still frames accumulate.
#include "MiniBayCloudsSection.h"
#include "MiniBayScene.h"
#include "MiniBayTestUtilities.h"
#include "MiniBayViewer.h"

#include "vtkMiniBayAtmosphere.h"
#include "vtkMiniBayCloudMapper.h"
#include "vtkMiniBayCloudShadowMap.h"
#include "vtkMiniBayCloudSource.h"
#include "vtkRenderWindow.h"
#include "vtkTimerLog.h"
#include "vtkVolume.h"

#include <cmath>
#include <cstdio>

int TestMiniBayViewClouds(int, char*[])
{
  using namespace minibay_test;
  minibay::Scene scene;
  scene.Load(Env("MINIBAY_TEST_INPUT_DIR") + "/clouds_single.json");
  auto* clouds = scene.FindSection<minibay::CloudsSection>();
  MINIBAY_CHECK(clouds != nullptr);
  clouds->SetDriftMode(minibay::CloudsSection::MoveGrid);
  scene.SetInteractive(true);
  scene.Build(320, 240);
  minibay::Viewer viewer(scene);
  viewer.SetInteractiveReduction(4);
  const std::string shot = Temp("TestMiniBayViewClouds.png");
  std::remove(Temp("TestMiniBayViewClouds_0000.png").c_str());
  viewer.SetScreenshotPattern(shot);
  auto* mapper = vtkMiniBayCloudMapper::SafeDownCast(clouds->GetVolume()->GetMapper());
  MINIBAY_CHECK(mapper && mapper->GetAccumulate() && mapper->GetReductionFactor() == 1);
  scene.GetRenderWindow()->Render();
  vtkMiniBayCloudShadowMap* shadows = scene.GetContext().Atmosphere->GetShadowMap();
  const int bakes = clouds->GetSource()->GetBakeCount();
  const int builds = shadows->GetBuildCount();

  // The clock: 60 s later the grid sits 60 s x the drift velocity away; no bake.
  viewer.SetTime(scene.TimeStart + 60.0);
  scene.GetRenderWindow()->Render();
  double v[3], pos[3];
  clouds->GetDriftVelocity(v);
  clouds->GetVolume()->GetPosition(pos);
  MINIBAY_CHECK(std::abs(v[0]) > 0.0);
  for (int i = 0; i < 3; ++i)
  {
    MINIBAY_CHECK_NEAR(pos[i], 60.0 * v[i], 1e-9);
  }
  MINIBAY_CHECK(clouds->GetSource()->GetBakeCount() == bakes);
  MINIBAY_CHECK(shadows->GetBuildCount() == builds);
  MINIBAY_CHECK(shadows->GetMoveCount() >= 1);

  // An orbit drag: reduced clouds while it lasts (the idle timer restores them).
  viewer.PlayEvents("# StreamVersion 1\n"
                    "LeftButtonPressEvent 160 120 0 0 0 0 0\n"
                    "MouseMoveEvent 170 120 0 0 0 0 0\n");
  MINIBAY_CHECK(mapper->GetReductionFactor() == 4);
  MINIBAY_CHECK(scene.GetInteracting()); // the opaque scene's level of detail too
  viewer.PlayEvents("# StreamVersion 1\nLeftButtonReleaseEvent 170 120 0 0 0 0 0\n");
  MINIBAY_CHECK(shadows->GetBuildCount() == builds); // a camera move rebuilds nothing
  // Within a quarter second of the move: still reduced; after it, full quality.
  viewer.Idle(vtkTimerLog::GetUniversalTime());
  MINIBAY_CHECK(mapper->GetReductionFactor() == 4 && scene.GetInteracting());
  viewer.Idle(vtkTimerLog::GetUniversalTime() + 1.0);
  MINIBAY_CHECK(mapper->GetReductionFactor() == 1 && !scene.GetInteracting());
  // The clock alone reduces the clouds but not the opaque scene.
  viewer.SetPlaying(true);
  viewer.Tick(0.1);
  MINIBAY_CHECK(mapper->GetReductionFactor() == 4 && !scene.GetInteracting());
  viewer.SetPlaying(false);

  // A screenshot is a still full-resolution frame; still frames then accumulate.
  viewer.PlayEvents("# StreamVersion 1\nCharEvent 160 120 0 0 112 1 p\n");
  MINIBAY_CHECK(mapper->GetReductionFactor() == 1);
  MINIBAY_CHECK(viewer.GetScreenshots().size() == 1 && FileExists(viewer.GetScreenshots()[0]));
  scene.GetRenderWindow()->Render();
  scene.GetRenderWindow()->Render();
  MINIBAY_CHECK(mapper->GetAccumulatedFrames() == 3);
  return EXIT_SUCCESS;
}
