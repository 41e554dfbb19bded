// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayMapSection.h"
#include "MiniBayTerrainSection.h"

#include <MiniBayLabelsParameters.h>
#include <MiniBayMercator.h>
#include <vtkActor2DCollection.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkMiniBayDrape.h>
#include <vtkMiniBayGroundMap.h>
#include <vtkMiniBayLabels.h>
#include <vtkMiniBayMapLabels.h>
#include <vtkMiniBayMapLayerReader.h>
#include <vtkMiniBayModelPlacement.h>
#include <vtkMiniBayRoadsLOD.h>
#include <vtkMiniBaySceneCatalog.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cstdlib>
#include <vector>

namespace minibay
{
namespace
{
const char* const Attribution = "\xC2\xA9 OpenStreetMap contributors";

bool HasOsm(const std::string& dir)
{
  return vtksys::SystemTools::FileExists(dir + "/sf/land.geojson", true);
}

/// The layer reader's attribute filter for these classes ("class IN ('a', 'b')"); empty: every class.
std::string ClassFilter(const std::vector<std::string>& classes)
{
  std::string filter;
  for (const std::string& c : classes)
  {
    filter += (filter.empty() ? "class IN ('" : "', '") + c;
  }
  return filter.empty() ? filter : filter + "')";
}
}

std::string ResolveOsmDir(const std::string& explicitDir, const SceneContext& ctx)
{
  if (!explicitDir.empty())
  {
    return vtksys::SystemTools::FileIsFullPath(explicitDir) ? explicitDir
                                                             : ctx.SceneDir + "/" + explicitDir;
  }
  if (const char* env = std::getenv("MINIBAY_OSM_DIR"))
  {
    if (*env)
    {
      return env;
    }
  }
  return MINIBAY_DEFAULT_OSM_DIR;
}

void AddMapAttribution(SceneContext& ctx)
{
  vtkActor2DCollection* actors = ctx.Renderer->GetActors2D();
  actors->InitTraversal();
  while (vtkActor2D* a = actors->GetNextActor2D())
  {
    auto* text = vtkTextActor::SafeDownCast(a);
    if (text && text->GetInput() && std::string(text->GetInput()) == Attribution)
    {
      return;
    }
  }
  vtkNew<vtkTextActor> credit;
  credit->SetInput(Attribution);
  vtkTextProperty* p = credit->GetTextProperty();
  p->SetFontSize(std::max(10, ctx.WindowSize[1] / 60));
  p->SetColor(0.15, 0.15, 0.15);
  p->SetBackgroundColor(1.0, 1.0, 1.0);
  p->SetBackgroundOpacity(0.65);
  p->SetJustificationToRight();
  p->SetVerticalJustificationToBottom();
  credit->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  credit->GetPositionCoordinate()->SetValue(0.995, 0.005);
  ctx.Renderer->AddActor2D(credit);
}

void ParseLonLatBox(const nlohmann::json& obj, const char* key, const std::string& path,
  const JsonReader& reader, double box[4])
{
  if (!obj.contains(key))
  {
    return;
  }
  double b[4];
  reader.Vector(obj, key, path, b, 4);
  const std::string field = JsonReader::Join(path, key);
  if (!(b[0] < b[2]) || !(b[1] < b[3]) || b[0] < -180 || b[2] > 180 ||
    b[1] < -mercator::MaxLatitude || b[3] > mercator::MaxLatitude)
  {
    reader.Fail(field, "expected [west, south, east, north] in degrees with west < east and south < north");
  }
  std::copy(b, b + 4, box);
}

void MapSection::Parse(const nlohmann::json& v, const JsonReader& reader)
{
  const std::string key = "map";
  this->File = reader.GetFile();
  this->Present = true;
  reader.RequireObject(v, key);
  reader.CheckKeys(v, key, { "dir", "box", "ground", "roads", "labels", "style" });
  this->Dir = reader.String(v, "dir", key, "");
  ParseLonLatBox(v, "box", key, reader, this->Box);
  this->Ground = reader.Bool(v, "ground", key, true);
  if (v.contains("roads") && v.at("roads").is_object())
  {
    const auto& r = v.at("roads");
    const std::string path = "map.roads";
    reader.CheckKeys(r, path, { "classes", "widthScale" });
    this->Roads = true;
    if (r.contains("classes"))
    {
      const auto& c = r.at("classes");
      if (!c.is_array() || c.empty())
      {
        reader.Fail(path + ".classes", "expected a non-empty array of class names");
      }
      for (size_t i = 0; i < c.size(); ++i)
      {
        const std::string name = c[i].is_string() ? c[i].get<std::string>() : std::string();
        if (name.empty() || name.find_first_not_of("abcdefghijklmnopqrstuvwxyz_") != std::string::npos)
        {
          reader.Fail(JsonReader::Index(path + ".classes", i), "expected a class name (lower case, _)");
        }
        this->RoadClasses.push_back(name);
      }
    }
    this->WidthScale =
      reader.Number(r, path, DrapeParameters::WidthScale, DrapeParameters::WidthScale.Default);
  }
  else
  {
    this->Roads = reader.Bool(v, "roads", key, true);
  }
  if (v.contains("labels") && v.at("labels").is_object())
  {
    const auto& l = v.at("labels");
    const std::string path = "map.labels";
    reader.CheckKeys(l, path, { "layers", "size", "max" });
    this->Labels = true;
    if (l.contains("layers"))
    {
      const auto& c = l.at("layers");
      if (!c.is_array())
      {
        reader.Fail(path + ".layers", "expected an array of layer names (place, mountain_peak, poi)");
      }
      this->LabelLayers.clear();
      for (size_t i = 0; i < c.size(); ++i)
      {
        const std::string name = c[i].is_string() ? c[i].get<std::string>() : std::string();
        if (name != "place" && name != "mountain_peak" && name != "poi")
        {
          reader.Fail(JsonReader::Index(path + ".layers", i), "expected place, mountain_peak or poi");
        }
        this->LabelLayers.push_back(name);
      }
    }
    // vtkMiniBayMapLabels's table; the font size has the labels' own range.
    namespace P = MapLabelsParameters;
    static_assert(P::FontSize.Min == LabelsParameters::FontSize.Min &&
        P::FontSize.Max == LabelsParameters::FontSize.Max,
      "map.labels.size takes the labels' FontSize range");
    this->LabelSize = reader.Integer(l, path, P::FontSize, P::FontSize.IntDefault());
    this->MaxLabels =
      reader.Integer(l, path, P::MaximumNumberOfLabels, P::MaximumNumberOfLabels.IntDefault());
  }
  else
  {
    this->Labels = reader.Bool(v, "labels", key, true);
  }
  this->Style = ParseOptionalStyle(v, "style", key, reader);
}

vtkSmartPointer<vtkMiniBayMapLayerReader> MapSection::ReadLayer(
  SceneContext& ctx, const std::string& dir, const std::string& file, const std::string& filter) const
{
  const double* origin = ctx.Frame->GetOrigin();
  auto reader = vtkSmartPointer<vtkMiniBayMapLayerReader>::New();
  reader->SetFileName((dir + "/" + file).c_str());
  reader->SetOrigin(origin[0], origin[1], origin[2]);
  reader->SetLonLatBox(this->Box[0], this->Box[1], this->Box[2], this->Box[3]);
  reader->SetAttributeFilter(filter.c_str());
  UpdateOrThrow(reader, this->File + ": map: " + file);
  return reader;
}

void MapSection::Build(SceneContext& ctx)
{
  if (!this->Present)
  {
    return;
  }
  const std::string dir = ResolveOsmDir(this->Dir, ctx);
  if (!HasOsm(dir))
  {
    ctx.Warnings.push_back("map: OpenStreetMap data not found in " + dir +
      " (set MINIBAY_OSM_DIR or map.dir). Rendering the rest of the scene.");
    return;
  }
  vtkMiniBaySceneCatalog* catalog = ctx.Catalog;
  const bool terrain = catalog->HasEntry(TerrainSection::TerrainId);
  // The labels stand on the terrain as the terrain section made it (the
  // ground lookup of the scene), not on the map's painted copy.
  vtkNew<vtkPolyData> unpainted;
  if (terrain)
  {
    unpainted->ShallowCopy(catalog->GetPlacement(TerrainSection::TerrainId)->GetOutputDataObject(0));
  }
  if (this->Ground && terrain)
  {
    this->BuildGround(ctx, dir);
  }
  else if (this->Ground)
  {
    ctx.Warnings.push_back(this->File + ": map.ground: no terrain to paint; leaving it out");
  }
  if (this->Roads && terrain)
  {
    this->BuildRoads(ctx, dir);
  }
  else if (this->Roads)
  {
    ctx.Warnings.push_back(this->File + ": map.roads: no terrain to drape the roads on; leaving them out");
  }
  if (this->Labels && !this->LabelLayers.empty() && this->MaxLabels > 0)
  {
    this->BuildLabels(ctx, dir, terrain ? unpainted.Get() : nullptr);
  }
  AddMapAttribution(ctx);
}

void MapSection::BuildGround(SceneContext& ctx, const std::string& dir)
{
  // The terrain entry's data becomes the painted terrain (same mesh, map colors).
  vtkMiniBaySceneCatalog* catalog = ctx.Catalog;
  vtkNew<vtkMiniBayGroundMap> ground;
  ground->SetInputConnection(catalog->GetOutputPort(TerrainSection::TerrainId));
  ground->SetLandConnection(this->ReadLayer(ctx, dir, "sf/land.geojson", "")->GetOutputPort());
  ground->SetLandCoverConnection(
    this->ReadLayer(ctx, dir, "sf/landcover.geojson", "")->GetOutputPort());
  UpdateOrThrow(ground, this->File + ": map.ground");
  vtkNew<vtkPolyData> painted;
  painted->DeepCopy(ground->GetOutput());
  catalog->SetData(TerrainSection::TerrainId, painted);
}

void MapSection::BuildRoads(SceneContext& ctx, const std::string& dir)
{
  auto roads =
    this->ReadLayer(ctx, dir, "sf/transportation.geojson.gz", ClassFilter(this->RoadClasses));
  vtkNew<vtkMiniBayDrape> drape;
  drape->SetInputConnection(roads->GetOutputPort());
  drape->SetTerrainConnection(ctx.Catalog->GetOutputPort(TerrainSection::TerrainId));
  drape->SetWidthScale(this->WidthScale);
  UpdateOrThrow(drape, this->File + ": map.roads");
  vtkNew<vtkPolyData> ribbons;
  ribbons->DeepCopy(drape->GetOutput());
  vtkSmartPointer<vtkPolyDataMapper> mapper = MakeStyledMapper(this->Style, ctx);
  mapper->SetInputData(ribbons);
  mapper->SetScalarModeToUseCellFieldData();
  mapper->SelectColorArray("Colors");
  mapper->SetColorModeToDirectScalars();
  mapper->ScalarVisibilityOn();
  this->RoadActor = vtkSmartPointer<vtkActor>::New();
  this->RoadActor->SetMapper(mapper);
  this->RoadActor->GetProperty()->SetAmbient(0.9);
  this->RoadActor->GetProperty()->SetDiffuse(0.5);
  ctx.Renderer->AddActor(this->RoadActor);
}

void MapSection::BuildLabels(SceneContext& ctx, const std::string& dir, vtkPolyData* terrain)
{
  // vtkMiniBayMapLabels picks, ranks and caps the labels (its rules by layer name).
  vtkNew<vtkMiniBayMapLabels> labels;
  // Of the points of interest only the landmarks are read (the filter keeps only them).
  std::vector<std::string> landmarks;
  for (int i = 0; i < vtkMiniBayMapLabels::GetNumberOfLandmarkClasses(); ++i)
  {
    landmarks.emplace_back(vtkMiniBayMapLabels::GetLandmarkClass(i));
  }
  for (const std::string& name : this->LabelLayers)
  {
    const std::string filter = name == "poi" ? ClassFilter(landmarks) : "";
    labels->AddInputConnection(
      this->ReadLayer(ctx, dir, "sf/" + name + ".geojson", filter)->GetOutputPort());
  }
  if (terrain)
  {
    labels->SetInputData(1, terrain);
  }
  labels->SetMaximumNumberOfLabels(this->MaxLabels);
  labels->SetFontSize(this->LabelSize);
  UpdateOrThrow(labels, this->File + ": map.labels");
  vtkNew<vtkPolyData> points;
  points->ShallowCopy(labels->GetOutput());
  this->LabelActor = vtkSmartPointer<vtkMiniBayLabels>::New();
  this->LabelActor->SetModeToPlaced();
  this->LabelActor->SetInputData(points);
  this->LabelActor->SetLabelArrayName("Name");
  this->LabelActor->SetPriorityArrayName("Priority");
  vtkTextProperty* tp = this->LabelActor->GetTextProperty();
  tp->SetFontSize(std::max(8, this->LabelSize * ctx.WindowSize[1] / 900));
  tp->SetColor(0.12, 0.12, 0.16);
  tp->SetBold(true);
  tp->SetBackgroundColor(1.0, 1.0, 1.0);
  tp->SetBackgroundOpacity(0.55);
  tp->SetJustificationToCentered();
  tp->SetVerticalJustificationToCentered();
  ctx.Renderer->AddViewProp(this->LabelActor);
}

void MapSection::SetInteracting(SceneContext& ctx, bool interacting)
{
  if (!this->RoadActor)
  {
    return;
  }
  if (interacting && !this->MajorRoadActor)
  {
    auto* roads = vtkPolyData::SafeDownCast(this->RoadActor->GetMapper()->GetInputDataObject(0, 0));
    if (!roads || !roads->GetCellData()->GetArray("Width"))
    {
      return;
    }
    vtkNew<vtkMiniBayRoadsLOD> major;
    major->SetInputData(roads);
    major->SetMinimumWidth(this->InteractiveRoadWidth);
    major->Update();
    vtkNew<vtkPolyData> stand;
    stand->ShallowCopy(major->GetOutput());
    this->MajorRoadActor = MakeStandInActor(this->RoadActor, stand, ctx.Renderer);
  }
  if (this->MajorRoadActor)
  {
    this->MajorRoadActor->SetVisibility(interacting);
    this->RoadActor->SetVisibility(!interacting);
  }
}
}
