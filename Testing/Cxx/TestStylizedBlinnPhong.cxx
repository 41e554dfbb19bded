// SPDX-License-Identifier: BSD-3-Clause
// Blinn-Phong: the image of a lit sphere matches a CPU evaluation of
// ambient + diffuse * N.L + specular * (N.H)^power at sampled pixels.
#include "MiniBayStylizedTestScene.h"
#include "MiniBayTestUtilities.h"

#include <vtkMiniBayStylizedMapper.h>
#include <vtkOpenGLPolyDataMapper.h>
#include <vtkRegressionTestImage.h>

#include <algorithm>

int TestStylizedBlinnPhong(int argc, char* argv[])
{
  using namespace stylized_test;
  const double toLight[3] = { 1.0, 1.0, 1.2 };
  Scene scene(toLight);

  StylizedSphere sphere(vtkMiniBayStylizedShading::BLINN_PHONG, 256);
  vtkMiniBayStylizedMapper* mapper = sphere.Mapper;
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  const double color[3] = { 0.8, 0.35, 0.2 };
  const double ka = 0.15, kd = 0.7, ks = 0.4, power = 12.0;
  actor->GetProperty()->SetColor(color[0], color[1], color[2]);
  actor->GetProperty()->SetAmbient(ka);
  actor->GetProperty()->SetDiffuse(kd);
  actor->GetProperty()->SetSpecular(ks);
  actor->GetProperty()->SetSpecularPower(power);
  actor->GetProperty()->SetSpecularColor(1, 1, 1);
  scene.Renderer->AddActor(actor);

  double l[3] = { toLight[0], toLight[1], toLight[2] };
  vtkMath::Normalize(l);
  const double v[3] = { 0.0, 0.0, 1.0 };
  double h[3] = { l[0] + v[0], l[1] + v[1], l[2] + v[2] };
  vtkMath::Normalize(h);

  // Worst per-channel difference to the CPU formula over a grid of pixels
  // inside 0.9 of the radius (and the worst inside the highlight).
  int sampled = 0;
  const auto compare = [&](const std::vector<unsigned char>& img, double& worst,
                         double& worstHighlight) {
    sampled = 0;
    worst = worstHighlight = 0.0;
    for (int j = 5; j < Size; j += 10)
    {
      for (int i = 5; i < Size; i += 10)
      {
        double x, y;
        PixelToScene(i, j, x, y);
        const double r2 = x * x + y * y;
        if (r2 > 0.9 * 0.9)
        {
          continue;
        }
        const double n[3] = { x, y, std::sqrt(1.0 - r2) };
        const double ndl = std::max(0.0, vtkMath::Dot(n, l));
        const double spec = ndl > 0.0 ? std::pow(std::max(0.0, vtkMath::Dot(n, h)), power) : 0.0;
        const auto p = Pixel(img, i, j);
        for (int c = 0; c < 3; ++c)
        {
          const double expected = std::min(1.0, ka * color[c] + kd * color[c] * ndl + ks * spec);
          const double err = std::abs(p[c] / 255.0 - expected);
          worst = std::max(worst, err);
          if (spec > 0.2)
          {
            worstHighlight = std::max(worstHighlight, err);
          }
        }
        ++sampled;
      }
    }
  };

  // Tolerance: 8-bit output (0.5/255) plus the facet normals of a 256 x 256
  // sphere interpolated per fragment (measured worst: about 0.002).
  const double tolerance = 0.01;
  double worst, worstHighlight;
  compare(scene.Grab(), worst, worstHighlight);
  std::cout << "stylized: " << sampled << " pixels, worst error " << worst
            << ", in the highlight " << worstHighlight << "\n";
  MINIBAY_CHECK(!mapper->GetShaderFallback());
  MINIBAY_CHECK(sampled > 350);
  MINIBAY_CHECK(worst < tolerance);

  // The comparison can fail: VTK's stock shading (Phong's reflection vector)
  // misses the same formula in the highlight.
  vtkNew<vtkOpenGLPolyDataMapper> stock;
  stock->SetInputConnection(sphere.Source->GetOutputPort());
  actor->SetMapper(stock);
  double stockWorst, stockHighlight;
  compare(scene.Grab(), stockWorst, stockHighlight);
  std::cout << "stock: worst error " << stockWorst << ", in the highlight " << stockHighlight
            << "\n";
  MINIBAY_CHECK(stockHighlight > 3 * tolerance);
  actor->SetMapper(mapper);
  scene.Window->Render();

  const int retVal = vtkRegressionTestImageThreshold(scene.Window, 0.05);
  return !retVal;
}
