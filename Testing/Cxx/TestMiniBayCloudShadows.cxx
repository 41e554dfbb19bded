// SPDX-License-Identifier: BSD-3-Clause
// Cloud shadows against a CPU reference: a flat, diffuse-only ground seen
// from straight above, one cloud at 1 km, the sun at 45° from the west. For
// sample points under the shadow's middle, on its soft edge, beside it,
// straight under the cloud (lit: the sun is at 45°) and far outside, the
// shaded brightness must equal the unshadowed brightness times the
// transmittance along the sun ray marched directly through the grid
// (vtkMiniBayCloudShadowMap::ComputeTransmittance, 0.1-voxel steps):
// |B_on − B_off·T| ≤ 2/255 + 0.03·B_off (8-bit rounding plus the map's
// bilinear texels, about 7 m). In stock and Blinn-Phong shading;
// cel must band the shadowed light (darker band, one of its four factors).
// The shadowed image is the baseline.
#include "MiniBayCloudTestGrid.h"
#include "MiniBayRenderTestUtilities.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkMiniBayAtmosphere.h>
#include <vtkMiniBayCloudMapper.h>
#include <vtkMiniBayCloudShadowMap.h>
#include <vtkMiniBayStylizedMapper.h>
#include <vtkMiniBayStylizedShading.h>
#include <vtkMiniBaySun.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkProperty.h>
#include <vtkRegressionTestImage.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>

#include <cmath>
#include <cstdio>

namespace
{
constexpr int Size = 600;
constexpr double Half = 2000.0; // the view spans [-Half, Half]² meters

double Brightness(vtkImageData* image, double x, double y)
{
  const int i = static_cast<int>((x + Half) / (2 * Half) * Size);
  const int j = static_cast<int>((y + Half) / (2 * Half) * Size);
  auto* s = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  const int nc = s->GetNumberOfComponents();
  const vtkIdType id = static_cast<vtkIdType>(j) * Size + i;
  return s->GetValue(id * nc) / 255.0; // red channel (the ground is grey)
}
}

int TestMiniBayCloudShadows(int argc, char* argv[])
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-3000, -3000, 0);
  plane->SetPoint1(3000, -3000, 0);
  plane->SetPoint2(-3000, 3000, 0);
  vtkNew<vtkMiniBayStylizedMapper> mapper;
  mapper->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkActor> ground;
  ground->SetMapper(mapper);
  ground->GetProperty()->SetColor(0.85, 0.85, 0.85);
  ground->GetProperty()->SetAmbient(0.0);
  ground->GetProperty()->SetDiffuse(1.0);
  ground->GetProperty()->SetSpecular(0.0);

  vtkNew<vtkRenderer> ren;
  ren->AddActor(ground);
  ren->SetBackground(0.2, 0.3, 0.5);
  ren->AutomaticLightCreationOff();
  ren->SetAmbient(0, 0, 0);
  vtkNew<vtkMiniBaySun> sun;
  sun->SetAzimuth(270.0);
  sun->SetElevation(45.0);
  sun->SetIntensity(1.0);
  sun->SetColor(1, 1, 1);
  ren->AddLight(sun);
  vtkNew<vtkRenderWindow> win;
  win->SetSize(Size, Size);
  win->SetMultiSamples(0);
  win->AddRenderer(ren);
  vtkCamera* cam = ren->GetActiveCamera();
  cam->ParallelProjectionOn();
  cam->SetPosition(0, 0, 5000);
  cam->SetFocalPoint(0, 0, 0);
  cam->SetViewUp(0, 1, 0);
  cam->SetParallelScale(Half);
  cam->SetClippingRange(100, 10000);

  // The cloud casts shadows without being drawn (it would hide the ground below it).
  const double center[3] = { 0.0, 0.0, 1000.0 };
  vtkNew<vtkMiniBayCloudMapper> cloudMapper;
  cloudMapper->SetInputData(minibay_test::MakeCloudGrid(48, 300.0, center));
  vtkNew<vtkVolume> cloud;
  cloud->SetMapper(cloudMapper);
  vtkNew<vtkMiniBayAtmosphere> air;
  air->GetShadowMap()->AddVolume(cloud);
  vtkMiniBayAtmosphere::SetOnRenderer(ren, air);

  // The shadow's middle: the cloud's center projected along the sun onto z = 0.
  const double sx = 1000.0;
  const double samples[][2] = { { sx, 0 }, { sx + 170, 0 }, { sx, 190 }, { sx + 520, 0 },
    { 0, 0 }, { -1500, -1500 } };
  int failures = 0;
  vtkSmartPointer<vtkImageData> baselineImage;
  for (int style : { vtkMiniBayStylizedShading::STOCK, vtkMiniBayStylizedShading::BLINN_PHONG,
         vtkMiniBayStylizedShading::CEL })
  {
    mapper->SetStyle(style);
    air->CloudShadowsOff();
    auto off = minibay_test::GrabWindow(win);
    air->CloudShadowsOn();
    auto on = minibay_test::GrabWindow(win);
    const char* name = vtkMiniBayStylizedShading::GetStyleName(style);
    double darkest = 1.0;
    for (const auto& s : samples)
    {
      const double t = air->GetShadowMap()->ComputeTransmittance(s[0], s[1], 0.0, 0.1);
      const double b0 = Brightness(off, s[0], s[1]);
      const double b1 = Brightness(on, s[0], s[1]);
      darkest = std::min(darkest, t);
      std::printf("%-12s (%6.0f, %6.0f): T_ref %.4f map %.4f  off %.4f on %.4f  expected %.4f\n",
        name, s[0], s[1], t, air->GetShadowMap()->GetTransmittance(s[0], s[1], 0.0), b0, b1,
        b0 * t);
      if (style == vtkMiniBayStylizedShading::CEL)
      {
        // Cel: no brighter than unshadowed, and darker where the sun is mostly blocked.
        if (b1 > b0 + 2.0 / 255 || (t < 0.5 && !(b1 < b0 - 0.05)))
        {
          std::printf("  FAIL: cel does not band the shadowed light\n");
          ++failures;
        }
        continue;
      }
      if (std::abs(b1 - b0 * t) > 2.0 / 255 + 0.03 * b0)
      {
        std::printf("  FAIL: |on - off * T| = %.4f\n", std::abs(b1 - b0 * t));
        ++failures;
      }
    }
    if (!(darkest < 0.3))
    {
      std::printf("FAIL: the samples never enter a dark shadow (min T %.3f)\n", darkest);
      ++failures;
    }
    if (style == vtkMiniBayStylizedShading::BLINN_PHONG)
    {
      baselineImage = on;
    }
  }
  // Outside the shadow nothing changes; straight under the cloud is lit.
  if (air->GetShadowMap()->GetTransmittance(0, 0, 0) < 0.99 ||
    air->GetShadowMap()->GetTransmittance(-1500, -1500, 0) != 1.0)
  {
    std::printf("FAIL: points outside the shadow are shadowed\n");
    ++failures;
  }
  if (air->GetShadowMap()->GetBuildCount() != 1)
  {
    std::printf("FAIL: the map was rebuilt %d times for an unchanged scene\n",
      air->GetShadowMap()->GetBuildCount());
    ++failures;
  }
  std::printf("shadow map %d x %d built in %.1f ms\n", air->GetShadowMap()->GetWidth(),
    air->GetShadowMap()->GetHeight(), 1000.0 * air->GetShadowMap()->GetLastBuildSeconds());

  // Drifting: moving the cloud moves the shadow; a pure translation moves
  // the map with it instead of rebuilding it.
  cloud->SetPosition(300, 0, 0);
  win->Render();
  const double moved = air->GetShadowMap()->GetTransmittance(sx + 300, 0, 0);
  if (air->GetShadowMap()->GetBuildCount() != 1 || air->GetShadowMap()->GetMoveCount() != 1 ||
    std::abs(moved - air->GetShadowMap()->ComputeTransmittance(sx + 300, 0, 0, 0.1)) > 0.03)
  {
    std::printf("FAIL: the shadow did not follow the cloud (builds %d, moves %d, T %.3f)\n",
      air->GetShadowMap()->GetBuildCount(), air->GetShadowMap()->GetMoveCount(), moved);
    ++failures;
  }
  cloud->SetPosition(0, 0, 0);
  mapper->SetStyle(vtkMiniBayStylizedShading::BLINN_PHONG);
  win->Render();
  if (failures)
  {
    return EXIT_FAILURE;
  }
  const int retVal = vtkRegressionTestImageThreshold(win, 0.15);
  return retVal == vtkRegressionTester::PASSED ? EXIT_SUCCESS : EXIT_FAILURE;
}
