// SPDX-License-Identifier: BSD-3-Clause
// A small fixed scene for the stylized-shading tests: a parallel camera on +Z
// looking at the origin, one white directional scene light, a 300 x 300
// window. With this camera, window pixel (i, j) sees scene (x, y) =
// ((i + 0.5 - 150) / 150 * Scale, (j + 0.5 - 150) / 150 * Scale) and the
// view direction is +Z everywhere, so shading can be evaluated on the CPU.
#ifndef MiniBayStylizedTestScene_h
#define MiniBayStylizedTestScene_h

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkLight.h>
#include <vtkMath.h>
#include <vtkMiniBayStylizedMapper.h>
#include <vtkNew.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>

#include <array>
#include <cmath>
#include <vector>

namespace stylized_test
{
constexpr int Size = 300;
constexpr double Scale = 1.2; // half height of the view, scene units
constexpr double Background[3] = { 0.1, 0.1, 0.1 };

struct Scene
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkLight> Light;

  /// Light direction: toward the light, scene frame (normalized here).
  explicit Scene(const double toLight[3])
  {
    this->Window->SetSize(Size, Size);
    this->Window->SetMultiSamples(0);
    this->Window->OffScreenRenderingOn();
    this->Window->AddRenderer(this->Renderer);
    this->Renderer->SetBackground(Background[0], Background[1], Background[2]);
    this->Renderer->AutomaticLightCreationOff();
    this->Light->SetLightTypeToSceneLight();
    this->Light->PositionalOff();
    double d[3] = { toLight[0], toLight[1], toLight[2] };
    vtkMath::Normalize(d);
    this->Light->SetPosition(d);
    this->Light->SetFocalPoint(0, 0, 0);
    this->Light->SetColor(1, 1, 1);
    this->Light->SetIntensity(1.0);
    this->Renderer->AddLight(this->Light);
    vtkCamera* cam = this->Renderer->GetActiveCamera();
    cam->ParallelProjectionOn();
    cam->SetParallelScale(Scale);
    cam->SetPosition(0, 0, 10);
    cam->SetFocalPoint(0, 0, 0);
    cam->SetViewUp(0, 1, 0);
    cam->SetClippingRange(5, 15);
  }

  /// Render and return the window's RGB pixels, row 0 at the bottom.
  std::vector<unsigned char> Grab()
  {
    this->Window->Render();
    vtkNew<vtkUnsignedCharArray> rgb;
    this->Window->GetPixelData(0, 0, Size - 1, Size - 1, 0, rgb);
    const unsigned char* p = rgb->GetPointer(0);
    return std::vector<unsigned char>(p, p + 3 * Size * Size);
  }
};

/// The tests' unit sphere (`resolution` in theta and phi) and a stylized mapper of `style` drawing it.
struct StylizedSphere
{
  vtkNew<vtkSphereSource> Source;
  vtkNew<vtkMiniBayStylizedMapper> Mapper;

  explicit StylizedSphere(int style, int resolution = 128)
  {
    this->Source->SetRadius(1.0);
    this->Source->SetThetaResolution(resolution);
    this->Source->SetPhiResolution(resolution);
    this->Mapper->SetInputConnection(this->Source->GetOutputPort());
    this->Mapper->SetStyle(style);
  }
};

/// Scene coordinates of a pixel centre.
inline void PixelToScene(int i, int j, double& x, double& y)
{
  x = (i + 0.5 - Size / 2.0) / (Size / 2.0) * Scale;
  y = (j + 0.5 - Size / 2.0) / (Size / 2.0) * Scale;
}

inline std::array<int, 3> Pixel(const std::vector<unsigned char>& img, int i, int j)
{
  const unsigned char* p = &img[3 * (j * Size + i)];
  return { p[0], p[1], p[2] };
}

inline bool IsBackground(const std::vector<unsigned char>& img, int i, int j)
{
  const auto p = Pixel(img, i, j);
  for (int c = 0; c < 3; ++c)
  {
    if (std::abs(p[c] - static_cast<int>(Background[c] * 255.0 + 0.5)) > 1)
    {
      return false;
    }
  }
  return true;
}

inline double Luminance(const std::array<int, 3>& p)
{
  return (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 255.0;
}
}

#endif
