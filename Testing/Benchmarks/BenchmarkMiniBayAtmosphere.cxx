// SPDX-License-Identifier: BSD-3-Clause
// Cloud shadows and haze: what they add to a frame of the default scene.
//
// Data/scenes/sf.json at 1280x720 through the scene library, in one run:
//  - Frame/Plain:   haze off, cloud shadows off (today's picture);
//  - Frame/Air:     haze and cloud shadows on (the scene's look), the shadow
//                   map already built (a still scene, or a camera move);
//  - Drift/Plain and Drift/Air: the scene time advances every frame (the
//                   field re-bakes as it drifts; with shadows the map is rebuilt too);
//  - ShadowMapBuild: one rebuild of the shadow map for the baked field.
// Ratios Air/Plain are printed by scripts or read off the report (docs/atmosphere.md).
// Run: xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" build/bin/BenchmarkMiniBayAtmosphere
#include "MiniBayScene.h"

#include <benchmark/benchmark.h>
#include <vtkMiniBayAtmosphere.h>
#include <vtkMiniBayCloudShadowMap.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <cstdlib>
#include <memory>
#include <string>

namespace
{
std::string SceneFile()
{
  const char* src = std::getenv("MINIBAY_SOURCE_DIR");
  return std::string(src ? src : MINIBAY_BENCH_SOURCE_DIR) + "/Data/scenes/sf.json";
}

std::unique_ptr<minibay::Scene> MakeScene(bool air)
{
  auto scene = std::make_unique<minibay::Scene>();
  scene->Load(SceneFile());
  scene->Build(1280, 720, MINIBAY_BENCH_DEM_DIR);
  vtkMiniBayAtmosphere* a = scene->GetContext().Atmosphere;
  a->SetHaze(air);
  a->SetCloudShadows(air);
  scene->GetRenderWindow()->Render(); // shaders and the map built outside the timing
  return scene;
}

void Frame(benchmark::State& state, bool air)
{
  auto scene = MakeScene(air);
  for (auto _ : state)
  {
    scene->GetRenderWindow()->Render();
  }
  state.SetLabel(air ? "haze + cloud shadows" : "no atmosphere");
}

void Drift(benchmark::State& state, bool air)
{
  auto scene = MakeScene(air);
  double t = 0.0;
  for (auto _ : state)
  {
    t += 1.0;
    scene->SetTime(t);
    scene->GetRenderWindow()->Render();
  }
  state.SetLabel(air ? "haze + cloud shadows, clouds drifting" : "no atmosphere, clouds drifting");
}

void ShadowMapBuild(benchmark::State& state)
{
  auto scene = MakeScene(true);
  vtkMiniBayCloudShadowMap* map = scene->GetContext().Atmosphere->GetShadowMap();
  map->SetResolution(static_cast<int>(state.range(0)));
  for (auto _ : state)
  {
    map->Modified();
    map->SetResolution(static_cast<int>(state.range(0)) + 1); // force a rebuild
    map->Update(scene->GetRenderer());
    map->SetResolution(static_cast<int>(state.range(0)));
    map->Update(scene->GetRenderer());
  }
  state.SetLabel(std::to_string(map->GetWidth()) + " x " + std::to_string(map->GetHeight()) +
    " texels, two rebuilds per iteration");
}
}

BENCHMARK_CAPTURE(Frame, Plain, false)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK_CAPTURE(Frame, Air, true)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK_CAPTURE(Drift, Plain, false)->Unit(benchmark::kMillisecond)->MinTime(5.0);
BENCHMARK_CAPTURE(Drift, Air, true)->Unit(benchmark::kMillisecond)->MinTime(5.0);
BENCHMARK(ShadowMapBuild)->Arg(128)->Arg(256)->Arg(512)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
