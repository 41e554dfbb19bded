// SPDX-License-Identifier: BSD-3-Clause
// vtkMiniBayGTFSReader's MaxSpeed on the tiny feed's first leg (A 08:00:00 ->
// B 08:04:00, about 1 km): a top speed under the leg's cruise puts the train
// where the capped profile puts it (ahead early in the leg, at MaxSpeed),
// it still keeps its timetable, no speed exceeds MaxSpeed, and a top speed
// under the leg's average speed leaves the timetable's motion as it is.
#include "MiniBayGTFSTestFeed.h"

#include <vtkDataArray.h>
#include <vtkMiniBayGTFSReader.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <cmath>

namespace
{
constexpr double Depart = 8 * 3600.0, Arrive = 8 * 3600.0 + 240.0; // the first leg
constexpr double A = 0.1;                                          // Acceleration, m/s^2

/// The train's DistanceAlong and Speed at time t (false if not exactly one train runs).
bool TrainAt(vtkMiniBayGTFSReader* r, double t, double& along, double& speed)
{
  r->SetTime(t);
  r->Update();
  vtkPolyData* trains = vtkPolyData::SafeDownCast(r->GetOutputDataObject(2));
  if (!trains || trains->GetNumberOfPoints() != 1)
  {
    return false;
  }
  along = trains->GetPointData()->GetArray("DistanceAlong")->GetTuple1(0);
  speed = trains->GetPointData()->GetArray("Speed")->GetTuple1(0);
  return true;
}
}

int TestMiniBayGTFSReaderMaxSpeed(int, char*[])
{
  using namespace minibay_test;
  const std::string dir = Temp("gtfs-maxspeed");
  WriteFolder(dir, TinyFeed());
  vtkNew<vtkMiniBayGTFSReader> r;
  r->SetFileName(dir.c_str());
  r->SetServiceDate("2024-03-04");
  r->SetAcceleration(A);
  double u0, u1, s, v;
  MINIBAY_CHECK(TrainAt(r, Depart, u0, v) && TrainAt(r, Arrive, u1, v));
  const double d = u1 - u0, T = Arrive - Depart;
  // The timetable's own cruise over the leg with A (about 5.4 m/s).
  const double cruise = A * (T - std::sqrt(T * T - 4.0 * d / A)) / 2.0;
  MINIBAY_CHECK(cruise > 5.0 && cruise < 6.0 && cruise / A > 30.0);

  // Default: still accelerating 30 s into the leg.
  MINIBAY_CHECK(TrainAt(r, Depart + 30.0, s, v));
  MINIBAY_CHECK_NEAR(s - u0, 0.5 * A * 30.0 * 30.0, 1e-6);
  MINIBAY_CHECK_NEAR(v, A * 30.0, 1e-9);

  // MaxSpeed 4.5: reached sooner with a harder acceleration, then cruised at.
  const double vmax = 4.5;
  r->SetMaxSpeed(vmax);
  MINIBAY_CHECK(r->GetMaxSpeed() == vmax);
  const double a = vmax * vmax / (vmax * T - d), ta = vmax / a;
  MINIBAY_CHECK(ta < 30.0);
  MINIBAY_CHECK(TrainAt(r, Depart + 30.0, s, v));
  MINIBAY_CHECK_NEAR(s - u0, 0.5 * a * ta * ta + vmax * (30.0 - ta), 1e-6);
  MINIBAY_CHECK_NEAR(v, vmax, 1e-9);
  for (double t = Depart; t <= Arrive; t += 7.0)
  {
    MINIBAY_CHECK(TrainAt(r, t, s, v) && v <= vmax + 1e-9);
  }
  MINIBAY_CHECK(TrainAt(r, Arrive, s, v));
  MINIBAY_CHECK_NEAR(s, u1, 1e-6);

  // MaxSpeed under the leg's average speed (d / T, about 4.2 m/s): the timetable wins.
  r->SetMaxSpeed(0.9 * d / T);
  MINIBAY_CHECK(TrainAt(r, Depart + 30.0, s, v));
  MINIBAY_CHECK_NEAR(s - u0, 0.5 * A * 30.0 * 30.0, 1e-6);

  // The range: 0.1..150 m/s.
  r->SetMaxSpeed(0.0);
  MINIBAY_CHECK(r->GetMaxSpeed() == 0.1);
  r->SetMaxSpeed(1e9);
  MINIBAY_CHECK(r->GetMaxSpeed() == 150.0);
  return EXIT_SUCCESS;
}
