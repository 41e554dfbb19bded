// SPDX-License-Identifier: BSD-3-Clause
// The cloud mapper's frame budget (ReductionFactor, Accumulate) on one cloud
// with an opaque box in front of part of it:
// - today's frame (full resolution, one dithered frame, drawn directly) is the
//   default: turning both off again gives the same pixels;
// - accumulating 32 still frames converges toward a fine (0.005 R, undithered)
//   march: its error is below a single frame's, the count is reported and a
//   camera move starts again;
// - half resolution (f = 2) stays close to the full frame, and the
//   depth-aware upsampling keeps the cloud off the box: the box's pixels equal
//   the box drawn without clouds (a plain bilinear upsampling would bleed);
// - the baseline is the half-resolution frame.
#include "MiniBayCloudTestGrid.h"
#include "MiniBayTestUtilities.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCubeSource.h>
#include <vtkFloatArray.h>
#include <vtkMiniBayCloudMapper.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRegressionTestImage.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>

#include <cmath>
#include <iostream>

namespace
{
double Rmse(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b)
{
  double sum = 0.0;
  const size_t n = a.size() / 3;
  for (size_t i = 0; i < n; ++i)
  {
    const double d = 255.0 * (minibay_test::Luma(a, i) - minibay_test::Luma(b, i));
    sum += d * d;
  }
  return std::sqrt(sum / n);
}
}

int TestMiniBayCloudMapperFrameBudget(int argc, char* argv[])
{
  using namespace minibay_test;
  const int W = 320, H = 240;
  vtkSmartPointer<vtkImageData> grid = MakeCloudGrid(64, 1.0);
  vtkNew<vtkRenderWindow> win;
  win->SetMultiSamples(0);
  win->SetSize(W, H);
  vtkNew<vtkRenderer> ren;
  ren->SetBackground(0.36, 0.58, 0.85);
  win->AddRenderer(ren);
  vtkNew<vtkMiniBayCloudMapper> mapper;
  mapper->SetInputData(grid);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  ren->AddVolume(volume);
  AddSun(ren, 1.0, -0.3, 0.6, 1.0);
  // An opaque box in front of the cloud's left half.
  vtkNew<vtkCubeSource> cube;
  cube->SetBounds(-0.9, -0.1, -1.2, -1.0, -0.6, 0.4);
  vtkNew<vtkPolyDataMapper> cubeMapper;
  cubeMapper->SetInputConnection(cube->GetOutputPort());
  vtkNew<vtkActor> box;
  box->SetMapper(cubeMapper);
  box->GetProperty()->SetColor(0.8, 0.3, 0.2);
  ren->AddActor(box);
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetPosition(0, -3.2, 0.5);
  cam->SetFocalPoint(0, 0, 0);
  cam->SetViewUp(0, 0, 1);
  ren->ResetCameraClippingRange();

  // The box alone, and where it is (depth below the far plane).
  volume->VisibilityOff();
  win->Render();
  const std::vector<unsigned char> boxOnly = ReadPixels(win);
  vtkNew<vtkFloatArray> z;
  win->GetZbufferData(0, 0, W - 1, H - 1, z);
  volume->VisibilityOn();

  // Fine reference: 0.005 R, no dithering.
  mapper->SetStepFraction(0.005);
  mapper->DitheringOff();
  win->Render();
  const std::vector<unsigned char> fine = ReadPixels(win);
  mapper->SetStepFraction(0.02);
  mapper->DitheringOn();

  // Today's frame.
  mapper->SetDitherFrame(0);
  win->Render();
  const std::vector<unsigned char> today = ReadPixels(win);
  MINIBAY_CHECK(mapper->GetAccumulatedFrames() == 1);

  // Accumulation over 32 still frames.
  mapper->AccumulateOn();
  mapper->SetDitherFrame(0);
  for (int i = 0; i < 32; ++i)
  {
    win->Render();
  }
  MINIBAY_CHECK(mapper->GetAccumulatedFrames() == 32);
  const std::vector<unsigned char> converged = ReadPixels(win);
  const double eToday = Rmse(today, fine), eConverged = Rmse(converged, fine);
  std::cout << "luma RMSE (0-255) vs a 0.005 R march: one frame " << eToday << ", 32 accumulated "
            << eConverged << "; converged vs today's frame " << Rmse(converged, today) << "\n";
  MINIBAY_CHECK(eConverged < eToday);
  cam->Azimuth(0.5);
  win->Render();
  MINIBAY_CHECK(mapper->GetAccumulatedFrames() == 1);
  cam->Azimuth(-0.5);
  mapper->ResetAccumulation();
  win->Render();
  MINIBAY_CHECK(mapper->GetAccumulatedFrames() == 1);

  // Half resolution, one frame.
  mapper->AccumulateOff();
  mapper->SetReductionFactor(2);
  mapper->SetDitherFrame(0);
  win->Render();
  const std::vector<unsigned char> half = ReadPixels(win);
  const double eHalf = Rmse(half, today);
  std::cout << "luma RMSE (0-255) half resolution vs today's frame: " << eHalf << "\n";
  MINIBAY_CHECK(eHalf < 1.0);
  // No cloud over the box: its pixels are the box alone (two levels of rounding).
  int boxPixels = 0, bleeding = 0;
  for (size_t i = 0; i < static_cast<size_t>(W) * H; ++i)
  {
    if (z->GetValue(static_cast<vtkIdType>(i)) < 1.0f)
    {
      ++boxPixels;
      bleeding += PixelDiff(half, boxOnly, i) > 2 ? 1 : 0;
    }
  }
  std::cout << "box pixels " << boxPixels << ", with cloud bled over them " << bleeding << "\n";
  MINIBAY_CHECK(boxPixels > 1000);
  MINIBAY_CHECK(bleeding == 0);

  const int retVal = vtkRegressionTestImageThreshold(win, 0.15);

  // Both off: today's pixels again.
  mapper->SetReductionFactor(1);
  mapper->SetDitherFrame(0);
  win->Render();
  MINIBAY_CHECK(Rmse(ReadPixels(win), today) == 0.0);
  return !retVal;
}
