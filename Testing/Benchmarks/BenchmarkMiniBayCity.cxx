// SPDX-License-Identifier: BSD-3-Clause
// The whole city (every footprint of building.geojson.gz, ~237,000, those on
// the DEMs extruded):
// - Load/ReadOnly (the peer) vs Load/ReadAndExtrude: what extrusion adds;
// - counters: triangles and memory of the buildings vs the terrain;
// - Frame/<stock|cel>/<terrain|city>: 1280x720 frame time of the terrain
//   alone vs terrain + buildings + draped roads (one actor each), and with
//   buildings under 1.5 pixels culled (vtkMiniBayBuildingsLOD, "-lod").
// Set MINIBAY_DEM_DIR / MINIBAY_OSM_DIR to override the build's data folders.
#include "MiniBayBenchmarkWindow.h"
#include "vtkMiniBayBuildings.h"
#include "vtkMiniBayBuildingsLOD.h"
#include "vtkMiniBayDrape.h"
#include "vtkMiniBayMapLayerReader.h"
#include "vtkMiniBayStylizedMapper.h"
#include "vtkMiniBayTerrainSource.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkOpenGLPolyDataMapper.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTimerLog.h>

#include <benchmark/benchmark.h>

#include <cstdlib>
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

struct City
{
  vtkNew<vtkMiniBayTerrainSource> Terrain;
  vtkNew<vtkPolyData> Buildings;
  vtkNew<vtkPolyData> Roads;
  bool Ok = false;
};

City& GetCity()
{
  static City city;
  static bool tried = false;
  if (!tried)
  {
    tried = true;
    const std::string dem = Dir("MINIBAY_DEM_DIR", MINIBAY_BENCH_DEM_DIR);
    const std::string osm = Dir("MINIBAY_OSM_DIR", MINIBAY_BENCH_OSM_DIR);
    if (!Exists(dem + "/sf_north.dem") || !Exists(osm + "/sf/building.geojson.gz"))
    {
      return city;
    }
    city.Terrain->AddFileName((dem + "/sf_north.dem").c_str());
    city.Terrain->AddFileName((dem + "/sf_south.dem").c_str());
    city.Terrain->Update();
    city.Ok = true;
  }
  return city;
}

void BM_Load(benchmark::State& state, bool extrude)
{
  City& city = GetCity();
  if (!city.Ok)
  {
    state.SkipWithError("DEMs or OSM data not found (MINIBAY_DEM_DIR, MINIBAY_OSM_DIR)");
    return;
  }
  const std::string osm = Dir("MINIBAY_OSM_DIR", MINIBAY_BENCH_OSM_DIR);
  for (auto _ : state)
  {
    vtkNew<vtkMiniBayMapLayerReader> reader;
    reader->SetFileName((osm + "/sf/building.geojson.gz").c_str());
    reader->Update();
    state.counters["footprints"] = static_cast<double>(reader->GetNumberOfFeatures());
    if (!extrude)
    {
      continue;
    }
    vtkNew<vtkMiniBayBuildings> buildings;
    buildings->SetInputConnection(reader->GetOutputPort());
    buildings->SetTerrainConnection(city.Terrain->GetOutputPort());
    vtkNew<vtkTimerLog> t;
    t->StartTimer();
    buildings->Update();
    t->StopTimer();
    vtkPolyData* out = buildings->GetOutput();
    state.counters["extrude_s"] = t->GetElapsedTime();
    state.counters["buildings"] = static_cast<double>(buildings->GetNumberOfBuildings());
    state.counters["off_terrain"] = static_cast<double>(buildings->GetNumberOfBuildingsOffTerrain());
    // Triangles as drawn: a quad wall is two.
    double triangles = 0;
    for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
    {
      triangles += out->GetCellSize(c) - 2;
    }
    vtkPolyData* terrain = city.Terrain->GetOutput();
    state.counters["triangles"] = triangles;
    state.counters["terrain_triangles"] = static_cast<double>(terrain->GetNumberOfCells());
    state.counters["MiB"] = out->GetActualMemorySize() / 1024.0;
    state.counters["terrain_MiB"] = terrain->GetActualMemorySize() / 1024.0;
    if (city.Buildings->GetNumberOfCells() == 0)
    {
      city.Buildings->ShallowCopy(out);
    }
  }
}

void EnsureRoads(City& city)
{
  if (city.Roads->GetNumberOfCells() > 0)
  {
    return;
  }
  const std::string osm = Dir("MINIBAY_OSM_DIR", MINIBAY_BENCH_OSM_DIR);
  vtkNew<vtkMiniBayMapLayerReader> reader;
  reader->SetFileName((osm + "/sf/transportation.geojson.gz").c_str());
  vtkNew<vtkMiniBayDrape> drape;
  drape->SetInputConnection(reader->GetOutputPort());
  drape->SetTerrainConnection(city.Terrain->GetOutputPort());
  drape->Update();
  city.Roads->ShallowCopy(drape->GetOutput());
}

void BM_Frame(benchmark::State& state, bool cel, bool withCity, bool lod = false)
{
  City& city = GetCity();
  if (!city.Ok)
  {
    state.SkipWithError("DEMs or OSM data not found (MINIBAY_DEM_DIR, MINIBAY_OSM_DIR)");
    return;
  }
  if (withCity && city.Buildings->GetNumberOfCells() == 0)
  {
    state.SkipWithError("run Load/ReadAndExtrude first (it makes the city)");
    return;
  }
  if (withCity)
  {
    EnsureRoads(city);
  }
  static vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  minibay_bench::SetUpWindow(window, renderer, 1280, 720);
  auto add = [&](vtkPolyData* data, double r, double g, double b) {
    vtkSmartPointer<vtkOpenGLPolyDataMapper> mapper;
    if (cel)
    {
      auto stylized = vtkSmartPointer<vtkMiniBayStylizedMapper>::New();
      stylized->SetStyle(vtkMiniBayStylizedShading::CEL);
      mapper = stylized;
    }
    else
    {
      mapper = vtkSmartPointer<vtkOpenGLPolyDataMapper>::New();
    }
    mapper->SetInputData(data);
    mapper->ScalarVisibilityOff();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(r, g, b);
    renderer->AddActor(actor);
  };
  add(city.Terrain->GetOutput(), 0.78, 0.76, 0.72);
  vtkNew<vtkMiniBayBuildingsLOD> cull;
  if (withCity && lod)
  {
    // The scene's default: buildings under 1.5 pixels tall culled for this camera.
    cull->SetInputData(city.Buildings);
    cull->SetCameraPosition(2600, -3100, 1100);
    cull->SetViewAngle(48);
    cull->SetViewHeight(720);
    cull->Update();
    state.counters["kept_buildings"] = static_cast<double>(cull->GetNumberOfKeptBuildings());
    double triangles = 0;
    for (vtkIdType c = 0; c < cull->GetOutput()->GetNumberOfCells(); ++c)
    {
      triangles += cull->GetOutput()->GetCellSize(c) - 2;
    }
    state.counters["triangles"] = triangles;
    add(cull->GetOutput(), 0.84, 0.81, 0.76);
    add(city.Roads, 0.97, 0.96, 0.94);
  }
  else if (withCity)
  {
    add(city.Buildings, 0.84, 0.81, 0.76);
    add(city.Roads, 0.97, 0.96, 0.94);
  }
  // sf.json's view: above Bernal Heights toward the Golden Gate, the whole city in view.
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(2600, -3100, 1100);
  camera->SetFocalPoint(-3000, 5600, 40);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(48);
  renderer->ResetCameraClippingRange();
  window->Render(); // compile shaders, upload buffers
  for (auto _ : state)
  {
    window->Render();
    window->WaitForCompletion();
  }
  window->RemoveRenderer(renderer);
}
}

BENCHMARK_CAPTURE(BM_Load, ReadOnly, false)->Name("Load/ReadOnly")->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK_CAPTURE(BM_Load, ReadAndExtrude, true)->Name("Load/ReadAndExtrude")->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK_CAPTURE(BM_Frame, StockTerrain, false, false)->Name("Frame/stock/terrain")->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK_CAPTURE(BM_Frame, StockCity, false, true)->Name("Frame/stock/city")->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK_CAPTURE(BM_Frame, StockCityLOD, false, true, true)->Name("Frame/stock/city-lod")->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK_CAPTURE(BM_Frame, CelTerrain, true, false)->Name("Frame/cel/terrain")->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK_CAPTURE(BM_Frame, CelCity, true, true)->Name("Frame/cel/city")->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK_CAPTURE(BM_Frame, CelCityLOD, true, true, true)->Name("Frame/cel/city-lod")->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

BENCHMARK_MAIN();
