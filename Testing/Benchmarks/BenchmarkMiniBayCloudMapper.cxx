// SPDX-License-Identifier: BSD-3-Clause
// Frame time of vtkMiniBayCloudMapper against vtkOpenGLGPUVolumeRayCastMapper
// (composite, shading on, linear density -> opacity, same sample distance)
// and OpenVDB's vdb_render (same grid exported as .vdb, same step in voxels),
// with the same 128^3 grid, window and camera; and how frame time grows with
// window size and step count. Run under Xvfb:
//   xvfb-run -a build/bin/MiniBayCloudMapperBenchmark
#include "MiniBayCloudTestGrid.h"

#include <MiniBayAtomicFile.h>

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkMiniBayCloudMapper.h>
#include <vtkNew.h>
#include <vtkOpenGLGPUVolumeRayCastMapper.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkPiecewiseFunction.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <benchmark/benchmark.h>

#ifdef MINIBAY_HAVE_OPENVDB
#include <openvdb/openvdb.h>
#include <openvdb/tools/Dense.h>
#endif

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace
{
constexpr int GridSize = 128;
const double CameraPosition[3] = { 0.0, -3.2, 0.6 };
const double SunDirection[3] = { 0.6, -0.4, 0.7 };

vtkImageData* Grid()
{
  static vtkSmartPointer<vtkImageData> grid = minibay_test::MakeCloudGrid(GridSize, 1.0);
  return grid;
}

// Bounding-sphere radius of the grid: half its diagonal.
double Radius()
{
  return std::sqrt(3.0);
}

struct Scene
{
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkVolume> Volume;

  Scene(int size, vtkAbstractVolumeMapper* mapper)
  {
    this->Volume->SetMapper(mapper);
    this->Renderer->AddVolume(this->Volume);
    this->Renderer->SetBackground(0.36, 0.58, 0.85);
    minibay_test::AddSun(this->Renderer, SunDirection[0], SunDirection[1], SunDirection[2]);
    this->Window->SetMultiSamples(0);
    this->Window->OffScreenRenderingOn();
    this->Window->SetSize(size, size);
    this->Window->AddRenderer(this->Renderer);
    vtkCamera* cam = this->Renderer->GetActiveCamera();
    cam->SetPosition(CameraPosition[0], CameraPosition[1], CameraPosition[2]);
    cam->SetFocalPoint(0, 0, 0);
    cam->SetViewUp(0, 0, 1);
    cam->SetViewAngle(45);
    this->Renderer->ResetCameraClippingRange();
    this->Window->Render(); // uploads, shader compiles
  }

  void Frame()
  {
    this->Window->Render();
    vtkOpenGLRenderWindow::SafeDownCast(this->Window)->WaitForCompletion();
  }
};

void Run(benchmark::State& state, Scene& scene)
{
  for (auto _ : state)
  {
    scene.Frame();
  }
  state.counters["pixels"] = static_cast<double>(state.range(0) * state.range(0));
}

// Our mapper. range(0): window side, range(1): steps across the diameter
// (0: the default, 0.02 R = 100 steps), range(2): 1 clips to the box.
void BM_MiniBayCloudMapper(benchmark::State& state)
{
  vtkNew<vtkMiniBayCloudMapper> mapper;
  mapper->SetInputData(Grid());
  if (state.range(1) > 0)
  {
    mapper->SetSteps(static_cast<int>(state.range(1)));
  }
  if (state.range(2))
  {
    mapper->SetBoundsShapeToBox();
  }
  Scene scene(static_cast<int>(state.range(0)), mapper);
  Run(state, scene);
}

void BM_MiniBayCloudMapperPhysicallyBased(benchmark::State& state)
{
  vtkNew<vtkMiniBayCloudMapper> mapper;
  mapper->SetInputData(Grid());
  mapper->SetLightingModeToPhysicallyBased();
  Scene scene(static_cast<int>(state.range(0)), mapper);
  Run(state, scene);
}

// VTK's GPU ray caster, sample distance matched to our default step (0.02 R).
void BM_VTKGPURayCast(benchmark::State& state)
{
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> mapper;
  mapper->SetInputData(Grid());
  mapper->SetBlendModeToComposite();
  mapper->AutoAdjustSampleDistancesOff();
  mapper->SetSampleDistance(static_cast<float>(0.02 * Radius()));
  vtkNew<vtkPiecewiseFunction> opacity;
  // Our opacity per step at density d: 1 - exp(-10 d 0.02) ~ 0.18 d.
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(1.0, 0.18);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 1, 1, 1);
  color->AddRGBPoint(1.0, 1, 1, 1);
  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacity(opacity);
  property->SetColor(color);
  property->SetScalarOpacityUnitDistance(0.02 * Radius());
  property->ShadeOn();
  property->SetInterpolationTypeToLinear();
  Scene scene(static_cast<int>(state.range(0)), mapper);
  scene.Volume->SetProperty(property);
  scene.Window->Render();
  Run(state, scene);
}

#ifdef MINIBAY_HAVE_OPENVDB
// The same grid as a fog volume, 1 unit per voxel; vdb_render marches it with
// the same step in voxels (0.02 R).
std::string WriteVdb()
{
  static std::string path;
  if (!path.empty())
  {
    return path;
  }
  openvdb::initialize();
  vtkImageData* grid = Grid();
  auto* values = static_cast<float*>(grid->GetPointData()->GetScalars()->GetVoidPointer(0));
  openvdb::CoordBBox box(openvdb::Coord(0), openvdb::Coord(GridSize - 1));
  openvdb::tools::Dense<float, openvdb::tools::LayoutXYZ> dense(box, values);
  openvdb::FloatGrid::Ptr vdb = openvdb::FloatGrid::create(0.0f);
  openvdb::tools::copyFromDense(dense, *vdb, 0.0f);
  vdb->setName("density");
  vdb->setGridClass(openvdb::GRID_FOG_VOLUME);
  const double h = 2.0 / (GridSize - 1);
  vdb->setTransform(openvdb::math::Transform::createLinearTransform(h));
  // Center the grid on the origin like the VTK one.
  vdb->transform().postTranslate(openvdb::Vec3d(-1.0, -1.0, -1.0));
  const std::string target = "/tmp/minibay-cloud-benchmark.vdb";
  std::string error;
  if (!minibay::WriteFileAtomically(
        target,
        [&](const std::string& temp, std::string&)
        {
          openvdb::io::File(temp).write({ vdb });
          return true;
        },
        error))
  {
    std::fprintf(stderr, "%s: cannot write: %s\n", target.c_str(), error.c_str());
    return std::string();
  }
  path = target;
  return path;
}

void BM_VdbRender(benchmark::State& state)
{
  const std::string vdb = WriteVdb();
  if (vdb.empty())
  {
    state.SkipWithError("cannot write the OpenVDB grid");
    return;
  }
  const double stepVoxels = 0.02 * Radius() * (GridSize - 1) / 2.0;
  char command[1024];
  std::snprintf(command, sizeof(command),
    "vdb_render %s /tmp/minibay-cloud-benchmark.ppm -res %dx%d -translate %g,%g,%g "
    "-lookat 0,0,0 -up 0,0,1 -fov 45 -step %g -shadowstep %g -light %g,%g,%g,1,1,1 -cpus 0 "
    ">/dev/null 2>&1",
    vdb.c_str(), static_cast<int>(state.range(0)), static_cast<int>(state.range(0)),
    CameraPosition[0], CameraPosition[1], CameraPosition[2], stepVoxels, stepVoxels * 2.0,
    SunDirection[0], SunDirection[1], SunDirection[2]);
  for (auto _ : state)
  {
    if (std::system(command) != 0)
    {
      state.SkipWithError("vdb_render failed (is libopenvdb-tools installed?)");
      break;
    }
  }
  state.counters["pixels"] = static_cast<double>(state.range(0) * state.range(0));
}
BENCHMARK(BM_VdbRender)->Arg(256)->Arg(512)->Arg(1024)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
#endif
}

BENCHMARK(BM_MiniBayCloudMapper)
  ->Args({ 256, 0, 0 })
  ->Args({ 512, 0, 0 })
  ->Args({ 1024, 0, 0 })
  ->Args({ 512, 0, 1 })
  ->Args({ 512, 25, 0 })
  ->Args({ 512, 50, 0 })
  ->Args({ 512, 200, 0 })
  ->Args({ 512, 400, 0 })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime()
  ->Iterations(5);
BENCHMARK(BM_MiniBayCloudMapperPhysicallyBased)
  ->Arg(512)
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime()
  ->Iterations(5);
BENCHMARK(BM_VTKGPURayCast)
  ->Arg(256)
  ->Arg(512)
  ->Arg(1024)
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime()
  ->Iterations(5);

BENCHMARK_MAIN();
