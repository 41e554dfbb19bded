// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayCloudsSection.h"

#include <vtkMiniBayCloudFieldSource.h>
#include <MiniBayCloudMapperParameters.h>
#include <MiniBayCloudParameters.h>
#include <vtkMiniBayCloudMapper.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <MiniBayMercator.h>

#include <cmath>
#include <sstream>

namespace minibay
{
namespace
{
/// [min, max] with min <= max, each within [lo, hi].
void Range(const JsonReader& reader, const nlohmann::json& obj, const char* key,
  const std::string& path, double out[2], double lo, double hi)
{
  if (!obj.contains(key))
  {
    return;
  }
  reader.Vector(obj, key, path, out, 2);
  const std::string where = JsonReader::Join(path, key);
  if (!(out[0] >= lo && out[1] <= hi))
  {
    std::ostringstream s;
    s << "values must lie within [" << lo << ", " << hi << "]";
    reader.Fail(where, s.str());
  }
  if (!(out[0] <= out[1]))
  {
    reader.Fail(where, "expected [min, max] with min <= max");
  }
}
}

void CloudsSection::Parse(const nlohmann::json& v, const JsonReader& reader)
{
  const std::string key = "clouds";
  this->File = reader.GetFile();
  this->Present = true;
  reader.CheckKeys(v, key, { "voxelSize", "octaves", "persistence", "lacunarity", "frequency",
                             "noiseStrength", "falloffStart", "falloffEnd", "densityScale",
                             "wind", "windSpeed", "seed", "memoryBudget", "opacity", "color",
                             "rendering", "cloud", "field", "shadows" });
  namespace P = CloudSourceParameters;
  this->Noise.VoxelSize = reader.Number(v, key, P::VoxelSize, this->Noise.VoxelSize);
  this->Noise.Octaves = reader.Integer(v, key, P::Octaves, this->Noise.Octaves);
  this->Noise.Persistence = reader.Number(v, key, P::Persistence, this->Noise.Persistence);
  this->Noise.Lacunarity = reader.Number(v, key, P::Lacunarity, this->Noise.Lacunarity);
  this->Noise.Frequency = reader.Number(v, key, P::Frequency, this->Noise.Frequency);
  this->Noise.NoiseStrength = reader.Number(v, key, P::NoiseStrength, this->Noise.NoiseStrength);
  this->Noise.FalloffStart = reader.Number(v, key, P::FalloffStart, this->Noise.FalloffStart);
  this->Noise.FalloffEnd = reader.Number(v, key, P::FalloffEnd, this->Noise.FalloffEnd);
  if (!(this->Noise.FalloffStart < this->Noise.FalloffEnd))
  {
    reader.Fail("clouds.falloffStart", "must be below clouds.falloffEnd (" +
        std::to_string(this->Noise.FalloffEnd) + ")");
  }
  this->Noise.DensityScale = reader.Number(v, key, P::DensityScale, this->Noise.DensityScale);
  if (v.contains("wind"))
  {
    reader.Vector(v, "wind", key, this->Noise.Wind, 3);
  }
  this->Noise.WindSpeed = reader.Number(v, key, P::WindSpeed, this->Noise.WindSpeed);
  this->Noise.Seed = reader.Integer(v, key, P::Seed, this->Noise.Seed);
  this->Noise.MemoryBudget = reader.Number(v, key, P::MemoryBudget, this->Noise.MemoryBudget);
  this->Opacity = reader.Number(v, key, CloudMapperParameters::OpacityPerVoxel, this->Opacity);
  reader.Color(v, "color", key, this->Color);
  if (v.contains("shadows"))
  {
    const nlohmann::json& sh = v.at("shadows");
    const std::string path = "clouds.shadows";
    if (sh.is_boolean())
    {
      this->Shadows = sh.get<bool>();
    }
    else if (sh.is_object())
    {
      reader.CheckKeys(sh, path, { "enabled", "strength", "resolution" });
      this->Shadows = reader.Bool(sh, "enabled", path, true);
      this->ShadowStrength =
        reader.Number(sh, path, CloudShadowParameters::ShadowStrength, this->ShadowStrength);
      this->ShadowResolution =
        reader.Integer(sh, path, CloudShadowParameters::ShadowResolution, this->ShadowResolution);
    }
    else
    {
      reader.Fail(path, "expected true, false or an object with enabled, strength, resolution");
    }
  }
  if (v.contains("rendering"))
  {
    this->Render.Parse(v.at("rendering"), reader, "clouds.rendering");
  }

  const bool hasCloud = v.contains("cloud"), hasField = v.contains("field");
  if (hasCloud == hasField)
  {
    reader.Fail(key, "expected exactly one of 'cloud' (one cloud) or 'field' (a cloud field)");
  }
  this->IsField = hasField;
  if (hasCloud)
  {
    const nlohmann::json& c = v.at("cloud");
    const std::string path = "clouds.cloud";
    reader.CheckKeys(c, path, { "center", "radius" });
    reader.LonLatAlt(c, "center", path, this->Center);
    this->Radius = reader.Number(c, path, P::Radius, this->Radius);
  }
  else
  {
    const nlohmann::json& f = v.at("field");
    const std::string path = "clouds.field";
    reader.CheckKeys(f, path, { "count", "lon", "lat", "alt", "radius" });
    this->Count = reader.Integer(f, path, CloudFieldParameters::NumberOfClouds, this->Count);
    Range(reader, f, "lon", path, this->Lon, -180.0, 180.0);
    Range(reader, f, "lat", path, this->Lat, -mercator::MaxLatitude, mercator::MaxLatitude);
    Range(reader, f, "alt", path, this->Alt, -1000.0, 1e5);
    Range(reader, f, "radius", path, this->Radii, 1.0, 1e6);
  }
}

vtkSmartPointer<vtkMiniBayCloudSource> CloudsSection::MakeSource(vtkMiniBayFrame* frame) const
{
  vtkSmartPointer<vtkMiniBayCloudSource> s;
  if (this->IsField)
  {
    auto field = vtkSmartPointer<vtkMiniBayCloudFieldSource>::New();
    field->SetNumberOfClouds(this->Count);
    field->SetLongitudeRange(this->Lon[0], this->Lon[1]);
    field->SetLatitudeRange(this->Lat[0], this->Lat[1]);
    field->SetAltitudeRange(this->Alt[0], this->Alt[1]);
    field->SetRadiusRange(this->Radii[0], this->Radii[1]);
    s = field;
  }
  else
  {
    s = vtkSmartPointer<vtkMiniBayCloudSource>::New();
    s->SetCenter(this->Center[0], this->Center[1], this->Center[2]);
    s->SetRadius(this->Radius);
  }
  double origin[3];
  frame->GetOrigin(origin);
  s->SetOrigin(origin);
  this->Noise.ApplyTo(s.Get());
  return s;
}

void CloudsSection::Build(SceneContext& ctx)
{
  if (!this->Present)
  {
    return;
  }
  this->Source = this->MakeSource(ctx.Frame);
  UpdateOrThrow(this->Source, this->File + ": clouds");

  vtkNew<vtkMiniBayCloudMapper> mapper;
  mapper->SetInputConnection(this->Source->GetOutputPort());
  mapper->SetCloudColor(this->Color);
  // Lengths follow a typical cloud, so a field is marched like one cloud.
  const double radius = this->IsField ? 0.5 * (this->Radii[0] + this->Radii[1]) : this->Radius;
  this->Render.Apply(mapper, radius);
  // `opacity` is per voxel at density 1 (the mapper's OpacityPerVoxel).
  mapper->UseOpacityPerVoxelOn();
  mapper->SetOpacityPerVoxel(this->Opacity);
  this->Volume = vtkSmartPointer<vtkVolume>::New();
  this->Volume->SetMapper(mapper);
  ctx.Renderer->AddVolume(this->Volume);
  // The clouds' shadows on every surface of the scene (vtkMiniBayAtmosphere).
  ctx.Atmosphere->SetCloudShadows(this->Shadows);
  ctx.Atmosphere->SetShadowStrength(this->ShadowStrength);
  ctx.Atmosphere->GetShadowMap()->SetResolution(this->ShadowResolution);
  if (this->Shadows)
  {
    ctx.Atmosphere->GetShadowMap()->AddVolume(this->Volume);
  }
}

void CloudsSection::GetDriftVelocity(double v[3]) const
{
  const double len = std::sqrt(
    this->Noise.Wind[0] * this->Noise.Wind[0] + this->Noise.Wind[1] * this->Noise.Wind[1] + this->Noise.Wind[2] * this->Noise.Wind[2]);
  for (int i = 0; i < 3; ++i)
  {
    v[i] = len > 0.0 && this->Noise.Frequency > 0.0
      ? -this->Noise.Wind[i] / len * this->Noise.WindSpeed / this->Noise.Frequency
      : 0.0;
  }
}

void CloudsSection::SetTime(SceneContext&, double t)
{
  if (!this->Source)
  {
    return;
  }
  if (this->DriftMode == MoveGrid && this->Baked)
  {
    // The grid baked once, carried along with the noise: the shadow map
    // follows the volume's matrix, nothing is baked in the frame path.
    double v[3];
    this->GetDriftVelocity(v);
    const double dt = t - this->BuildTime;
    this->Volume->SetPosition(v[0] * dt, v[1] * dt, v[2] * dt);
    return;
  }
  this->Source->SetTime(t);
  if (this->DriftMode == MoveGrid)
  {
    this->BuildTime = t;
    this->Baked = true;
  }
  UpdateOrThrow(this->Source, this->File + ": clouds");
}
}
