// SPDX-License-Identifier: BSD-3-Clause
// A close-up of BART trains at 24th St. Mission at 08:01:00 on a weekday
// (Testing/Data/Input/transit/bart-gtfs-station.json; skipped without the
// feed or the DEMs): the timetable has a northbound and a southbound train
// departing there then, so both stand at the station, side by side on their
// tracks, on the ground, their cars drawn from the BART car model.
#include "MiniBayGTFSTestFeed.h"
#include "MiniBayRenderTestUtilities.h"
#include "MiniBayScene.h"
#include "MiniBayTransitSection.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStringArray.h"

#include <set>

int TestMiniBayTransitStation(int argc, char* argv[])
{
  using namespace minibay_test;
  if (Dem(argc, argv, "sf_north.dem").empty() || Dem(argc, argv, "sf_south.dem").empty() ||
    BartFeed().empty())
  {
    return Skip;
  }
  minibay::Scene scene;
  scene.Load(Env("MINIBAY_SOURCE_DIR") + "/Testing/Data/Input/transit/bart-gtfs-station.json");
  MINIBAY_CHECK(scene.TimeStart == 8 * 3600.0 + 60.0); // "08:01:00"
  scene.Build(640, 360, DemDir(argc, argv));
  auto* transit = scene.FindSection<minibay::TransitSection>();
  MINIBAY_CHECK(transit && transit->GetReader());
  vtkMiniBayGTFSReader* reader = transit->GetReader();
  minibay::SceneContext& ctx = scene.GetContext();

  // The station and the trains standing at it.
  vtkPolyData* stations = reader->GetOutput(vtkMiniBayGTFSReader::STATIONS);
  auto* ids = vtkStringArray::SafeDownCast(stations->GetPointData()->GetAbstractArray("StopId"));
  double station[3] = { 0, 0, 0 };
  for (vtkIdType i = 0; i < stations->GetNumberOfPoints(); ++i)
  {
    if (ids->GetValue(i) == "24TH")
    {
      stations->GetPoint(i, station);
    }
  }
  double ground;
  MINIBAY_CHECK(ctx.TerrainHeight(station[0], station[1], ground));
  MINIBAY_CHECK_NEAR(station[2], ground, 0.5); // the station sits on the terrain
  vtkPolyData* trains = reader->GetOutput(vtkMiniBayGTFSReader::TRAINS);
  auto* next = vtkStringArray::SafeDownCast(trains->GetPointData()->GetAbstractArray("NextStopId"));
  vtkDataArray* speed = trains->GetPointData()->GetArray("Speed");
  vtkDataArray* heading = trains->GetPointData()->GetArray("Heading");
  std::set<int> directions;
  int standing = 0;
  for (vtkIdType i = 0; i < trains->GetNumberOfPoints(); ++i)
  {
    double p[3];
    trains->GetPoint(i, p);
    const double d = std::hypot(p[0] - station[0], p[1] - station[1]);
    if (d < 100.0)
    {
      std::cout << "train " << i << ": " << d << " m from the station marker, speed "
                << speed->GetTuple1(i) << " m/s, heading " << heading->GetTuple1(i)
                << ", next stop " << next->GetValue(i) << "\n";
      MINIBAY_CHECK(speed->GetTuple1(i) == 0.0);
      MINIBAY_CHECK(next->GetValue(i) != "24TH"); // it has arrived: the next stop is beyond
      directions.insert(static_cast<int>(heading->GetTuple1(i) + 90) % 360 / 180);
      ++standing;
      MINIBAY_CHECK(ctx.TerrainHeight(p[0], p[1], ground));
      MINIBAY_CHECK_NEAR(p[2], ground, 1.0); // on the ground-clamped track
    }
  }
  MINIBAY_CHECK(standing == 2 && directions.size() == 2);

  // The cars are what the picture shows.
  vtkRenderWindow* win = scene.GetRenderWindow();
  scene.GetRenderer()->ResetCameraClippingRange();
  auto with = GrabWindow(win);
  for (const auto& a : transit->GetCarActors())
  {
    a->VisibilityOff();
  }
  auto without = GrabWindow(win);
  for (const auto& a : transit->GetCarActors())
  {
    a->VisibilityOn();
  }
  const int carPixels = CountDifferentPixels(with, without, 30);
  std::cout << "pixels showing cars: " << carPixels << "\n";
  MINIBAY_CHECK(carPixels > 5000);

  win->Render();
  const int retVal = vtkRegressionTestImageThreshold(win, 0.15);
  return !retVal;
}
