// SPDX-License-Identifier: BSD-3-Clause
// The GTFS core on a synthetic feed: RFC 4180 CSV (quotes, CRLF, BOM, any
// column order), the service calendar, trips past midnight, frequencies,
// and the motion rules (stand at stops, move between them, never backwards).
#include "MiniBayGTFSFeed.h"
#include "MiniBayGTFSSchedule.h"
#include "MiniBayGTFSTestFeed.h"

#include <cmath>

namespace gtfs = minibay::gtfs;

namespace
{
gtfs::Schedule::Projection Flat()
{
  // Equirectangular meters around (-122.45, 37.75): enough for a 2 km line.
  return [](double lon, double lat) {
    const double k = 6371008.8 * M_PI / 180.0;
    return std::array<double, 3>{ { (lon + 122.45) * k * std::cos(37.75 * M_PI / 180.0),
      (lat - 37.75) * k, 0.0 } };
  };
}

int Count(const gtfs::Schedule& s, double t)
{
  std::vector<gtfs::Schedule::Train> trains;
  s.Running(t, trains);
  return static_cast<int>(trains.size());
}
}

int TestMiniBayGTFSFeed(int, char*[])
{
  using namespace minibay_test;
  // Times and dates.
  double t;
  MINIBAY_CHECK(gtfs::ParseTime("08:04:30", t) && t == 8 * 3600 + 4 * 60 + 30);
  MINIBAY_CHECK(gtfs::ParseTime("7:05:00", t) && t == 7 * 3600 + 300);
  MINIBAY_CHECK(gtfs::ParseTime("25:10:00", t) && t == 25 * 3600 + 600);
  MINIBAY_CHECK(!gtfs::ParseTime("25:61:00", t));
  MINIBAY_CHECK(!gtfs::ParseTime("08:00", t));
  MINIBAY_CHECK(!gtfs::ParseTime("08:0a:00", t));
  gtfs::Day d;
  MINIBAY_CHECK(gtfs::ParseDate("20240229", d) && gtfs::FormatDate(d) == "2024-02-29");
  MINIBAY_CHECK(gtfs::ParseDate("2024-07-04", d) && gtfs::Weekday(d) == 3); // Thursday
  MINIBAY_CHECK(!gtfs::ParseDate("20230229", d));
  MINIBAY_CHECK(!gtfs::ParseDate("2024-13-01", d));

  // CSV: BOM, CRLF, columns reordered, an unknown column, quoted names with commas and quotes.
  Files files = TinyFeed();
  files["stops.txt"] = "\xEF\xBB\xBFstop_lon,extra,stop_id,stop_name,stop_lat\r\n"
                       "-122.45,x,A,\"Alpha, \"\"the first\"\"\",37.75\r\n"
                       "-122.438636,,B,\"Be\nta\",37.75\r\n"
                       "-122.427272,,C,Gamma,37.75\r\n";
  gtfs::Feed feed;
  std::vector<std::string> warnings;
  std::string message;
  if (!gtfs::Parse(files, feed, &warnings, &message))
  {
    std::cerr << message << "\n";
    return EXIT_FAILURE;
  }
  MINIBAY_CHECK(feed.Stops.size() == 3);
  MINIBAY_CHECK(feed.Stops[0].Name == "Alpha, \"the first\"");
  MINIBAY_CHECK(feed.Stops[1].Name == "Be\nta");
  MINIBAY_CHECK_NEAR(feed.Stops[1].Lon, -122.438636, 1e-9);
  MINIBAY_CHECK(feed.Routes[0].HasColor && feed.Routes[0].Color[0] == 1.0 && feed.Routes[0].Color[1] == 0.0);
  MINIBAY_CHECK(feed.TimeZone() == "America/Los_Angeles");
  MINIBAY_CHECK(warnings.empty());

  // The same feed from a folder and from a zip.
  for (int z = 0; z < 2; ++z)
  {
    const std::string path = Temp(z ? "gtfs_tiny.zip" : "gtfs_tiny");
    if (z)
    {
      MINIBAY_CHECK(WriteZip(path, TinyFeed()));
    }
    else
    {
      WriteFolder(path, TinyFeed());
    }
    gtfs::Feed f2;
    if (!gtfs::Load(path, f2, nullptr, &message))
    {
      std::cerr << message << "\n";
      return EXIT_FAILURE;
    }
    MINIBAY_CHECK(f2.Trips.size() == 2 && f2.Shapes.size() == 1 && f2.Shapes[0].Points.size() == 3);
  }

  // The calendar: weekdays, a removed holiday, an added Saturday.
  gtfs::Schedule s;
  s.SetFeed(feed);
  MINIBAY_CHECK(s.Build(Flat(), &warnings, &message));
  const double t0 = 8 * 3600.0;
  auto date = [](const char* text) {
    gtfs::Day v = 0;
    gtfs::ParseDate(text, v);
    return v;
  };
  MINIBAY_CHECK(s.SetServiceDate(date("2024-07-03"), {}, &message)); // Wednesday
  MINIBAY_CHECK(Count(s, t0 + 60) == 1);
  MINIBAY_CHECK(Count(s, t0 - 1) == 0);
  MINIBAY_CHECK(Count(s, t0 + 8 * 60 + 1) == 0);
  // The day starts at midnight with the 2nd's late trip (00:06), ends with the 3rd's.
  MINIBAY_CHECK(s.StartTime() == 0.0 && s.EndTime() == 24 * 3600 + 6 * 60);
  MINIBAY_CHECK(Count(s, 3 * 60) == 1);
  MINIBAY_CHECK(s.SetServiceDate(date("2024-07-04"), {}, &message)); // removed
  MINIBAY_CHECK(Count(s, t0 + 60) == 0);
  // After midnight of the 4th, the 3rd's late trip still runs (24:02 = 00:02).
  MINIBAY_CHECK(Count(s, 2 * 60) == 1);
  MINIBAY_CHECK(s.SetServiceDate(date("2024-07-06"), {}, &message)); // added Saturday
  MINIBAY_CHECK(Count(s, t0 + 60) == 1);
  MINIBAY_CHECK(s.SetServiceDate(date("2024-07-07"), {}, &message)); // Sunday
  MINIBAY_CHECK(Count(s, t0 + 60) == 0);
  MINIBAY_CHECK(Count(s, 2 * 60) == 1); // Saturday's late trip
  MINIBAY_CHECK(s.SetServiceDate(date("2024-07-08"), {}, &message)); // Monday
  MINIBAY_CHECK(Count(s, 2 * 60) == 0);                              // Sunday had none
  MINIBAY_CHECK(!s.SetServiceDate(date("2025-01-02"), {}, &message));
  MINIBAY_CHECK(message.find("outside the feed's service (2024-01-01 to 2024-12-31)") != std::string::npos);

  // Motion: stands at stops, strictly between them halfway, never backwards.
  MINIBAY_CHECK(s.SetServiceDate(date("2024-07-03"), {}, &message));
  const int trip = feed.TripIndex.at("T1");
  const auto& u = s.PatternOf(trip).U;
  MINIBAY_CHECK(u.size() == 3);
  MINIBAY_CHECK_NEAR(u[1] - u[0], 1000.0, 5.0);
  double v;
  MINIBAY_CHECK_NEAR(s.PositionAt(trip, t0, &v), u[0], 1e-6);
  MINIBAY_CHECK_NEAR(s.PositionAt(trip, t0 + 4 * 60 + 10, &v), u[1], 1e-6); // dwelling
  MINIBAY_CHECK(v == 0.0);
  MINIBAY_CHECK_NEAR(s.PositionAt(trip, t0 + 4 * 60 + 30, &v), u[1], 1e-6); // departure
  const double mid = s.PositionAt(trip, t0 + 120, &v);
  MINIBAY_CHECK(mid > u[0] && mid < u[1] && v > 0);
  double prev = -1, prevV = 0;
  for (double tt = t0; tt <= t0 + 8 * 60; tt += 1.0)
  {
    const double p = s.PositionAt(trip, tt, &v);
    MINIBAY_CHECK(p >= prev);
    MINIBAY_CHECK(std::abs(v - prevV) <= 1.0 + 1e-9); // 1 m/s^2: no jumps in speed
    prev = p;
    prevV = v;
  }

  // Frequencies: T1 every 3 minutes from 06:00 to 07:00 (20 runs) replaces its own run.
  files = TinyFeed();
  files["frequencies.txt"] = "trip_id,start_time,end_time,headway_secs,exact_times\nT1,06:00:00,07:00:00,180,1\n";
  MINIBAY_CHECK(gtfs::Parse(files, feed, nullptr, &message));
  gtfs::Schedule fs;
  fs.SetFeed(feed);
  MINIBAY_CHECK(fs.Build(Flat(), nullptr, &message));
  MINIBAY_CHECK(fs.SetServiceDate(date("2024-07-03"), {}, &message));
  MINIBAY_CHECK(fs.Runs().size() == 20 + 2); // and T2 of this day and of the day before
  MINIBAY_CHECK(Count(fs, 6 * 3600 + 7 * 60) == 3);  // the 06:00, 06:03 and 06:06 runs
  MINIBAY_CHECK(Count(fs, 7 * 3600 + 5 * 60 + 1) == 0); // the last (06:57) arrived at 07:05
  MINIBAY_CHECK(Count(fs, t0 + 60) == 0);            // the template's own 08:00 does not run
  return EXIT_SUCCESS;
}
