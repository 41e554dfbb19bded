// SPDX-License-Identifier: BSD-3-Clause
// Transit benchmarks. Compare in one run (ratios in docs/transit.md):
// - a frame (reader update for the new time plus render at 1280x720) of
//   Data/scenes/bart-gtfs.json: BART's real feed at the weekday morning peak
//   (62 trains, 10 cars each), a synthetic feed scaled to Mini Tokyo 3D's
//   2,200 trains (BART's weekday trips copied 36 times, each copy shifted by
//   97 s), and the same frame with the transit section removed;
// - the 2,200-train frame with every car drawn as the full model (trains.lod
//   false: the drawing before the levels of detail), and the memory each
//   scene adds (resident set after building and the first frame);
// - a still frame close up (cars over 20 px) with the levels against the
//   full-model frame: RMSE over the cars' pixels and over the frame;
// - the reader's update alone (no render) for both feeds;
// - loading BART's feed (parse, validate, service date, geometry).
// Needs the DEMs and the feed (MINIBAY_DEM_DIR, MINIBAY_GTFS_DIR).
// Run: xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" build/bin/BenchmarkMiniBayTransit
#include "MiniBayGTFSTestFeed.h"
#include "MiniBayScene.h"
#include "MiniBayTransitSection.h"
#include "vtkMiniBayGTFSReader.h"

#include "MiniBayRenderTestUtilities.h"

#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkMiniBayCarLOD.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <unistd.h>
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

/// The process's resident memory now (MiB; /proc/self/statm).
double ResidentMiB()
{
  long pages = 0, resident = 0;
  std::ifstream("/proc/self/statm") >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

/// Data/scenes/bart-gtfs.json with the given feed ("" removes the transit section), trains.lod `lod`.
std::string SceneFile(const std::string& feed, const std::string& name, bool lod = true)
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
    scene["transit"]["trains"]["lod"] = lod;
    // Cars narrower than a pixel as lines: the BART car box is 4.7 times as long as wide.
    scene["transit"]["trains"]["linePixels"] = 4.7;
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
void Frames(benchmark::State& state, const std::string& feed, const char* name, bool lod = true,
  bool cars = true)
{
  if (!Ready(state))
  {
    return;
  }
  const double before = ResidentMiB();
  auto scene = Build(SceneFile(feed, name, lod));
  auto* transit = scene->FindSection<minibay::TransitSection>();
  if (!cars && transit && transit->GetCarLOD())
  {
    transit->GetCarLOD()->SetCullPixels(100.0); // every car of this view under it: none drawn
  }
  double t = 8 * 3600.0;
  scene->SetTime(t);
  scene->GetRenderWindow()->Render();
  state.counters["added_MiB"] = ResidentMiB() - before;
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
/// The same without drawing a car: the reader's, the catalog's and the levels' work per frame.
void BM_FrameSynthetic2200NoCars(benchmark::State& state)
{
  if (!Ready(state))
  {
    return;
  }
  Frames(state, SyntheticFeed(36), "bench_transit_synthetic_nocars", true, false);
}
void BM_FrameSynthetic2200FullModel(benchmark::State& state)
{
  if (!Ready(state))
  {
    return;
  }
  Frames(state, SyntheticFeed(36), "bench_transit_synthetic_full", false);
}

/// RMSE (0-255) of two frames over the pixels where `mask` differs from `base` by more than 30, and over all.
void Rmse(vtkImageData* a, vtkImageData* b, vtkImageData* mask, vtkImageData* base, double& cars,
  double& frame, double& covered)
{
  auto* pa = static_cast<unsigned char*>(a->GetScalarPointer());
  auto* pb = static_cast<unsigned char*>(b->GetScalarPointer());
  auto* pm = static_cast<unsigned char*>(mask->GetScalarPointer());
  auto* p0 = static_cast<unsigned char*>(base->GetScalarPointer());
  const int comps = a->GetNumberOfScalarComponents();
  const vtkIdType n = a->GetNumberOfPoints();
  double sumCars = 0.0, sumAll = 0.0;
  vtkIdType nCars = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    double e = 0.0;
    int m = 0;
    for (int c = 0; c < 3; ++c)
    {
      const double d = double(pa[comps * i + c]) - double(pb[comps * i + c]);
      e += d * d;
      m = std::max(m, std::abs(int(pm[comps * i + c]) - int(p0[comps * i + c])));
    }
    sumAll += e / 3.0;
    if (m > 30)
    {
      sumCars += e / 3.0;
      ++nCars;
    }
  }
  cars = nCars ? std::sqrt(sumCars / nCars) : 0.0;
  frame = std::sqrt(sumAll / n);
  covered = static_cast<double>(nCars);
}

/**
 * A still frame close up (the camera 400 m from a train at 08:00, cars of
 * 100 m over 20 px): the levels of detail against every car the model.
 */
void BM_CloseUpRMSE(benchmark::State& state)
{
  if (!Ready(state))
  {
    return;
  }
  auto scene = Build(SceneFile(Feed(), "bench_transit_closeup"));
  scene->SetTime(8 * 3600.0);
  auto* transit = scene->FindSection<minibay::TransitSection>();
  vtkPolyData* trains = transit->GetReader()->GetOutput(vtkMiniBayGTFSReader::TRAINS);
  double p[3];
  trains->GetPoint(0, p);
  vtkCamera* cam = scene->GetRenderer()->GetActiveCamera();
  cam->SetFocalPoint(p);
  cam->SetPosition(p[0] + 300.0, p[1] - 150.0, p[2] + 220.0);
  cam->SetViewUp(0, 0, 1);
  scene->GetRenderer()->ResetCameraClippingRange();
  vtkRenderWindow* win = scene->GetRenderWindow();
  vtkMiniBayCarLOD* lod = transit->GetCarLOD();
  vtkSmartPointer<vtkImageData> levels, full, none;
  for (auto _ : state)
  {
    lod->SetModelPixels(20.0);
    levels = minibay_test::GrabWindow(win);
    lod->SetModelPixels(0.0);
    lod->SetCullPixels(0.0);
    full = minibay_test::GrabWindow(win);
    lod->SetCullPixels(1.0);
  }
  for (const auto& a : transit->GetCarActors())
  {
    a->VisibilityOff();
  }
  none = minibay_test::GrabWindow(win);
  double cars, frame, covered;
  Rmse(levels, full, full, none, cars, frame, covered);
  state.counters["rmse_cars"] = cars;
  state.counters["rmse_frame"] = frame;
  state.counters["car_pixels"] = covered;
  state.counters["model_cars"] =
    static_cast<double>(lod->GetLevel(vtkMiniBayCarLOD::MODEL)->GetNumberOfPoints());
  state.counters["box_cars"] =
    static_cast<double>(lod->GetLevel(vtkMiniBayCarLOD::BOX)->GetNumberOfPoints());
}

/**
 * The far view of bart-gtfs.json (cars of 2 to 4 px): every car as the box,
 * and as the far levels (lines under linePixels, boxes above), against
 * every car the model.
 */
void BM_FarLevelsRMSE(benchmark::State& state)
{
  if (!Ready(state))
  {
    return;
  }
  auto scene = Build(SceneFile(Feed(), "bench_transit_far"));
  scene->SetTime(8 * 3600.0);
  auto* transit = scene->FindSection<minibay::TransitSection>();
  vtkMiniBayCarLOD* lod = transit->GetCarLOD();
  vtkRenderWindow* win = scene->GetRenderWindow();
  const double lines = lod->GetLinePixels();
  vtkSmartPointer<vtkImageData> boxes, far, full, none;
  for (auto _ : state)
  {
    lod->SetModelPixels(1e4);
    far = minibay_test::GrabWindow(win);
    lod->SetLinePixels(0.0);
    boxes = minibay_test::GrabWindow(win);
    lod->SetModelPixels(0.0);
    full = minibay_test::GrabWindow(win);
    lod->SetLinePixels(lines);
  }
  for (const auto& a : transit->GetCarActors())
  {
    a->VisibilityOff();
  }
  none = minibay_test::GrabWindow(win);
  double cars, frame, covered;
  Rmse(boxes, full, full, none, cars, frame, covered);
  state.counters["boxes_rmse_cars"] = cars;
  state.counters["boxes_rmse_frame"] = frame;
  state.counters["car_pixels"] = covered;
  Rmse(far, full, full, none, cars, frame, covered);
  state.counters["far_rmse_cars"] = cars;
  state.counters["far_rmse_frame"] = frame;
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
BENCHMARK(BM_FrameSynthetic2200NoCars)->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK(BM_FrameSynthetic2200FullModel)->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK(BM_CloseUpRMSE)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_FarLevelsRMSE)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_UpdateBART)->Unit(benchmark::kMillisecond)->Iterations(50);
BENCHMARK(BM_UpdateSynthetic2200)->Unit(benchmark::kMillisecond)->Iterations(20);
BENCHMARK(BM_LoadBART)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK_MAIN();
