// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayTransitSection.h"

#include "MiniBayCarGlyphs.h"
#include "MiniBayModelsSection.h"
#include "MiniBayTerrainSection.h"

#include <MiniBayTime.h>
#include <vtkAlgorithmOutput.h>
#include <vtkCallbackCommand.h>
#include <vtkCellData.h>
#include <vtkCylinderSource.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <MiniBayLabelsParameters.h>
#include <vtkMiniBayFrame.h>
#include <vtkMiniBayModelPlacement.h>
#include <vtkMiniBayTransitLines.h>
#include <vtkMiniBaySceneCatalog.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtkTextProperty.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkUnsignedCharArray.h>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace minibay
{
namespace
{
bool LooksLikeDate(const std::string& s)
{
  int year, month, day;
  return ParseCalendarDate(s, year, month, day); // MiniBayTime.h
}
}

TransitSection::~TransitSection()
{
  if (this->Renderer && this->RenderObserver)
  {
    this->Renderer->RemoveObserver(this->RenderObserver);
  }
}

void TransitSection::Parse(const nlohmann::json& v, const JsonReader& reader)
{
  this->File = reader.GetFile();
  const std::string key = "transit";
  this->Path = key;
  reader.RequireObject(v, key);
  reader.CheckKeys(
    v, key, { "feed", "serviceDate", "routes", "idPrefix", "altitude", "lines", "stations", "trains" });
  this->Feed = reader.String(v, "feed", key, "");
  if (this->Feed.empty())
  {
    reader.Fail("transit.feed", "missing (a GTFS .zip or folder)");
  }
  this->ServiceDate = reader.String(v, "serviceDate", key, "");
  if (!this->ServiceDate.empty() && !LooksLikeDate(this->ServiceDate))
  {
    reader.Fail("transit.serviceDate", "expected YYYY-MM-DD, got \"" + this->ServiceDate + "\"");
  }
  if (v.contains("routes"))
  {
    const auto& r = v.at("routes");
    if (!r.is_array())
    {
      reader.Fail("transit.routes", "expected an array of route_id strings");
    }
    for (size_t i = 0; i < r.size(); ++i)
    {
      if (!r[i].is_string())
      {
        reader.Fail(JsonReader::Index("transit.routes", i), "expected a route_id string");
      }
      this->Routes.push_back(r[i].get<std::string>());
    }
  }
  this->IdPrefix = reader.String(v, "idPrefix", key, "BART");
  const std::string altitude = reader.String(v, "altitude", key, "terrain");
  if (altitude != "terrain" && altitude != "sea")
  {
    reader.Fail("transit.altitude", "expected \"terrain\" or \"sea\", got \"" + altitude + "\"");
  }
  this->Terrain = altitude == "terrain";
  if (v.contains("lines"))
  {
    this->ParseLines(v.at("lines"), reader);
  }
  if (v.contains("stations"))
  {
    this->ParseStations(v.at("stations"), reader);
  }
  if (v.contains("trains"))
  {
    this->ParseTrains(v.at("trains"), reader);
  }
}

void TransitSection::ParseLines(const nlohmann::json& l, const JsonReader& reader)
{
  const std::string p = "transit.lines";
  reader.RequireObject(l, p);
  reader.CheckKeys(l, p, { "style", "width", "height", "sharedTrackSpacing", "sharedTrackTolerance" });
  this->LineStyle = reader.String(l, "style", p, this->LineStyle);
  if (this->LineStyle != "ribbon" && this->LineStyle != "tube" && this->LineStyle != "none")
  {
    reader.Fail("transit.lines.style",
      "expected \"ribbon\", \"tube\" or \"none\", got \"" + this->LineStyle + "\"");
  }
  // The lines filter's parameters (MiniBayTransitLinesParameters.h): key, default, range.
  this->LineWidth = reader.Number(l, p, TransitLinesParameters::Width, this->LineWidth);
  this->LineHeight = reader.Number(l, p, TransitLinesParameters::Height, this->LineHeight);
  // Routes on shared track side by side: the ribbons and the trains take the same values.
  this->SharedTrackSpacing =
    reader.Number(l, p, TransitLinesParameters::SharedTrackSpacing, this->SharedTrackSpacing);
  this->SharedTrackTolerance =
    reader.Number(l, p, TransitLinesParameters::SharedTrackTolerance, this->SharedTrackTolerance);
}

void TransitSection::ParseStations(const nlohmann::json& s, const JsonReader& reader)
{
  const std::string p = "transit.stations";
  reader.RequireObject(s, p);
  reader.CheckKeys(s, p,
    { "markers", "labels", "size", "labelSize", "labelHeight", "labelColor", "labelSpacing" });
  // The labels' declutter distance (MiniBayLabelsParameters.h).
  this->LabelSpacing = reader.Number(s, "labelSpacing", p, this->LabelSpacing,
    LabelsParameters::DeclutterDistance.Min, LabelsParameters::DeclutterDistance.Max);
  this->Markers = reader.Bool(s, "markers", p, this->Markers);
  this->LabelsOn = reader.Bool(s, "labels", p, this->LabelsOn);
  this->MarkerSize = reader.Number(s, "size", p, this->MarkerSize, 0.1, 10000.0);
  // The labels' font sizes (MiniBayLabelsParameters.h).
  this->LabelSize = reader.Integer(s, "labelSize", p, this->LabelSize,
    LabelsParameters::FontSize.IntMin(), LabelsParameters::FontSize.IntMax());
  this->LabelHeight = reader.Number(s, "labelHeight", p, this->LabelHeight, 0.0, 10000.0);
  if (s.contains("labelColor"))
  {
    reader.Color(s, "labelColor", p, this->LabelColor);
  }
}

void TransitSection::ParseTrains(const nlohmann::json& t, const JsonReader& reader)
{
  const std::string p = "transit.trains";
  reader.RequireObject(t, p);
  reader.CheckKeys(t, p,
    { "model", "cars", "carsPerRoute", "tint", "carLength", "carGap", "bogieSpacing",
      "acceleration", "maxSpeed", "scale", "trackOffset", "minPixels", "modelPixels", "linePixels", "lod" });
  this->Model = reader.String(t, "model", p, "");
  // The reader's parameters (MiniBayTransitParameters.h): key, default, range.
  namespace P = GTFSReaderParameters;
  this->Cars = reader.Integer(t, p, P::NumberOfCars, this->Cars);
  if (t.contains("carsPerRoute"))
  {
    const auto& c = t.at("carsPerRoute");
    const std::string cp = "transit.trains.carsPerRoute";
    reader.RequireObject(c, cp);
    for (auto it = c.begin(); it != c.end(); ++it)
    {
      this->RouteCars[it.key()] = reader.Integer(c, it.key().c_str(), cp, this->Cars,
        P::NumberOfCars.IntMin(), P::NumberOfCars.IntMax());
    }
  }
  this->Tint = reader.Number(t, "tint", p, this->Tint, 0.0, 1.0);
  this->CarLength = reader.Number(t, p, P::CarLength, this->CarLength);
  this->CarGap = reader.Number(t, p, P::CarGap, this->CarGap);
  this->BogieSpacing = reader.Number(t, p, P::BogieSpacing, this->BogieSpacing);
  this->Acceleration = reader.Number(t, p, P::Acceleration, this->Acceleration);
  this->MaxSpeed = reader.Number(t, p, P::MaxSpeed, this->MaxSpeed);
  // Deprecated: trains.scale lengthens every car at every distance (the
  // reader's lengths, clamped); trains.minPixels enlarges only far trains.
  this->Scale = reader.Number(t, "scale", p, this->Scale, 0.1, 100.0);
  // vtkMiniBayCarLOD's clamps: a car at least minPixels long on screen, the model from modelPixels.
  this->MinPixels = reader.Number(t, "minPixels", p, this->MinPixels, 0.0, 100.0);
  this->ModelPixels = reader.Number(t, "modelPixels", p, this->ModelPixels, 0.0, 10000.0);
  // Cars shorter on screen are lines (default: where the car is a pixel wide).
  this->LinePixels = reader.Number(t, "linePixels", p, this->LinePixels, 0.0, 10000.0);
  // false: every car the model, none left out (the drawing before the levels).
  this->Lod = reader.Bool(t, "lod", p, this->Lod);
  this->TrackOffset = reader.Number(t, p, P::TrackOffset, this->TrackOffset);
}

void TransitSection::Build(SceneContext& ctx)
{
  if (this->Feed.empty())
  {
    return; // no "transit" in this scene
  }
  const std::string feed = this->FeedPath(ctx);
  const std::string date = !this->ServiceDate.empty() ? this->ServiceDate : ctx.Date;
  if (date.empty())
  {
    throw SceneError(this->File + ": transit.serviceDate: missing (give it, or time.date)");
  }

  this->BuildReader(ctx, feed, date);

  const double k = ctx.Frame->AltitudeScale(ctx.Frame->GetOrigin()[1]);
  // Lines in their route colors, lifted a little above the ground.
  if (this->LineStyle != "none")
  {
    this->BuildLines(ctx, k);
  }

  // Stations: a white disc each, and its name on a billboard above it.
  vtkPolyData* stations = this->Reader->GetOutput(vtkMiniBayGTFSReader::STATIONS);
  if (this->Markers)
  {
    this->BuildMarkers(ctx, stations, k);
  }
  if (this->LabelsOn)
  {
    this->BuildLabels(ctx, stations, k);
  }

  this->BuildCars(ctx, k);
  ModelsSection::KeepNearPlaneClose(ctx.Renderer);
}

std::string TransitSection::FeedPath(const SceneContext& ctx) const
{
  // The feed: beside the scene file, else in $MINIBAY_GTFS_DIR.
  std::string feed = this->Feed;
  if (!vtksys::SystemTools::FileIsFullPath(feed))
  {
    feed = vtksys::SystemTools::CollapseFullPath(feed, ctx.SceneDir);
  }
  if (!vtksys::SystemTools::PathExists(feed))
  {
    const char* dir = std::getenv("MINIBAY_GTFS_DIR");
    const std::string alt = dir && *dir
      ? std::string(dir) + "/" + vtksys::SystemTools::GetFilenameName(this->Feed)
      : std::string();
    if (alt.empty() || !vtksys::SystemTools::PathExists(alt))
    {
      throw SceneError(this->File + ": transit.feed: " + feed +
        ": no such file or folder (relative paths start at the scene file; $MINIBAY_GTFS_DIR is "
        "searched too)");
    }
    feed = alt;
  }
  return feed;
}

void TransitSection::BuildReader(SceneContext& ctx, const std::string& feed, const std::string& date)
{
  this->Reader = vtkSmartPointer<vtkMiniBayGTFSReader>::New();
  this->Reader->SetFileName(feed.c_str());
  this->Reader->SetServiceDate(date.c_str());
  this->Reader->SetOrigin(ctx.Frame->GetOrigin());
  for (const auto& r : this->Routes)
  {
    this->Reader->AddRoute(r.c_str());
  }
  this->Reader->SetNumberOfCars(this->Cars);
  for (const auto& rc : this->RouteCars)
  {
    this->Reader->SetRouteNumberOfCars(rc.first.c_str(), rc.second);
  }
  // trains.scale enlarges every car (and its spacing) to be seen from far away.
  // Scaled lengths stay within the reader's ranges (its set-clamps).
  this->Reader->SetCarLength(this->CarLength * this->Scale);
  this->Reader->SetCarGap(this->CarGap * this->Scale);
  this->Reader->SetBogieSpacing(this->BogieSpacing * this->Scale);
  this->Reader->SetAcceleration(this->Acceleration);
  this->Reader->SetMaxSpeed(this->MaxSpeed);
  this->Reader->SetTrackOffset(this->TrackOffset * this->Scale);
  this->Reader->SetSharedTrackSpacing(this->SharedTrackSpacing);
  this->Reader->SetSharedTrackTolerance(this->SharedTrackTolerance);
  if (this->Terrain)
  {
    if (ctx.Catalog->HasEntry(TerrainSection::TerrainId))
    {
      this->Reader->SetInputConnection(0, ctx.Catalog->GetOutputPort(TerrainSection::TerrainId));
    }
    else
    {
      ctx.Warnings.push_back(this->File + ": transit: no terrain (DEMs missing); the lines run at sea level");
    }
  }
  UpdateOrThrow(this->Reader, this->File + ": transit");
  this->ReportReaderWarnings(ctx);
}

void TransitSection::ReportReaderWarnings(SceneContext& ctx) const
{
  vtkNew<vtkStringArray> warnings;
  this->Reader->GetWarnings(warnings);
  for (vtkIdType i = 0; i < warnings->GetNumberOfValues() && i < 5; ++i)
  {
    ctx.Warnings.push_back(this->File + ": transit.feed: " + warnings->GetValue(i));
  }
  if (warnings->GetNumberOfValues() > 5)
  {
    ctx.Warnings.push_back(this->File + ": transit.feed: " +
      std::to_string(warnings->GetNumberOfValues() - 5) + " more warnings");
  }
  if (!ctx.TimeZone.empty() && ctx.TimeZone != this->Reader->GetTimeZone())
  {
    ctx.Warnings.push_back(this->File + ": transit: the feed's time zone (" +
      this->Reader->GetTimeZone() + ") differs from time.timeZone (" + ctx.TimeZone + ")");
  }
}

void TransitSection::BuildMarkers(SceneContext& ctx, vtkPolyData* stations, double k)
{
  // A white disc each.
  vtkNew<vtkCylinderSource> disc;
  disc->SetRadius(this->MarkerSize / 2.0);
  disc->SetHeight(std::max(this->MarkerSize / 6.0, 2.0 * this->LineHeight * k + 1.0));
  disc->SetResolution(24);
  vtkNew<vtkTransform> axis;
  axis->RotateX(90.0); // the cylinder's axis along +Z
  vtkNew<vtkTransformPolyDataFilter> upright;
  upright->SetInputConnection(disc->GetOutputPort());
  upright->SetTransform(axis);
  vtkNew<vtkGlyph3DMapper> mapper;
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(stations);
  mapper->SetInputData(copy);
  mapper->SetSourceConnection(upright->GetOutputPort());
  mapper->ScalingOff();
  mapper->OrientOff();
  mapper->ScalarVisibilityOff();
  this->StationsActor = vtkSmartPointer<vtkActor>::New();
  this->StationsActor->SetMapper(mapper);
  this->StationsActor->GetProperty()->SetColor(0.97, 0.97, 0.97);
  ModelsSection::ApplyStockLighting(this->StationsActor);
  ctx.Renderer->AddActor(this->StationsActor);
}

void TransitSection::BuildLabels(SceneContext& ctx, vtkPolyData* stations, double k)
{
  // Each station's name on a billboard above it.
  auto* names = vtkStringArray::SafeDownCast(stations->GetPointData()->GetAbstractArray("StopName"));
  vtkNew<vtkPoints> anchors;
  vtkNew<vtkStringArray> text;
  text->SetName("Label");
  for (vtkIdType i = 0; names && i < stations->GetNumberOfPoints(); ++i)
  {
    double p[3];
    stations->GetPoint(i, p);
    anchors->InsertNextPoint(p[0], p[1], p[2] + this->LabelHeight * k);
    text->InsertNextValue(names->GetValue(i));
  }
  vtkNew<vtkPolyData> points;
  points->SetPoints(anchors);
  points->GetPointData()->AddArray(text);
  this->Labels = vtkSmartPointer<vtkMiniBayLabels>::New();
  this->Labels->SetModeToBillboard();
  this->Labels->SetInputData(points);
  // Decluttered by the labels themselves (no priority array: feed order):
  // no label within labelSpacing meters of one kept before it.
  this->Labels->SetDeclutterDistance(this->LabelSpacing);
  // And on the screen at every render: no two names overlap at any zoom.
  this->Labels->ScreenDeclutterOn();
  vtkTextProperty* tp = this->Labels->GetTextProperty();
  tp->SetFontSize(this->LabelSize);
  tp->SetColor(this->LabelColor);
  tp->BoldOn();
  tp->ShadowOn();
  tp->SetJustificationToCentered();
  tp->SetVerticalJustificationToBottom();
  ctx.Renderer->AddViewProp(this->Labels);
}

double TransitSection::CarScale() const
{
  // The reader clamps the scaled car length to its range: the drawn cars
  // follow the length it spaces them by, so they never overlap.
  return this->Reader->GetCarLength() / this->CarLength;
}

std::vector<CarPart> TransitSection::CarParts(SceneContext& ctx, double k) const
{
  if (this->Model.empty())
  {
    return { CarBoxPart(this->CarLength, k * this->CarScale()) };
  }
  vtkMiniBayModelPlacement* entry =
    ctx.Catalog->HasEntry(this->Model) ? ctx.Catalog->GetPlacement(this->Model) : nullptr;
  if (!entry)
  {
    throw SceneError(this->File + ": transit.trains.model: unknown id '" + this->Model +
      "' (give the id of a model in \"models\")");
  }
  vtkAlgorithm* carReader = entry->GetInputAlgorithm(0, 0);
  UpdateOrThrow(carReader, this->File + ": transit.trains.model '" + this->Model + "'");
  return CarModelParts(carReader->GetOutputDataObject(0), k * this->CarScale());
}

vtkSmartPointer<vtkGlyph3DMapper> TransitSection::CarMapper(
  const CarPart& part, int level, size_t index)
{
  vtkSmartPointer<vtkGlyph3DMapper> mapper = NewScaledCarGlyphMapper(part.Shape);
  mapper->SetInputData(this->CarLOD->GetLevel(level));
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray(("Tint" + std::to_string(index)).c_str());
  mapper->SetColorModeToDirectScalars();
  mapper->ScalarVisibilityOn();
  // In front of the lines they ride on (which are in front of the water).
  mapper->SetResolveCoincidentTopologyToPolygonOffset();
  mapper->SetRelativeCoincidentTopologyPolygonOffsetParameters(-2.0, -24.0);
  return mapper;
}

void TransitSection::BuildCars(SceneContext& ctx, double k)
{
  // Near cars: one glyph mapper per model part (one draw per part for every
  // car), each part tinted toward its route color; far cars: one box each.
  this->CarLOD = vtkSmartPointer<vtkMiniBayCarLOD>::New();
  this->CarLOD->SetCarLength(this->Reader->GetCarLength());
  this->CarLOD->SetMinPixels(this->MinPixels);
  this->CarLOD->SetModelPixels(this->Lod ? this->ModelPixels : 0.0);
  this->CarLOD->SetCullPixels(this->Lod ? 1.0 : 0.0);
  const std::vector<CarPart> parts = this->CarParts(ctx, k);
  for (size_t i = 0; i < parts.size(); ++i)
  {
    this->PartColors.push_back(parts[i].Color);
    this->CarMappers.push_back(this->CarMapper(parts[i], vtkMiniBayCarLOD::MODEL, i));
  }
  const CarPart box = CarProxyPart(parts);
  this->BoxColor = box.Color;
  this->CarMappers.push_back(this->CarMapper(box, vtkMiniBayCarLOD::BOX, 0));
  for (auto& mapper : this->CarMappers)
  {
    this->CarActors.push_back(AddCarActor(mapper, ctx.Renderer));
  }
  this->BuildCarLines(ctx, box.Shape->GetBounds());
  this->Renderer = ctx.Renderer;
  this->RenderObserver =
    ctx.Renderer->AddObserver(vtkCommand::StartEvent, this, &TransitSection::UpdateLevels);
}

void TransitSection::BuildCarLines(SceneContext& ctx, const double* box)
{
  // The far cars as lines at the box's middle height, below trains.linePixels
  // (0, the default: none; about the box's length over its width, where it
  // is a pixel wide, changes the picture by under a pixel).
  this->CarLOD->SetLinePixels(this->Lod ? this->LinePixels : 0.0);
  this->CarLOD->SetLineHeight((box[4] + box[5]) / 2.0);
  if (this->CarLOD->GetLinePixels() <= 0.0)
  {
    return;
  }
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(this->CarLOD->GetLevel(vtkMiniBayCarLOD::LINE));
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("Tint0");
  mapper->SetColorModeToDirectScalars();
  mapper->ScalarVisibilityOn();
  mapper->SetResolveCoincidentTopologyToPolygonOffset();
  mapper->SetRelativeCoincidentTopologyLineOffsetParameters(-2.0, -24.0);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  ModelsSection::ApplyStockLighting(actor);
  actor->GetProperty()->SetLineWidth(1.0);
  ctx.Renderer->AddActor(actor);
  this->CarActors.push_back(actor);
}

void TransitSection::BuildLines(SceneContext& ctx, double k)
{
  // A copy: the reader re-executes every frame, the lines need not.
  auto network = vtkSmartPointer<vtkPolyData>::New();
  network->ShallowCopy(this->Reader->GetOutput(vtkMiniBayGTFSReader::NETWORK));
  auto lines = vtkSmartPointer<vtkMiniBayTransitLines>::New();
  lines->SetInputData(network);
  lines->SetStyle(
    this->LineStyle == "tube" ? vtkMiniBayTransitLines::TUBE : vtkMiniBayTransitLines::RIBBON);
  lines->SetWidth(this->LineWidth);
  lines->SetHeight(this->LineHeight * k);
  lines->SetSharedTrackSpacing(this->SharedTrackSpacing);
  lines->SetSharedTrackTolerance(this->SharedTrackTolerance);
  UpdateOrThrow(lines, this->File + ": transit.lines");
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(lines->GetOutputPort());
  mapper->SetScalarModeToUseCellFieldData();
  mapper->SelectColorArray("RouteColor");
  mapper->SetColorModeToDirectScalars();
  mapper->ScalarVisibilityOn();
  // Seen from kilometers away a few meters above the water are within the
  // depth buffer's resolution: draw the lines in front of what they lie on.
  mapper->SetResolveCoincidentTopologyToPolygonOffset();
  mapper->SetRelativeCoincidentTopologyPolygonOffsetParameters(-1.0, -8.0);
  this->LinesActor = vtkSmartPointer<vtkActor>::New();
  this->LinesActor->SetMapper(mapper);
  this->LinesActor->GetProperty()->SetAmbient(0.7);
  this->LinesActor->GetProperty()->SetDiffuse(0.5);
  ctx.Renderer->AddActor(this->LinesActor);
}

void TransitSection::SetTime(SceneContext& ctx, double t)
{
  if (!this->Reader)
  {
    return;
  }
  this->Reader->SetTime(t);
  UpdateOrThrow(this->Reader, this->File + ": transit");

  this->UpdateCars(ctx);
  this->UpdateCatalog(ctx);
}

void TransitSection::UpdateCars(SceneContext& ctx)
{
  // The reader's cars as they are: the levels copy only the cars they draw,
  // lifted like the lines they ride on.
  const bool lifted = this->LineStyle != "none";
  this->CarLOD->SetLift(
    lifted ? this->LineHeight * ctx.Frame->AltitudeScale(ctx.Frame->GetOrigin()[1]) : 0.0);
  this->CarLOD->SetInputData(this->Reader->GetOutput(vtkMiniBayGTFSReader::CARS));
  // The levels now for the camera as it is (the mappers' inputs are whole
  // before any render, as ParaView's scene reader takes them); each render
  // updates them again if the camera moved.
  this->UpdateLevels();
}

void TransitSection::UpdateLevels()
{
  if (!this->CarLOD || !this->Renderer || this->CarLOD->IsUpToDate(this->Renderer))
  {
    return;
  }
  this->CarLOD->Update(this->Renderer);
  AddCarTints(this->CarLOD->GetLevel(vtkMiniBayCarLOD::MODEL), this->PartColors, this->Tint);
  AddCarTints(this->CarLOD->GetLevel(vtkMiniBayCarLOD::BOX), { this->BoxColor }, this->Tint);
  AddCarTints(this->CarLOD->GetLevel(vtkMiniBayCarLOD::LINE), { this->BoxColor }, this->Tint);
}

void TransitSection::UpdateCatalog(SceneContext& ctx)
{
  // Every running train is a catalog entry <prefix>-<run>, its data carrying the trip id.
  vtkPolyData* trains = this->Reader->GetOutput(vtkMiniBayGTFSReader::TRAINS);
  auto* trip = vtkStringArray::SafeDownCast(trains->GetPointData()->GetAbstractArray("TripId"));
  auto* routeId = vtkStringArray::SafeDownCast(trains->GetPointData()->GetAbstractArray("RouteId"));
  vtkDataArray* run = trains->GetPointData()->GetArray("RunIndex");
  vtkDataArray* heading = trains->GetPointData()->GetArray("Heading");
  std::set<std::string> now;
  for (vtkIdType i = 0; i < trains->GetNumberOfPoints(); ++i)
  {
    const std::string id =
      vtkMiniBaySceneCatalog::ListId(this->IdPrefix, static_cast<int>(run->GetTuple1(i)));
    now.insert(id);
    if (!this->TrainIds.count(id))
    {
      if (ctx.Catalog->HasEntry(id))
      {
        throw SceneError(this->File + ": transit.idPrefix: duplicate id '" + id + "'");
      }
      auto data = vtkSmartPointer<vtkPolyData>::New();
      for (auto [name, value] : { std::make_pair("TripId", trip->GetValue(i)),
             std::make_pair("RouteId", routeId->GetValue(i)) })
      {
        vtkNew<vtkStringArray> a;
        a->SetName(name);
        a->InsertNextValue(value);
        data->GetFieldData()->AddArray(a);
      }
      ctx.Catalog->AddEntry(id, data);
    }
    double p[3], lla[3];
    trains->GetPoint(i, p);
    ctx.Frame->SceneToGeographic(p, lla);
    ctx.Catalog->SetPosition(id, lla[0], lla[1], lla[2]);
    ctx.Catalog->SetRotation(id, heading->GetTuple1(i), 0.0, 0.0);
  }
  for (const auto& id : this->TrainIds)
  {
    if (!now.count(id))
    {
      ctx.Catalog->RemoveEntry(id);
    }
  }
  this->TrainIds = std::move(now);
}
}
