// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayCloudsSection.h"

#include <MiniBayInputFile.h>
#include <vtkMiniBayCloudFieldSource.h>
#include <vtkMiniBayWeatherCloudSource.h>
#include <vtkMiniBayWeatherReader.h>
#include <vtksys/SystemTools.hxx>
#include <MiniBayCloudMapperParameters.h>
#include <MiniBayCloudParameters.h>
#include <vtkMiniBayCloudMapper.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <MiniBayMercator.h>

#include <cmath>
#include <cstdlib>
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
                             "rendering", "cloud", "field", "weather", "shadows" });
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

  this->ParseForm(v, reader);
}

void CloudsSection::ParseForm(const nlohmann::json& v, const JsonReader& reader)
{
  const std::string key = "clouds";
  namespace P = CloudSourceParameters;
  const bool hasCloud = v.contains("cloud"), hasField = v.contains("field");
  const bool hasWeather = v.contains("weather");
  if (int(hasCloud) + int(hasField) + int(hasWeather) != 1)
  {
    reader.Fail(key, "expected exactly one of 'cloud' (one cloud), 'field' (a cloud field) or "
                     "'weather' (a layer from a forecast's cloud cover)");
  }
  this->IsField = hasField;
  this->IsWeather = hasWeather;
  if (hasWeather)
  {
    // A layer tens of kilometers wide: its own defaults unless the file sets them.
    if (!v.contains("voxelSize"))
    {
      this->Noise.VoxelSize = 100.0;
    }
    if (!v.contains("frequency"))
    {
      this->Noise.Frequency = 1.0 / 1500.0;
    }
    this->ParseWeather(v.at("weather"), reader);
  }
  else if (hasCloud)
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

void CloudsSection::ParseWeather(const nlohmann::json& w, const JsonReader& reader)
{
  const std::string path = "clouds.weather";
  reader.RequireObject(w, path);
  reader.CheckKeys(w, path, { "file", "variable", "level", "base", "top", "box", "spacing",
                              "verticalVoxelSize", "edgeWidth", "baseDensity", "coverScale",
                              "terrain", "heightVariable", "heightScale", "verticalSpacing",
                              "altitudes", "referenceWaterContent" });
  WeatherSettings& s = this->Weather;
  if (!w.contains("file"))
  {
    reader.Fail(JsonReader::Join(path, "file"), "required: the weather file (GRIB2, netCDF)");
  }
  const std::string name = reader.String(w, "file", path, "");
  if (name.empty())
  {
    reader.Fail(JsonReader::Join(path, "file"), "must not be empty");
  }
  // Relative names resolve in $MINIBAY_WEATHER_DIR, else beside the scene file.
  const char* env = std::getenv("MINIBAY_WEATHER_DIR");
  const std::string dir = env && *env ? env : vtksys::SystemTools::GetFilenamePath(reader.GetFile());
  s.File = vtksys::SystemTools::FileIsFullPath(name) || dir.empty() ? name : dir + "/" + name;
  s.Variable = reader.String(w, "variable", path, s.Variable);
  s.Level = reader.Integer(w, "level", path, s.Level, 0, 100000);
  s.Base = reader.Number(w, "base", path, s.Base, -500.0, 20000.0);
  s.Top = reader.Number(w, "top", path, s.Top, -500.0, 20000.0);
  if (!(s.Base < s.Top))
  {
    reader.Fail(JsonReader::Join(path, "top"), "must be above clouds.weather.base (" +
        std::to_string(s.Base) + " m)");
  }
  if (w.contains("box"))
  {
    reader.Vector(w, "box", path, s.Box, 4);
    if (!(s.Box[0] < s.Box[2] && s.Box[1] < s.Box[3] && s.Box[0] >= -180.0 && s.Box[2] <= 180.0 &&
          s.Box[1] >= -mercator::MaxLatitude && s.Box[3] <= mercator::MaxLatitude))
    {
      reader.Fail(JsonReader::Join(path, "box"),
        "expected [west, south, east, north] with west < east, south < north, in degrees");
    }
  }
  s.Spacing = reader.Number(w, "spacing", path, s.Spacing, 10.0, 1.0e6);
  s.VerticalVoxelSize = reader.Number(w, "verticalVoxelSize", path, s.VerticalVoxelSize, 1.0, 1000.0);
  s.EdgeWidth = reader.Number(w, "edgeWidth", path, s.EdgeWidth, 0.001, 1.0);
  s.BaseDensity = reader.Number(w, "baseDensity", path, s.BaseDensity, 0.0, 1.0);
  s.CoverScale = reader.Number(w, "coverScale", path, s.CoverScale, 0.0, 1.0e6);
  s.Terrain = reader.Bool(w, "terrain", path, s.Terrain);
  s.HeightVariable = reader.String(w, "heightVariable", path, s.HeightVariable);
  s.HeightScale = reader.Number(w, "heightScale", path, s.HeightScale, 0.0, 1.0e6);
  s.VerticalSpacing = reader.Number(w, "verticalSpacing", path, s.VerticalSpacing, 1.0, 1.0e5);
  s.ReferenceWaterContent =
    reader.Number(w, "referenceWaterContent", path, s.ReferenceWaterContent, 1.0e-6, 0.01);
  if (w.contains("altitudes"))
  {
    reader.Vector(w, "altitudes", path, s.Altitudes, 2);
    if (!(s.Altitudes[0] < s.Altitudes[1] && s.Altitudes[0] >= -1000.0 && s.Altitudes[1] <= 1.0e5))
    {
      reader.Fail(JsonReader::Join(path, "altitudes"),
        "expected [low, high] meters with low < high, within [-1000, 100000]");
    }
  }
}

vtkSmartPointer<vtkMiniBayCloudSource> CloudsSection::MakeWeatherSource(const double origin[3]) const
{
  const WeatherSettings& w = this->Weather;
  std::string error;
  if (!CheckInputFile(w.File, 4 * GiB, error))
  {
    throw SceneError(this->File + ": clouds.weather.file: " + w.File + ": " + error);
  }
  vtkNew<vtkMiniBayWeatherReader> reader;
  reader->SetFileName(w.File.c_str());
  reader->SetVariable(w.Variable.c_str());
  reader->SetLevel(w.Level);
  reader->SetOrigin(origin[0], origin[1], origin[2]);
  reader->SetLonLatBox(w.Box[0], w.Box[1], w.Box[2], w.Box[3]);
  reader->SetSpacing(w.Spacing);
  if (!w.HeightVariable.empty())
  {
    reader->SetHeightVariable(w.HeightVariable.c_str());
    reader->SetHeightScale(w.HeightScale);
    reader->SetVerticalSpacing(w.VerticalSpacing);
    reader->SetAltitudeRange(w.Altitudes[0], w.Altitudes[1]);
  }
  auto layer = vtkSmartPointer<vtkMiniBayWeatherCloudSource>::New();
  layer->SetInputConnection(reader->GetOutputPort());
  layer->SetBaseAltitude(w.Base);
  layer->SetTopAltitude(w.Top);
  layer->SetVerticalVoxelSize(w.VerticalVoxelSize);
  layer->SetEdgeWidth(w.EdgeWidth);
  layer->SetBaseDensity(w.BaseDensity);
  layer->SetCoverScale(w.CoverScale);
  layer->SetReferenceWaterContent(w.ReferenceWaterContent);
  return layer;
}

vtkSmartPointer<vtkMiniBayCloudSource> CloudsSection::MakeSource(vtkMiniBayFrame* frame) const
{
  vtkSmartPointer<vtkMiniBayCloudSource> s;
  double frameOrigin[3];
  frame->GetOrigin(frameOrigin);
  if (this->IsWeather)
  {
    s = this->MakeWeatherSource(frameOrigin);
  }
  else if (this->IsField)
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
  s->SetOrigin(frameOrigin);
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
  if (this->IsWeather)
  {
    auto* layer = vtkMiniBayWeatherCloudSource::SafeDownCast(this->Source);
    if (layer && this->Weather.Terrain && ctx.TerrainHeight)
    {
      layer->SetGroundFunction(ctx.TerrainHeight);
    }
  }
  UpdateOrThrow(this->Source, this->File + (this->IsWeather ? ": clouds.weather" : ": clouds"));

  vtkNew<vtkMiniBayCloudMapper> mapper;
  mapper->SetInputConnection(this->Source->GetOutputPort());
  mapper->SetCloudColor(this->Color);
  // Lengths follow a typical cloud, so a field is marched like one cloud.
  // A weather layer is marched like a cloud as thick as the layer, inside its box.
  const double radius = this->IsWeather ? this->Weather.Top - this->Weather.Base
    : this->IsField                     ? 0.5 * (this->Radii[0] + this->Radii[1])
                                        : this->Radius;
  this->Render.Apply(mapper, radius);
  if (this->IsWeather)
  {
    mapper->SetBoundsShapeToBox();
  }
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
  UpdateOrThrow(this->Source, this->File + (this->IsWeather ? ": clouds.weather" : ": clouds"));
}
}
