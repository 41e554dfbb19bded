// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayWeatherCloudSource.h"

#include "MiniBayCloudGrid.h"
#include "MiniBayInputFile.h"
#include "MiniBayTerrainProbe.h"
#include "MiniBayWeatherLayer.h"
#include "vtkMiniBayFrame.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkGenericCell.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkMiniBayWeatherCloudSource);

struct vtkMiniBayWeatherCloudSource::Internals
{
  std::function<bool(double, double, double&)> Ground;
  openvdb::FloatGrid::Ptr Grid;
  // The ground heights of the last bake, reused while the extent, the
  // terrain and the ground function stay (a new time re-bakes, the ground stays).
  std::vector<float> GroundHeights;
  int GroundExtent[6] = { 0, -1, 0, -1, 0, -1 };
  vtkPolyData* GroundTerrain = nullptr;
  vtkMTimeType GroundTerrainTime = 0;
  unsigned GroundGeneration = 0, CachedGeneration = ~0u;
};

namespace
{
void AddValue(vtkFieldData* fd, const char* name, double v)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(v);
  fd->AddArray(a);
}

/// The scene-lattice range [lo, hi] of points inside [a, b] at spacing h.
void LatticeRange(double a, double b, double h, int range[2])
{
  range[0] = static_cast<int>(std::ceil(a / h - 1e-9));
  range[1] = static_cast<int>(std::floor(b / h + 1e-9));
}

/// Scene z of altitude `alt` at scene y (the frame scales altitudes by latitude).
double SceneZ(const double origin[3], double y, double alt)
{
  double p[3] = { 0.0, y, 0.0 }, lla[3], xyz[3];
  vtkMiniBayFrame::SceneToGeographic(origin, p, lla);
  lla[2] = alt;
  vtkMiniBayFrame::GeographicToScene(origin, lla, xyz);
  return xyz[2];
}

/// TIME_STEPS / TIME_RANGE as vtkMiniBayCloudSource advertises them.
void AdvertiseTime(vtkInformation* outInfo, int count, const double range[2])
{
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  if (count <= 0)
  {
    return;
  }
  std::vector<double> steps(static_cast<size_t>(count));
  const double dt = count > 1 ? (range[1] - range[0]) / (count - 1) : 0.0;
  for (size_t i = 0; i < steps.size(); ++i)
  {
    steps[i] = range[0] + static_cast<double>(i) * dt;
  }
  steps.back() = count > 1 ? range[1] : range[0];
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), steps.data(), count);
  const double r[2] = { steps.front(), steps.back() };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), r, 2);
}

/// Terrain heights per column of `extent` (NaN off the terrain), in parallel.
void ProbeGround(const minibay::TerrainProbe& probe, const int extent[6], double h,
  std::vector<float>& ground)
{
  const long long nx = extent[1] - extent[0] + 1, ny = extent[3] - extent[2] + 1;
  tbb::parallel_for(tbb::blocked_range<long long>(0, ny), [&](const tbb::blocked_range<long long>& r) {
    vtkNew<vtkGenericCell> cell;
    for (long long j = r.begin(); j != r.end(); ++j)
    {
      for (long long i = 0; i < nx; ++i)
      {
        double z = 0.0;
        const bool on = probe.Height((extent[0] + i) * h, (extent[2] + j) * h, z, cell);
        ground[static_cast<size_t>(j * nx + i)] =
          on ? static_cast<float>(z) : std::numeric_limits<float>::quiet_NaN();
      }
    }
  });
}
}

//------------------------------------------------------------------------------
vtkMiniBayWeatherCloudSource::vtkMiniBayWeatherCloudSource()
  : Internal(new Internals)
{
  this->SetNumberOfInputPorts(2);
  // A layer tens of kilometers wide: 100 m columns, features of 1.5 km
  // (finest octave about 190 m), finer than the forecast's 2.5 km cells.
  this->VoxelSize = 100.0;
  this->Frequency = 1.0 / 1500.0;
}

//------------------------------------------------------------------------------
vtkMiniBayWeatherCloudSource::~vtkMiniBayWeatherCloudSource()
{
  this->SetCoverArrayName(nullptr);
}

//------------------------------------------------------------------------------
void vtkMiniBayWeatherCloudSource::SetGroundFunction(std::function<bool(double, double, double&)> g)
{
  this->Internal->Ground = std::move(g);
  ++this->Internal->GroundGeneration;
  this->Modified();
}

openvdb::FloatGrid::Ptr vtkMiniBayWeatherCloudSource::GetGrid() const
{
  return this->Internal->Grid;
}

//------------------------------------------------------------------------------
int vtkMiniBayWeatherCloudSource::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkMiniBayWeatherCloudSource::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  std::string error;
  if (!vtkMiniBayFrame::CheckValidOrigin(this->Origin, &error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  if (!(this->BaseAltitude < this->TopAltitude))
  {
    vtkErrorMacro("TopAltitude: " << this->TopAltitude << " m must be above BaseAltitude "
                                  << this->BaseAltitude << " m.");
    return 0;
  }
  if (!std::isfinite(this->TimeRange[0]) || !std::isfinite(this->TimeRange[1]) ||
    this->TimeRange[0] > this->TimeRange[1])
  {
    vtkErrorMacro("TimeRange: [" << this->TimeRange[0] << ", " << this->TimeRange[1]
                                 << "] s is not a finite, ordered range.");
    return 0;
  }
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  int in[6];
  double spacing[3], origin[3];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), in);
  inInfo->Get(vtkDataObject::SPACING(), spacing);
  inInfo->Get(vtkDataObject::ORIGIN(), origin);
  const double h = this->VoxelSize, hz = this->VerticalVoxelSize;
  int extent[6];
  LatticeRange(origin[0] + in[0] * spacing[0], origin[0] + in[1] * spacing[0], h, extent);
  LatticeRange(origin[1] + in[2] * spacing[1], origin[1] + in[3] * spacing[1], h, extent + 2);
  if (in[5] > in[4])
  {
    // A 3-D condensate: its own altitudes.
    LatticeRange(origin[2] + in[4] * spacing[2], origin[2] + in[5] * spacing[2], hz, extent + 4);
  }
  else
  {
    const double y[2] = { extent[2] * h, extent[3] * h };
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (double yy : y)
    {
      lo = std::min(lo, SceneZ(this->Origin, yy, this->BaseAltitude));
      hi = std::max(hi, SceneZ(this->Origin, yy, this->TopAltitude));
    }
    extent[4] = static_cast<int>(std::floor(lo / hz)) - 1;
    extent[5] = static_cast<int>(std::ceil(hi / hz)) + 1;
  }
  if (extent[1] < extent[0] || extent[3] < extent[2])
  {
    vtkErrorMacro("VoxelSize: " << h << " m leaves no column inside the cover grid.");
    return 0;
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const double out[3] = { h, h, hz }, zero[3] = { 0.0, 0.0, 0.0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::SPACING(), out, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), zero, 3);
  outInfo->Set(CAN_PRODUCE_SUB_EXTENT(), 1);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 1);
  AdvertiseTime(outInfo, this->NumberOfTimeSteps, this->TimeRange);
  return 1;
}

//------------------------------------------------------------------------------
int vtkMiniBayWeatherCloudSource::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The whole cover (it is small: a few hundred cells a side), the whole terrain.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  int whole[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), whole, 6);
  if (vtkInformation* t = inputVector[1]->GetInformationObject(0))
  {
    t->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
    t->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
  }
  return 1;
}

namespace
{
/// The cover grid of the input image; null with a one-line reason.
std::unique_ptr<minibay::CoverGrid> CoverOf(
  vtkImageData* image, const char* arrayName, double scale, std::string& error)
{
  vtkDataArray* a = arrayName && *arrayName ? image->GetPointData()->GetArray(arrayName)
                                            : image->GetPointData()->GetScalars();
  int ext[6];
  image->GetExtent(ext);
  const long long nx = ext[1] - ext[0] + 1, ny = ext[3] - ext[2] + 1;
  if (!a || a->GetNumberOfComponents() != 1 || nx <= 0 || ny <= 0 ||
    a->GetNumberOfTuples() != nx * ny * (ext[5] - ext[4] + 1))
  {
    error = std::string("CoverArrayName: the input has no one-component cover array ") +
      (arrayName && *arrayName ? std::string("'") + arrayName + "'" : "(no active scalars)") +
      " on a 2-D grid";
    return nullptr;
  }
  std::vector<float> v(static_cast<size_t>(nx * ny));
  for (vtkIdType n = 0; n < nx * ny; ++n)
  {
    v[static_cast<size_t>(n)] = static_cast<float>(a->GetComponent(n, 0)); // the lowest layer
  }
  const double* s = image->GetSpacing();
  const double* o = image->GetOrigin();
  if (!(s[0] > 0.0) || std::abs(s[0] - s[1]) > 1e-6 * s[0])
  {
    error = "the cover grid must have equal, positive x and y spacing";
    return nullptr;
  }
  return std::make_unique<minibay::CoverGrid>(
    v.data(), int(nx), int(ny), o[0] + ext[0] * s[0], o[1] + ext[2] * s[1], s[0], scale);
}

/// The dense bake's size against the budget and this process's memory.
bool CheckMemory(const int extent[6], double h, double hz, double budgetMiB, std::string& error)
{
  const double n[3] = { double(extent[1]) - extent[0] + 1, double(extent[3]) - extent[2] + 1,
    double(extent[5]) - extent[4] + 1 };
  const double bytes = n[0] * n[1] * n[2] * sizeof(float);
  const double memory = static_cast<double>(minibay::MemoryLimit());
  std::ostringstream e;
  e << "MemoryBudget: " << n[0] << " x " << n[1] << " x " << n[2] << " voxels at " << h << " x "
    << h << " x " << hz << " m need " << bytes / double(minibay::MiB) << " MiB";
  if (bytes > budgetMiB * double(minibay::MiB))
  {
    error = e.str() + ", over the budget of " + std::to_string(budgetMiB) +
      " MiB (raise VoxelSize or MemoryBudget).";
    return false;
  }
  if (memory > 0.0 && 2.0 * bytes > memory)
  {
    error = e.str() + ", which with their sparse grid exceeds this process's memory (raise VoxelSize).";
    return false;
  }
  return true;
}
}

//------------------------------------------------------------------------------
int vtkMiniBayWeatherCloudSource::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* cover = vtkImageData::GetData(inputVector[0], 0);
  vtkPolyData* terrain = vtkPolyData::GetData(inputVector[1], 0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  this->Internal->Grid = nullptr;
  std::string error;
  if (!vtkMiniBayFrame::CheckOrigin(cover, this->Origin, &error) ||
    (terrain && !vtkMiniBayFrame::CheckOrigin(terrain, this->Origin, &error)))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  const bool condensate = cover->GetExtent()[5] > cover->GetExtent()[4];
  std::unique_ptr<minibay::CoverGrid> grid =
    condensate ? nullptr : CoverOf(cover, this->CoverArrayName, this->CoverScale, error);
  int extent[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
  const double h = this->VoxelSize, hz = this->VerticalVoxelSize;
  if ((!condensate && !grid) || (condensate && !cover->GetPointData()->GetScalars()) ||
    !CheckMemory(extent, h, hz, this->MemoryBudget, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  double t = 0.0;
  if (!this->RequestedTime(outInfo, t))
  {
    return 0;
  }
  const long long nx = extent[1] - extent[0] + 1, ny = extent[3] - extent[2] + 1;
  const long long nz = extent[5] - extent[4] + 1;
  auto density = vtkSmartPointer<vtkFloatArray>::New();
  density->SetName(DensityArrayName());
  try
  {
    std::vector<float> ground;
    this->Ground(terrain, extent, ground);
    const vtkIdType count = static_cast<vtkIdType>(std::max(0LL, nx * ny * nz));
    if (!density->SetNumberOfValues(count) || (count > 0 && !density->GetPointer(0)))
    {
      throw std::bad_alloc();
    }
    float* out = count > 0 ? density->GetPointer(0) : nullptr;
    if (condensate)
    {
      this->BakeCondensate(cover, extent, ground, out);
    }
    else
    {
      this->BakeLayer(*grid, t, extent, ground, out);
    }
    const double origin[3] = { 0.0, 0.0, 0.0 }, spacing[3] = { h, h, hz };
    this->Internal->Grid = minibay::MakeDensityGrid(
      out, extent, origin, spacing, nullptr, DensityArrayName(), this->NumberOfThreads);
    this->VoxelCount = static_cast<double>(count);
    this->CloudyVoxelCount = static_cast<double>(this->Internal->Grid->activeVoxelCount());
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro("MemoryBudget: out of memory baking the weather layer.");
    return 0;
  }
  ++this->BakeCount;
  this->BakedTime = t;
  output->SetExtent(extent);
  output->SetSpacing(h, h, hz);
  output->SetOrigin(0.0, 0.0, 0.0);
  output->GetPointData()->SetScalars(density);
  output->GetFieldData()->Initialize();
  this->Stamp(output, t, grid ? grid->Mean() : std::nan(""));
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), t);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMiniBayWeatherCloudSource::Ground(
  vtkPolyData* terrain, const int extent[6], std::vector<float>& ground)
{
  Internals& I = *this->Internal;
  const vtkMTimeType terrainTime = terrain ? terrain->GetMTime() : 0;
  if (I.CachedGeneration == I.GroundGeneration && I.GroundTerrain == terrain &&
    I.GroundTerrainTime == terrainTime && std::equal(extent, extent + 4, I.GroundExtent))
  {
    ground = I.GroundHeights;
    return;
  }
  this->ProbeColumns(terrain, extent, ground);
  I.GroundHeights = ground;
  std::copy(extent, extent + 6, I.GroundExtent);
  I.GroundTerrain = terrain;
  I.GroundTerrainTime = terrainTime;
  I.CachedGeneration = I.GroundGeneration;
}

//------------------------------------------------------------------------------
void vtkMiniBayWeatherCloudSource::ProbeColumns(
  vtkPolyData* terrain, const int extent[6], std::vector<float>& ground) const
{
  ground.clear();
  const long long nx = extent[1] - extent[0] + 1, ny = extent[3] - extent[2] + 1;
  const std::shared_ptr<const minibay::TerrainProbe> probe =
    terrain ? minibay::TerrainProbe::For(terrain) : nullptr;
  if ((!probe && !this->Internal->Ground) || nx <= 0 || ny <= 0)
  {
    return;
  }
  ground.assign(static_cast<size_t>(nx * ny), std::numeric_limits<float>::quiet_NaN());
  if (probe)
  {
    ProbeGround(*probe, extent, this->VoxelSize, ground);
    return;
  }
  for (long long j = 0; j < ny; ++j)
  {
    for (long long i = 0; i < nx; ++i)
    {
      double z = 0.0;
      if (this->Internal->Ground((extent[0] + i) * this->VoxelSize, (extent[2] + j) * this->VoxelSize, z))
      {
        ground[static_cast<size_t>(j * nx + i)] = static_cast<float>(z);
      }
    }
  }
}

//------------------------------------------------------------------------------
void vtkMiniBayWeatherCloudSource::BakeLayer(const minibay::CoverGrid& cover, double t,
  const int extent[6], const std::vector<float>& ground, float* out) const
{
  const size_t ny = static_cast<size_t>(std::max(0, extent[3] - extent[2] + 1));
  std::vector<double> base(ny), top(ny);
  for (size_t j = 0; j < ny; ++j)
  {
    const double y = (extent[2] + double(j)) * this->VoxelSize;
    base[j] = SceneZ(this->Origin, y, this->BaseAltitude);
    top[j] = SceneZ(this->Origin, y, this->TopAltitude);
  }
  const minibay::WeatherLayer layer(cover, this->NoiseParameters(), this->LayerParameters());
  layer.Bake(t, this->VoxelSize, this->VerticalVoxelSize, extent,
    ground.empty() ? nullptr : ground.data(), base, top, out, this->NumberOfThreads);
}

//------------------------------------------------------------------------------
void vtkMiniBayWeatherCloudSource::BakeCondensate(
  vtkImageData* input, const int extent[6], const std::vector<float>& ground, float* out) const
{
  vtkDataArray* q = input->GetPointData()->GetScalars();
  std::vector<float> values(static_cast<size_t>(q->GetNumberOfTuples()));
  for (vtkIdType n = 0; n < q->GetNumberOfTuples(); ++n)
  {
    values[static_cast<size_t>(n)] = static_cast<float>(q->GetComponent(n, 0));
  }
  int dims[3], ext[6];
  input->GetDimensions(dims);
  input->GetExtent(ext);
  const double* s = input->GetSpacing();
  const double* o = input->GetOrigin();
  const double first[3] = { o[0] + ext[0] * s[0], o[1] + ext[2] * s[1], o[2] + ext[4] * s[2] };
  const minibay::CondensateGrid grid(values.data(), dims, first, s);
  const double h = this->VoxelSize;
  const size_t ny = static_cast<size_t>(std::max(0, extent[3] - extent[2] + 1));
  std::vector<double> z0(ny), dz(ny);
  for (size_t j = 0; j < ny; ++j)
  {
    z0[j] = SceneZ(this->Origin, (extent[2] + double(j)) * h, 0.0);
    dz[j] = SceneZ(this->Origin, (extent[2] + double(j)) * h, 1.0) - z0[j];
  }
  minibay::BakeCondensate(grid, h, this->VerticalVoxelSize, extent,
    ground.empty() ? nullptr : ground.data(), z0, dz, this->ReferenceWaterContent, out,
    this->NumberOfThreads);
}

//------------------------------------------------------------------------------
minibay::CloudNoiseParameters vtkMiniBayWeatherCloudSource::NoiseParameters() const
{
  minibay::CloudNoiseParameters n;
  n.Octaves = this->Octaves;
  n.Persistence = this->Persistence;
  n.Lacunarity = this->Lacunarity;
  n.Frequency = this->Frequency;
  n.DensityScale = this->DensityScale;
  std::copy(this->Wind, this->Wind + 3, n.Wind);
  n.WindSpeed = this->WindSpeed;
  n.Seed = static_cast<std::uint32_t>(this->Seed);
  return n;
}

minibay::WeatherLayerParameters vtkMiniBayWeatherCloudSource::LayerParameters() const
{
  minibay::WeatherLayerParameters p;
  p.Base = this->BaseAltitude;
  p.Top = this->TopAltitude;
  p.EdgeWidth = this->EdgeWidth;
  p.BaseDensity = this->BaseDensity;
  p.DensityScale = this->DensityScale;
  return p;
}

//------------------------------------------------------------------------------
void vtkMiniBayWeatherCloudSource::Stamp(vtkImageData* output, double t, double coverMean) const
{
  vtkMiniBayFrame::StampFieldData(output, this->Origin);
  vtkFieldData* fd = output->GetFieldData();
  AddValue(fd, "MiniBayCloudOctaves", this->Octaves);
  AddValue(fd, "MiniBayCloudPersistence", this->Persistence);
  AddValue(fd, "MiniBayCloudLacunarity", this->Lacunarity);
  AddValue(fd, "MiniBayCloudFrequency", this->Frequency);
  AddValue(fd, "MiniBayCloudDensityScale", this->DensityScale);
  AddValue(fd, "MiniBayCloudWindSpeed", this->WindSpeed);
  AddValue(fd, "MiniBayCloudSeed", this->Seed);
  AddValue(fd, "MiniBayCloudVoxelSize", this->VoxelSize);
  AddValue(fd, "MiniBayCloudTime", t);
  AddValue(fd, "MiniBayWeatherBaseAltitude", this->BaseAltitude);
  AddValue(fd, "MiniBayWeatherTopAltitude", this->TopAltitude);
  AddValue(fd, "MiniBayWeatherVerticalVoxelSize", this->VerticalVoxelSize);
  AddValue(fd, "MiniBayWeatherCoverMean", coverMean);
}

//------------------------------------------------------------------------------
void vtkMiniBayWeatherCloudSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BaseAltitude: " << this->BaseAltitude << " m\n";
  os << indent << "TopAltitude: " << this->TopAltitude << " m\n";
  os << indent << "VerticalVoxelSize: " << this->VerticalVoxelSize << " m\n";
  os << indent << "EdgeWidth: " << this->EdgeWidth << "\n";
  os << indent << "BaseDensity: " << this->BaseDensity << "\n";
  os << indent << "CoverScale: " << this->CoverScale << "\n";
  os << indent << "ReferenceWaterContent: " << this->ReferenceWaterContent << " kg/m3\n";
  os << indent << "CoverArrayName: " << (this->CoverArrayName ? this->CoverArrayName : "(scalars)")
     << "\n";
  os << indent << "VoxelCount: " << this->VoxelCount << "\n";
  os << indent << "CloudyVoxelCount: " << this->CloudyVoxelCount << "\n";
}
