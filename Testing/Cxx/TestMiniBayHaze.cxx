// SPDX-License-Identifier: BSD-3-Clause
// Haze measured on rendered pixels. A flat ground seen from 60 m up toward
// the horizon: for every fourth ground pixel the distance comes from the
// depth buffer, and the hazed color must equal
// mix(c_off, HazeColor, 1 − exp(−density·d)) within 3/255 per channel
// (8-bit rounding of both images); the haze fraction must grow
// monotonically with distance. With a height falloff the same check uses the
// height-integrated formula (vtkMiniBayAtmosphere::ComputeHazeFactor).
// Then a cloud at distance d gets the same haze as a surface at d: over a
// black and a white background (which give its coverage α) its hazed
// premultiplied color must equal C(1 − f) + HazeColor·f·α within 4/255.
// Off (or no atmosphere) reproduces the unhazed image exactly.
#include "MiniBayCloudTestGrid.h"
#include "MiniBayRenderTestUtilities.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkFloatArray.h>
#include <vtkMiniBayAtmosphere.h>
#include <vtkMiniBayCloudMapper.h>
#include <vtkMiniBayStylizedMapper.h>
#include <vtkMiniBayStylizedShading.h>
#include <vtkMiniBaySun.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

namespace
{
constexpr int W = 400, H = 300;

unsigned char Channel(vtkImageData* image, int i, int j, int c)
{
  auto* s = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  return s->GetValue((static_cast<vtkIdType>(j) * W + i) * s->GetNumberOfComponents() + c);
}

/// World point of a window pixel from the depth buffer, or false for the background.
bool WorldPoint(vtkRenderer* ren, const std::vector<float>& z, int i, int j, double p[3])
{
  const float depth = z[static_cast<size_t>(j) * W + i];
  if (!(depth < 1.0f))
  {
    return false;
  }
  ren->SetDisplayPoint(i + 0.5, j + 0.5, depth);
  ren->DisplayToWorld();
  double w[4];
  ren->GetWorldPoint(w);
  for (int k = 0; k < 3; ++k)
  {
    p[k] = w[k] / w[3];
  }
  return true;
}
}

int TestMiniBayHaze(int, char*[])
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-20000, -1000, 0);
  plane->SetPoint1(20000, -1000, 0);
  plane->SetPoint2(-20000, 60000, 0);
  vtkNew<vtkMiniBayStylizedMapper> mapper;
  mapper->SetInputConnection(plane->GetOutputPort());
  mapper->SetStyle(vtkMiniBayStylizedShading::STOCK);
  vtkNew<vtkActor> ground;
  ground->SetMapper(mapper);
  ground->GetProperty()->SetColor(0.2, 0.55, 0.25);
  ground->GetProperty()->SetSpecular(0.0);

  vtkNew<vtkRenderer> ren;
  ren->AddActor(ground);
  ren->SetBackground(0, 0, 0);
  ren->AutomaticLightCreationOff();
  vtkNew<vtkMiniBaySun> sun;
  sun->SetElevation(50.0);
  ren->AddLight(sun);
  vtkNew<vtkRenderWindow> win;
  win->SetSize(W, H);
  win->SetMultiSamples(0);
  win->AddRenderer(ren);
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetPosition(0, 0, 60);
  cam->SetFocalPoint(0, 1000, -20);
  cam->SetViewUp(0, 0, 1);
  cam->SetViewAngle(50);
  cam->SetClippingRange(10, 80000);

  int failures = 0;
  auto off = minibay_test::GrabWindow(win);
  std::vector<float> z(static_cast<size_t>(W) * H);
  win->GetZbufferData(0, 0, W - 1, H - 1, z.data());

  vtkNew<vtkMiniBayAtmosphere> air;
  vtkMiniBayAtmosphere::SetOnRenderer(ren, air);
  air->HazeOff();
  auto stillOff = minibay_test::GrabWindow(win);
  if (minibay_test::CountDifferentPixels(off, stillOff, 0) != 0)
  {
    std::printf("FAIL: an atmosphere with haze off changes the image\n");
    ++failures;
  }

  air->HazeOn();
  air->SetHazeColor(0.8, 0.85, 0.95);
  for (double falloff : { 0.0, 2.0e-3 })
  {
    air->SetHazeDensity(6.0e-5);
    air->SetHazeHeightFalloff(falloff);
    auto on = minibay_test::GrabWindow(win);
    double worst = 0.0;
    int checked = 0;
    std::map<int, double> byDistance; // haze fraction per km bin, for monotonicity
    for (int j = 0; j < H; j += 4)
    {
      for (int i = 0; i < W; i += 4)
      {
        double p[3];
        if (!WorldPoint(ren, z, i, j, p))
        {
          continue;
        }
        const double d = std::sqrt(p[0] * p[0] + p[1] * p[1] + (p[2] - 60) * (p[2] - 60));
        const double f = air->ComputeHazeFactor(d, 60.0, p[2]);
        const double* hc = air->GetHazeColor();
        for (int c = 0; c < 3; ++c)
        {
          const double expected = (1 - f) * Channel(off, i, j, c) + f * 255.0 * hc[c];
          worst = std::max(worst, std::abs(expected - Channel(on, i, j, c)));
        }
        // The measured fraction from the green channel.
        const double c0 = Channel(off, i, j, 1), c1 = Channel(on, i, j, 1);
        if (std::abs(255.0 * hc[1] - c0) > 40)
        {
          auto& bin = byDistance[static_cast<int>(d / 500.0)];
          bin = std::max(bin, (c1 - c0) / (255.0 * hc[1] - c0));
        }
        ++checked;
      }
    }
    double previous = -1.0;
    bool monotonic = true;
    for (const auto& [bin, f] : byDistance)
    {
      monotonic = monotonic && f >= previous - 0.02;
      previous = f;
    }
    std::printf("falloff %g: %d pixels, worst |expected - rendered| %.2f/255, %zu distance "
                "bins, monotonic %s, farthest fraction %.3f\n",
      falloff, checked, worst, byDistance.size(), monotonic ? "yes" : "no", previous);
    if (checked < 1000 || worst > 3.0 || !monotonic || byDistance.size() < 8)
    {
      std::printf("FAIL: haze does not follow the formula\n");
      ++failures;
    }
  }

  // A cloud 8 km away, drawn alone: haze on vs off over black and white.
  ren->RemoveActor(ground);
  air->SetHazeHeightFalloff(0.0);
  const double center[3] = { 0.0, 8000.0, 100.0 };
  vtkNew<vtkMiniBayCloudMapper> cloudMapper;
  cloudMapper->SetInputData(minibay_test::MakeCloudGrid(32, 150.0, center));
  cloudMapper->DitheringOff();
  cloudMapper->SetCloudColor(0.4, 0.4, 0.4); // no channel saturates: the mix is measurable
  cloudMapper->SetAmbient(0.2);
  vtkNew<vtkVolume> cloud;
  cloud->SetMapper(cloudMapper);
  ren->AddVolume(cloud);
  cam->SetPosition(0, 0, 100);
  cam->SetFocalPoint(0, 8000, 100);
  cam->SetViewAngle(4);
  air->HazeOff();
  auto black = minibay_test::GrabWindow(win);
  ren->SetBackground(1, 1, 1);
  auto white = minibay_test::GrabWindow(win);
  ren->SetBackground(0, 0, 0);
  air->HazeOn();
  auto hazed = minibay_test::GrabWindow(win);
  const double f = air->ComputeHazeFactor(8000.0, 100.0, 100.0);
  double worst = 0.0;
  int covered = 0;
  for (int j = 0; j < H; ++j)
  {
    for (int i = 0; i < W; ++i)
    {
      const double alpha = 1.0 - (Channel(white, i, j, 0) - Channel(black, i, j, 0)) / 255.0;
      if (alpha < 0.2)
      {
        continue;
      }
      ++covered;
      for (int c = 0; c < 3; ++c)
      {
        const double expected =
          (1 - f) * Channel(black, i, j, c) + f * 255.0 * air->GetHazeColor()[c] * alpha;
        const double e = std::abs(expected - Channel(hazed, i, j, c));
        worst = std::max(worst, e);
      }
    }
  }
  std::printf("cloud at 8 km: haze fraction %.3f, %d covered pixels, worst %.2f/255\n", f,
    covered, worst);
  if (covered < 500 || worst > 4.0)
  {
    std::printf("FAIL: the cloud is not hazed like a surface at its distance\n");
    ++failures;
  }
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
