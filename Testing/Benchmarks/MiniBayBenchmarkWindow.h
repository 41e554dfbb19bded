// SPDX-License-Identifier: BSD-3-Clause
// The rendering benchmarks' set-up: an offscreen window without
// multisampling holding the renderer, on a sky-blue background, lit by one
// directional scene light (the sun from the south-west, 32 degrees up).
#ifndef MiniBayBenchmarkWindow_h
#define MiniBayBenchmarkWindow_h

#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

namespace minibay_bench
{
inline void SetUpWindow(vtkRenderWindow* window, vtkRenderer* renderer, int width, int height)
{
  window->SetOffScreenRendering(1);
  window->SetSize(width, height);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  renderer->SetBackground(0.5, 0.6, 0.8);
  renderer->AutomaticLightCreationOff();
  vtkNew<vtkLight> sun;
  sun->SetLightTypeToSceneLight();
  sun->PositionalOff();
  sun->SetPosition(-0.67, -0.47, 0.53);
  sun->SetFocalPoint(0, 0, 0);
  renderer->AddLight(sun);
}
}

#endif
