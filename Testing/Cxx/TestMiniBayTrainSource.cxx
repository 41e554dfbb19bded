// SPDX-License-Identifier: BSD-3-Clause
// Trains at known times: stopped at a station, mid-way (the speed profile is
// symmetric), dwelling, running in reverse, following a curve car by car, on
// an explicit timetable (within MaxSpeed), and ground clamped.
#include "MiniBayTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkMath.h"
#include "vtkMiniBayFrame.h"
#include "vtkMiniBayTrainSource.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>

namespace
{
constexpr double R = 300.0; // curve radius, m
const double kPi = 3.14159265358979323846;

/// Scene (x, y) -> lon/lat, so the test track is exact in scene meters.
void LonLat(double x, double y, double& lon, double& lat)
{
  vtkNew<vtkMiniBayFrame> frame;
  const double xyz[3] = { x, y, 0 };
  double lla[3];
  frame->SceneToGeographic(xyz, lla);
  lon = lla[0];
  lat = lla[1];
}

void AddPoint(vtkMiniBayTrainSource* src, double x, double y)
{
  double lon, lat;
  LonLat(x, y, lon, lat);
  src->AddRoutePoint(lon, lat, 0.0);
}

void AddStation(vtkMiniBayTrainSource* src, const char* name, double x, double y)
{
  double lon, lat;
  LonLat(x, y, lon, lat);
  src->AddStation(name, lon, lat);
}

/// East 2000 m, a left quarter circle of radius R, north 2000 m.
void BuildTrack(vtkMiniBayTrainSource* src)
{
  AddPoint(src, 0, 0);
  AddPoint(src, 2000, 0);
  for (int i = 1; i <= 90; ++i)
  {
    const double phi = vtkMath::RadiansFromDegrees(static_cast<double>(i));
    AddPoint(src, 2000 + R * std::sin(phi), R - R * std::cos(phi));
  }
  AddPoint(src, 2000 + R, R + 2000);
}

/// Mean position and heading of one train's cars.
void TrainMiddle(vtkPolyData* out, int train, double mid[3], double* heading = nullptr)
{
  vtkDataArray* ids = out->GetPointData()->GetArray("TrainId");
  vtkDataArray* h = out->GetPointData()->GetArray("Heading");
  int n = 0;
  mid[0] = mid[1] = mid[2] = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    if (static_cast<int>(ids->GetTuple1(i)) == train)
    {
      double p[3];
      out->GetPoint(i, p);
      for (int c = 0; c < 3; ++c)
      {
        mid[c] += p[c];
      }
      if (heading && n == 0)
      {
        *heading = h->GetTuple1(i);
      }
      ++n;
    }
  }
  for (int c = 0; c < 3; ++c)
  {
    mid[c] /= n > 0 ? n : 1;
  }
}
}

int TestMiniBayTrainSource(int, char*[])
{
  vtkNew<vtkMiniBayTrainSource> src;
  src->SetAltitudeMode(vtkMiniBayTrainSource::ABSOLUTE);
  BuildTrack(src);
  const double arcMid = 2000.0 + kPi * R / 4.0;
  AddStation(src, "West", 100, 0);
  AddStation(src, "Curve", 2000 + R * std::sin(kPi / 4), R - R * std::cos(kPi / 4));
  AddStation(src, "North", 2000 + R, R + 1900);
  src->SetMaxSpeed(20.0);
  src->SetAcceleration(1.0);
  src->SetDwellTime(30.0);
  src->SetNumberOfCars(8);
  const int east = src->AddTrain(100.0, +1);
  const int south = src->AddTrain(0.0, -1);

  src->SetTime(80.0);
  src->Update();
  vtkPolyData* out = src->GetOutput();
  MINIBAY_CHECK(out->GetNumberOfPoints() == 16);
  double frameOrigin[3];
  MINIBAY_CHECK(vtkMiniBayFrame::ReadFieldData(out, frameOrigin));
  MINIBAY_CHECK_NEAR(src->GetRouteLength(), 4000.0 + kPi * R / 2.0, 0.1); // 1-degree chords
  MINIBAY_CHECK_NEAR(src->GetStationArcLength(0), 100.0, 1e-6);
  MINIBAY_CHECK_NEAR(src->GetStationArcLength(1), arcMid, 0.1);

  // Before departure the eastbound train waits centered on West, facing east.
  double mid[3], heading = 0;
  TrainMiddle(out, east, mid, &heading);
  MINIBAY_CHECK_NEAR(mid[0], 100.0, 1e-6);
  MINIBAY_CHECK_NEAR(mid[1], 0.0, 1e-6);
  MINIBAY_CHECK_NEAR(heading, 90.0, 1e-6);

  // The leg West -> Curve: run time from the profile; half-way at half time.
  const double d = src->GetStationArcLength(1) - 100.0;
  const double T = d / 20.0 + 20.0 / 1.0;
  double arrive, depart;
  MINIBAY_CHECK(src->GetStopTimes(east, 1, arrive, depart));
  MINIBAY_CHECK_NEAR(arrive, 100.0 + T, 1e-9);
  MINIBAY_CHECK_NEAR(depart, 130.0 + T, 1e-9);
  src->SetTime(100.0 + T / 2.0);
  src->Update();
  TrainMiddle(out, east, mid);
  MINIBAY_CHECK_NEAR(mid[0], 100.0 + d / 2.0, 1e-6);
  vtkDataArray* speed = out->GetPointData()->GetArray("Speed");
  MINIBAY_CHECK_NEAR(speed->GetTuple1(0), 20.0, 1e-9);

  // Dwelling at Curve: every car on the arc, pointing along its tangent.
  src->SetTime(arrive + 15.0);
  src->Update();
  vtkDataArray* ids = out->GetPointData()->GetArray("TrainId");
  vtkDataArray* headings = out->GetPointData()->GetArray("Heading");
  speed = out->GetPointData()->GetArray("Speed");
  int onArc = 0;
  double first = -1, last = -1;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    if (static_cast<int>(ids->GetTuple1(i)) != east)
    {
      continue;
    }
    MINIBAY_CHECK_NEAR(speed->GetTuple1(i), 0.0, 1e-12);
    double p[3];
    out->GetPoint(i, p);
    const double r = std::hypot(p[0] - 2000.0, p[1] - R);
    // Between its bogies a car is a chord: its middle is the sagitta (< 0.1 m) inside the arc.
    MINIBAY_CHECK(r < R + 0.05 && r > R - 0.2);
    const double phi = vtkMath::DegreesFromRadians(std::atan2(p[0] - 2000.0, R - p[1]));
    MINIBAY_CHECK_NEAR(headings->GetTuple1(i), 90.0 - phi, 0.3);
    first = first < 0 ? headings->GetTuple1(i) : first;
    last = headings->GetTuple1(i);
    ++onArc;
  }
  MINIBAY_CHECK(onArc == 8);
  MINIBAY_CHECK(first < last - 20.0); // the head car has turned further north than the tail

  // Southbound: starts at North facing south; at its first arrival it is at Curve.
  src->SetTime(-5.0);
  src->Update();
  TrainMiddle(out, south, mid, &heading);
  MINIBAY_CHECK_NEAR(mid[0], 2000.0 + R, 1e-6);
  MINIBAY_CHECK_NEAR(mid[1], R + 1900.0, 1e-6);
  MINIBAY_CHECK_NEAR(heading, 180.0, 1e-6);

  // An explicit timetable.
  src->RemoveAllTrains();
  const int timed = src->AddTrain(0.0, +1);
  src->AddTrainStop(timed, 0.0, 10.0);
  src->AddTrainStop(timed, 200.0, 260.0);
  src->AddTrainStop(timed, 500.0, 500.0);
  src->SetTime(230.0);
  src->Update();
  TrainMiddle(out, timed, mid);
  const double c[2] = { 2000 + R * std::sin(kPi / 4), R - R * std::cos(kPi / 4) };
  MINIBAY_CHECK(std::hypot(mid[0] - c[0], mid[1] - c[1]) < 5.0); // centered on Curve (on the arc)
  src->SetTime(105.0); // moving
  src->Update();
  TrainMiddle(out, timed, mid);
  MINIBAY_CHECK(mid[0] > 150.0 && mid[0] < 2000.0);
  // A top speed under the leg's cruise (about 12 m/s) and over its average
  // (11.2 m/s): cruised at, the timetable kept.
  MINIBAY_CHECK(out->GetPointData()->GetArray("Speed")->GetTuple1(0) > 11.9);
  src->SetMaxSpeed(11.5);
  src->Update();
  MINIBAY_CHECK_NEAR(out->GetPointData()->GetArray("Speed")->GetTuple1(0), 11.5, 1e-9);
  src->SetTime(230.0);
  src->Update();
  TrainMiddle(out, timed, mid);
  MINIBAY_CHECK(std::hypot(mid[0] - c[0], mid[1] - c[1]) < 5.0);
  src->SetMaxSpeed(20.0);
  // Outside its service, a train is not shown.
  src->SetTime(1000.0);
  src->Update();
  MINIBAY_CHECK(out->GetNumberOfPoints() == 0);
  const int executions = src->GetExecutionCount();
  src->SetTime(1000.0);
  src->Update();
  MINIBAY_CHECK(src->GetExecutionCount() == executions);

  // Ground clamped on a synthetic terrain: cars ride on it.
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-500, -500, 0);
  plane->SetPoint1(3000, -500, 0);
  plane->SetPoint2(-500, 3000, 0);
  plane->SetResolution(175, 175);
  plane->Update();
  vtkNew<vtkPolyData> terrain;
  terrain->DeepCopy(plane->GetOutput());
  auto f = [](double x, double y) { return 20.0 + 0.01 * x + 5.0 * std::sin(y / 300.0); };
  for (vtkIdType i = 0; i < terrain->GetNumberOfPoints(); ++i)
  {
    double p[3];
    terrain->GetPoint(i, p);
    p[2] = f(p[0], p[1]);
    terrain->GetPoints()->SetPoint(i, p);
  }
  vtkNew<vtkMiniBayFrame> frame;
  frame->StampFieldData(terrain);
  src->SetInputData(terrain);
  src->SetAltitudeMode(vtkMiniBayTrainSource::RELATIVE_TO_TERRAIN);
  src->SetTime(300.0);
  src->Update();
  MINIBAY_CHECK(out->GetNumberOfPoints() == 8);
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double p[3];
    out->GetPoint(i, p);
    MINIBAY_CHECK_NEAR(p[2], f(p[0], p[1]), 0.5);
  }
  return EXIT_SUCCESS;
}
