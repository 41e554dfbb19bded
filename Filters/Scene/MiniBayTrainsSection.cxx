// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayTrainsSection.h"

#include "MiniBayCarGlyphs.h"
#include "MiniBayModelsSection.h"
#include "MiniBayTerrainSection.h"

#include <vtkDataArray.h>
#include <vtkGlyph3DMapper.h>
#include <MiniBayMercator.h>
#include <vtkMiniBayFrame.h>
#include <MiniBayModelsParameters.h>
#include <vtkMiniBayModelPlacement.h>
#include <vtkMiniBaySceneCatalog.h>
#include <vtkMiniBayTrainCars.h>
#include <vtkPolyDataMapper.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>

#include <cmath>

namespace minibay
{
namespace
{
using json = nlohmann::json;

/// `<path>.route`: at least 2 points {lon, lat, alt}.
std::vector<TrainsSection::Point> ParseRoute(
  const json& l, const std::string& path, const JsonReader& reader)
{
  const std::string rpath = JsonReader::Join(path, "route");
  if (!l.contains("route") || !l.at("route").is_array())
  {
    reader.Fail(rpath, "missing (an array of {\"lon\", \"lat\"} points)");
  }
  const auto& route = l.at("route");
  if (route.size() < 2)
  {
    reader.Fail(rpath, "needs at least 2 points, got " + std::to_string(route.size()));
  }
  std::vector<TrainsSection::Point> points;
  for (size_t k = 0; k < route.size(); ++k)
  {
    const std::string p = JsonReader::Index(rpath, k);
    reader.RequireObject(route[k], p);
    reader.CheckKeys(route[k], p, { "lon", "lat", "alt" });
    points.push_back({ reader.RequiredNumber(route[k], "lon", p, -180.0, 180.0),
      reader.RequiredNumber(route[k], "lat", p, -mercator::MaxLatitude, mercator::MaxLatitude),
      reader.Number(route[k], "alt", p, 0.0, -1e6, 1e6) });
  }
  return points;
}

/// `<path>.stations`: at least 2 stations {name, lon, lat}, in route order.
std::vector<TrainsSection::Station> ParseStations(
  const json& l, const std::string& path, const JsonReader& reader)
{
  const std::string spath = JsonReader::Join(path, "stations");
  if (!l.contains("stations") || !l.at("stations").is_array() || l.at("stations").size() < 2)
  {
    reader.Fail(spath, "needs at least 2 stations ({\"name\", \"lon\", \"lat\"}), in route order");
  }
  const auto& stations = l.at("stations");
  std::vector<TrainsSection::Station> out;
  for (size_t k = 0; k < stations.size(); ++k)
  {
    const std::string p = JsonReader::Index(spath, k);
    reader.RequireObject(stations[k], p);
    reader.CheckKeys(stations[k], p, { "name", "code", "lon", "lat" });
    out.push_back({ reader.String(stations[k], "name", p, ""),
      reader.RequiredNumber(stations[k], "lon", p, -180.0, 180.0),
      reader.RequiredNumber(stations[k], "lat", p, -mercator::MaxLatitude, mercator::MaxLatitude) });
  }
  return out;
}

/// A train's `direction`: +1 forward (route order), -1 reverse.
int ParseDirection(const json& obj, const std::string& p, const JsonReader& reader)
{
  const std::string d = reader.String(obj, "direction", p, "forward");
  if (d != "forward" && d != "reverse")
  {
    reader.Fail(JsonReader::Join(p, "direction"),
      "expected \"forward\" (route order) or \"reverse\", got \"" + d + "\"");
  }
  return d == "forward" ? 1 : -1;
}

/// A train's `stops`: one [arrive, depart] pair per station, in time order.
void ParseStops(const json& stops, const std::string& sp, size_t stations, const JsonReader& reader,
  TrainsSection::Train& t)
{
  if (!stops.is_array() || stops.size() != stations)
  {
    reader.Fail(sp, "expected one [arrive, depart] pair (seconds) per station (" +
        std::to_string(stations) + ")");
  }
  for (size_t s = 0; s < stops.size(); ++s)
  {
    if (!stops[s].is_array() || stops[s].size() != 2 || !stops[s][0].is_number() ||
      !stops[s][1].is_number())
    {
      reader.Fail(JsonReader::Index(sp, s), "expected [arrive, depart] in seconds");
    }
    const double arrive = stops[s][0].get<double>(), depart = stops[s][1].get<double>();
    if (depart < arrive)
    {
      reader.Fail(JsonReader::Index(sp, s),
        "departs (" + std::to_string(depart) + " s) before it arrives (" +
          std::to_string(arrive) + " s)");
    }
    if (s > 0 && !(arrive > t.Stops.back().second))
    {
      reader.Fail(JsonReader::Index(sp, s),
        "timetable out of order: arrives (" + std::to_string(arrive) +
          " s) no later than the previous stop departs (" +
          std::to_string(t.Stops.back().second) + " s)");
    }
    t.Stops.emplace_back(arrive, depart);
  }
  t.Depart = t.Stops.front().second;
}

/// `<path>.trains`: each {depart, direction} or {stops, direction}.
void ParseTrains(const json& l, const std::string& path, const JsonReader& reader,
  TrainsSection::Line& line)
{
  const std::string tpath = JsonReader::Join(path, "trains");
  if (!l.at("trains").is_array())
  {
    reader.Fail(tpath, "expected an array of trains");
  }
  const auto& trains = l.at("trains");
  for (size_t k = 0; k < trains.size(); ++k)
  {
    const std::string p = JsonReader::Index(tpath, k);
    reader.RequireObject(trains[k], p);
    reader.CheckKeys(trains[k], p, { "depart", "direction", "stops" });
    TrainsSection::Train t;
    t.Direction = ParseDirection(trains[k], p, reader);
    if (trains[k].contains("stops"))
    {
      ParseStops(trains[k].at("stops"), JsonReader::Join(p, "stops"), line.Stations.size(), reader, t);
    }
    else
    {
      t.Depart = reader.RequiredNumber(trains[k], "depart", p, -1e7, 1e7);
    }
    line.Trains.push_back(t);
  }
}

/// `<path>.headway`: a departure every `every` seconds from `first` to `last`.
void ParseHeadway(const json& l, const std::string& path, const JsonReader& reader,
  TrainsSection::Line& line)
{
  const std::string hp = JsonReader::Join(path, "headway");
  const auto& h = l.at("headway");
  reader.RequireObject(h, hp);
  reader.CheckKeys(h, hp, { "first", "last", "every", "directions" });
  const double first = reader.RequiredNumber(h, "first", hp, -1e7, 1e7);
  const double last = reader.RequiredNumber(h, "last", hp, -1e7, 1e7);
  const double every = reader.RequiredNumber(h, "every", hp, 1.0, 1e6);
  if (last < first)
  {
    reader.Fail(JsonReader::Join(hp, "last"), "must not be before headway.first");
  }
  const std::string dirs = reader.String(h, "directions", hp, "both");
  if (dirs != "both" && dirs != "forward" && dirs != "reverse")
  {
    reader.Fail(JsonReader::Join(hp, "directions"),
      "expected \"both\", \"forward\" or \"reverse\", got \"" + dirs + "\"");
  }
  if ((last - first) / every > 5000)
  {
    reader.Fail(hp, "more than 5000 departures; use a longer \"every\"");
  }
  for (double t = first; t <= last + 1e-9; t += every)
  {
    if (dirs != "reverse")
    {
      line.Trains.push_back({ t, 1, {} });
    }
    if (dirs != "forward")
    {
      line.Trains.push_back({ t, -1, {} });
    }
  }
}

/// One entry of `trains.lines`.
TrainsSection::Line ParseLine(const json& l, const std::string& path, const JsonReader& reader)
{
  reader.RequireObject(l, path);
  reader.CheckKeys(l, path,
    { "idPrefix", "altitude", "height", "route", "stations", "cars", "carLength", "carGap",
      "bogieSpacing", "maxSpeed", "acceleration", "dwell", "trains", "headway" });
  TrainsSection::Line line;
  line.Path = path;
  line.IdPrefix = reader.String(l, "idPrefix", path, "BART");
  const std::string altitude = reader.String(l, "altitude", path, "terrain");
  if (altitude != "absolute" && altitude != "terrain")
  {
    reader.Fail(JsonReader::Join(path, "altitude"),
      "expected \"absolute\" or \"terrain\", got \"" + altitude + "\"");
  }
  line.Terrain = altitude == "terrain";
  line.Height = reader.Number(l, "height", path, 0.0, -1000.0, 1000.0);
  // The train source's parameters (MiniBayModelsParameters.h): key, default, range.
  namespace P = TrainSourceParameters;
  line.Cars = reader.Integer(l, path, P::NumberOfCars, P::NumberOfCars.IntDefault());
  line.CarLength = reader.Number(l, path, P::CarLength, P::CarLength.Default);
  line.CarGap = reader.Number(l, path, P::CarGap, P::CarGap.Default);
  line.BogieSpacing = reader.Number(l, path, P::BogieSpacing, P::BogieSpacing.Default);
  line.MaxSpeed = reader.Number(l, path, P::MaxSpeed, P::MaxSpeed.Default);
  line.Acceleration = reader.Number(l, path, P::Acceleration, P::Acceleration.Default);
  line.Dwell = reader.Number(l, path, P::DwellTime, P::DwellTime.Default);
  line.Route = ParseRoute(l, path, reader);
  line.Stations = ParseStations(l, path, reader);
  if (l.contains("trains"))
  {
    ParseTrains(l, path, reader, line);
  }
  if (l.contains("headway"))
  {
    ParseHeadway(l, path, reader, line);
  }
  if (line.Trains.empty())
  {
    reader.Fail(path, "no trains: give \"trains\" or \"headway\"");
  }
  return line;
}
}

void TrainsSection::Parse(const nlohmann::json& v, const JsonReader& reader)
{
  this->File = reader.GetFile();
  const std::string key = "trains";
  reader.RequireObject(v, key);
  reader.CheckKeys(v, key, { "model", "style", "lines" });
  this->Model = reader.String(v, "model", key, "");
  if (this->Model.empty())
  {
    reader.Fail("trains.model", "missing (the id of a model in \"models\" to use as the car)");
  }
  this->Style = ParseOptionalStyle(v, "style", key, reader);
  if (!v.contains("lines") || !v.at("lines").is_array() || v.at("lines").empty())
  {
    reader.Fail("trains.lines", "expected a non-empty array of lines");
  }
  const auto& lines = v.at("lines");
  for (size_t i = 0; i < lines.size(); ++i)
  {
    this->Lines.push_back(ParseLine(lines[i], JsonReader::Index("trains.lines", i), reader));
  }
}

void TrainsSection::Build(SceneContext& ctx)
{
  if (this->Lines.empty())
  {
    return; // no "trains" in this scene
  }
  vtkAlgorithm* carReader = this->CarModel(ctx);
  this->AllCars = vtkSmartPointer<vtkAppendPolyData>::New();
  for (size_t li = 0; li < this->Lines.size(); ++li)
  {
    vtkSmartPointer<vtkMiniBayTrainSource> src = this->BuildSource(ctx, li, carReader);
    this->Sources.push_back(src);
    this->AllCars->AddInputConnection(src->GetOutputPort());
  }

  ModelsSection::KeepNearPlaneClose(ctx.Renderer);
  const double k = ctx.Frame->AltitudeScale(ctx.Frame->GetOrigin()[1]);
  const StyleSettings& style = ResolveStyle(this->Style, ctx);
  if (style.Shading)
  {
    this->BuildStyledCars(ctx, style, carReader, k);
    return;
  }
  // One glyph mapper per car part: every car in one draw per part.
  for (const CarPart& part : CarModelParts(carReader->GetOutputDataObject(0), k))
  {
    vtkSmartPointer<vtkGlyph3DMapper> mapper = NewCarGlyphMapper(part.Shape);
    mapper->SetInputConnection(this->AllCars->GetOutputPort());
    mapper->ScalarVisibilityOff();
    vtkSmartPointer<vtkActor> actor = AddCarActor(mapper, ctx.Renderer);
    actor->GetProperty()->SetColor(part.Color[0], part.Color[1], part.Color[2]);
    this->Actors.push_back(actor);
  }
}

vtkAlgorithm* TrainsSection::CarModel(SceneContext& ctx) const
{
  vtkMiniBaySceneCatalog* catalog = ctx.Catalog;
  vtkMiniBayModelPlacement* carEntry =
    catalog->HasEntry(this->Model) ? catalog->GetPlacement(this->Model) : nullptr;
  if (!carEntry)
  {
    vtkNew<vtkStringArray> ids;
    catalog->GetIds(ids);
    std::string known;
    for (vtkIdType i = 0; i < ids->GetNumberOfValues() && i < 10; ++i)
    {
      known += (i ? ", " : "") + ids->GetValue(i);
    }
    throw SceneError(this->File + ": trains.model: unknown id '" + this->Model + "'" +
      (known.empty() ? std::string(" (the scene has no models)") : " (known ids: " + known + ")"));
  }
  vtkAlgorithm* carReader = carEntry->GetInputAlgorithm(0, 0);
  UpdateOrThrow(carReader, this->File + ": trains.model '" + this->Model + "'");
  return carReader;
}

vtkSmartPointer<vtkMiniBayTrainSource> TrainsSection::BuildSource(
  SceneContext& ctx, size_t li, vtkAlgorithm* carReader)
{
  vtkMiniBaySceneCatalog* catalog = ctx.Catalog;
  const Line& line = this->Lines[li];
  auto src = vtkSmartPointer<vtkMiniBayTrainSource>::New();
  src->SetOrigin(ctx.Frame->GetOrigin());
  const bool clamp = line.Terrain && catalog->HasEntry(TerrainSection::TerrainId);
  if (line.Terrain && !clamp)
  {
    ctx.Warnings.push_back(this->File + ": " + line.Path +
      ": no terrain (DEMs missing); running the trains at their route altitudes");
  }
  // Ground clamping by the source itself, on the terrain's port (the route
  // resampled every 10 m onto the terrain).
  src->SetAltitudeMode(
    clamp ? vtkMiniBayTrainSource::RELATIVE_TO_TERRAIN : vtkMiniBayTrainSource::ABSOLUTE);
  if (clamp)
  {
    src->SetInputConnection(0, catalog->GetOutputPort(TerrainSection::TerrainId));
    src->SetClampSpacing(10.0);
  }
  for (const Point& p : line.Route)
  {
    src->AddRoutePoint(p.Lon, p.Lat, p.Alt + line.Height);
  }
  for (const Station& s : line.Stations)
  {
    src->AddStation(s.Name.c_str(), s.Lon, s.Lat);
  }
  src->SetNumberOfCars(line.Cars);
  src->SetCarLength(line.CarLength);
  src->SetCarGap(line.CarGap);
  src->SetBogieSpacing(line.BogieSpacing);
  src->SetMaxSpeed(line.MaxSpeed);
  src->SetAcceleration(line.Acceleration);
  src->SetDwellTime(line.Dwell);
  this->AddTrains(ctx, li, src, carReader);
  try
  {
    UpdateOrThrow(src, this->File + ": " + line.Path);
  }
  catch (const SceneError& e)
  {
    std::string what = e.what();
    if (clamp && what.find("outside the terrain") != std::string::npos)
    {
      if (!what.empty() && what.back() == '.')
      {
        what.pop_back();
      }
      throw SceneError(what + "; use \"altitude\": \"absolute\" for this line");
    }
    throw;
  }
  return src;
}

void TrainsSection::AddTrains(
  SceneContext& ctx, size_t li, vtkMiniBayTrainSource* src, vtkAlgorithm* carReader)
{
  const Line& line = this->Lines[li];
  for (size_t ti = 0; ti < line.Trains.size(); ++ti)
  {
    const Train& t = line.Trains[ti];
    const int index = src->AddTrain(t.Depart, t.Direction);
    for (const auto& stop : t.Stops)
    {
      src->AddTrainStop(index, stop.first, stop.second);
    }
    const std::string id = vtkMiniBaySceneCatalog::ListId(line.IdPrefix, static_cast<int>(ti));
    if (!ctx.Catalog->AddEntryConnection(id, carReader->GetOutputPort()))
    {
      throw SceneError(this->File + ": " + line.Path + ".idPrefix: duplicate id '" + id + "'");
    }
    ctx.Catalog->SetShading(id, ResolveStyle(this->Style, ctx).Name);
    this->TrainIds.emplace_back(static_cast<int>(li), id);
  }
}

void TrainsSection::BuildStyledCars(
  SceneContext& ctx, const StyleSettings& style, vtkAlgorithm* carReader, double k)
{
  // A stylized style: the cars as geometry (vtkMiniBayTrainCars), drawn by
  // the stylized mapper in one actor; the pipeline re-executes per frame.
  this->Cars = vtkSmartPointer<vtkMiniBayTrainCars>::New();
  this->Cars->SetInputConnection(this->AllCars->GetOutputPort());
  this->Cars->SetModelConnection(carReader->GetOutputPort());
  this->Cars->SetScale(k);
  UpdateOrThrow(this->Cars, this->File + ": trains");
  vtkSmartPointer<vtkPolyDataMapper> mapper = MakeStyledMapper(style);
  mapper->SetInputConnection(this->Cars->GetOutputPort());
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("Colors");
  mapper->SetColorModeToDirectScalars();
  mapper->ScalarVisibilityOn();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  ctx.Renderer->AddActor(actor);
  this->Actors.push_back(actor);
}

void TrainsSection::SetTime(SceneContext& ctx, double t)
{
  for (auto& src : this->Sources)
  {
    src->SetTime(t);
  }
  // The catalog follows each train's head car (the drawing is instanced).
  for (size_t li = 0; li < this->Sources.size(); ++li)
  {
    vtkMiniBayTrainSource* src = this->Sources[li];
    UpdateOrThrow(src, this->File + ": " + this->Lines[li].Path);
    vtkPolyData* out = src->GetOutput();
    vtkDataArray* train = out->GetPointData()->GetArray("TrainId");
    vtkDataArray* car = out->GetPointData()->GetArray("CarIndex");
    vtkDataArray* heading = out->GetPointData()->GetArray("Heading");
    vtkDataArray* pitch = out->GetPointData()->GetArray("Pitch");
    int first = 0;
    while (first < static_cast<int>(this->TrainIds.size()) &&
      this->TrainIds[first].first != static_cast<int>(li))
    {
      ++first;
    }
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      if (car->GetTuple1(i) != 0)
      {
        continue;
      }
      const std::string& id = this->TrainIds[first + static_cast<int>(train->GetTuple1(i))].second;
      double p[3], lla[3];
      out->GetPoint(i, p);
      ctx.Frame->SceneToGeographic(p, lla);
      ctx.Catalog->SetPosition(id, lla[0], lla[1], lla[2]);
      ctx.Catalog->SetRotation(id, heading->GetTuple1(i), pitch->GetTuple1(i), 0.0);
    }
  }
}
}
