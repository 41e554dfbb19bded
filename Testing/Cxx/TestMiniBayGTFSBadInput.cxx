// SPDX-License-Identifier: BSD-3-Clause
// Bad GTFS input: each case is one clear line naming the file, line and
// column (or a warning where the rest of the feed can still be drawn), never
// a crash. The core on in-memory feeds, then the reader on files.
#include "MiniBayGTFSFeed.h"
#include "MiniBayGTFSTestFeed.h"
#include "vtkMiniBayGTFSReader.h"

#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <functional>
#include <random>

namespace gtfs = minibay::gtfs;
using minibay_test::Files;

namespace
{
struct ErrorCatcher : vtkCommand
{
  static ErrorCatcher* New() { return new ErrorCatcher; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    this->Messages.push_back(static_cast<const char*>(data));
  }
  std::vector<std::string> Messages;
};

void Replace(std::string& s, const std::string& from, const std::string& to)
{
  const auto at = s.find(from);
  if (at != std::string::npos)
  {
    s.replace(at, from.size(), to);
  }
}

bool Contains(const std::string& s, const std::string& part)
{
  return s.find(part) != std::string::npos;
}
}

int TestMiniBayGTFSBadInput(int, char*[])
{
  using namespace minibay_test;
  struct Case
  {
    const char* Name;
    std::function<void(Files&)> Break;
    const char* Expect; ///< substring of the error (or of a warning when Warn)
    bool Warn;
  };
  const std::vector<Case> cases = {
    { "missing stops.txt", [](Files& f) { f.erase("stops.txt"); },
      "stops.txt: required file missing from the feed", false },
    { "no calendar", [](Files& f) { f.erase("calendar.txt"); f.erase("calendar_dates.txt"); },
      "calendar.txt: required file missing", false },
    { "empty feed", [](Files& f) { f.clear(); }, "empty feed: no GTFS .txt files", false },
    { "empty routes", [](Files& f) { f["routes.txt"] = ""; }, "routes.txt:1: empty file", false },
    { "no trips", [](Files& f) { f["trips.txt"] = "route_id,service_id,trip_id\n"; },
      "trips.txt:2: no records", false },
    { "malformed time", [](Files& f) { Replace(f["stop_times.txt"], "08:04:00", "25:61:00"); },
      "stop_times.txt:3: column 'arrival_time': malformed time '25:61:00'", false },
    { "out of order",
      [](Files& f) { Replace(f["stop_times.txt"], "T1,08:08:00,08:08:00", "T1,08:03:00,08:03:00"); },
      "stop_times.txt:4: column 'arrival_time': stop times out of order in trip 'T1'", false },
    { "departs before arriving",
      [](Files& f) { Replace(f["stop_times.txt"], "08:04:00,08:04:30", "08:04:30,08:04:00"); },
      "stop_times.txt:3: column 'departure_time': departs (08:04:00) before it arrives (08:04:30)", false },
    { "unknown stop_id", [](Files& f) { Replace(f["stop_times.txt"], ",B,2", ",Z,2"); },
      "stop_times.txt:3: column 'stop_id': unknown stop_id 'Z'", false },
    { "line break in an id", [](Files& f) { Replace(f["stop_times.txt"], ",B,2", ",\"B\nX\",2"); },
      "stop_times.txt:3: column 'stop_id': unknown stop_id 'B\\nX'", false },
    { "unknown trip_id", [](Files& f) { f["stop_times.txt"] += "T9,09:00:00,09:00:00,A,1\n"; },
      "stop_times.txt:8: column 'trip_id': unknown trip_id 'T9'", false },
    { "unknown route_id", [](Files& f) { Replace(f["trips.txt"], "R1,WK,T2", "R7,WK,T2"); },
      "trips.txt:3: column 'route_id': unknown route_id 'R7'", false },
    { "unknown service_id", [](Files& f) { Replace(f["trips.txt"], "R1,WK,T2", "R1,XX,T2"); },
      "trips.txt:3: column 'service_id': unknown service_id 'XX'", false },
    { "unknown shape_id", [](Files& f) { Replace(f["trips.txt"], "T2,S1", "T2,S9"); },
      "trips.txt:3: column 'shape_id': unknown shape_id 'S9'; trip 'T2' runs on the line through its stops", true },
    { "shape with one point",
      [](Files& f) { f["shapes.txt"] += "S2,37.75,-122.45,0\n"; Replace(f["trips.txt"], "T2,S1", "T2,S2"); },
      "shapes.txt: shape 'S2' has 1 point; its trips run on the line through their stops", true },
    { "trip with one stop",
      [](Files& f) { f["trips.txt"] += "R1,WK,T3,S1\n"; f["stop_times.txt"] += "T3,09:00:00,09:00:00,A,1\n"; },
      "stop_times.txt:8: trip 'T3' has one stop; it is not drawn", true },
    { "bad latitude", [](Files& f) { Replace(f["stops.txt"], "B,Beta,37.75", "B,Beta,97.75"); },
      "stops.txt:3: column 'stop_lat': '97.75' is not a number in [-90, 90]", false },
    { "missing column", [](Files& f) { Replace(f["stop_times.txt"], "stop_sequence", "seq"); },
      "stop_times.txt:1: missing required column 'stop_sequence'", false },
    { "bad quote", [](Files& f) { Replace(f["stops.txt"], "A,Alpha", "A,Al\"pha"); },
      "stops.txt:2: malformed CSV", false },
    { "unknown time zone", [](Files& f) { Replace(f["agency.txt"], "America/Los_Angeles", "Mars/Olympus"); },
      "agency.txt:2: column 'agency_timezone': unknown time zone 'Mars/Olympus'", false },
    { "bad date", [](Files& f) { Replace(f["calendar.txt"], "20241231", "20241232"); },
      "calendar.txt:2: column 'end_date': malformed date '20241232'", false },
    { "bad exception", [](Files& f) { Replace(f["calendar_dates.txt"], "20240704,2", "20240704,3"); },
      "calendar_dates.txt:2: column 'exception_type': '3' is not 1 (added) or 2 (removed)", false },
    { "bad headway",
      [](Files& f) { f["frequencies.txt"] = "trip_id,start_time,end_time,headway_secs\nT1,06:00:00,07:00:00,0\n"; },
      "frequencies.txt:2: column 'headway_secs': '0' is not a positive number of seconds", false },
  };
  int failures = 0;
  for (const auto& c : cases)
  {
    Files files = TinyFeed();
    c.Break(files);
    gtfs::Feed feed;
    std::vector<std::string> warnings;
    std::string message;
    const bool ok = gtfs::Parse(files, feed, &warnings, &message);
    bool pass;
    if (c.Warn)
    {
      pass = ok;
      bool found = false;
      for (const auto& w : warnings)
      {
        found = found || Contains(w, c.Expect);
        message += w + " | ";
      }
      pass = pass && found;
    }
    else
    {
      pass = !ok && Contains(message, c.Expect) && message.find('\n') == std::string::npos;
    }
    std::cout << (pass ? "ok   " : "FAIL ") << c.Name << ": " << message << "\n";
    failures += pass ? 0 : 1;
  }

  // Random damage (bytes replaced, inserted, removed; files truncated): every
  // result is a parse or a one-line error, never a crash or a hang.
  {
    std::mt19937 rng(20181121);
    const std::string alphabet = ",\"\r\n:0123456789abcXYZ-. \xEF\xBB\xBF";
    int errors = 0;
    for (int trial = 0; trial < 3000; ++trial)
    {
      Files files = TinyFeed();
      auto it = files.begin();
      std::advance(it, rng() % files.size());
      std::string& text = it->second;
      const int edits = 1 + static_cast<int>(rng() % 4);
      for (int e = 0; e < edits && !text.empty(); ++e)
      {
        const size_t at = rng() % text.size();
        switch (rng() % 4)
        {
          case 0: text[at] = alphabet[rng() % alphabet.size()]; break;
          case 1: text.insert(at, 1, alphabet[rng() % alphabet.size()]); break;
          case 2: text.erase(at, 1 + rng() % 8); break;
          default: text.resize(at); break;
        }
      }
      gtfs::Feed feed;
      std::string message;
      if (!gtfs::Parse(files, feed, nullptr, &message))
      {
        ++errors;
        if (message.empty() || message.find('\n') != std::string::npos)
        {
          std::cout << "FAIL random damage " << trial << ": message '" << message << "'\n";
          ++failures;
        }
      }
    }
    std::cout << "ok   random damage: 3000 feeds, " << errors << " rejected with one line\n";
  }

  // The reader: files on disk, errors through vtkErrorMacro and a failed update.
  auto run = [&](const std::string& path, const char* date, const char* expect) {
    vtkNew<vtkMiniBayGTFSReader> reader;
    vtkNew<ErrorCatcher> errors;
    reader->AddObserver(vtkCommand::ErrorEvent, errors);
    reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
    reader->SetFileName(path.c_str());
    reader->SetServiceDate(date);
    reader->Update(vtkMiniBayGTFSReader::TRAINS);
    bool found = false;
    for (const auto& m : errors->Messages)
    {
      found = found || Contains(m, expect);
    }
    std::cout << (found ? "ok   " : "FAIL ") << "reader " << path << ": "
              << (errors->Messages.empty() ? "(no error)" : errors->Messages[0]) << "\n";
    failures += found ? 0 : 1;
  };
  const std::string corrupt = Temp("gtfs_corrupt.zip");
  {
    std::ofstream(corrupt, std::ios::binary) << "PK\x03\x04 this is not really a zip archive";
  }
  run(corrupt, "2024-07-03", "gtfs_corrupt.zip: cannot open as a zip archive");
  const std::string truncated = Temp("gtfs_truncated.zip");
  if (WriteZip(Temp("gtfs_full.zip"), TinyFeed()))
  {
    std::ifstream in(Temp("gtfs_full.zip"), std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
    run(truncated, "2024-07-03", "gtfs_truncated.zip: cannot open as a zip archive");
  }
  Files noStops = TinyFeed();
  noStops.erase("stops.txt");
  WriteFolder(Temp("gtfs_nostops"), noStops);
  run(Temp("gtfs_nostops"), "2024-07-03", "gtfs_nostops: stops.txt: required file missing");
  WriteFolder(Temp("gtfs_empty"), {});
  run(Temp("gtfs_empty"), "2024-07-03", "gtfs_empty: empty feed");
  run(Temp("gtfs_no_such.zip"), "2024-07-03", "gtfs_no_such.zip: no such file or folder");
  WriteFolder(Temp("gtfs_ok"), TinyFeed());
  run(Temp("gtfs_ok"), "2030-01-01",
    "ServiceDate 2030-01-01 is outside the feed's service (2024-01-01 to 2024-12-31)");
  run(Temp("gtfs_ok"), "July 3rd", "ServiceDate: 'July 3rd' is not a date");
  {
    // A terrain input without polygons (here: another feed's network) is refused by name.
    vtkNew<vtkMiniBayGTFSReader> lines;
    lines->SetFileName(Temp("gtfs_ok").c_str());
    lines->SetServiceDate("2024-07-03");
    vtkNew<vtkMiniBayGTFSReader> reader;
    vtkNew<ErrorCatcher> errors;
    reader->AddObserver(vtkCommand::ErrorEvent, errors);
    reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
    reader->SetFileName(Temp("gtfs_ok").c_str());
    reader->SetServiceDate("2024-07-03");
    reader->SetInputConnection(0, lines->GetOutputPort(vtkMiniBayGTFSReader::NETWORK));
    reader->Update(vtkMiniBayGTFSReader::TRAINS);
    const bool ok = !errors->Messages.empty() &&
      Contains(errors->Messages[0], "terrain: the input has no polygons (1 other cells)");
    std::cout << (ok ? "ok   " : "FAIL ") << "terrain without polygons: "
              << (errors->Messages.empty() ? "(no error)" : errors->Messages[0]) << "\n";
    failures += ok ? 0 : 1;
  }
  {
    // A warning-only feed still draws: the unknown shape's trip runs stop to stop.
    Files f = TinyFeed();
    Replace(f["trips.txt"], "T1,S1", "T1,S9");
    WriteFolder(Temp("gtfs_noshape"), f);
    vtkNew<vtkMiniBayGTFSReader> reader;
    vtkNew<ErrorCatcher> warnings;
    reader->AddObserver(vtkCommand::WarningEvent, warnings);
    reader->SetFileName(Temp("gtfs_noshape").c_str());
    reader->SetServiceDate("2024-07-03");
    reader->SetTime(8 * 3600 + 120);
    reader->Update(vtkMiniBayGTFSReader::TRAINS);
    vtkPolyData* trains = reader->GetOutput(vtkMiniBayGTFSReader::TRAINS);
    vtkPolyData* network = reader->GetOutput(vtkMiniBayGTFSReader::NETWORK);
    const bool ok = trains->GetNumberOfPoints() == 1 && network->GetNumberOfLines() == 2 &&
      !warnings->Messages.empty() && Contains(warnings->Messages[0], "unknown shape_id 'S9'");
    std::cout << (ok ? "ok   " : "FAIL ") << "unknown shape draws stop to stop ("
              << network->GetNumberOfLines() << " lines, " << trains->GetNumberOfPoints()
              << " train)\n";
    failures += ok ? 0 : 1;
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
