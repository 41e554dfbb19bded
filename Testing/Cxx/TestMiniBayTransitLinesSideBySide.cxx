// SPDX-License-Identifier: BSD-3-Clause
// BART's network at 08:00 on a weekday from above the Bay, between downtown
// San Francisco and Oakland, as a transit map draws it: ribbons 120 m wide
// with SharedTrackSpacing 120 m, so the four routes through the Transbay
// Tube (yellow, green, red, blue) are four parallel colored bands that part
// in Oakland, and every train (a white disc) rides on its own route's band.
// Each of the four colors covers a measurable part of the picture; the
// regression image shows the rest (skipped without the feed).
#include "MiniBayGTFSTestFeed.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkGlyph3DMapper.h"
#include "vtkImageData.h"
#include "vtkMiniBayFrame.h"
#include "vtkMiniBayGTFSReader.h"
#include "vtkMiniBayTransitLines.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <array>
#include <cmath>

namespace
{
/// Pixels within 40 (per channel) of an RGB color.
int PixelsOf(vtkImageData* image, const std::array<int, 3>& rgb)
{
  auto* px = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  const int nc = px->GetNumberOfComponents();
  int n = 0;
  for (vtkIdType i = 0; i < px->GetNumberOfTuples(); ++i)
  {
    bool near = true;
    for (int c = 0; c < 3; ++c)
    {
      near = near && std::abs(px->GetValue(i * nc + c) - rgb[c]) <= 40;
    }
    n += near ? 1 : 0;
  }
  return n;
}
}

int TestMiniBayTransitLinesSideBySide(int argc, char* argv[])
{
  const std::string feed = minibay_test::BartFeed();
  if (feed.empty())
  {
    return 125;
  }
  const double width = 120.0;
  vtkNew<vtkMiniBayGTFSReader> reader;
  reader->SetFileName(feed.c_str());
  reader->SetServiceDate("2019-06-12");
  reader->SetTime(8 * 3600.0);
  reader->SetSharedTrackSpacing(width);
  vtkNew<vtkMiniBayTransitLines> lines;
  lines->SetInputConnection(reader->GetOutputPort(vtkMiniBayGTFSReader::NETWORK));
  lines->SetWidth(width);
  lines->SetSharedTrackSpacing(width);

  vtkNew<vtkPolyDataMapper> linesMapper;
  linesMapper->SetInputConnection(lines->GetOutputPort());
  linesMapper->SetScalarModeToUseCellData();
  linesMapper->SetColorModeToDirectScalars();
  vtkNew<vtkActor> linesActor;
  linesActor->SetMapper(linesMapper);
  linesActor->GetProperty()->SetAmbient(1.0);
  linesActor->GetProperty()->SetDiffuse(0.0);

  vtkNew<vtkSphereSource> disc;
  disc->SetRadius(0.4 * width);
  vtkNew<vtkGlyph3DMapper> trainsMapper;
  trainsMapper->SetInputConnection(reader->GetOutputPort(vtkMiniBayGTFSReader::TRAINS));
  trainsMapper->SetSourceConnection(disc->GetOutputPort());
  trainsMapper->ScalingOff();
  trainsMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> trainsActor;
  trainsActor->SetMapper(trainsMapper);
  trainsActor->SetPosition(0, 0, 20);
  trainsActor->GetProperty()->SetColor(1, 1, 1);
  trainsActor->GetProperty()->SetAmbient(1.0);
  trainsActor->GetProperty()->SetDiffuse(0.0);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(linesActor);
  renderer->AddActor(trainsActor);
  renderer->SetBackground(0.12, 0.14, 0.18);
  vtkNew<vtkRenderWindow> win;
  win->SetSize(900, 500);
  win->AddRenderer(renderer);
  // Looking down on the tube: Market Street on the left, the Oakland Wye, 12th St. and Lake
  // Merritt on the right.
  vtkNew<vtkMiniBayFrame> frame;
  const double center[3] = { -122.335, 37.806, 0 };
  double c[3];
  frame->GeographicToScene(center, c);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(c[0], c[1], 0);
  camera->SetPosition(c[0], c[1], 20000);
  camera->SetViewUp(0, 1, 0);
  camera->SetParallelScale(4000);
  renderer->ResetCameraClippingRange();
  win->Render();

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(win);
  grab->Update();
  vtkImageData* image = grab->GetOutput();
  // The four routes of the tube in their colors (route_color): each at least 5,000 pixels.
  for (const auto& rgb : { std::array<int, 3>{ { 255, 255, 51 } }, { { 51, 153, 51 } },
         { { 255, 0, 0 } }, { { 0, 153, 204 } } })
  {
    const int n = PixelsOf(image, rgb);
    std::cout << "pixels of (" << rgb[0] << ", " << rgb[1] << ", " << rgb[2] << "): " << n << "\n";
    MINIBAY_CHECK(n > 5000);
  }
  const int retVal = vtkRegressionTestImageThreshold(win, 0.15);
  return !retVal;
}
