// SPDX-License-Identifier: BSD-3-Clause
// frequencies.txt: where the trips of a frequency row start. exact_times=1
// (schedule-based) runs trips at exactly start_time + k * headway_secs for
// every k with that time before end_time (start inclusive, end exclusive);
// a headway that does not divide the window stops at the last start before
// end_time; a row that starts where the previous ends makes no second trip
// at that instant. exact_times=0 or empty (frequency-based: the spec gives no
// times) runs them at the same start_time + k * headway, the headway kept
// and the first trip at start_time. Any other exact_times value is an error
// naming the file, line and column. The reader's train leaves stop A at
// exactly each start and is not running a second before.
#include "MiniBayGTFSSchedule.h"
#include "MiniBayGTFSTestFeed.h"

#include <vtkDataArray.h>
#include <vtkMiniBayGTFSReader.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <cmath>
#include <string>
#include <vector>

namespace
{
constexpr double H = 3600.0, M = 60.0;

/// The starts of the runs of `trip` on 2024-03-04 (a Monday of the tiny feed), sorted.
std::vector<double> StartsOf(const minibay::gtfs::Feed& feed, const char* trip)
{
  minibay::gtfs::Schedule schedule;
  schedule.SetFeed(feed);
  std::string message;
  schedule.Build(
    [](double lon, double lat) { return std::array<double, 3>{ { lon * 1e5, lat * 1e5, 0.0 } }; },
    nullptr, &message);
  minibay::gtfs::Day day;
  minibay::gtfs::ParseDate("2024-03-04", day);
  schedule.SetServiceDate(day, {}, &message);
  std::vector<double> starts;
  for (const auto& run : schedule.Runs())
  {
    if (feed.Trips[run.Trip].Id == trip)
    {
      starts.push_back(run.Start);
    }
  }
  return starts;
}

bool Same(const std::vector<double>& got, const std::vector<double>& expected, const char* what)
{
  bool same = got.size() == expected.size();
  for (size_t i = 0; same && i < got.size(); ++i)
  {
    same = got[i] == expected[i]; // whole seconds: exact
  }
  if (!same)
  {
    std::cerr << what << ": starts";
    for (double t : got)
    {
      std::cerr << " " << t / H << " h";
    }
    std::cerr << " (expected " << expected.size() << ")\n";
  }
  return same;
}

/// Trains of `trip` at reader time t, with the first one's DistanceAlong.
int TrainsOf(vtkMiniBayGTFSReader* r, double t, const char* trip, double& along)
{
  r->SetTime(t);
  r->Update();
  vtkPolyData* trains = vtkPolyData::SafeDownCast(r->GetOutputDataObject(2));
  auto* ids = vtkStringArray::SafeDownCast(trains->GetPointData()->GetAbstractArray("TripId"));
  int n = 0;
  for (vtkIdType i = 0; i < trains->GetNumberOfPoints(); ++i)
  {
    if (ids->GetValue(i) == trip && n++ == 0)
    {
      along = trains->GetPointData()->GetArray("DistanceAlong")->GetTuple1(i);
    }
  }
  return n;
}
}

int TestMiniBayGTFSFrequencies(int, char*[])
{
  using namespace minibay_test;
  Files files = TinyFeed(); // T1: A 08:00:00 -> B 08:04:00 -> C 08:08:00 (8 minutes)
  files["frequencies.txt"] = "trip_id,start_time,end_time,headway_secs,exact_times\n"
                             "T1,06:00:00,07:00:00,600,1\n"  // 06:00 .. 06:50, not 07:00
                             "T1,07:00:00,07:25:00,700,1\n"  // 07:00, 07:11:40, 07:23:20
                             "T2,09:00:00,10:00:00,900,0\n"  // frequency-based
                             "T2,10:00:00,10:30:00,1200,\n"; // empty: frequency-based
  minibay::gtfs::Feed feed;
  std::string message;
  MINIBAY_CHECK(minibay::gtfs::Parse(files, feed, nullptr, &message));
  MINIBAY_CHECK(feed.Frequencies.size() == 4 && feed.Frequencies[0].ExactTimes &&
    !feed.Frequencies[2].ExactTimes && !feed.Frequencies[3].ExactTimes);
  bool ok = true;
  ok &= Same(StartsOf(feed, "T1"),
    { 6 * H, 6 * H + 10 * M, 6 * H + 20 * M, 6 * H + 30 * M, 6 * H + 40 * M, 6 * H + 50 * M, 7 * H,
      7 * H + 700, 7 * H + 1400 },
    "exact_times=1");
  ok &= Same(StartsOf(feed, "T2"),
    { 9 * H, 9 * H + 15 * M, 9 * H + 30 * M, 9 * H + 45 * M, 10 * H, 10 * H + 20 * M },
    "exact_times=0");

  // exact_times is 0, 1 or empty (GTFS's enum): anything else is an error, not "0".
  for (const char* bad : { "2", "yes", "-1", "1.0" })
  {
    Files f = TinyFeed();
    f["frequencies.txt"] = std::string("trip_id,start_time,end_time,headway_secs,exact_times\n"
                                       "T1,06:00:00,07:00:00,600,") +
      bad + "\n";
    minibay::gtfs::Feed g;
    std::string m;
    const bool parsed = minibay::gtfs::Parse(f, g, nullptr, &m);
    const std::string expected = "frequencies.txt:2: column 'exact_times': '" + std::string(bad) +
      "' is not 0 or 1";
    if (parsed || m.find(expected) == std::string::npos)
    {
      std::cerr << "exact_times '" << bad << "': " << (parsed ? "accepted" : m) << "\n";
      ok = false;
    }
  }

  // The reader: the train at A at each start, none a second before; the window's end excluded.
  const std::string dir = Temp("gtfs-frequencies");
  WriteFolder(dir, files);
  vtkNew<vtkMiniBayGTFSReader> r;
  r->SetFileName(dir.c_str());
  r->SetServiceDate("2024-03-04");
  double atA = -1, along = -1;
  MINIBAY_CHECK(TrainsOf(r, 6 * H + 50 * M, "T1", atA) == 1);
  MINIBAY_CHECK(TrainsOf(r, 6 * H + 50 * M - 1, "T1", along) == 0); // 06:40's arrived at 06:48
  MINIBAY_CHECK(TrainsOf(r, 7 * H, "T1", along) == 1 && along == atA); // one 07:00, not two
  MINIBAY_CHECK(TrainsOf(r, 7 * H + 1400, "T1", along) == 1 && along == atA); // 07:23:20
  MINIBAY_CHECK(TrainsOf(r, 7 * H + 35 * M + 1, "T1", along) == 0); // no 07:35:00: end excluded
  MINIBAY_CHECK(TrainsOf(r, 9 * H + 15 * M, "T2", along) == 1 && std::abs(along - atA) < 1e-9);
  MINIBAY_CHECK(ok);
  return EXIT_SUCCESS;
}
