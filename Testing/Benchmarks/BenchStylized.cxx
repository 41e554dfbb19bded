// SPDX-License-Identifier: BSD-3-Clause
// Frame time of each stylized style against VTK's stock vtkOpenGLPolyDataMapper
// (the peer), on the full San Francisco terrain (both USGS DEMs, every post)
// and on a 1M-triangle sphere, 1280 x 720, one directional scene light.
// Each frame is rendered and waited for (glFinish) before the clock stops.
#include "MiniBayBenchmarkWindow.h"

#include <benchmark/benchmark.h>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkMiniBayStylizedMapper.h>
#include <vtkMiniBayTerrainSource.h>
#include <vtkNew.h>
#include <vtkOpenGLPolyDataMapper.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>

#include <chrono>
#include <cstdlib>
#include <map>
#include <string>
#include <sys/stat.h>

namespace
{
constexpr int Width = 1280, Height = 720;

std::string DemDir()
{
  const char* env = std::getenv("MINIBAY_DEM_DIR");
  return env && *env ? env : MINIBAY_BENCH_DEM_DIR;
}

bool Exists(const std::string& path)
{
  struct stat st;
  return stat(path.c_str(), &st) == 0;
}

/// The meshes, built once.
vtkPolyData* Mesh(const std::string& name)
{
  static std::map<std::string, vtkSmartPointer<vtkPolyData>> meshes;
  auto it = meshes.find(name);
  if (it != meshes.end())
  {
    return it->second;
  }
  vtkSmartPointer<vtkPolyData> mesh;
  if (name == "terrain")
  {
    const std::string north = DemDir() + "/sf_north.dem", south = DemDir() + "/sf_south.dem";
    if (Exists(north) && Exists(south))
    {
      vtkNew<vtkMiniBayTerrainSource> source;
      source->AddFileName(north.c_str());
      source->AddFileName(south.c_str());
      const double origin[3] = { -122.4375, 37.75, 0.0 };
      source->SetOrigin(origin);
      source->Update();
      mesh = source->GetOutput();
    }
  }
  else
  {
    // 2 * 1000 * (502 - 2) = 1,000,000 triangles.
    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(1000);
    sphere->SetPhiResolution(502);
    sphere->SetRadius(1.0);
    sphere->Update();
    mesh = sphere->GetOutput();
  }
  meshes[name] = mesh;
  return mesh;
}

/**
 * One style against the stock mapper, interleaved: each iteration draws the
 * mesh once with vtkOpenGLPolyDataMapper and once with the stylized mapper
 * (same window, same camera, the other actor hidden), so both see the same
 * load on a shared machine. The reported time is the stylized frame; the
 * counters give both means and their ratio.
 */
void BM_Style(benchmark::State& state, const std::string& meshName, int style)
{
  vtkPolyData* mesh = Mesh(meshName);
  if (!mesh || mesh->GetNumberOfCells() == 0)
  {
    state.SkipWithError("DEMs not found (set MINIBAY_DEM_DIR)");
    return;
  }
  // One window for every benchmark: the same context and X connection throughout.
  static vtkNew<vtkRenderWindow> window;
  static vtkNew<vtkRenderer> renderer;
  if (!window->HasRenderer(renderer))
  {
    minibay_bench::SetUpWindow(window, renderer, Width, Height);
  }

  vtkNew<vtkOpenGLPolyDataMapper> stock;
  vtkNew<vtkMiniBayStylizedMapper> stylized;
  stylized->SetStyle(style);
  vtkNew<vtkActor> stockActor, styleActor;
  stockActor->SetMapper(stock);
  styleActor->SetMapper(stylized);
  for (vtkOpenGLPolyDataMapper* mapper : { static_cast<vtkOpenGLPolyDataMapper*>(stock),
         static_cast<vtkOpenGLPolyDataMapper*>(stylized) })
  {
    mapper->SetInputData(mesh);
    mapper->ScalarVisibilityOff();
  }
  for (vtkActor* actor : { static_cast<vtkActor*>(stockActor), static_cast<vtkActor*>(styleActor) })
  {
    actor->GetProperty()->SetColor(0.55, 0.65, 0.4);
    actor->GetProperty()->SetSpecular(0.2);
    renderer->AddActor(actor);
  }

  vtkCamera* camera = renderer->GetActiveCamera();
  if (meshName == "terrain")
  {
    // Over the Mission looking north-west, the whole city in view.
    camera->SetPosition(4000, -5000, 2500);
    camera->SetFocalPoint(-2500, 3500, 0);
    camera->SetViewUp(0, 0, 1);
    camera->SetViewAngle(45);
  }
  else
  {
    camera->SetPosition(0, 0, 3.2);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 1, 0);
  }
  renderer->ResetCameraClippingRange();

  const auto frame = [&](vtkActor* shown, vtkActor* hidden) {
    shown->VisibilityOn();
    hidden->VisibilityOff();
    const auto t0 = std::chrono::steady_clock::now();
    window->Render();
    window->WaitForCompletion();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  frame(stockActor, styleActor); // upload buffers, build shaders
  frame(styleActor, stockActor);
  double stockTotal = 0.0, styleTotal = 0.0;
  for (auto _ : state)
  {
    stockTotal += frame(stockActor, styleActor);
    const double t = frame(styleActor, stockActor);
    styleTotal += t;
    state.SetIterationTime(t);
  }
  renderer->RemoveActor(stockActor);
  renderer->RemoveActor(styleActor);
  stock->ReleaseGraphicsResources(window);
  stylized->ReleaseGraphicsResources(window);
  const double n = static_cast<double>(state.iterations());
  state.counters["stock_ms"] = 1e3 * stockTotal / n;
  state.counters["style_ms"] = 1e3 * styleTotal / n;
  state.counters["ratio"] = styleTotal / stockTotal;
  state.counters["triangles"] = static_cast<double>(mesh->GetNumberOfCells());
}


int Register()
{
  for (const char* mesh : { "terrain", "sphere1M" })
  {
    for (int style = 0; style < 5; ++style)
    {
      benchmark::RegisterBenchmark((std::string("Style/") + mesh + "/" +
                                     vtkMiniBayStylizedShading::GetStyleName(style))
                                     .c_str(),
        [mesh, style](benchmark::State& state) { BM_Style(state, mesh, style); })
        ->Unit(benchmark::kMillisecond)
        ->UseManualTime()
        ->Iterations(8);
    }
  }
  return 0;
}
const int Registered = Register();
}

BENCHMARK_MAIN();
