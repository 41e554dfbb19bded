// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayCloudSource.h"

#include "MiniBayCloudGrid.h"
#include "MiniBayCloudModel.h"
#include "MiniBayInputFile.h"
#include "vtkMiniBayFrame.h"

#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <new>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMiniBayCloudSource);

struct vtkMiniBayCloudSource::Internals
{
  std::vector<minibay::CloudSphere> Clouds;
  minibay::CloudNoiseParameters Noise;

  // The last bake, reused when asked again for the same thing.
  bool CacheValid = false;
  minibay::CloudNoiseParameters CachedNoise;
  std::vector<minibay::CloudSphere> CachedClouds;
  double CachedVoxelSize = 0.0;
  double CachedTime = 0.0;
  int CachedExtent[6] = { 0, -1, 0, -1, 0, -1 };
  vtkSmartPointer<vtkFloatArray> Density;
  openvdb::FloatGrid::Ptr Grid;
};

namespace
{
void AddValue(vtkFieldData* fd, const std::string& name, double v)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name.c_str());
  a->InsertNextValue(v);
  fd->AddArray(a);
}

void AddVector(vtkFieldData* fd, const std::string& name, const double v[3])
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name.c_str());
  a->SetNumberOfComponents(3);
  a->InsertNextTuple(v);
  fd->AddArray(a);
}

/// The parameters as one-value field arrays (vtkMiniBayVDBWriter turns them into metadata).
void StampParameters(vtkFieldData* fd, const minibay::CloudNoiseParameters& n,
  const std::vector<minibay::CloudSphere>& clouds, double voxelSize, double t)
{
  AddValue(fd, "MiniBayCloudOctaves", n.Octaves);
  AddValue(fd, "MiniBayCloudPersistence", n.Persistence);
  AddValue(fd, "MiniBayCloudLacunarity", n.Lacunarity);
  AddValue(fd, "MiniBayCloudFrequency", n.Frequency);
  AddValue(fd, "MiniBayCloudNoiseStrength", n.NoiseStrength);
  AddValue(fd, "MiniBayCloudFalloffStart", n.FalloffStart);
  AddValue(fd, "MiniBayCloudFalloffEnd", n.FalloffEnd);
  AddValue(fd, "MiniBayCloudDensityScale", n.DensityScale);
  AddVector(fd, "MiniBayCloudWind", n.Wind);
  AddValue(fd, "MiniBayCloudWindSpeed", n.WindSpeed);
  AddValue(fd, "MiniBayCloudSeed", n.Seed);
  AddValue(fd, "MiniBayCloudVoxelSize", voxelSize);
  AddValue(fd, "MiniBayCloudTime", t);
  AddValue(fd, "MiniBayCloudCount", static_cast<double>(clouds.size()));
  const size_t stamped =
    std::min(clouds.size(), static_cast<size_t>(vtkMiniBayCloudSource::MaxStampedClouds));
  for (size_t i = 0; i < stamped; ++i)
  {
    const std::string p = "MiniBayCloud" + std::to_string(i);
    AddVector(fd, p + "Center", clouds[i].LonLatAlt);
    AddValue(fd, p + "Radius", clouds[i].Radius);
    AddVector(fd, p + "Phase", clouds[i].Phase);
  }
}
}

//------------------------------------------------------------------------------
vtkMiniBayCloudSource::vtkMiniBayCloudSource()
  : Internal(new Internals)
{
  vtkMiniBayFrame::GetDefaultOrigin(this->Origin);
  this->SetNumberOfInputPorts(0);
  minibay::InitializeOpenVDB();
}

//------------------------------------------------------------------------------
vtkMiniBayCloudSource::~vtkMiniBayCloudSource() = default;

//------------------------------------------------------------------------------
openvdb::FloatGrid::Ptr vtkMiniBayCloudSource::GetGrid() const
{
  return this->Internal->Grid;
}

//------------------------------------------------------------------------------
const std::vector<minibay::CloudSphere>& vtkMiniBayCloudSource::GetClouds() const
{
  return this->Internal->Clouds;
}

//------------------------------------------------------------------------------
minibay::CloudNoiseParameters vtkMiniBayCloudSource::GetNoiseParameters() const
{
  return this->Internal->Noise;
}

//------------------------------------------------------------------------------
int vtkMiniBayCloudSource::GetCloudCount() const
{
  return static_cast<int>(this->Internal->Clouds.size());
}

//------------------------------------------------------------------------------
bool vtkMiniBayCloudSource::BuildClouds(
  const double origin[3], std::vector<minibay::CloudSphere>& clouds, std::string& error)
{
  minibay::CloudSphere c;
  std::copy(this->Center, this->Center + 3, c.LonLatAlt);
  if (!vtkMiniBayFrame::GeographicToScene(origin, this->Center, c.Center))
  {
    error = "Center: (" + std::to_string(this->Center[0]) + ", " +
      std::to_string(this->Center[1]) + ", " + std::to_string(this->Center[2]) +
      ") is not a valid longitude/latitude/altitude";
    return false;
  }
  c.Radius = this->Radius;
  clouds.assign(1, c);
  return true;
}

//------------------------------------------------------------------------------
int vtkMiniBayCloudSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  std::string message;
  if (!vtkMiniBayFrame::CheckValidOrigin(this->Origin, &message))
  {
    vtkErrorMacro(<< message);
    return 0;
  }

  minibay::CloudNoiseParameters& n = this->Internal->Noise;
  n.Octaves = this->Octaves;
  n.Persistence = this->Persistence;
  n.Lacunarity = this->Lacunarity;
  n.Frequency = this->Frequency;
  n.NoiseStrength = this->NoiseStrength;
  n.FalloffStart = this->FalloffStart;
  n.FalloffEnd = this->FalloffEnd;
  n.DensityScale = this->DensityScale;
  std::copy(this->Wind, this->Wind + 3, n.Wind);
  n.WindSpeed = this->WindSpeed;
  n.Seed = static_cast<std::uint32_t>(this->Seed);

  std::string error;
  this->Internal->Clouds.clear();
  if (!this->BuildClouds(this->Origin, this->Internal->Clouds, error))
  {
    vtkErrorMacro(<< error << ".");
    return 0;
  }
  const minibay::CloudModel model(n, this->Internal->Clouds);
  error = model.Validate(this->VoxelSize);
  if (!error.empty())
  {
    vtkErrorMacro(<< error << ".");
    return 0;
  }
  if (!std::isfinite(this->TimeRange[0]) || !std::isfinite(this->TimeRange[1]) ||
    this->TimeRange[0] > this->TimeRange[1])
  {
    vtkErrorMacro("TimeRange: [" << this->TimeRange[0] << ", " << this->TimeRange[1]
                                 << "] s is not a finite, ordered range.");
    return 0;
  }
  int extent[6];
  if (!model.WholeExtent(this->VoxelSize, extent))
  {
    vtkErrorMacro("VoxelSize: " << this->VoxelSize
                                << " m is too small for the clouds' extent (indices overflow).");
    return 0;
  }

  const double spacing[3] = { this->VoxelSize, this->VoxelSize, this->VoxelSize };
  const double origin[3] = { 0.0, 0.0, 0.0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(CAN_PRODUCE_SUB_EXTENT(), 1);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 1);

  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  if (this->NumberOfTimeSteps > 0)
  {
    std::vector<double> steps(static_cast<size_t>(this->NumberOfTimeSteps));
    const double dt = this->NumberOfTimeSteps > 1
      ? (this->TimeRange[1] - this->TimeRange[0]) / (this->NumberOfTimeSteps - 1)
      : 0.0;
    for (size_t i = 0; i < steps.size(); ++i)
    {
      steps[i] = this->TimeRange[0] + static_cast<double>(i) * dt;
    }
    steps.back() = this->NumberOfTimeSteps > 1 ? this->TimeRange[1] : this->TimeRange[0];
    outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), steps.data(),
      static_cast<int>(steps.size()));
    const double range[2] = { steps.front(), steps.back() };
    outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  }
  return 1;
}

//------------------------------------------------------------------------------
bool vtkMiniBayCloudSource::CheckRequest(const int extent[6], std::string& error) const
{
  const double n[3] = { std::max(0.0, double(extent[1]) - extent[0] + 1),
    std::max(0.0, double(extent[3]) - extent[2] + 1),
    std::max(0.0, double(extent[5]) - extent[4] + 1) };
  const double bytes = n[0] * n[1] * n[2] * sizeof(float);
  const double budget = this->MemoryBudget * double(minibay::MiB);
  // The bake holds the dense image and the sparse grid made from it (at
  // most about as large again) at once.
  const double memory = static_cast<double>(minibay::MemoryLimit());
  std::ostringstream e;
  e << "MemoryBudget: " << n[0] << " x " << n[1] << " x " << n[2] << " voxels at "
    << this->VoxelSize << " m need " << bytes / double(minibay::MiB) << " MiB";
  if (bytes > budget)
  {
    e << ", over the budget of " << this->MemoryBudget << " MiB (raise VoxelSize or MemoryBudget)";
    error = e.str() + ".";
    return false;
  }
  if (memory > 0.0 && 2.0 * bytes > memory)
  {
    e << ", which with their sparse grid exceeds this process's memory of "
      << minibay::FormatBytes(static_cast<std::uint64_t>(memory)) << " (raise VoxelSize)";
    error = e.str() + ".";
    return false;
  }
  const minibay::CloudModel model(this->Internal->Noise, this->Internal->Clouds);
  const double work = model.Work(this->VoxelSize, extent);
  if (work > minibay::CloudModel::MaxWork)
  {
    std::ostringstream w;
    w << "VoxelSize: " << this->Internal->Clouds.size() << " clouds at " << this->VoxelSize
      << " m need " << work << " density evaluations, over the limit of "
      << minibay::CloudModel::MaxWork << " (fewer or smaller clouds, or a larger VoxelSize).";
    error = w.str();
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkMiniBayCloudSource::RequestedTime(vtkInformation* outInfo, double& t)
{
  t = this->Time;
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    t = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  }
  if (!std::isfinite(t))
  {
    vtkErrorMacro("Time: " << t << " s is not finite.");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkMiniBayCloudSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  Internals& I = *this->Internal;

  int extent[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
  double t = 0.0;
  if (!this->RequestedTime(outInfo, t))
  {
    return 0;
  }

  // Every count in double until checked: extents of 1e9 voxels overflow 64 bits.
  const long long nx = std::max(0, extent[1] - extent[0] + 1);
  const long long ny = std::max(0, extent[3] - extent[2] + 1);
  const long long nz = std::max(0, extent[5] - extent[4] + 1);
  std::string error;
  if (!this->CheckRequest(extent, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  const double mib = static_cast<double>(nx) * ny * nz * sizeof(float) / (1024.0 * 1024.0);

  const bool hit = I.CacheValid && I.CachedNoise == I.Noise && I.CachedClouds == I.Clouds &&
    I.CachedVoxelSize == this->VoxelSize && I.CachedTime == t &&
    std::equal(extent, extent + 6, I.CachedExtent);
  if (!hit)
  {
    I.CacheValid = false;
    I.Density = nullptr;
    I.Grid = nullptr;
    auto density = vtkSmartPointer<vtkFloatArray>::New();
    density->SetName(DensityArrayName());
    const minibay::CloudModel model(I.Noise, I.Clouds);
    try
    {
      if (!density->SetNumberOfValues(static_cast<vtkIdType>(nx * ny * nz)) ||
        (nx * ny * nz > 0 && !density->GetPointer(0)))
      {
        throw std::bad_alloc();
      }
      if (nx * ny * nz > 0)
      {
        model.Bake(t, this->VoxelSize, extent, density->GetPointer(0), this->NumberOfThreads);
      }
      I.Grid = minibay::MakeDensityGrid(nx * ny * nz > 0 ? density->GetPointer(0) : nullptr,
        extent, this->VoxelSize, DensityArrayName(), this->NumberOfThreads);
    }
    catch (const std::bad_alloc&)
    {
      I.Grid = nullptr;
      vtkErrorMacro("MemoryBudget: out of memory baking " << mib << " MiB of density.");
      return 0;
    }
    catch (const std::exception&)
    {
      I.Grid = nullptr;
      vtkErrorMacro("cannot bake the clouds: the sparse grid could not be built.");
      return 0;
    }
    I.Density = density;
    I.CachedNoise = I.Noise;
    I.CachedClouds = I.Clouds;
    I.CachedVoxelSize = this->VoxelSize;
    I.CachedTime = t;
    std::copy(extent, extent + 6, I.CachedExtent);
    I.CacheValid = true;
    ++this->BakeCount;
  }
  this->BakedTime = t;

  output->SetExtent(extent);
  output->SetSpacing(this->VoxelSize, this->VoxelSize, this->VoxelSize);
  output->SetOrigin(0.0, 0.0, 0.0);
  output->GetPointData()->SetScalars(I.Density);
  output->GetFieldData()->Initialize();
  vtkMiniBayFrame::StampFieldData(output, this->Origin);
  StampParameters(output->GetFieldData(), I.Noise, I.Clouds, this->VoxelSize, t);
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), t);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMiniBayCloudSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Origin: (" << this->Origin[0] << ", " << this->Origin[1] << ", "
     << this->Origin[2] << ")\n";
  os << indent << "Center: (" << this->Center[0] << ", " << this->Center[1] << ", "
     << this->Center[2] << ")\n";
  os << indent << "Radius: " << this->Radius << " m\n";
  os << indent << "VoxelSize: " << this->VoxelSize << " m\n";
  os << indent << "Octaves: " << this->Octaves << "\n";
  os << indent << "Persistence: " << this->Persistence << "\n";
  os << indent << "Lacunarity: " << this->Lacunarity << "\n";
  os << indent << "Frequency: " << this->Frequency << " 1/m\n";
  os << indent << "NoiseStrength: " << this->NoiseStrength << "\n";
  os << indent << "FalloffStart: " << this->FalloffStart << "\n";
  os << indent << "FalloffEnd: " << this->FalloffEnd << "\n";
  os << indent << "DensityScale: " << this->DensityScale << "\n";
  os << indent << "Wind: (" << this->Wind[0] << ", " << this->Wind[1] << ", " << this->Wind[2]
     << ")\n";
  os << indent << "WindSpeed: " << this->WindSpeed << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "Time: " << this->Time << " s\n";
  os << indent << "TimeRange: [" << this->TimeRange[0] << ", " << this->TimeRange[1] << "] s\n";
  os << indent << "NumberOfTimeSteps: " << this->NumberOfTimeSteps << "\n";
  os << indent << "MemoryBudget: " << this->MemoryBudget << " MiB\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "BakeCount: " << this->BakeCount << "\n";
}
