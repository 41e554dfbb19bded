// SPDX-License-Identifier: BSD-3-Clause
// `minibay view`'s frame budget: frames per second of Data/scenes/sf.json at
// 1280x720 through the scene library, in one run, against today's path.
//  - Still/Today:        a still frame at full resolution (what render draws);
//  - Interact/Today:     the camera orbits 0.5 degree per frame (20 frames one way, 20 back),
//                        clouds at full resolution;
//  - Interact/Half, /Quarter: the same, clouds marched at 1/2 or 1/4 resolution
//                        and upsampled with the depth (what view draws while moving);
//  - Interact/NoClouds:  the same without clouds (terrain, roads, buildings, haze, status);
//  - Interact/QuarterLOD, /EighthLOD, /NoCloudsLOD: clouds at 1/4, 1/8 or none with the
//                        opaque scene's interaction level of detail (Scene::SetInteracting:
//                        coarse terrain, major roads, buildings' culling frozen at 4 px;
//                        what view draws while the camera moves; roads at least 12 m wide);
//  - Interact/QuarterLODRoads9m: QuarterLOD with the roads at least 9 m wide while moving;
//  - Time/Today:         the clock advances 1 s per frame, the field re-baked (render's path);
//  - Time/MoveGrid:      the same with the baked grid moved, full resolution;
//  - Time/MoveGridHalf, /MoveGridQuarter: moved grid at 1/2, 1/4 resolution (view while playing);
//  - Time/MoveGridQuarterNoShadows: the same without cloud shadows (the shadow map's rebuild);
//  - Fidelity:           one iteration that reports luma RMSE (0-255): 32 accumulated still
//                        frames vs today's frame, 1/2, 1/4 and 1/8 resolution vs today's frame,
//                        a grid moved for 60 s vs the field re-baked at +60 s, and one
//                        interaction-LOD frame (full-resolution clouds) vs today's frame.
// Counters: fps (wall clock) and cpu_ms (the process's CPU time per frame, every
// thread, the software renderer's too: less sensitive to other work on the machine).
// Read fps off the counters; ratios against Interact/Today and Time/Today
// are in docs/interactive.md.
// Run: xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" build/bin/BenchmarkMiniBayView
#include "MiniBayCloudsSection.h"
#include "MiniBayImageOutput.h"
#include "MiniBayMapSection.h"
#include "MiniBayScene.h"

#include <vtkMiniBayAtmosphere.h>

#include <benchmark/benchmark.h>
#include <vtkCamera.h>
#include <vtkMiniBayCloudMapper.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <sys/resource.h>

namespace
{
std::string SceneFile()
{
  const char* src = std::getenv("MINIBAY_SOURCE_DIR");
  return std::string(src ? src : MINIBAY_BENCH_SOURCE_DIR) + "/Data/scenes/sf.json";
}

std::unique_ptr<minibay::Scene> MakeScene(bool moveGrid)
{
  auto scene = std::make_unique<minibay::Scene>();
  scene->Load(SceneFile());
  if (moveGrid)
  {
    scene->FindSection<minibay::CloudsSection>()->SetDriftMode(minibay::CloudsSection::MoveGrid);
  }
  scene->Build(1280, 720, MINIBAY_BENCH_DEM_DIR);
  scene->GetRenderWindow()->Render(); // shaders and textures outside the timing
  return scene;
}

vtkMiniBayCloudMapper* Clouds(minibay::Scene& scene)
{
  return vtkMiniBayCloudMapper::SafeDownCast(
    scene.FindSection<minibay::CloudsSection>()->GetVolume()->GetMapper());
}

/// The process's CPU time (every thread: the software renderer's too), in ms.
double ProcessCpuMs()
{
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return 1e3 * (u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
    1e-3 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

/// fps (wall clock) and cpu_ms: the process's CPU time per frame, all threads,
/// which other work on the machine changes far less than the wall clock.
void Fps(benchmark::State& state, double cpuStart)
{
  state.counters["fps"] = benchmark::Counter(
    static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["cpu_ms"] =
    (ProcessCpuMs() - cpuStart) / std::max<double>(1.0, static_cast<double>(state.iterations()));
}

void Still(benchmark::State& state)
{
  auto scene = MakeScene(false);
  const double cpu = ProcessCpuMs();
  for (auto _ : state)
  {
    scene->GetRenderWindow()->Render();
  }
  Fps(state, cpu);
}

void Interact(benchmark::State& state, int reduction, bool lod = false, double roadWidth = 0.0)
{
  auto scene = MakeScene(true);
  Clouds(*scene)->SetReductionFactor(std::max(reduction, 1));
  if (roadWidth > 0.0)
  {
    scene->FindSection<minibay::MapSection>()->SetInteractiveRoadWidth(roadWidth);
  }
  if (lod)
  {
    // The stand-ins are built at the first interaction, outside the timing.
    scene->SetInteracting(true);
    scene->GetRenderWindow()->Render();
  }
  if (reduction == 0)
  {
    // The floor: everything but the clouds.
    scene->FindSection<minibay::CloudsSection>()->GetVolume()->VisibilityOff();
  }
  vtkCamera* cam = scene->GetRenderer()->GetActiveCamera();
  const double cpu = ProcessCpuMs();
  int frame = 0;
  for (auto _ : state)
  {
    // Back and forth over 10 degrees, so that a longer run sees the same views.
    cam->Azimuth((frame++ / 20) % 2 == 0 ? 0.5 : -0.5);
    scene->GetRenderWindow()->Render();
  }
  Fps(state, cpu);
  state.SetLabel((reduction ? "clouds at 1/" + std::to_string(reduction) : std::string("no clouds")) +
    (lod ? ", interaction LOD" : "") +
    (roadWidth > 0.0 ? ", roads >= " + std::to_string(static_cast<int>(roadWidth)) + " m" : ""));
}

void Time(benchmark::State& state, bool moveGrid, int reduction, bool shadows = true)
{
  auto scene = MakeScene(moveGrid);
  Clouds(*scene)->SetReductionFactor(reduction);
  if (!shadows)
  {
    scene->GetContext().Atmosphere->SetCloudShadows(false);
  }
  double t = scene->TimeStart;
  const double cpu = ProcessCpuMs();
  for (auto _ : state)
  {
    t += 1.0;
    scene->SetTime(t);
    scene->GetRenderWindow()->Render();
  }
  Fps(state, cpu);
  state.SetLabel(std::string(moveGrid ? "grid moved" : "re-baked") + ", clouds at 1/" +
    std::to_string(reduction));
}

std::vector<unsigned char> Pixels(minibay::Scene& scene)
{
  vtkRenderWindow* win = scene.GetRenderWindow();
  const int* size = win->GetSize();
  vtkNew<vtkUnsignedCharArray> data;
  win->GetPixelData(0, 0, size[0] - 1, size[1] - 1, 0, data);
  return std::vector<unsigned char>(
    data->GetPointer(0), data->GetPointer(0) + static_cast<size_t>(size[0]) * size[1] * 3);
}

double Rmse(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b)
{
  double sum = 0.0;
  const size_t n = a.size() / 3;
  for (size_t i = 0; i < n; ++i)
  {
    const double la = 0.2126 * a[3 * i] + 0.7152 * a[3 * i + 1] + 0.0722 * a[3 * i + 2];
    const double lb = 0.2126 * b[3 * i] + 0.7152 * b[3 * i + 1] + 0.0722 * b[3 * i + 2];
    sum += (la - lb) * (la - lb);
  }
  return std::sqrt(sum / n);
}

void Fidelity(benchmark::State& state)
{
  for (auto _ : state)
  {
    auto scene = MakeScene(false);
    vtkMiniBayCloudMapper* m = Clouds(*scene);
    m->SetDitherFrame(0);
    scene->GetRenderWindow()->Render();
    const std::vector<unsigned char> today = Pixels(*scene);
    m->AccumulateOn();
    for (int i = 0; i < 32; ++i)
    {
      scene->GetRenderWindow()->Render();
    }
    state.counters["rmse_converged32_vs_today"] = Rmse(Pixels(*scene), today);
    m->AccumulateOff();
    for (int f : { 2, 4, 8 })
    {
      m->SetReductionFactor(f);
      m->SetDitherFrame(0);
      scene->GetRenderWindow()->Render();
      state.counters["rmse_1/" + std::to_string(f) + "_vs_today"] = Rmse(Pixels(*scene), today);
    }
    // Drift: the re-baked field at +60 s against the grid baked at 0 and moved.
    m->SetReductionFactor(1);
    m->DitheringOff();
    scene->SetTime(scene->TimeStart + 60.0);
    scene->GetRenderWindow()->Render();
    const std::vector<unsigned char> rebaked = Pixels(*scene);
    auto moved = MakeScene(true);
    Clouds(*moved)->DitheringOff();
    moved->SetTime(moved->TimeStart + 60.0);
    moved->GetRenderWindow()->Render();
    state.counters["rmse_moved60s_vs_rebaked"] = Rmse(Pixels(*moved), rebaked);
    // The interaction level of detail alone (clouds at full resolution, undithered).
    auto lod = MakeScene(false);
    Clouds(*lod)->SetDitherFrame(0);
    lod->GetRenderWindow()->Render();
    const std::vector<unsigned char> full = Pixels(*lod);
    lod->SetInteracting(true);
    lod->GetRenderWindow()->Render();
    state.counters["rmse_lod_vs_today"] = Rmse(Pixels(*lod), full);
    if (const char* png = std::getenv("MINIBAY_BENCH_LOD_PNG"))
    {
      minibay::WriteWindowPNG(lod->GetRenderWindow(), png); // to look at the interaction LOD
    }
  }
}
}

BENCHMARK(Still)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK_CAPTURE(Interact, Today, 1)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK_CAPTURE(Interact, Half, 2)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK_CAPTURE(Interact, Quarter, 4)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK_CAPTURE(Interact, NoClouds, 0)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK_CAPTURE(Interact, QuarterLOD, 4, true)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK_CAPTURE(Interact, QuarterLODRoads9m, 4, true, 9.0)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK_CAPTURE(Interact, EighthLOD, 8, true)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK_CAPTURE(Interact, NoCloudsLOD, 0, true)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK_CAPTURE(Time, Today, false, 1)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK_CAPTURE(Time, MoveGrid, true, 1)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK_CAPTURE(Time, MoveGridHalf, true, 2)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK_CAPTURE(Time, MoveGridQuarter, true, 4)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK_CAPTURE(Time, MoveGridQuarterNoShadows, true, 4, false)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK(Fidelity)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_MAIN();
