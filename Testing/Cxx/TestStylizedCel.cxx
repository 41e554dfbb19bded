// SPDX-License-Identifier: BSD-3-Clause
// Cel: a lit sphere shows at most four lit shades, each the base color times
// its band factor, in the bands the thresholds put them.
#include "MiniBayStylizedTestScene.h"
#include "MiniBayTestUtilities.h"

#include <vtkMiniBayStylizedMapper.h>
#include <vtkOpenGLPolyDataMapper.h>
#include <vtkRegressionTestImage.h>

#include <set>

namespace
{
/// Distinct colors of the non-background pixels.
std::set<std::array<int, 3>> Shades(const std::vector<unsigned char>& img)
{
  using namespace stylized_test;
  std::set<std::array<int, 3>> shades;
  for (int j = 0; j < Size; ++j)
  {
    for (int i = 0; i < Size; ++i)
    {
      if (!IsBackground(img, i, j))
      {
        shades.insert(Pixel(img, i, j));
      }
    }
  }
  return shades;
}
}

int TestStylizedCel(int argc, char* argv[])
{
  using namespace stylized_test;
  const double toLight[3] = { -1.0, 1.0, 1.0 };
  Scene scene(toLight);

  StylizedSphere sphere(vtkMiniBayStylizedShading::CEL);
  vtkMiniBayStylizedMapper* mapper = sphere.Mapper;
  const double factors[4] = { 1.0, 0.7, 0.45, 0.25 };
  mapper->GetShading()->SetCelThresholds(0.85, 0.5, 0.15);
  mapper->GetShading()->SetCelFactors(factors);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  const double color[3] = { 0.3, 0.7, 0.9 };
  actor->GetProperty()->SetColor(color[0], color[1], color[2]);
  actor->GetProperty()->SetDiffuse(1.0);
  actor->GetProperty()->SetSpecular(0.5);
  scene.Renderer->AddActor(actor);

  const std::vector<unsigned char> img = scene.Grab();
  MINIBAY_CHECK(!mapper->GetShaderFallback());
  const auto shades = Shades(img);
  std::cout << "cel: " << shades.size() << " lit shades\n";
  MINIBAY_CHECK(shades.size() >= 3 && shades.size() <= 4);
  for (const auto& s : shades)
  {
    bool matched = false;
    for (double f : factors)
    {
      bool ok = true;
      for (int c = 0; c < 3; ++c)
      {
        ok = ok && std::abs(s[c] / 255.0 - color[c] * f) <= 1.0 / 255.0;
      }
      matched = matched || ok;
    }
    if (!matched)
    {
      std::cerr << "shade (" << s[0] << ", " << s[1] << ", " << s[2]
                << ") is not the base color times a band factor\n";
      return EXIT_FAILURE;
    }
  }

  // Each sampled pixel is in the band that its N.L selects (away from band borders).
  double l[3] = { toLight[0], toLight[1], toLight[2] };
  vtkMath::Normalize(l);
  int checked = 0;
  for (int j = 3; j < Size; j += 6)
  {
    for (int i = 3; i < Size; i += 6)
    {
      double x, y;
      PixelToScene(i, j, x, y);
      if (x * x + y * y > 0.9 * 0.9)
      {
        continue;
      }
      const double n[3] = { x, y, std::sqrt(1.0 - x * x - y * y) };
      const double d = std::max(0.0, vtkMath::Dot(n, l));
      if (std::abs(d - 0.85) < 0.02 || std::abs(d - 0.5) < 0.02 || std::abs(d - 0.15) < 0.02)
      {
        continue;
      }
      const double f = d > 0.85 ? factors[0] : d > 0.5 ? factors[1] : d > 0.15 ? factors[2] : factors[3];
      MINIBAY_CHECK_NEAR(Pixel(img, i, j)[2] / 255.0, color[2] * f, 1.5 / 255.0);
      ++checked;
    }
  }
  MINIBAY_CHECK(checked > 1000);

  // The count can fail: stock shading has many shades.
  vtkNew<vtkOpenGLPolyDataMapper> stock;
  stock->SetInputConnection(sphere.Source->GetOutputPort());
  actor->SetMapper(stock);
  const auto stockShades = Shades(scene.Grab());
  std::cout << "stock: " << stockShades.size() << " shades\n";
  MINIBAY_CHECK(stockShades.size() > 20);
  actor->SetMapper(mapper);
  scene.Window->Render();

  const int retVal = vtkRegressionTestImageThreshold(scene.Window, 0.05);
  return !retVal;
}
