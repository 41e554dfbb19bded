// SPDX-License-Identifier: BSD-3-Clause
// Step-count study of vtkMiniBayCloudMapper: image error against a 1024-step
// reference as a function of the number of steps across the cloud, without
// dithering, with blue-noise dithering (one frame) and with dithering
// accumulated over 8 frames (the temporal offsets a moving camera would
// average). Writes CSV to the file given as first argument (or stdout):
//   steps,mode,rmse,blurred_rmse
// rmse: per-channel RMSE in 8-bit levels over the whole 256 x 256 image;
// blurred_rmse: the same after an 8 x 8 box filter on both images (the
// low-frequency part of the error: banding rather than grain).
#include "MiniBayCloudTestGrid.h"

#include <vtkCamera.h>
#include <vtkMiniBayCloudMapper.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <vector>

namespace
{
constexpr int Size = 256;

std::vector<double> ToDouble(const std::vector<unsigned char>& px)
{
  return std::vector<double>(px.begin(), px.end());
}

double Rmse(const std::vector<double>& a, const std::vector<double>& b)
{
  double sum = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
  {
    sum += (a[i] - b[i]) * (a[i] - b[i]);
  }
  return std::sqrt(sum / a.size());
}

std::vector<double> Blur(const std::vector<double>& img)
{
  const int r = 4;
  std::vector<double> out((Size / (2 * r)) * (Size / (2 * r)) * 3, 0.0);
  for (int y = 0; y < Size; ++y)
  {
    for (int x = 0; x < Size; ++x)
    {
      for (int k = 0; k < 3; ++k)
      {
        out[((y / (2 * r)) * (Size / (2 * r)) + x / (2 * r)) * 3 + k] +=
          img[(static_cast<size_t>(y) * Size + x) * 3 + k] / (4.0 * r * r);
      }
    }
  }
  return out;
}
}

int main(int argc, char* argv[])
{
  std::ofstream file;
  if (argc > 1)
  {
    file.open(argv[1]);
  }
  std::ostream& out = argc > 1 ? file : std::cout;

  vtkNew<vtkMiniBayCloudMapper> mapper;
  mapper->SetInputData(minibay_test::MakeCloudGrid(128, 1.0));
  mapper->AutoAdvanceDitherOff();
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  vtkNew<vtkRenderer> ren;
  ren->SetBackground(0.36, 0.58, 0.85);
  ren->AddVolume(volume);
  minibay_test::AddSun(ren, 0.6, -0.4, 0.7);
  vtkNew<vtkRenderWindow> win;
  win->SetMultiSamples(0);
  win->OffScreenRenderingOn();
  win->SetSize(Size, Size);
  win->AddRenderer(ren);
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetPosition(0.0, -3.2, 0.6);
  cam->SetFocalPoint(0, 0, 0);
  cam->SetViewUp(0, 0, 1);
  cam->SetViewAngle(45);
  ren->ResetCameraClippingRange();

  auto render = [&](int steps, bool dither, int frame) {
    mapper->SetSteps(steps);
    mapper->SetDithering(dither);
    mapper->SetDitherFrame(frame);
    win->Render();
    return ToDouble(minibay_test::ReadPixels(win));
  };

  const std::vector<double> reference = render(1024, false, 0);
  const std::vector<double> referenceBlur = Blur(reference);
  out << "steps,mode,rmse,blurred_rmse\n";
  for (int steps : { 8, 12, 16, 24, 32, 48, 64, 96, 128, 192, 256 })
  {
    const std::vector<double> plain = render(steps, false, 0);
    const std::vector<double> single = render(steps, true, 0);
    std::vector<double> accumulated(single.size(), 0.0);
    for (int frame = 0; frame < 8; ++frame)
    {
      const std::vector<double> img = frame == 0 ? single : render(steps, true, frame);
      for (size_t i = 0; i < img.size(); ++i)
      {
        accumulated[i] += img[i] / 8.0;
      }
    }
    out << steps << ",none," << Rmse(plain, reference) << "," << Rmse(Blur(plain), referenceBlur)
        << "\n";
    out << steps << ",dither-1," << Rmse(single, reference) << ","
        << Rmse(Blur(single), referenceBlur) << "\n";
    out << steps << ",dither-8," << Rmse(accumulated, reference) << ","
        << Rmse(Blur(accumulated), referenceBlur) << "\n";
    out.flush();
  }
  return 0;
}
