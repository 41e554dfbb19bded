// SPDX-License-Identifier: BSD-3-Clause
// GTFS times count from "noon minus 12 h" of the service date in the agency's
// zone: 23:00 of the evening before on the day clocks spring forward
// (2019-03-10 in America/Los_Angeles), 01:00 on the day they fall back
// (2019-11-03). A feed that runs every day a 10-minute trip at 08:00:00 and
// two that pass midnight (24:30:00 and 25:30:00) must put each train where
// its timetable does at the wall-clock instant, on those days as on a normal
// day (2019-06-12): 5 minutes after its departure the train is exactly where
// it is 5 minutes after its departure on the normal day, and an hour off it
// is not running at all. The reader's time is the scene clock's (seconds
// elapsed since local midnight of the service date, as the sun's
// `fromTime` counts them) or, with TimeReference SERVICE_DAY, GTFS's own
// seconds since noon minus 12 h; the schedule's runs of the previous date
// start where its day really began (the Saturday before fall-back lasts 25
// hours, the one before spring-forward 23).
#include "MiniBayGTFSSchedule.h"
#include "MiniBayGTFSTestFeed.h"

#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkMiniBayGTFSReader.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <cmath>
#include <string>

namespace
{
constexpr double H = 3600.0, M = 60.0;

/// Every day of 2019: a trip at 08:00 and two past midnight, each 10 minutes from A to B (2 km).
minibay_test::Files DailyFeed()
{
  minibay_test::Files f;
  f["agency.txt"] = "agency_id,agency_name,agency_url,agency_timezone\n"
                    "T,Clock Transit,http://example.org,America/Los_Angeles\n";
  f["routes.txt"] = "route_id,route_short_name,route_type,route_color\nR1,Red,1,ff0000\n";
  f["stops.txt"] = "stop_id,stop_name,stop_lat,stop_lon\nA,Alpha,37.75,-122.45\nB,Beta,37.75,-122.427272\n";
  f["calendar.txt"] =
    "service_id,monday,tuesday,wednesday,thursday,friday,saturday,sunday,start_date,end_date\n"
    "ALL,1,1,1,1,1,1,1,20190101,20191231\n";
  f["shapes.txt"] = "shape_id,shape_pt_lat,shape_pt_lon,shape_pt_sequence\n"
                    "S1,37.75,-122.451,0\nS1,37.75,-122.426,1\n";
  f["trips.txt"] = "route_id,service_id,trip_id,shape_id\nR1,ALL,D0800,S1\nR1,ALL,N2430,S1\n"
                   "R1,ALL,N2530,S1\n";
  f["stop_times.txt"] = "trip_id,arrival_time,departure_time,stop_id,stop_sequence\n"
                        "D0800,08:00:00,08:00:00,A,1\nD0800,08:10:00,08:10:00,B,2\n"
                        "N2430,24:30:00,24:30:00,A,1\nN2430,24:40:00,24:40:00,B,2\n"
                        "N2530,25:30:00,25:30:00,A,1\nN2530,25:40:00,25:40:00,B,2\n";
  return f;
}

/// The one train running at reader time t: its trip and DistanceAlong (empty trip if not one).
std::string TrainAt(vtkMiniBayGTFSReader* r, double t, double& along)
{
  r->SetTime(t);
  r->Update();
  vtkPolyData* trains = vtkPolyData::SafeDownCast(r->GetOutputDataObject(2));
  if (!trains || trains->GetNumberOfPoints() != 1)
  {
    std::cerr << "  " << (trains ? trains->GetNumberOfPoints() : -1) << " trains at " << t / H
              << " h\n";
    return std::string();
  }
  along = trains->GetPointData()->GetArray("DistanceAlong")->GetTuple1(0);
  return vtkStringArray::SafeDownCast(trains->GetPointData()->GetAbstractArray("TripId"))
    ->GetValue(0);
}

/// Whether the train of `trip` runs at reader time t, 5 minutes into its leg (at `mid`, within 1 mm).
bool MidLegAt(vtkMiniBayGTFSReader* r, const char* date, double t, const char* trip, double mid)
{
  r->SetServiceDate(date);
  double along = -1;
  const std::string got = TrainAt(r, t, along);
  if (got != trip || std::abs(along - mid) > 1e-3)
  {
    std::cerr << date << " at " << t / H << " h: expected " << trip << " at " << mid << " m, got '"
              << got << "' at " << along << " m\n";
    return false;
  }
  return true;
}
}

int TestMiniBayGTFSDaylightSaving(int, char*[])
{
  using namespace minibay_test;
  const std::string dir = Temp("gtfs-dst");
  WriteFolder(dir, DailyFeed());
  vtkNew<vtkMiniBayGTFSReader> r;
  r->SetFileName(dir.c_str());

  // The normal day: 08:05 PDT, the train 5 minutes out of A (half way: the profile is symmetric).
  r->SetServiceDate("2019-06-12");
  double mid = -1;
  MINIBAY_CHECK(TrainAt(r, 8 * H + 5 * M, mid) == "D0800");
  MINIBAY_CHECK(mid > 900 && mid < 1100);
  bool ok = true; // every case is checked (and reported) before the test fails
  ok &= (MidLegAt(r, "2019-06-12", 0 * H + 35 * M, "N2430", mid));
  ok &= (MidLegAt(r, "2019-06-12", 1 * H + 35 * M, "N2530", mid));

  // Spring forward, Sunday 2019-03-10: midnight is 08:00 UTC (PST), 08:05 PDT is 15:05 UTC:
  // 7 h 05 elapsed. Saturday's 24:30 runs at 00:30 PST (08:30 UTC, Saturday began at 08:00 UTC
  // on the 9th); Sunday's own 24:30 at 00:30 PDT on the 11th (07:30 UTC, 23 h 30 after midnight).
  ok &= (MidLegAt(r, "2019-03-10", 7 * H + 5 * M, "D0800", mid));
  ok &= (MidLegAt(r, "2019-03-10", 0 * H + 35 * M, "N2430", mid));
  ok &= (MidLegAt(r, "2019-03-10", 1 * H + 35 * M, "N2530", mid));
  ok &= (MidLegAt(r, "2019-03-10", 23 * H + 35 * M, "N2430", mid));

  // Fall back: Saturday 2019-11-02 starts at midnight PDT (07:00 UTC); its 25:30 runs at 08:30 UTC
  // on the 3rd, 01:30 PDT, the first of the two 01:30s: 25 h 30 after Saturday's midnight.
  ok &= (MidLegAt(r, "2019-11-02", 8 * H + 5 * M, "D0800", mid));
  ok &= (MidLegAt(r, "2019-11-02", 24 * H + 35 * M, "N2430", mid));
  ok &= (MidLegAt(r, "2019-11-02", 25 * H + 35 * M, "N2530", mid));
  // Sunday 2019-11-03: midnight PDT is 07:00 UTC, 08:05 PST is 16:05 UTC: 9 h 05 elapsed; the
  // Saturday trips at 07:30 and 08:30 UTC.
  ok &= (MidLegAt(r, "2019-11-03", 9 * H + 5 * M, "D0800", mid));
  ok &= (MidLegAt(r, "2019-11-03", 0 * H + 35 * M, "N2430", mid));
  ok &= (MidLegAt(r, "2019-11-03", 1 * H + 35 * M, "N2530", mid));

  // The reader's advertised range starts at Saturday's 24:30 trip: 00:30 PDT on Sunday.
  r->SetServiceDate("2019-11-03");
  r->UpdateInformation();
  ok &= std::abs(r->GetTimeRange()[0] - 0.5 * H) < 1e-9;

  // TimeReference SERVICE_DAY: GTFS's own seconds since noon minus 12 h of the date.
  r->SetTimeReferenceToServiceDay();
  ok &= MidLegAt(r, "2019-03-10", 8 * H + 5 * M, "D0800", mid);
  ok &= MidLegAt(r, "2019-03-10", 1 * H + 35 * M, "N2430", mid); // 08:30 UTC, 1 h 30 after 23:00 PST
  ok &= MidLegAt(r, "2019-11-03", 8 * H + 5 * M, "D0800", mid);
  ok &= MidLegAt(r, "2019-11-03", 0 * H + 35 * M, "N2530", mid); // 08:30 UTC, 0 h 30 after 01:00 PDT
  ok &= MidLegAt(r, "2019-11-03", -0.5 * H + 5 * M, "N2430", mid);
  ok &= MidLegAt(r, "2019-06-12", 8 * H + 5 * M, "D0800", mid);
  r->SetTimeReferenceToLocalMidnight();

  // The zone counted in: London's clocks do not change on 2019-03-10, so its day starts at midnight.
  r->SetServiceTimeZone("Europe/London");
  ok &= MidLegAt(r, "2019-03-10", 8 * H + 5 * M, "D0800", mid);
  r->SetServiceTimeZone("Mars/Olympus");
  r->SetServiceDate("2019-06-12");
  ok &= r->GetExecutive()->Update() == 0; // an unknown zone fails the request, naming it
  r->SetServiceTimeZone(nullptr);

  // The schedule on GTFS's own axis (seconds since noon minus 12 h of the date): Saturday
  // 2019-11-02 lasted 25 h, so its 25:30 trip leaves 0 h 30 into Sunday's service day.
  minibay::gtfs::Feed feed;
  std::string message;
  MINIBAY_CHECK(minibay::gtfs::Load(dir, feed, nullptr, &message));
  minibay::gtfs::Schedule schedule;
  schedule.SetFeed(feed);
  MINIBAY_CHECK(schedule.Build(
    [](double lon, double lat) { return std::array<double, 3>{ { lon * 1e5, lat * 1e5, 0.0 } }; },
    nullptr, &message));
  auto startOf = [&](const char* date, const char* trip, double after) {
    minibay::gtfs::Day day;
    minibay::gtfs::ParseDate(date, day);
    schedule.SetServiceDate(day, {}, &message);
    for (const auto& run : schedule.Runs())
    {
      if (feed.Trips[run.Trip].Id == trip && run.Start >= after)
      {
        return run.Start;
      }
    }
    return -1e9;
  };
  auto near = [](double a, double b, const char* what) {
    if (std::abs(a - b) > 1e-9)
    {
      std::cerr << what << ": run starts at " << a / H << " h, expected " << b / H << " h\n";
      return false;
    }
    return true;
  };
  ok &= near(startOf("2019-11-03", "N2530", -2 * H), 0.5 * H, "2019-11-03 N2530");
  ok &= near(startOf("2019-11-03", "N2430", -2 * H), -0.5 * H, "2019-11-03 N2430");
  ok &= near(startOf("2019-03-10", "N2430", -2 * H), 1.5 * H, "2019-03-10 N2430");
  ok &= near(startOf("2019-06-12", "N2430", -2 * H), 0.5 * H, "2019-06-12 N2430");
  MINIBAY_CHECK(ok);
  return EXIT_SUCCESS;
}
