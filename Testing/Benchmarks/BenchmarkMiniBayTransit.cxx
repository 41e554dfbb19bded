// SPDX-License-Identifier: BSD-3-Clause
// Transit benchmarks. Compare in one run (ratios in docs/transit.md):
// - a frame (reader update for the new time plus render at 1280x720) of
//   Data/scenes/bart-gtfs.json: BART's real feed at the weekday morning peak
//   (62 trains, 10 cars each), a synthetic feed scaled to Mini Tokyo 3D's
//   2,200 trains (BART's weekday trips copied 36 times, each copy shifted by
//   97 s), and the same frame with the transit section removed;
// - the reader's update alone (no render) for both feeds;
// - loading BART's feed (parse, validate, service date, geometry).
// Needs the DEMs and the feed (MINIBAY_DEM_DIR, MINIBAY_GTFS_DIR).
// Run: xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" build/bin/BenchmarkMiniBayTransit
#include "MiniBayGTFSTestFeed.h"
#include "MiniBayScene.h"
#include "MiniBayTransitSection.h"
#include "vtkMiniBayGTFSReader.h"

#include <vtkPolyData.h>
#include <vtkRenderWindow.h>

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>

namespace
{
std::string SourceDir()
{
  const char* s = std::getenv("MINIBAY_SOURCE_DIR");
  return s ? s : MINIBAY_SOURCE_DIR_DEFAULT;
}

std::string Feed()
{
  const char* d = std::getenv("MINIBAY_GTFS_DIR");
  return std::string(d ? d : MINIBAY_GTFS_DIR_DEFAULT) + "/bart-2018.zip";
}

std::string DemDir()
{
  const char* d = std::getenv("MINIBAY_DEM_DIR");
  return d ? d : MINIBAY_DEM_DIR_DEFAULT;
}

std::string TempDir()
{
  const char* d = std::getenv("MINIBAY_TEST_TEMP_DIR");
  return d ? d : "/tmp";
}

/// BART's feed with every weekday trip copied `copies` times, each copy shifted by 97 s.
std::string SyntheticFeed(int copies)
{
  const std::string dir = TempDir() + "/gtfs_synthetic_" + std::to_string(copies);
  if (minibay_test::FileExists(dir + "/stop_times.txt"))
  {
    return dir;
  }
  minibay_test::Files files;
  minibay_test::ReadZip(Feed(), files);
  auto trips = minibay_test::Split(files["trips.txt"]);
  auto times = minibay_test::Split(files["stop_times.txt"]);
  std::string tripsOut = "route_id,service_id,trip_id,shape_id\n";
  std::string timesOut = "trip_id,arrival_time,departure_time,stop_id,stop_sequence\n";
  auto hms = [](const std::string& s, int shift) {
    int h, m, sec;
    std::sscanf(s.c_str(), "%d:%d:%d", &h, &m, &sec);
    const int t = h * 3600 + m * 60 + sec + shift;
    char buf[16];
    std::snprintf(buf, sizeof(buf), "%02d:%02d:%02d", t / 3600, (t / 60) % 60, t % 60);
    return std::string(buf);
  };
  std::map<std::string, bool> weekday;
  for (size_t r = 0; r < trips.Rows.size(); ++r)
  {
    weekday[trips(r, "trip_id")] = trips(r, "service_id") == "WKDY";
  }
  for (int c = 0; c < copies; ++c)
  {
    const std::string suffix = c ? "_" + std::to_string(c) : "";
    for (size_t r = 0; r < trips.Rows.size(); ++r)
    {
      if (weekday[trips(r, "trip_id")] || c == 0)
      {
        tripsOut += trips(r, "route_id") + "," + trips(r, "service_id") + "," +
          trips(r, "trip_id") + suffix + "," + trips(r, "shape_id") + "\n";
      }
    }
    for (size_t r = 0; r < times.Rows.size(); ++r)
    {
      const std::string& trip = times(r, "trip_id");
      if (weekday[trip] || c == 0)
      {
        timesOut += trip + suffix + "," + hms(times(r, "arrival_time"), 97 * c) + "," +
          hms(times(r, "departure_time"), 97 * c) + "," + times(r, "stop_id") + "," +
          times(r, "stop_sequence") + "\n";
      }
    }
  }
  files["trips.txt"] = tripsOut;
  files["stop_times.txt"] = timesOut;
  minibay_test::WriteFolder(dir, files);
  return dir;
}

/// Data/scenes/bart-gtfs.json with the given feed ("" removes the transit section).
std::string SceneFile(const std::string& feed, const std::string& name)
{
  nlohmann::json scene;
  std::ifstream(SourceDir() + "/Data/scenes/bart-gtfs.json") >> scene;
  if (feed.empty())
  {
    scene.erase("transit");
  }
  else
  {
    scene["transit"]["feed"] = feed;
  }
  scene["models"][0]["file"] = SourceDir() + "/Data/models/bart_car.glb";
  const std::string path = TempDir() + "/" + name + ".json";
  std::ofstream(path) << scene.dump(2);
  return path;
}

std::unique_ptr<minibay::Scene> Build(const std::string& file)
{
  auto scene = std::make_unique<minibay::Scene>();
  scene->Load(file);
  scene->Build(1280, 720, DemDir());
  return scene;
}

bool Ready(benchmark::State& state)
{
  if (!minibay_test::FileExists(Feed()) || !minibay_test::FileExists(DemDir() + "/sf_north.dem"))
  {
    state.SkipWithError("needs the BART feed and the DEMs (MINIBAY_GTFS_DIR, MINIBAY_DEM_DIR)");
    return false;
  }
  return true;
}

/// One frame: move to the next second of the morning peak, then render.
void Frames(benchmark::State& state, const std::string& feed, const char* name)
{
  if (!Ready(state))
  {
    return;
  }
  auto scene = Build(SceneFile(feed, name));
  double t = 8 * 3600.0;
  scene->SetTime(t);
  scene->GetRenderWindow()->Render();
  auto* transit = scene->FindSection<minibay::TransitSection>();
  for (auto _ : state)
  {
    t += 1.0;
    scene->SetTime(t);
    scene->GetRenderWindow()->Render();
  }
  if (transit && transit->GetReader())
  {
    state.counters["trains"] = static_cast<double>(
      transit->GetReader()->GetOutput(vtkMiniBayGTFSReader::TRAINS)->GetNumberOfPoints());
  }
}

void BM_FrameTransitOff(benchmark::State& state)
{
  Frames(state, "", "bench_transit_off");
}
void BM_FrameBART(benchmark::State& state)
{
  Frames(state, Feed(), "bench_transit_bart");
}
void BM_FrameSynthetic2200(benchmark::State& state)
{
  if (!Ready(state))
  {
    return;
  }
  Frames(state, SyntheticFeed(36), "bench_transit_synthetic");
}

/// The reader's per-frame work alone: the next second's trains and cars.
void Updates(benchmark::State& state, const std::string& feed)
{
  vtkNew<vtkMiniBayGTFSReader> reader;
  reader->SetFileName(feed.c_str());
  reader->SetServiceDate("2019-06-12");
  double t = 8 * 3600.0;
  reader->SetTime(t);
  reader->Update(vtkMiniBayGTFSReader::CARS);
  for (auto _ : state)
  {
    t += 1.0;
    reader->SetTime(t);
    reader->Update(vtkMiniBayGTFSReader::CARS);
  }
  state.counters["trains"] =
    static_cast<double>(reader->GetOutput(vtkMiniBayGTFSReader::TRAINS)->GetNumberOfPoints());
  state.counters["examined"] = static_cast<double>(reader->GetLastExamined());
}
void BM_UpdateBART(benchmark::State& state)
{
  if (Ready(state))
  {
    Updates(state, Feed());
  }
}
void BM_UpdateSynthetic2200(benchmark::State& state)
{
  if (Ready(state))
  {
    Updates(state, SyntheticFeed(36));
  }
}

/// Loading the feed: parse and validate, select the service date, build the geometry.
void BM_LoadBART(benchmark::State& state)
{
  if (!Ready(state))
  {
    return;
  }
  for (auto _ : state)
  {
    vtkNew<vtkMiniBayGTFSReader> reader;
    reader->SetFileName(Feed().c_str());
    reader->SetServiceDate("2019-06-12");
    reader->Update(vtkMiniBayGTFSReader::NETWORK);
    benchmark::DoNotOptimize(reader->GetOutput(vtkMiniBayGTFSReader::NETWORK));
  }
}
}

BENCHMARK(BM_FrameTransitOff)->Unit(benchmark::kMillisecond)->Iterations(20);
BENCHMARK(BM_FrameBART)->Unit(benchmark::kMillisecond)->Iterations(20);
BENCHMARK(BM_FrameSynthetic2200)->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK(BM_UpdateBART)->Unit(benchmark::kMillisecond)->Iterations(50);
BENCHMARK(BM_UpdateSynthetic2200)->Unit(benchmark::kMillisecond)->Iterations(20);
BENCHMARK(BM_LoadBART)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK_MAIN();
