// SPDX-License-Identifier: BSD-3-Clause
// Models benchmarks. Compare in one run (ratios in docs/models.md):
// - a frame of 1,000 BART cars drawn by the shipped `trains` section (a
//   minibay::Scene loaded from a scene file: vtkMiniBayTrainSource per line,
//   one vtkGlyph3DMapper per car part) vs the same cars, at the same poses,
//   as 1,000 actors (one vtkCompositePolyDataMapper2 actor per car, sharing
//   one model), still and with the scene time advanced every frame;
// - scene-catalog updates with 10,000 entries: one entry moved and its
//   output updated, against 100 entries (constant time), against pulling
//   every entry's output, and against re-executing every placement.
// Run: xvfb-run -a -s "-screen 0 1280x1024x24" build/bin/BenchmarkMiniBayModels
#include "MiniBayScene.h"
#include "MiniBayTestUtilities.h"
#include "MiniBayTrainsSection.h"

#include "vtkActor.h"
#include "vtkCompositePolyDataMapper2.h"
#include "vtkCubeSource.h"
#include "vtkDataArray.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkMiniBayFrame.h"
#include "vtkMiniBayGLTFModelReader.h"
#include "vtkMiniBayModelPlacement.h"
#include "vtkMiniBaySceneCatalog.h"
#include "vtkMiniBayTrainSource.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <sys/stat.h>

namespace
{
/// 25 lines (tracks 30 m apart) of 5 eight-car trains: 1,000 cars.
constexpr int Lines = 25, TrainsPerLine = 5, CarsPerTrain = 8;
constexpr int Cars = Lines * TrainsPerLine * CarsPerTrain;
/// Scene time of the first frame: every train is running, none has arrived.
constexpr double StartTime = 0.0;

std::string SourceDir()
{
  return minibay_test::Env("MINIBAY_SOURCE_DIR", MINIBAY_SOURCE_DIR_DEFAULT);
}

nlohmann::json LonLat(const double origin[3], double x, double y, double z)
{
  const double xyz[3] = { x, y, z };
  double lla[3];
  vtkMiniBayFrame::SceneToGeographic(origin, xyz, lla);
  return { { "lon", lla[0] }, { "lat", lla[1] }, { "alt", lla[2] } };
}

/**
 * A scene file whose `trains` section runs 1,000 cars over about 1.1 km x
 * 750 m: each line is a straight 2 km track heading east; its trains left
 * the west end 20 to 60 s before StartTime, 10 s apart.
 */
std::string TrainsScene()
{
  const double origin[3] = { -122.4375, 37.75, 0.0 };
  nlohmann::json scene;
  scene["description"] = "BenchmarkMiniBayModels: 1,000 instanced BART cars";
  scene["origin"] = { { "lon", origin[0] }, { "lat", origin[1] }, { "alt", origin[2] } };
  scene["camera"] = { { "eye", LonLat(origin, 620, -650, 650) },
    { "lookAt", LonLat(origin, 620, 375, 0) }, { "fov", 50 } };
  scene["models"] = nlohmann::json::array(
    { { { "id", "car" }, { "file", SourceDir() + "/Data/models/bart_car.glb" },
      { "show", false } } });
  nlohmann::json lines = nlohmann::json::array();
  for (int l = 0; l < Lines; ++l)
  {
    const double y = 30.0 * l;
    nlohmann::json trains = nlohmann::json::array();
    for (int t = 0; t < TrainsPerLine; ++t)
    {
      trains.push_back({ { "depart", StartTime - 20.0 - 10.0 * t } });
    }
    lines.push_back({ { "idPrefix", "L" + std::to_string(l) }, { "altitude", "absolute" },
      { "cars", CarsPerTrain },
      { "route", { LonLat(origin, 0, y, 0), LonLat(origin, 2000, y, 0) } },
      { "stations",
        { { { "name", "West" }, { "lon", LonLat(origin, 0, y, 0)["lon"] },
            { "lat", LonLat(origin, 0, y, 0)["lat"] } },
          { { "name", "East" }, { "lon", LonLat(origin, 2000, y, 0)["lon"] },
            { "lat", LonLat(origin, 2000, y, 0)["lat"] } } } },
      { "trains", trains } });
  }
  scene["trains"] = { { "model", "car" }, { "lines", lines } };
  const std::string path = minibay_test::Temp("benchmark_models_trains.json");
  std::ofstream(path) << scene.dump(2);
  return path;
}

/**
 * The scene as `minibay render` builds it, at StartTime, 800x600 offscreen.
 * Its DEM folder holds no DEMs, so the terrain section (on by default) adds
 * nothing and the frame holds the cars alone.
 */
std::unique_ptr<minibay::Scene> BuildScene()
{
  const std::string noDems = minibay_test::Temp("benchmark_models_no_dems");
  mkdir(noDems.c_str(), 0755);
  auto scene = std::make_unique<minibay::Scene>();
  scene->Load(TrainsScene());
  scene->Build(800, 600, noDems);
  scene->SetTime(StartTime);
  return scene;
}

/// Every car the trains section draws: one vertex per car, in the scene frame.
vtkIdType CountCars(minibay::Scene& scene)
{
  vtkIdType n = 0;
  for (const auto& source : scene.FindSection<minibay::TrainsSection>()->GetSources())
  {
    n += source->GetOutput()->GetNumberOfPoints();
  }
  return n;
}

/// The BART car, converted to scene axes (Z up, +Y forward) at the scene's scale.
vtkSmartPointer<vtkMultiBlockDataSet> Car(double scale)
{
  vtkNew<vtkMiniBayGLTFModelReader> reader;
  reader->SetFileName((SourceDir() + "/Data/models/bart_car.glb").c_str());
  reader->Update();
  vtkNew<vtkTransform> t;
  vtkMiniBayModelPlacement::SceneAxesTransform(vtkMiniBayModelPlacement::GLTF_Y_UP, scale, t);
  auto out = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  vtkMultiBlockDataSet* in = reader->GetOutput();
  for (unsigned int b = 0; b < in->GetNumberOfBlocks(); ++b)
  {
    vtkNew<vtkTransformPolyDataFilter> tf;
    tf->SetInputData(in->GetBlock(b));
    tf->SetTransform(t);
    tf->Update();
    vtkNew<vtkPolyData> part;
    part->DeepCopy(tf->GetOutput());
    out->SetBlock(b, part);
  }
  return out;
}

/**
 * The peer: the trains section's cars as separate actors, one composite
 * mapper actor per car (sharing one model), posed from the train sources'
 * output (position and Orientation quaternion) after every time step. The
 * section's own instanced actors are hidden.
 */
struct Separate
{
  std::vector<vtkSmartPointer<vtkActor>> Actors;
  vtkNew<vtkCompositePolyDataMapper2> Mapper;
  minibay::TrainsSection* Trains;

  void Pose()
  {
    size_t a = 0;
    for (const auto& source : this->Trains->GetSources())
    {
      vtkPolyData* cars = source->GetOutput();
      vtkDataArray* orientation = cars->GetPointData()->GetArray("Orientation");
      for (vtkIdType i = 0; i < cars->GetNumberOfPoints() && a < this->Actors.size(); ++i, ++a)
      {
        double p[3], q[4], r[3][3];
        cars->GetPoint(i, p);
        orientation->GetTuple(i, q);
        vtkMath::QuaternionToMatrix3x3(q, r);
        vtkNew<vtkMatrix4x4> m;
        for (int row = 0; row < 3; ++row)
        {
          for (int col = 0; col < 3; ++col)
          {
            m->SetElement(row, col, r[row][col]);
          }
          m->SetElement(row, 3, p[row]);
        }
        this->Actors[a]->SetUserMatrix(m);
      }
    }
  }

  explicit Separate(minibay::Scene& scene)
    : Trains(scene.FindSection<minibay::TrainsSection>())
  {
    for (const auto& actor : this->Trains->GetActors())
    {
      actor->VisibilityOff();
    }
    const minibay::SceneContext& ctx = scene.GetContext();
    this->Mapper->SetInputDataObject(Car(ctx.Frame->AltitudeScale(ctx.Frame->GetOrigin()[1])));
    this->Mapper->ScalarVisibilityOn();
    this->Mapper->SetScalarModeToUsePointFieldData();
    this->Mapper->SelectColorArray("Colors");
    this->Mapper->SetColorModeToDirectScalars();
    for (vtkIdType i = 0; i < CountCars(scene); ++i)
    {
      auto actor = vtkSmartPointer<vtkActor>::New();
      actor->SetMapper(this->Mapper);
      scene.GetRenderer()->AddActor(actor);
      this->Actors.push_back(actor);
    }
    this->Pose();
  }
};

void Frame(minibay::Scene& scene)
{
  scene.GetRenderWindow()->Render();
  scene.GetRenderWindow()->WaitForCompletion();
}

/// Frames of the scene; with state.range(0) != 0 the scene time advances 0.05 s per frame.
template <class AfterTimeStep>
void RunFrames(benchmark::State& state, minibay::Scene& scene, AfterTimeStep afterTimeStep)
{
  const bool moving = state.range(0) != 0;
  Frame(scene);
  double t = StartTime;
  for (auto _ : state)
  {
    if (moving)
    {
      scene.SetTime(t += 0.05);
      afterTimeStep();
    }
    Frame(scene);
  }
  state.counters["cars"] = static_cast<double>(CountCars(scene));
}

void BM_Frame_Instanced1000Cars(benchmark::State& state)
{
  auto scene = BuildScene();
  if (CountCars(*scene) != Cars)
  {
    state.SkipWithError("the benchmark scene does not show 1,000 cars");
    return;
  }
  RunFrames(state, *scene, [] {});
  state.counters["draws_per_frame"] =
    static_cast<double>(scene->FindSection<minibay::TrainsSection>()->GetActors().size());
}
BENCHMARK(BM_Frame_Instanced1000Cars)->Arg(0)->Arg(1)->ArgName("moving")->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_Frame_Separate1000Actors(benchmark::State& state)
{
  auto scene = BuildScene();
  Separate cars(*scene);
  if (static_cast<int>(cars.Actors.size()) != Cars)
  {
    state.SkipWithError("the benchmark scene does not show 1,000 cars");
    return;
  }
  RunFrames(state, *scene, [&] { cars.Pose(); });
  state.counters["actors"] = static_cast<double>(cars.Actors.size());
}
BENCHMARK(BM_Frame_Separate1000Actors)->Arg(0)->Arg(1)->ArgName("moving")->Unit(benchmark::kMillisecond)->MinTime(2.0);

/// A catalog of n boxes, every placement executed once.
vtkSmartPointer<vtkMiniBaySceneCatalog> Catalog(int n)
{
  vtkNew<vtkCubeSource> cube;
  cube->Update();
  vtkNew<vtkPolyData> box;
  box->DeepCopy(cube->GetOutput());
  auto catalog = vtkSmartPointer<vtkMiniBaySceneCatalog>::New();
  catalog->AddEntries("obj", n, box);
  for (int i = 0; i < n; ++i)
  {
    const std::string id = vtkMiniBaySceneCatalog::ListId("obj", i);
    catalog->SetPosition(id, -122.45 + 1e-4 * (i % 100), 37.74 + 1e-4 * (i / 100), 0.0);
    catalog->GetPlacement(id)->Update();
  }
  return catalog;
}

/// The catalog's ids, in entry order.
std::vector<std::string> Ids(int n)
{
  std::vector<std::string> ids;
  for (int i = 0; i < n; ++i)
  {
    ids.push_back(vtkMiniBaySceneCatalog::ListId("obj", i));
  }
  return ids;
}

/// Every entry's placement, in entry order.
std::vector<vtkMiniBayModelPlacement*> Placements(vtkMiniBaySceneCatalog* catalog, int n)
{
  std::vector<vtkMiniBayModelPlacement*> all;
  for (const std::string& id : Ids(n))
  {
    all.push_back(catalog->GetPlacement(id));
  }
  return all;
}

void BM_CatalogUpdateOne(benchmark::State& state)
{
  const int n = static_cast<int>(state.range(0));
  auto catalog = Catalog(n);
  std::mt19937 rng(1);
  const std::vector<std::string> ids = Ids(n);
  double heading = 0.0;
  for (auto _ : state)
  {
    const std::string& id = ids[rng() % n];
    catalog->SetRotation(id, heading += 1.0, 0.0, 0.0);
    catalog->GetPlacement(id)->Update();
  }
}
BENCHMARK(BM_CatalogUpdateOne)->Arg(100)->Arg(10000)->ArgName("entries")->Unit(benchmark::kMicrosecond);

void BM_CatalogUpdateOnePullAll(benchmark::State& state)
{
  const int n = static_cast<int>(state.range(0));
  auto catalog = Catalog(n);
  const std::vector<vtkMiniBayModelPlacement*> all = Placements(catalog, n);
  double heading = 0.0;
  for (auto _ : state)
  {
    catalog->SetRotation("obj-7", heading += 1.0, 0.0, 0.0);
    for (auto* p : all)
    {
      p->Update(); // up to date except one: MTime checks
    }
  }
}
BENCHMARK(BM_CatalogUpdateOnePullAll)->Arg(10000)->ArgName("entries")->Unit(benchmark::kMicrosecond);

void BM_CatalogReexecuteAll(benchmark::State& state)
{
  const int n = static_cast<int>(state.range(0));
  auto catalog = Catalog(n);
  const std::vector<vtkMiniBayModelPlacement*> all = Placements(catalog, n);
  for (auto _ : state)
  {
    for (auto* p : all)
    {
      p->Modified(); // what a scene without per-entry MTime pays
      p->Update();
    }
  }
}
BENCHMARK(BM_CatalogReexecuteAll)->Arg(10000)->ArgName("entries")->Unit(benchmark::kMillisecond);

void BM_CatalogLookup(benchmark::State& state)
{
  const int n = static_cast<int>(state.range(0));
  auto catalog = Catalog(n);
  std::mt19937 rng(2);
  const std::vector<std::string> ids = Ids(n);
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(catalog->GetPlacement(ids[rng() % n]));
  }
}
BENCHMARK(BM_CatalogLookup)->Arg(100)->Arg(10000)->ArgName("entries");
}

BENCHMARK_MAIN();
