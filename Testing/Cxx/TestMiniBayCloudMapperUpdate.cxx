// SPDX-License-Identifier: BSD-3-Clause
// The mapper follows its input (a changed density array is uploaded again, as
// when a cloud source bakes a new time step), moves the dither pattern when
// its index changes and never by itself, and survives ReleaseGraphicsResources (everything is
// recreated on the next render, with the same image and no GL error).
#include "MiniBayCloudTestGrid.h"
#include "MiniBayTestUtilities.h"

#include <vtkCamera.h>
#include <vtkMiniBayCloudMapper.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>
#include <vtk_glew.h>

#include <iostream>
#include <limits>

int TestMiniBayCloudMapperUpdate(int, char*[])
{
  vtkSmartPointer<vtkImageData> grid = minibay_test::MakeCloudGrid(32, 1.0);
  vtkNew<vtkMiniBayCloudMapper> mapper;
  mapper->SetInputData(grid);
  mapper->AutoAdvanceDitherOff();
  mapper->SetStepFraction(0.1);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  vtkNew<vtkRenderer> ren;
  ren->AddVolume(volume);
  minibay_test::AddSun(ren, 1, 0, 1);
  vtkNew<vtkRenderWindow> win;
  win->SetMultiSamples(0);
  win->OffScreenRenderingOn();
  win->SetSize(96, 96);
  win->AddRenderer(ren);
  ren->GetActiveCamera()->SetPosition(0, -4, 0);
  ren->GetActiveCamera()->SetViewUp(0, 0, 1);
  ren->ResetCameraClippingRange();

  win->Render();
  const std::vector<unsigned char> first = minibay_test::ReadPixels(win);

  // Release and render again: identical.
  volume->ReleaseGraphicsResources(win);
  MINIBAY_CHECK(glGetError() == GL_NO_ERROR);
  win->Render();
  MINIBAY_CHECK(minibay_test::ReadPixels(win) == first);

  // A new "time step": halve the density in place.
  auto* density = vtkFloatArray::SafeDownCast(grid->GetPointData()->GetArray("density"));
  for (vtkIdType i = 0; i < density->GetNumberOfTuples(); ++i)
  {
    density->SetValue(i, 0.5f * density->GetValue(i));
  }
  density->Modified();
  win->Render();
  const std::vector<unsigned char> thinner = minibay_test::ReadPixels(win);
  const size_t center = (48 * 96 + 48);
  std::cout << "center pixel before " << int(first[3 * center]) << ", after halving the density "
            << int(thinner[3 * center]) << "\n";
  MINIBAY_CHECK(thinner != first);

  // Temporal dither: a frame differs when its index changes, not otherwise
  // (AutoAdvanceDither only advances it through an accumulated average).
  win->Render();
  MINIBAY_CHECK(minibay_test::ReadPixels(win) == thinner);
  mapper->AutoAdvanceDitherOn();
  const int frame = mapper->GetDitherFrame();
  win->Render();
  const std::vector<unsigned char> a = minibay_test::ReadPixels(win);
  MINIBAY_CHECK(a == thinner);
  mapper->SetDitherFrame(frame + 1);
  win->Render();
  const std::vector<unsigned char> b = minibay_test::ReadPixels(win);
  MINIBAY_CHECK(mapper->GetDitherFrame() == frame + 1 && mapper->GetDrawnDitherFrame() == frame + 1);
  MINIBAY_CHECK(a != b);
  // The index is clamped, so DitherFrame plus a still average's place is an int.
  mapper->SetDitherFrame(std::numeric_limits<int>::max());
  MINIBAY_CHECK(mapper->GetDitherFrame() == (1 << 30));
  mapper->SetDitherFrame(-5);
  MINIBAY_CHECK(mapper->GetDitherFrame() == 0);
  MINIBAY_CHECK(glGetError() == GL_NO_ERROR);
  return EXIT_SUCCESS;
}
