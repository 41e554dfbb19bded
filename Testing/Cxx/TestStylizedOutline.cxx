// SPDX-License-Identifier: BSD-3-Clause
// Outline: a ring at the sphere's silhouette takes the outline color, the
// centre keeps its Blinn-Phong shading.
#include "MiniBayStylizedTestScene.h"
#include "MiniBayTestUtilities.h"

#include <vtkMiniBayStylizedMapper.h>
#include <vtkRegressionTestImage.h>

int TestStylizedOutline(int argc, char* argv[])
{
  using namespace stylized_test;
  const double toLight[3] = { 0.0, 0.0, 1.0 }; // from the viewer: the rim is lit too
  Scene scene(toLight);

  StylizedSphere sphere(vtkMiniBayStylizedShading::OUTLINE);
  vtkMiniBayStylizedMapper* mapper = sphere.Mapper;
  mapper->GetShading()->SetOutlineRange(0.25, 0.35);
  mapper->GetShading()->SetOutlineColor(0.0, 0.0, 0.5);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.9, 0.8, 0.3);
  actor->GetProperty()->SetAmbient(0.6);
  actor->GetProperty()->SetDiffuse(0.4);
  scene.Renderer->AddActor(actor);
  const std::vector<unsigned char> img = scene.Grab();
  MINIBAY_CHECK(!mapper->GetShaderFallback());

  // |N.V| = sqrt(1 - r^2): below 0.25 (r > 0.968) outline, above 0.35 (r < 0.937) lit.
  int ring = 0, centre = 0;
  for (int j = 0; j < Size; ++j)
  {
    for (int i = 0; i < Size; ++i)
    {
      double x, y;
      PixelToScene(i, j, x, y);
      const double r = std::sqrt(x * x + y * y);
      const auto p = Pixel(img, i, j);
      if (r > 0.975 && r < 0.99)
      {
        // The outline color (0, 0, 0.5), not the yellow surface.
        if (!(p[0] < 20 && p[1] < 20 && std::abs(p[2] - 128) < 20))
        {
          std::cerr << "ring pixel (" << i << ", " << j << ") r = " << r << ": " << p[0] << " "
                    << p[1] << " " << p[2] << "\n";
          return EXIT_FAILURE;
        }
        ++ring;
      }
      else if (r < 0.9)
      {
        // Yellow, lit: red and green well above blue.
        if (!(p[0] > 150 && p[1] > 130 && p[2] < 100))
        {
          std::cerr << "centre pixel (" << i << ", " << j << ") r = " << r << ": " << p[0] << " "
                    << p[1] << " " << p[2] << "\n";
          return EXIT_FAILURE;
        }
        ++centre;
      }
    }
  }
  std::cout << "ring " << ring << " pixels, centre " << centre << " pixels\n";
  MINIBAY_CHECK(ring > 200 && centre > 10000);

  const int retVal = vtkRegressionTestImageThreshold(scene.Window, 0.05);
  return !retVal;
}
