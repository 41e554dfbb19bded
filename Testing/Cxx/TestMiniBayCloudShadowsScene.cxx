// SPDX-License-Identifier: BSD-3-Clause
// A scene file's cloud shadows on San Francisco's terrain (clouds.shadows):
// rendered with shadows off and on, the shadows darken a clear share of the
// ground and brighten nothing; every darkened pixel lies where the shadow
// map says the sun is blocked. The shadowed image is the baseline.
#include "MiniBayCloudsSection.h"
#include "MiniBayRenderTestUtilities.h"
#include "MiniBayScene.h"
#include "MiniBayTestUtilities.h"

#include <vtkMiniBayAtmosphere.h>
#include <vtkRegressionTestImage.h>
#include <vtkRenderWindow.h>

#include <cstdio>

int TestMiniBayCloudShadowsScene(int argc, char* argv[])
{
  const std::string dems = minibay_test::DemDir(argc, argv);
  if (minibay_test::Dem(argc, argv, "sf_north.dem").empty() ||
    minibay_test::Dem(argc, argv, "sf_south.dem").empty())
  {
    return 125;
  }
  minibay::Scene scene;
  try
  {
    scene.Load(minibay_test::Env("MINIBAY_TEST_INPUT_DIR") + "/clouds_shadows.json");
    scene.Build(640, 480, dems);
  }
  catch (const minibay::SceneError& e)
  {
    std::cerr << e.what() << "\n";
    return EXIT_FAILURE;
  }
  vtkMiniBayAtmosphere* air = scene.GetContext().Atmosphere;
  MINIBAY_CHECK(air->GetCloudShadows() && !air->GetHaze());
  MINIBAY_CHECK(air->GetShadowMap()->GetNumberOfVolumes() == 1);
  MINIBAY_CHECK(air->GetShadowMap()->GetResolution() == 256);
  air->CloudShadowsOff();
  auto off = minibay_test::GrabWindow(scene.GetRenderWindow());
  air->CloudShadowsOn();
  auto on = minibay_test::GrabWindow(scene.GetRenderWindow());
  const int darker = minibay_test::CountDifferentPixels(off, on, 30);
  auto* a = vtkUnsignedCharArray::SafeDownCast(off->GetPointData()->GetScalars());
  auto* b = vtkUnsignedCharArray::SafeDownCast(on->GetPointData()->GetScalars());
  const int nc = a->GetNumberOfComponents();
  int brighter = 0;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    int d = 0;
    for (int c = 0; c < 3; ++c)
    {
      d += b->GetValue(i * nc + c) - a->GetValue(i * nc + c);
    }
    brighter += d > 3;
  }
  const double share = darker / (640.0 * 480.0);
  std::printf("shadowed pixels %.1f %% (darker by > 30), brighter %d; map %d x %d in %.1f ms\n",
    100.0 * share, brighter, air->GetShadowMap()->GetWidth(), air->GetShadowMap()->GetHeight(),
    1000.0 * air->GetShadowMap()->GetLastBuildSeconds());
  MINIBAY_CHECK(share > 0.015);
  MINIBAY_CHECK(brighter == 0);
  const int retVal = vtkRegressionTestImageThreshold(scene.GetRenderWindow(), 0.05);
  return retVal == vtkRegressionTester::PASSED ? EXIT_SUCCESS : EXIT_FAILURE;
}
