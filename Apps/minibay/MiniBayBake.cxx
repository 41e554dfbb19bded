// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayBake.h"

#include "MiniBayCloudsSection.h"
#include "MiniBayScene.h"

#include <MiniBayAtomicFile.h>
#include <MiniBayInputFile.h>
#include <vtkImageData.h>
#include <vtkMiniBayCloudSource.h>
#include <vtkMiniBayFrame.h>
#include <vtkMiniBayVDBWriter.h>
#include <vtkNew.h>

#include <cmath>
#include <sstream>

#include <sys/stat.h>

namespace minibay
{
namespace
{
void Positive(double v, const char* option)
{
  if (!std::isfinite(v) || v <= 0.0)
  {
    std::ostringstream s;
    s << option << ": " << v << " m must be positive and finite";
    throw SceneError(s.str());
  }
}

/// Whether a and b name the same existing file.
bool SameFile(const std::string& a, const std::string& b)
{
  struct stat sa, sb;
  return stat(a.c_str(), &sa) == 0 && stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev &&
    sa.st_ino == sb.st_ino;
}
}

std::string Bake(const BakeOptions& o)
{
  // The output is checked before the work: a folder, a FIFO, a device, a
  // missing or read-only folder is refused now, not after the bake.
  std::string error;
  if (!CheckWritableFile(o.Output, error))
  {
    throw SceneError(o.Output + ": cannot write: " + error);
  }
  vtkSmartPointer<vtkMiniBayCloudSource> source;
  double t = o.TimeGiven ? o.Time : 0.0;
  std::string what;
  if (!o.Scene.empty())
  {
    if (!std::isnan(o.Lon) || !std::isnan(o.Lat))
    {
      throw SceneError("--lon/--lat: a single cloud's options do not combine with a scene file");
    }
    Scene scene;
    scene.Load(o.Scene);
    if (IsInputFile(o.Output) || SameFile(o.Output, o.Scene))
    {
      throw SceneError(o.Output + ": cannot write: it is an input of the bake (" + o.Scene +
        "), which the output would replace");
    }
    const CloudsSection* clouds = nullptr;
    for (const auto& section : scene.GetSections())
    {
      if (auto* c = dynamic_cast<const CloudsSection*>(section.get()))
      {
        clouds = c->IsPresent() ? c : nullptr;
      }
    }
    if (!clouds)
    {
      throw SceneError(o.Scene + ": no 'clouds' section to bake");
    }
    source = clouds->MakeSource(scene.GetContext().Frame);
    if (!o.TimeGiven)
    {
      t = scene.TimeStart;
    }
    what = o.Scene + ": clouds";
  }
  else
  {
    if (std::isnan(o.Lon) || std::isnan(o.Lat))
    {
      throw SceneError("--lon/--lat: give a scene file or the cloud's center");
    }
    Positive(o.Radius, "--radius");
    Positive(o.VoxelSize, "--voxel-size");
    const Parameter& octaves = CloudSourceParameters::Octaves;
    if (!octaves.Accepts(o.Octaves))
    {
      throw SceneError("--octaves: " + std::to_string(o.Octaves) + " is outside " +
        std::to_string(octaves.IntMin()) + "-" + std::to_string(octaves.IntMax()));
    }
    if (!(o.FalloffStart < o.FalloffEnd))
    {
      std::ostringstream s;
      s << "--falloff-start: " << o.FalloffStart << " must be below --falloff-end ("
        << o.FalloffEnd << ")";
      throw SceneError(s.str());
    }
    source = vtkSmartPointer<vtkMiniBayCloudSource>::New();
    vtkNew<vtkMiniBayFrame> frame;
    if (o.Origin.size() != 3)
    {
      double origin[3];
      vtkMiniBayFrame::GetDefaultOrigin(origin);
      frame->SetOrigin(origin);
    }
    else
    {
      frame->SetOrigin(o.Origin[0], o.Origin[1], o.Origin[2]);
    }
    if (!frame->IsValid())
    {
      throw SceneError("--origin: invalid scene origin");
    }
    source->SetOrigin(frame->GetOrigin());
    source->SetCenter(o.Lon, o.Lat, o.Alt);
    source->SetRadius(o.Radius);
    o.ApplyTo(source.Get());
    what = "bake";
  }
  source->SetMemoryBudget(o.MemoryBudget);
  source->SetNumberOfThreads(o.Threads);
  source->SetTime(t);
  UpdateOrThrow(source, what);

  vtkNew<vtkMiniBayVDBWriter> writer;
  writer->SetInputConnection(source->GetOutputPort());
  writer->SetFileName(o.Output.c_str());
  UpdateOrThrow(writer, "bake");

  std::ostringstream s;
  s << "wrote " << o.Output << ": grid 'density', " << source->GetCloudCount()
    << (source->GetCloudCount() == 1 ? " cloud, " : " clouds, ")
    << source->GetGrid()->activeVoxelCount() << " active voxels of " << source->GetVoxelSize()
    << " m, t = " << t << " s";
  return s.str();
}
}
