// SPDX-License-Identifier: BSD-3-Clause
// Pixel: inside the object the image is constant in N x N blocks aligned to
// the viewport, and the blocks still follow the shading.
#include "MiniBayStylizedTestScene.h"
#include "MiniBayTestUtilities.h"

#include <vtkMiniBayStylizedMapper.h>
#include <vtkRegressionTestImage.h>

namespace
{
/// Blocks entirely covered by the object, and how many of them are constant.
void CountBlocks(const std::vector<unsigned char>& img, int n, int& full, int& constant)
{
  using namespace stylized_test;
  full = constant = 0;
  for (int bj = 0; bj + n <= Size; bj += n)
  {
    for (int bi = 0; bi + n <= Size; bi += n)
    {
      bool covered = true, same = true;
      const auto first = Pixel(img, bi, bj);
      for (int j = bj; j < bj + n; ++j)
      {
        for (int i = bi; i < bi + n; ++i)
        {
          covered = covered && !IsBackground(img, i, j);
          same = same && Pixel(img, i, j) == first;
        }
      }
      full += covered ? 1 : 0;
      constant += covered && same ? 1 : 0;
    }
  }
}
}

int TestStylizedPixel(int argc, char* argv[])
{
  using namespace stylized_test;
  const double toLight[3] = { 1.0, 0.5, 1.0 };
  Scene scene(toLight);

  StylizedSphere sphere(vtkMiniBayStylizedShading::PIXEL);
  vtkMiniBayStylizedMapper* mapper = sphere.Mapper;
  MINIBAY_CHECK(mapper->GetShading()->GetPixelSize() == 10); // the documented default
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.4, 0.8, 0.4);
  actor->GetProperty()->SetAmbient(0.1);
  actor->GetProperty()->SetSpecular(0.3);
  scene.Renderer->AddActor(actor);

  for (int n : { 7, 10 })
  {
    mapper->GetShading()->SetPixelSize(n);
    const std::vector<unsigned char> img = scene.Grab();
    MINIBAY_CHECK(!mapper->GetShaderFallback());
    int full, constant;
    CountBlocks(img, n, full, constant);
    std::cout << "N = " << n << ": " << constant << " of " << full << " covered blocks constant\n";
    MINIBAY_CHECK(full > 300 / n * 300 / n / 2);
    MINIBAY_CHECK(constant == full);
    // Still shaded: neighbouring blocks differ somewhere.
    int differing = 0;
    for (int j = n / 2; j + n < Size; j += n)
    {
      for (int i = n / 2; i + n < Size; i += n)
      {
        if (!IsBackground(img, i, j) && !IsBackground(img, i + n, j) &&
          Pixel(img, i, j) != Pixel(img, i + n, j))
        {
          ++differing;
        }
      }
    }
    MINIBAY_CHECK(differing > full / 2);
  }

  // The block test can fail: Blinn-Phong alone is not blocky.
  mapper->SetStyle(vtkMiniBayStylizedShading::BLINN_PHONG);
  {
    int full, constant;
    CountBlocks(scene.Grab(), 10, full, constant);
    std::cout << "Blinn-Phong: " << constant << " of " << full << " blocks constant\n";
    MINIBAY_CHECK(constant < full / 4);
  }
  mapper->SetStyle(vtkMiniBayStylizedShading::PIXEL);
  scene.Window->Render();

  const int retVal = vtkRegressionTestImageThreshold(scene.Window, 0.05);
  return !retVal;
}
