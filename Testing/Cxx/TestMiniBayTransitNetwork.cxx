// SPDX-License-Identifier: BSD-3-Clause
// Data/scenes/bart-gtfs.json (BART's GTFS feed over the city at a weekday
// morning peak; skipped without the feed or the DEMs): every line drawn in
// its route color, the stations labeled, every running train a catalog entry
// with its trip id, and the trains moving from one frame to the next.
#include "MiniBayGTFSTestFeed.h"
#include "MiniBayRenderTestUtilities.h"
#include "MiniBayScene.h"
#include "MiniBayTransitSection.h"

#include "vtkBillboardTextActor3D.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkMiniBayModelPlacement.h"
#include "vtkMiniBaySceneCatalog.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <array>

namespace
{
/// Pixels within `tol` of a color in every channel.
int CountColor(vtkImageData* image, const std::array<int, 3>& rgb, int tol)
{
  auto* px = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  const int nc = px->GetNumberOfComponents();
  int n = 0;
  for (vtkIdType i = 0; i < px->GetNumberOfTuples(); ++i)
  {
    bool near = true;
    for (int c = 0; c < 3; ++c)
    {
      near = near && std::abs(px->GetValue(i * nc + c) - rgb[c]) <= tol;
    }
    n += near ? 1 : 0;
  }
  return n;
}
}

int TestMiniBayTransitNetwork(int argc, char* argv[])
{
  using namespace minibay_test;
  if (Dem(argc, argv, "sf_north.dem").empty() || Dem(argc, argv, "sf_south.dem").empty() ||
    BartFeed().empty())
  {
    return Skip;
  }
  minibay::Scene scene;
  scene.Load(Env("MINIBAY_SOURCE_DIR") + "/Data/scenes/bart-gtfs.json");
  MINIBAY_CHECK(scene.TimeStart == 8 * 3600.0); // "08:00:00"
  scene.Build(960, 540, DemDir(argc, argv));
  auto* transit = scene.FindSection<minibay::TransitSection>();
  MINIBAY_CHECK(transit && transit->GetReader() && transit->GetLinesActor());
  vtkMiniBayGTFSReader* reader = transit->GetReader();

  // Every line, every station with its label, the morning peak's trains.
  MINIBAY_CHECK(reader->GetOutput(vtkMiniBayGTFSReader::NETWORK)->GetNumberOfLines() == 12);
  // Labels decluttered (stations.labelSpacing 1800 m): fewer than the 48 stations, none crowded.
  MINIBAY_CHECK(transit->GetLabels() && transit->GetLabels()->GetMode() == vtkMiniBayLabels::Billboard);
  vtkMiniBayLabels* labels = transit->GetLabels();
  const int count = labels->GetNumberOfBillboards();
  std::cout << count << " of 48 stations labeled\n";
  MINIBAY_CHECK(count > 20 && count < 48 && labels->GetNumberOfLabels() == count);
  for (int a = 0; a < count; ++a)
  {
    for (int b = a + 1; b < count; ++b)
    {
      const double* pa = labels->GetBillboard(a)->GetPosition();
      const double* pb = labels->GetBillboard(b)->GetPosition();
      MINIBAY_CHECK(std::hypot(pa[0] - pb[0], pa[1] - pb[1]) >= 1800.0);
    }
  }
  vtkPolyData* trains = reader->GetOutput(vtkMiniBayGTFSReader::TRAINS);
  const vtkIdType running = trains->GetNumberOfPoints();
  std::cout << "trains running at 08:00 on 2019-06-12: " << running << "\n";
  MINIBAY_CHECK(running > 40);
  MINIBAY_CHECK(static_cast<vtkIdType>(transit->GetTrainIds().size()) == running);

  // The catalog: one entry per running train, its data carrying the trip id.
  auto* tripIds = vtkStringArray::SafeDownCast(trains->GetPointData()->GetAbstractArray("TripId"));
  vtkDataArray* runs = trains->GetPointData()->GetArray("RunIndex");
  minibay::SceneContext& ctx = scene.GetContext();
  for (vtkIdType i = 0; i < running; ++i)
  {
    const std::string id = vtkMiniBaySceneCatalog::ListId("BART", static_cast<int>(runs->GetTuple1(i)));
    MINIBAY_CHECK(ctx.Catalog->HasEntry(id));
    vtkDataObject* data = ctx.Catalog->GetPlacement(id)->GetInputDataObject(0, 0);
    auto* trip = vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray("TripId"));
    MINIBAY_CHECK(trip && trip->GetValue(0) == tripIds->GetValue(i));
  }

  // Lines in their route colors: the colors show, and go with the lines.
  vtkRenderWindow* win = scene.GetRenderWindow();
  scene.GetRenderer()->ResetCameraClippingRange();
  auto with = GrabWindow(win);
  transit->GetLinesActor()->VisibilityOff();
  auto without = GrabWindow(win);
  transit->GetLinesActor()->VisibilityOn();
  const std::array<std::array<int, 3>, 4> colors = { { { 255, 0, 0 }, { 255, 255, 51 },
    { 51, 153, 51 }, { 0, 153, 204 } } }; // red, yellow, green, blue routes
  for (const auto& c : colors)
  {
    const int on = CountColor(with, c, 30), off = CountColor(without, c, 30);
    std::cout << "route color (" << c[0] << ", " << c[1] << ", " << c[2] << "): " << on
              << " pixels with the lines, " << off << " without\n";
    MINIBAY_CHECK(on - off > 15); // the terrain has greens of its own
  }

  // Trains in motion: a minute later the cars have moved, and they are visible.
  vtkPolyData* cars = reader->GetOutput(vtkMiniBayGTFSReader::CARS);
  double before[3];
  cars->GetPoint(0, before);
  scene.SetTime(8 * 3600.0 + 60.0);
  double after[3];
  reader->GetOutput(vtkMiniBayGTFSReader::CARS)->GetPoint(0, after);
  scene.SetTime(8 * 3600.0);
  auto atStart = GrabWindow(win);
  for (const auto& a : transit->GetCarActors())
  {
    a->VisibilityOff();
  }
  auto noCars = GrabWindow(win);
  for (const auto& a : transit->GetCarActors())
  {
    a->VisibilityOn();
  }
  const int carPixels = CountDifferentPixels(atStart, noCars, 30);
  std::cout << "pixels showing cars: " << carPixels << "\n";
  MINIBAY_CHECK(carPixels > 100);
  MINIBAY_CHECK(std::hypot(after[0] - before[0], after[1] - before[1]) > 1.0 ||
    reader->GetOutput(vtkMiniBayGTFSReader::TRAINS)->GetNumberOfPoints() != running);

  win->Render();
  const int retVal = vtkRegressionTestImageThreshold(win, 0.15);
  return !retVal;
}
