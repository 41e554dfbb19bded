// SPDX-License-Identifier: BSD-3-Clause
// The sun at a date, time and place (vtkMiniBaySun, NOAA's algorithm)
// against published reference values, within 0.1 degree:
// - NREL's Solar Position Algorithm report (Reda & Andreas, NREL/TP-560-34302,
//   2003/2008), its worked example: Golden, Colorado (39.742476 N,
//   105.1786 W) on 2003-10-17 12:30:30 MST (UTC-7): topocentric zenith
//   50.11162 deg (elevation 39.88838), azimuth 194.34024 deg.
// - San Francisco (City Hall, 37.7793 N, 122.4193 W): PyEphem 4.1.4
//   (XEphem's libastro, VSOP87; refraction at 1010 hPa, 10 C), values
//   printed by scripts/solar-reference.py.
// Then the scene's sun.fromTime: the light follows the scene's clock.
#include "MiniBayScene.h"
#include "MiniBayTestUtilities.h"
#include "vtkMiniBaySun.h"

#include <vtkNew.h>

#include <cmath>
#include <fstream>

int TestMiniBaySolarPosition(int, char*[])
{
  using namespace minibay_test;
  struct Case
  {
    const char* What;
    int Y, M, D;
    double Utc, Lon, Lat, Azimuth, Elevation;
  };
  const Case cases[] = {
    { "NREL SPA example, Golden CO", 2003, 10, 17, 19 * 3600 + 30 * 60 + 30, -105.1786, 39.742476,
      194.34024, 90.0 - 50.11162 },
    { "SF 2019-06-12 08:00 PDT", 2019, 6, 12, 15 * 3600.0, -122.4193, 37.7793, 78.181, 23.591 },
    { "SF 2018-12-21 12:00 PST", 2018, 12, 21, 20 * 3600.0, -122.4193, 37.7793, 177.934, 28.784 },
    { "SF 2019-03-20 17:30 PDT", 2019, 3, 21, 0.5 * 3600, -122.4193, 37.7793, 252.858, 20.923 },
    { "SF 2018-11-21 07:15 PST", 2018, 11, 21, 15.25 * 3600, -122.4193, 37.7793, 117.786, 2.712 },
  };
  for (const auto& c : cases)
  {
    double az, el;
    vtkMiniBaySun::ComputeSolarPosition(c.Y, c.M, c.D, c.Utc, c.Lon, c.Lat, az, el);
    std::cout << c.What << ": azimuth " << az << " (reference " << c.Azimuth << "), elevation "
              << el << " (reference " << c.Elevation << ")\n";
    MINIBAY_CHECK_NEAR(az, c.Azimuth, 0.1);
    MINIBAY_CHECK_NEAR(el, c.Elevation, 0.1);
  }
  vtkNew<vtkMiniBaySun> sun;
  sun->SetDateTime(2019, 6, 12, 15 * 3600.0, -122.4193, 37.7793);
  MINIBAY_CHECK_NEAR(sun->GetAzimuth(), 78.181, 0.1);
  MINIBAY_CHECK_NEAR(sun->GetElevation(), 23.591, 0.1);

  // The scene: clock times in time.timeZone, the sun over the origin.
  const std::string file = Temp("solar_scene.json");
  std::ofstream(file) << R"({
  "origin": {"lon": -122.4193, "lat": 37.7793, "alt": 0},
  "sun": {"fromTime": true},
  "time": {"start": "08:00:00", "end": "17:30:00", "date": "2019-06-12",
           "timeZone": "America/Los_Angeles"}
})";
  minibay::Scene scene;
  scene.Load(file);
  MINIBAY_CHECK(scene.TimeStart == 8 * 3600.0 && scene.TimeEnd == 17.5 * 3600);
  scene.Build(16, 16, "");
  auto check = [&](double az, double el) {
    const double* d = scene.GetContext().SunDirection;
    const double gotEl = std::asin(d[2]) * 180 / M_PI;
    double gotAz = std::atan2(d[0], d[1]) * 180 / M_PI;
    gotAz += gotAz < 0 ? 360 : 0;
    std::cout << "scene sun: azimuth " << gotAz << ", elevation " << gotEl << "\n";
    return std::abs(gotAz - az) < 0.1 && std::abs(gotEl - el) < 0.1;
  };
  MINIBAY_CHECK(check(78.181, 23.591)); // 08:00 PDT = 15:00 UTC
  double az, el;
  vtkMiniBaySun::ComputeSolarPosition(2019, 6, 13, 0.5 * 3600, -122.4193, 37.7793, az, el);
  scene.SetTime(17.5 * 3600); // 17:30 PDT = 00:30 UTC the next day
  MINIBAY_CHECK(check(az, el));
  MINIBAY_CHECK(el > 10 && az > 270); // evening sun in the west-northwest
  return EXIT_SUCCESS;
}
