// SPDX-License-Identifier: BSD-3-Clause
// vtkMiniBayWorld over the whole Bay (the four SRTM tiles, the two USGS
// DEMs, the city's z14 vector tiles, the GSHHG land), 1280x720:
// - Open: Initialize() (the model read, the root tiles built);
// - Still/<view>: a cold still frame (Update() waiting for every tile);
// - First/<view>: the first interactive Update() after Initialize() (it
//   queues the view's tiles and draws the roots: it must not wait);
// - Update/<view> vs Render/<view> (the peer): a warm Update() (every tile
//   cached: selection, stand-ins, actors) against rendering the tiles it
//   shows, so the ratio is what streaming adds to a frame;
// - counters: tiles and triangles drawn, the triangles of the whole world at
//   full detail (every leaf tile's terrain), cache MiB.
// Views: "bay" straight down from 420 km (the whole box in view), "sf" an
// oblique look over San Francisco from 2.5 km. Set MINIBAY_SRTM_DIR,
// MINIBAY_DEM_DIR, MINIBAY_OSM_DIR, MINIBAY_COAST_DIR to override the
// build's data folders.
// Run: xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" build/bin/BenchmarkMiniBayWorld
#include "MiniBayBenchmarkWindow.h"
#include "MiniBayTileSelection.h"
#include "vtkMiniBayFrame.h"
#include "vtkMiniBayWorld.h"

#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <iostream>
#include <string>
#include <sys/stat.h>

namespace
{
std::string Dir(const char* env, const char* fallback)
{
  const char* v = std::getenv(env);
  return (v && *v) ? v : fallback;
}

bool Exists(const std::string& p)
{
  struct stat st;
  return stat(p.c_str(), &st) == 0;
}

/// A world over the whole Bay, or null (with a message) when data is missing.
vtkSmartPointer<vtkMiniBayWorld> MakeWorld(std::string& error)
{
  const std::string srtm = Dir("MINIBAY_SRTM_DIR", MINIBAY_BENCH_SRTM_DIR);
  const std::string dem = Dir("MINIBAY_DEM_DIR", MINIBAY_BENCH_DEM_DIR);
  const std::string osm = Dir("MINIBAY_OSM_DIR", MINIBAY_BENCH_OSM_DIR);
  const std::string coast = Dir("MINIBAY_COAST_DIR", MINIBAY_BENCH_COAST_DIR);
  auto world = vtkSmartPointer<vtkMiniBayWorld>::New();
  for (const char* name : { "N37W123.hgt", "N37W122.hgt", "N38W123.hgt", "N38W122.hgt" })
  {
    world->AddTerrainFile((srtm + "/" + name).c_str());
  }
  for (const char* name : { "sf_north.dem", "sf_south.dem" })
  {
    world->AddTerrainFile((dem + "/" + name).c_str());
  }
  if (Exists(osm + "/tiles/14"))
  {
    world->SetTileFolder((osm + "/tiles").c_str());
  }
  if (Exists(coast + "/gshhg_land_bayarea.geojson"))
  {
    world->SetLandFile((coast + "/gshhg_land_bayarea.geojson").c_str());
  }
  return world->Initialize(&error) ? world : nullptr;
}

/// Leaves of the world's quadtree (its full detail).
long long CountLeaves(const minibay::TileErrorModel& model, const minibay::TileKey& key)
{
  if (!model.CanRefine(key))
  {
    return 1;
  }
  long long n = 0;
  for (int i = 0; i < 4; ++i)
  {
    n += CountLeaves(model, key.Child(i));
  }
  return n;
}

void Look(vtkRenderer* renderer, const std::string& view)
{
  double origin[3];
  vtkMiniBayFrame::GetDefaultOrigin(origin);
  double eye[3], target[3];
  const double bayEye[3] = { -122.0, 38.0, 420000.0 }, bayTarget[3] = { -122.0, 38.0, 0.0 };
  const double sfEye[3] = { -122.44, 37.70, 2500.0 }, sfTarget[3] = { -122.42, 37.78, 0.0 };
  const bool bay = view == "bay";
  vtkMiniBayFrame::GeographicToScene(origin, bay ? bayEye : sfEye, eye);
  vtkMiniBayFrame::GeographicToScene(origin, bay ? bayTarget : sfTarget, target);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(eye);
  camera->SetFocalPoint(target);
  camera->SetViewUp(0, bay ? 1 : 0, bay ? 0 : 1);
  camera->SetViewAngle(30.0);
}

struct Fixture
{
  vtkSmartPointer<vtkMiniBayWorld> World;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
};

void SetCounters(benchmark::State& state, vtkMiniBayWorld* world)
{
  state.counters["tiles"] = world->GetNumberOfDrawnTiles();
  state.counters["triangles"] = static_cast<double>(world->GetNumberOfDrawnTriangles());
  state.counters["cacheMiB"] = world->GetCacheMiB();
  state.counters["peakMiB"] = world->GetPeakCacheMiB();
}

bool Prepare(benchmark::State& state, Fixture& f, const std::string& view)
{
  std::string error;
  f.World = MakeWorld(error);
  if (!f.World)
  {
    state.SkipWithError(("the Bay's data: " + error).c_str());
    return false;
  }
  minibay_bench::SetUpWindow(f.Window, f.Renderer, 1280, 720);
  f.World->SetWaitForTiles(true);
  Look(f.Renderer, view);
  return true;
}

void BM_Open(benchmark::State& state)
{
  for (auto _ : state)
  {
    std::string error;
    vtkSmartPointer<vtkMiniBayWorld> world = MakeWorld(error);
    if (!world)
    {
      state.SkipWithError(("the Bay's data: " + error).c_str());
      return;
    }
    long long leaves = 0;
    const minibay::TileErrorModel* model = world->GetErrorModel();
    for (const minibay::TileKey& root : model->Roots)
    {
      leaves += CountLeaves(*model, root);
    }
    state.counters["roots"] = static_cast<double>(model->Roots.size());
    state.counters["leaves"] = static_cast<double>(leaves);
    // A leaf's terrain: two triangles per cell of its 64 x 64 grid (skirts left out).
    state.counters["fullDetailTriangles"] = static_cast<double>(leaves) * 2.0 * 64.0 * 64.0;
  }
}

void BM_Still(benchmark::State& state, const std::string& view)
{
  Fixture f;
  if (!Prepare(state, f, view))
  {
    return;
  }
  for (auto _ : state)
  {
    f.World->Update(f.Renderer);
  }
  SetCounters(state, f.World);
}

void BM_First(benchmark::State& state, const std::string& view)
{
  Fixture f;
  if (!Prepare(state, f, view))
  {
    return;
  }
  f.World->SetWaitForTiles(false);
  for (auto _ : state)
  {
    f.World->Update(f.Renderer);
  }
  state.counters["queued"] = f.World->GetNumberOfQueuedTiles();
  SetCounters(state, f.World);
}

void BM_Warm(benchmark::State& state, const std::string& view, bool update)
{
  Fixture f;
  if (!Prepare(state, f, view))
  {
    return;
  }
  f.World->Update(f.Renderer);
  f.Renderer->ResetCameraClippingRange();
  f.Window->Render();
  for (auto _ : state)
  {
    if (update)
    {
      f.World->Update(f.Renderer);
    }
    else
    {
      f.Window->Render();
    }
  }
  SetCounters(state, f.World);
}
}

BENCHMARK(BM_Open)->Name("Open")->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK_CAPTURE(BM_Still, bay, std::string("bay"))->Name("Still/bay")->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK_CAPTURE(BM_Still, sf, std::string("sf"))->Name("Still/sf")->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK_CAPTURE(BM_First, bay, std::string("bay"))->Name("First/bay")->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK_CAPTURE(BM_First, sf, std::string("sf"))->Name("First/sf")->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK_CAPTURE(BM_Warm, UpdateBay, std::string("bay"), true)->Name("Update/bay")->Unit(benchmark::kMillisecond)->MinTime(1.0)->UseRealTime();
BENCHMARK_CAPTURE(BM_Warm, RenderBay, std::string("bay"), false)->Name("Render/bay")->Unit(benchmark::kMillisecond)->MinTime(1.0)->UseRealTime();
BENCHMARK_CAPTURE(BM_Warm, UpdateSF, std::string("sf"), true)->Name("Update/sf")->Unit(benchmark::kMillisecond)->MinTime(1.0)->UseRealTime();
BENCHMARK_CAPTURE(BM_Warm, RenderSF, std::string("sf"), false)->Name("Render/sf")->Unit(benchmark::kMillisecond)->MinTime(1.0)->UseRealTime();

BENCHMARK_MAIN();
