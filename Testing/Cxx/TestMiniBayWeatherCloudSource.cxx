// SPDX-License-Identifier: BSD-3-Clause
// vtkMiniBayWeatherCloudSource on a blocky 2.5 km cover (the forecast's cell
// size): the covered fraction is the cover's mean, no cell edge shows in
// the density, the top is flat, nothing lies below the ground, the wind
// moves the layer; then the whole Bay from the NBM file (bake time, memory
// and voxel counts printed for docs/weather.md).
#include "MiniBayTestUtilities.h"
#include "vtkMiniBayFrame.h"
#include "vtkMiniBayWeatherCloudSource.h"
#include "vtkMiniBayWeatherReader.h"

#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkTimerLog.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace
{
constexpr double Cell = 2500.0; // the NBM's cells
constexpr int Cells = 16;       // 40 km a side

/// A cover grid of 2.5 km cells with values from 0 to 100 %, stamped in the default frame.
void BlockyCover(vtkImageData* image)
{
  image->SetExtent(0, Cells - 1, 0, Cells - 1, 0, 0);
  image->SetSpacing(Cell, Cell, Cell);
  image->SetOrigin(-20000.0, -20000.0, 0.0);
  vtkNew<vtkFloatArray> v;
  v->SetName("TCDC");
  v->SetNumberOfValues(Cells * Cells);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> pick(0, 10);
  for (int i = 0; i < Cells * Cells; ++i)
  {
    v->SetValue(i, 10.0f * pick(rng));
  }
  image->GetPointData()->SetScalars(v);
  double origin[3];
  vtkMiniBayFrame::GetDefaultOrigin(origin);
  vtkMiniBayFrame::StampFieldData(image, origin);
}

struct Columns
{
  int Nx = 0, Ny = 0, Nz = 0;
  std::vector<double> Sum;  ///< column-integrated density
  std::vector<int> TopK;    ///< highest k with density > 0, -1 for none
};

Columns Integrate(vtkImageData* out)
{
  Columns c;
  int d[3];
  out->GetDimensions(d);
  c.Nx = d[0];
  c.Ny = d[1];
  c.Nz = d[2];
  const float* p = vtkFloatArray::SafeDownCast(out->GetPointData()->GetScalars())->GetPointer(0);
  c.Sum.assign(size_t(c.Nx) * c.Ny, 0.0);
  c.TopK.assign(c.Sum.size(), -1);
  for (int k = 0; k < c.Nz; ++k)
  {
    for (size_t col = 0; col < c.Sum.size(); ++col)
    {
      const float v = p[size_t(k) * c.Sum.size() + col];
      c.Sum[col] += v;
      c.TopK[col] = v > 0.0f ? k : c.TopK[col];
    }
  }
  return c;
}

double CoveredFraction(const Columns& c)
{
  size_t covered = 0;
  for (double s : c.Sum)
  {
    covered += s > 0.0 ? 1 : 0;
  }
  return double(covered) / double(c.Sum.size());
}

/**
 * The largest over the mean of the column density's steps |D(i+1) - D(i)|
 * binned by their place within a 2.5 km cell: about 1 for a layer whose
 * cells do not show, large where the steps sit at the cells' edges.
 */
double EdgeConcentration(const Columns& c, double h, double x0)
{
  const int bins = int(Cell / h);
  std::vector<double> step(size_t(bins), 0.0);
  for (int j = 0; j < c.Ny; ++j)
  {
    for (int i = 0; i + 1 < c.Nx; ++i)
    {
      const size_t n = size_t(j) * c.Nx + i;
      const double x = x0 + (i + 0.5) * h + 20000.0; // from the first cell's center
      const int b = int(std::floor(std::fmod(x + 0.5 * Cell, Cell) / h)) % bins;
      step[size_t(b)] += std::abs(c.Sum[n + 1] - c.Sum[n]);
    }
  }
  double mean = 0.0, most = 0.0;
  for (double s : step)
  {
    mean += s / bins;
    most = std::max(most, s);
  }
  return most / mean;
}
}

int TestMiniBayWeatherCloudSource(int, char*[])
{
  vtkNew<vtkImageData> cover;
  BlockyCover(cover);
  double mean = 0.0;
  for (int i = 0; i < Cells * Cells; ++i)
  {
    mean += cover->GetPointData()->GetScalars()->GetComponent(i, 0) / (100.0 * Cells * Cells);
  }
  vtkNew<vtkMiniBayWeatherCloudSource> layer;
  layer->SetInputData(cover);
  layer->SetVoxelSize(100.0);
  layer->SetVerticalVoxelSize(25.0);
  layer->SetBaseAltitude(50.0);
  layer->SetTopAltitude(450.0);
  layer->Update();
  vtkImageData* out = layer->GetOutput();
  MINIBAY_CHECK(out->GetPointData()->GetScalars() &&
    std::string(out->GetPointData()->GetScalars()->GetName()) == "density");
  MINIBAY_CHECK(layer->GetGrid() && layer->GetGrid()->activeVoxelCount() > 0);
  const Columns c = Integrate(out);
  double range[2];
  out->GetPointData()->GetScalars()->GetRange(range);
  MINIBAY_CHECK(range[0] >= 0.0 && range[1] <= 1.0 && range[1] > 0.5);

  // The covered fraction is the cover's: within 3 percentage points over
  // 40 km (the noise's 1.5 km features give about 700 independent samples).
  const double fraction = CoveredFraction(c);
  std::cout << "cover mean " << mean << ", covered fraction " << fraction << "\n";
  MINIBAY_CHECK_NEAR(fraction, mean, 0.03);

  // No 2.5 km blocks: the steps of the column density are spread evenly
  // over the place within a cell (at most 1.5 times their mean in any
  // 100 m bin); cells drawn as blocks put their steps at the edges.
  const double concentration = EdgeConcentration(c, 100.0, out->GetBounds()[0]);
  std::cout << "largest / mean step by place in a cell " << concentration << "\n";
  MINIBAY_CHECK(concentration < 1.5);
  // The same measure sees blocks: the cells copied onto a 100 m grid (the
  // layer's B-spline over 100 m cells keeps them as blocks).
  vtkNew<vtkImageData> blocks;
  blocks->SetExtent(0, 399, 0, 399, 0, 0);
  blocks->SetSpacing(100.0, 100.0, 100.0);
  blocks->SetOrigin(-21200.0, -21200.0, 0.0);
  vtkNew<vtkFloatArray> bv;
  bv->SetNumberOfValues(400 * 400);
  for (int j = 0; j < 400; ++j)
  {
    for (int i = 0; i < 400; ++i)
    {
      const int ci = std::min(Cells - 1, (i * 100 + 50) / 2500);
      const int cj = std::min(Cells - 1, (j * 100 + 50) / 2500);
      bv->SetValue(j * 400 + i, float(cover->GetPointData()->GetScalars()->GetComponent(cj * Cells + ci, 0)));
    }
  }
  blocks->GetPointData()->SetScalars(bv);
  blocks->GetFieldData()->ShallowCopy(cover->GetFieldData());
  vtkNew<vtkMiniBayWeatherCloudSource> blocky;
  blocky->SetInputData(blocks);
  blocky->Update();
  const double blockyConcentration =
    EdgeConcentration(Integrate(blocky->GetOutput()), 100.0, blocky->GetOutput()->GetBounds()[0]);
  std::cout << "the same for cells drawn as blocks " << blockyConcentration << "\n";
  MINIBAY_CHECK(blockyConcentration > 2.0);

  // Flat top: every cloudy column ends within one voxel of the same
  // height (the frame scales altitudes with latitude: 450 m is 449.6 to
  // 450.4 m of scene z across these 40 km), at most at 450 m.
  int top = -1, lowest = 1 << 30;
  for (int k : c.TopK)
  {
    top = std::max(top, k);
    lowest = k >= 0 ? std::min(lowest, k) : lowest;
  }
  const double topZ = (out->GetExtent()[4] + top) * 25.0;
  std::cout << "highest cloudy voxels at " << topZ << " m, lowest column top "
            << (out->GetExtent()[4] + lowest) * 25.0 << " m\n";
  MINIBAY_CHECK(topZ <= 450.0 * 1.001 && topZ >= 450.0 - 2 * 25.0);
  MINIBAY_CHECK(top - lowest <= 1);

  // The ground: a ridge across the layer, 600 m high at its crest.
  auto ridge = [](double x, double, double& z) {
    z = 600.0 * std::exp(-x * x / (2.0 * 1500.0 * 1500.0));
    return true;
  };
  layer->SetGroundFunction(ridge);
  layer->Update();
  const float* d = vtkFloatArray::SafeDownCast(out->GetPointData()->GetScalars())->GetPointer(0);
  const int* e = out->GetExtent();
  size_t below = 0, crest = 0;
  for (int k = e[4]; k <= e[5]; ++k)
  {
    for (int j = e[2]; j <= e[3]; ++j)
    {
      for (int i = e[0]; i <= e[1]; ++i)
      {
        const size_t n = size_t(k - e[4]) * c.Nx * c.Ny + size_t(j - e[2]) * c.Nx + size_t(i - e[0]);
        double g = 0.0;
        ridge(i * 100.0, j * 100.0, g);
        below += d[n] > 0.0f && k * 25.0 <= g ? 1 : 0;
        crest += d[n] > 0.0f && std::abs(i * 100.0) < 500.0 ? 1 : 0;
      }
    }
  }
  std::cout << below << " cloudy voxels at or below the ground, " << crest << " on the crest\n";
  MINIBAY_CHECK(below == 0 && crest == 0);
  layer->SetGroundFunction(nullptr);

  // The wind moves the pattern, the fraction stays.
  layer->SetWindSpeed(0.01);
  layer->SetTime(600.0);
  layer->Update();
  const Columns moved = Integrate(layer->GetOutput());
  double change = 0.0;
  for (size_t n = 0; n < c.Sum.size(); ++n)
  {
    change += std::abs(moved.Sum[n] - c.Sum[n]) / double(c.Sum.size());
  }
  std::cout << "mean column change after 600 s of wind " << change << ", fraction "
            << CoveredFraction(moved) << "\n";
  MINIBAY_CHECK(change > 0.5);
  MINIBAY_CHECK_NEAR(CoveredFraction(moved), mean, 0.03);

  // The whole Bay from the forecast: measured, not asserted beyond the fraction.
  const std::string file = minibay_test::Env("MINIBAY_WEATHER_DIR") + "/nbm-multilevel-tcdc.grib2";
  if (!minibay_test::FileExists(file))
  {
    std::cout << "no " << file << ": the Bay's layer not measured\n";
    return EXIT_SUCCESS;
  }
  vtkNew<vtkMiniBayWeatherReader> reader;
  reader->SetFileName(file.c_str());
  reader->SetVariable("TCDC");
  reader->Update();
  vtkNew<vtkMiniBayWeatherCloudSource> bay;
  bay->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  bay->Update();
  timer->StopTimer();
  const Columns b = Integrate(bay->GetOutput());
  double bayMean = 0.0;
  vtkDataArray* tcdc = reader->GetOutput()->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < tcdc->GetNumberOfTuples(); ++i)
  {
    bayMean += tcdc->GetComponent(i, 0) / (100.0 * tcdc->GetNumberOfTuples());
  }
  const double dense = bay->GetVoxelCount() * 4.0 / (1024.0 * 1024.0);
  std::cout << "Bay layer: " << b.Nx << " x " << b.Ny << " x " << b.Nz << " voxels, dense "
            << dense << " MiB, sparse grid " << bay->GetGrid()->memUsage() / (1024.0 * 1024.0)
            << " MiB, " << bay->GetCloudyVoxelCount() << " cloudy voxels, bake "
            << timer->GetElapsedTime() << " s; cover mean " << bayMean << ", covered fraction "
            << CoveredFraction(b) << "\n";
  MINIBAY_CHECK_NEAR(CoveredFraction(b), bayMean, 0.03);
  return EXIT_SUCCESS;
}
