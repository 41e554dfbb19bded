// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayMapSection.h"

#include <MiniBayLabelsParameters.h>
#include <MiniBayMercator.h>
#include <vtkActor2DCollection.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkMiniBayDrape.h>
#include <vtkMiniBayGroundMap.h>
#include <vtkMiniBayLabels.h>
#include <vtkMiniBayMapLayerReader.h>
#include <vtkMiniBaySceneCatalog.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cstdlib>
#include <numeric>

namespace minibay
{
namespace
{
const char* const Attribution = "\xC2\xA9 OpenStreetMap contributors";
const char* const TerrainId = "terrain";

bool HasOsm(const std::string& dir)
{
  return vtksys::SystemTools::FileExists(dir + "/sf/land.geojson", true);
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
    // The font size's range is the labels' own (MiniBayLabelsParameters.h).
    this->LabelSize = reader.Integer(l, "size", path, 16, LabelsParameters::FontSize.IntMin(),
      LabelsParameters::FontSize.IntMax());
    this->MaxLabels = reader.Integer(l, "max", path, 60, 0, 100000);
  }
  else
  {
    this->Labels = reader.Bool(v, "labels", key, true);
  }
  this->Style = ParseOptionalStyle(v, "style", key, reader);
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
  const double* origin = ctx.Frame->GetOrigin();
  vtkMiniBaySceneCatalog* catalog = ctx.Catalog;
  const bool terrain = catalog->HasEntry(TerrainId);
  auto layer = [&](const std::string& file, const std::string& filter) {
    auto reader = vtkSmartPointer<vtkMiniBayMapLayerReader>::New();
    reader->SetFileName((dir + "/" + file).c_str());
    reader->SetOrigin(origin[0], origin[1], origin[2]);
    reader->SetLonLatBox(this->Box[0], this->Box[1], this->Box[2], this->Box[3]);
    reader->SetAttributeFilter(filter.c_str());
    UpdateOrThrow(reader, this->File + ": map: " + file);
    return reader;
  };

  if (this->Ground && terrain)
  {
    // The terrain entry's data becomes the painted terrain (same mesh, map colors).
    vtkNew<vtkMiniBayGroundMap> ground;
    ground->SetInputConnection(catalog->GetOutputPort(TerrainId));
    ground->SetLandConnection(layer("sf/land.geojson", "")->GetOutputPort());
    ground->SetLandCoverConnection(layer("sf/landcover.geojson", "")->GetOutputPort());
    UpdateOrThrow(ground, this->File + ": map.ground");
    vtkNew<vtkPolyData> painted;
    painted->DeepCopy(ground->GetOutput());
    catalog->SetData(TerrainId, painted);
  }
  else if (this->Ground)
  {
    ctx.Warnings.push_back(this->File + ": map.ground: no terrain to paint; leaving it out");
  }

  if (this->Roads && terrain)
  {
    std::string filter;
    for (const std::string& c : this->RoadClasses)
    {
      filter += (filter.empty() ? "class IN ('" : "', '") + c;
    }
    filter += filter.empty() ? "" : "')";
    auto roads = layer("sf/transportation.geojson.gz", filter);
    vtkNew<vtkMiniBayDrape> drape;
    drape->SetInputConnection(roads->GetOutputPort());
    drape->SetTerrainConnection(catalog->GetOutputPort(TerrainId));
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
  else if (this->Roads)
  {
    ctx.Warnings.push_back(this->File + ": map.roads: no terrain to drape the roads on; leaving them out");
  }

  if (this->Labels && !this->LabelLayers.empty() && this->MaxLabels > 0)
  {
    // Label points a little above the ground, by priority: cities, then
    // towns and neighbourhoods, peaks by rank, landmarks by rank.
    struct Label
    {
      double X, Y, Z;
      std::string Text;
      int Priority;
    };
    std::vector<Label> labels;
    for (const std::string& name : this->LabelLayers)
    {
      // Points of interest: landmarks only, not every shop.
      auto reader = layer("sf/" + name + ".geojson",
        name == "poi" ? "class IN ('attraction', 'museum', 'stadium', 'theatre', 'monument', 'castle', 'tower')" : "");
      vtkPolyData* pd = reader->GetOutput();
      auto* text = vtkStringArray::SafeDownCast(pd->GetCellData()->GetAbstractArray("name:latin"));
      auto* cls = vtkStringArray::SafeDownCast(pd->GetCellData()->GetAbstractArray("class"));
      vtkDataArray* rank = pd->GetCellData()->GetArray("rank");
      if (!text)
      {
        continue;
      }
      for (vtkIdType c = 0; c < pd->GetNumberOfVerts(); ++c)
      {
        if (text->GetValue(c).empty())
        {
          continue;
        }
        double p[3];
        pd->GetPoint(pd->GetCell(c)->GetPointId(0), p);
        double z = 0.0;
        if (ctx.TerrainHeight)
        {
          ctx.TerrainHeight(p[0], p[1], z);
        }
        const std::string k = cls ? cls->GetValue(c) : std::string();
        const double r = rank && !std::isnan(rank->GetTuple1(c)) ? rank->GetTuple1(c) : 10.0;
        int priority = 10;
        if (name == "place")
        {
          priority = k == "city" ? 100 : (k == "town" || k == "island") ? 80 : k == "neighbourhood" ? 70 : 30;
        }
        else if (name == "mountain_peak")
        {
          priority = 60 - static_cast<int>(r);
        }
        else
        {
          priority = 40 - static_cast<int>(r);
        }
        labels.push_back({ p[0], p[1], z + 25.0, text->GetValue(c), priority });
      }
    }
    std::stable_sort(labels.begin(), labels.end(),
      [](const Label& a, const Label& b) { return a.Priority > b.Priority; });
    if (static_cast<int>(labels.size()) > this->MaxLabels)
    {
      labels.resize(static_cast<size_t>(this->MaxLabels));
    }
    vtkNew<vtkPolyData> points;
    vtkNew<vtkPoints> xyz;
    vtkNew<vtkStringArray> names;
    names->SetName("Name");
    vtkNew<vtkIntArray> priorities;
    priorities->SetName("Priority");
    for (const Label& l : labels)
    {
      xyz->InsertNextPoint(l.X, l.Y, l.Z);
      names->InsertNextValue(l.Text);
      priorities->InsertNextValue(l.Priority);
    }
    points->SetPoints(xyz);
    points->GetPointData()->AddArray(names);
    points->GetPointData()->AddArray(priorities);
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
  AddMapAttribution(ctx);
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
    vtkDataArray* width = roads ? roads->GetCellData()->GetArray("Width") : nullptr;
    if (!width || roads->GetNumberOfVerts() + roads->GetNumberOfLines() + roads->GetNumberOfStrips() > 0)
    {
      return;
    }
    // The ribbons are polygons only: cell i is polygon i.
    vtkNew<vtkPolyData> major;
    major->SetPoints(roads->GetPoints());
    major->GetPointData()->PassData(roads->GetPointData());
    vtkNew<vtkCellArray> polys;
    vtkNew<vtkIdList> cell;
    major->GetCellData()->CopyAllocate(roads->GetCellData());
    vtkCellArray* in = roads->GetPolys();
    for (vtkIdType i = 0; i < in->GetNumberOfCells(); ++i)
    {
      if (width->GetTuple1(i) >= this->InteractiveRoadWidth)
      {
        in->GetCellAtId(i, cell);
        major->GetCellData()->CopyData(roads->GetCellData(), i, polys->InsertNextCell(cell));
      }
    }
    major->SetPolys(polys);
    this->MajorRoadActor = MakeStandInActor(this->RoadActor, major, ctx.Renderer);
  }
  if (this->MajorRoadActor)
  {
    this->MajorRoadActor->SetVisibility(interacting);
    this->RoadActor->SetVisibility(!interacting);
  }
}
}
