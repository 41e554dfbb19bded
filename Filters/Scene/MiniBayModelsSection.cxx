// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayModelsSection.h"

#include "MiniBayTerrainSection.h"

#include <vtkCompositeDataIterator.h>
#include <vtkCompositeDataSet.h>
#include <vtkCompositeDataGeometryFilter.h>
#include <vtkCompositePolyDataMapper2.h>
#include <vtkPolyDataMapper.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <MiniBayMercator.h>
#include <vtkMiniBayFrame.h>
#include <MiniBayModelsParameters.h>
#include <vtkMiniBayModelPlacement.h>
#include <vtkMiniBaySceneCatalog.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtksys/SystemTools.hxx>

#include <set>
#include <sstream>

namespace minibay
{
namespace
{
/// The placement fields shared by an entry and its instances.
void ParsePlacement(const nlohmann::json& v, const std::string& path, const JsonReader& reader,
  ModelsSection::Instance& in)
{
  // Ranges and defaults: MiniBayModelsParameters.h (heading and roll are the file's own).
  namespace P = ModelPlacementParameters;
  in.Lon = reader.RequiredNumber(v, P::Longitude.Key, path, P::Longitude.Min, P::Longitude.Max);
  in.Lat = reader.RequiredNumber(v, P::Latitude.Key, path, P::Latitude.Min, P::Latitude.Max);
  in.Alt = reader.Number(v, path, P::Altitude, P::Altitude.Default);
  in.Heading = reader.Number(v, "heading", path, 0.0, -3600.0, 3600.0);
  in.Pitch = reader.Number(v, path, P::Pitch, P::Pitch.Default);
  in.Roll = reader.Number(v, "roll", path, 0.0, -3600.0, 3600.0);
  in.Scale = reader.Number(v, P::Scale.Key, path, P::Scale.Default);
  if (!P::Scale.Accepts(in.Scale))
  {
    std::ostringstream what;
    what << "must be > 0 and <= " << P::Scale.Max << " (meters per model unit), got "
         << v.at(P::Scale.Key).dump();
    reader.Fail(JsonReader::Join(path, P::Scale.Key), what.str());
  }
}
}

void ModelsSection::KeepNearPlaneClose(vtkRenderer* renderer)
{
  // Scenes span hundreds of km (the water plane); models are meters across and
  // often seen from close by: keep the near plane at 1e-5 of the far one.
  renderer->SetNearClippingPlaneTolerance(NearPlaneTolerance);
}

void ModelsSection::ApplyStockLighting(vtkActor* actor)
{
  vtkProperty* p = actor->GetProperty();
  // The renderer's ambient (the scene's "sun.ambient") lights the shadowed sides.
  p->SetAmbient(0.6);
  p->SetDiffuse(0.8);
  p->SetSpecular(0.2);
  p->SetSpecularPower(20.0);
}

void ModelsSection::Parse(const nlohmann::json& value, const JsonReader& reader)
{
  this->File = reader.GetFile();
  if (!value.is_array())
  {
    reader.Fail("models", "expected an array of models");
  }
  std::set<std::string> ids;
  for (size_t i = 0; i < value.size(); ++i)
  {
    const std::string path = JsonReader::Index("models", i);
    const nlohmann::json& v = value[i];
    reader.RequireObject(v, path);
    reader.CheckKeys(v, path,
      { "id", "idPrefix", "file", "lon", "lat", "alt", "heading", "pitch", "roll", "scale",
        "altitude", "style", "show", "instances" });
    Entry e;
    e.Path = path;
    e.File = reader.String(v, "file", path, "");
    if (e.File.empty())
    {
      reader.Fail(JsonReader::Join(path, "file"), "missing (a .gltf or .glb file is required)");
    }
    e.Style = ParseOptionalStyle(v, "style", path, reader);
    e.Show = reader.Bool(v, "show", path, true);
    const std::string altitude = reader.String(v, "altitude", path, "absolute");
    if (altitude != "absolute" && altitude != "terrain")
    {
      reader.Fail(JsonReader::Join(path, "altitude"),
        "expected \"absolute\" or \"terrain\", got \"" + altitude + "\"");
    }
    e.Terrain = altitude == "terrain";
    const bool hasId = v.contains("id"), hasPrefix = v.contains("idPrefix");
    if (hasId == hasPrefix)
    {
      reader.Fail(path, "needs exactly one of \"id\" (one model) or \"idPrefix\" (a list)");
    }
    if (hasId)
    {
      Instance in;
      in.Id = reader.String(v, "id", path, "");
      if (v.contains("instances"))
      {
        reader.Fail(JsonReader::Join(path, "instances"), "a list needs \"idPrefix\", not \"id\"");
      }
      if (!v.contains("lon") && !v.contains("lat") && !e.Show)
      {
        in.Lon = -122.4375; // a template: drawn elsewhere (trains), placed by its user
        in.Lat = 37.75;
      }
      else
      {
        ParsePlacement(v, path, reader, in);
      }
      e.Instances.push_back(in);
    }
    else
    {
      const std::string prefix = reader.String(v, "idPrefix", path, "");
      if (!v.contains("instances") || !v.at("instances").is_array() || v.at("instances").empty())
      {
        reader.Fail(JsonReader::Join(path, "instances"),
          "missing (a list with \"idPrefix\" needs a non-empty array of placements)");
      }
      const auto& list = v.at("instances");
      for (size_t k = 0; k < list.size(); ++k)
      {
        const std::string ipath = JsonReader::Index(JsonReader::Join(path, "instances"), k);
        reader.RequireObject(list[k], ipath);
        reader.CheckKeys(list[k], ipath, { "lon", "lat", "alt", "heading", "pitch", "roll", "scale" });
        Instance in;
        in.Id = prefix + "-" + std::to_string(k);
        ParsePlacement(list[k], ipath, reader, in);
        e.Instances.push_back(in);
      }
    }
    for (const Instance& in : e.Instances)
    {
      if (in.Id.empty())
      {
        reader.Fail(JsonReader::Join(path, hasId ? "id" : "idPrefix"), "must not be empty");
      }
      if (!ids.insert(in.Id).second)
      {
        reader.Fail(JsonReader::Join(path, hasId ? "id" : "idPrefix"),
          "duplicate id '" + in.Id + "' (ids must be unique in a scene)");
      }
    }
    this->Entries.push_back(e);
  }
}

void ModelsSection::Build(SceneContext& ctx)
{
  vtkMiniBaySceneCatalog* catalog = ctx.Catalog;
  catalog->SetOrigin(ctx.Frame->GetOrigin());
  for (const Entry& e : this->Entries)
  {
    std::string path = e.File;
    if (!vtksys::SystemTools::FileIsFullPath(path))
    {
      path = ctx.SceneDir + "/" + path;
    }
    path = vtksys::SystemTools::CollapseFullPath(path);
    auto& reader = this->Readers[path];
    if (!reader)
    {
      std::string message;
      if (!vtkMiniBayGLTFModelReader::CheckFile(path, &message))
      {
        throw SceneError(this->File + ": " + e.Path + ".file: " + message);
      }
      reader = vtkSmartPointer<vtkMiniBayGLTFModelReader>::New();
      reader->SetFileName(path.c_str());
      UpdateOrThrow(reader, this->File + ": " + e.Path + ".file");
    }
    const StyleSettings& style = ResolveStyle(e.Style, ctx);
    bool warnedTerrain = false;
    for (const Instance& in : e.Instances)
    {
      if (!catalog->AddEntryConnection(in.Id, reader->GetOutputPort()))
      {
        throw SceneError(this->File + ": " + e.Path + ": duplicate id '" + in.Id + "'");
      }
      catalog->SetShading(in.Id, style.Name);
      vtkMiniBayModelPlacement* place = catalog->GetPlacement(in.Id);
      place->SetPosition(in.Lon, in.Lat, in.Alt);
      place->SetHeading(in.Heading);
      place->SetPitch(in.Pitch);
      place->SetRoll(in.Roll);
      place->SetScale(in.Scale);
      if (e.Terrain)
      {
        double xyz[3];
        const double lla[3] = { in.Lon, in.Lat, 0.0 };
        ctx.Frame->GeographicToScene(lla, xyz);
        double z = 0.0;
        if (catalog->HasEntry(TerrainSection::TerrainId) && ctx.TerrainHeight &&
          ctx.TerrainHeight(xyz[0], xyz[1], z))
        {
          // Ground clamped by the placement itself, on the terrain's port.
          place->SetAltitudeModeToRelativeToTerrain();
          place->SetTerrainConnection(catalog->GetOutputPort(TerrainSection::TerrainId));
        }
        else if (!warnedTerrain)
        {
          warnedTerrain = true;
          ctx.Warnings.push_back(this->File + ": " + e.Path +
            ": no terrain under the model (DEMs missing or outside them); placing it at its "
            "altitude above sea level");
        }
      }
      if (!e.Show)
      {
        continue;
      }
      UpdateOrThrow(place, this->File + ": " + e.Path + " '" + in.Id + "'");
      KeepNearPlaneClose(ctx.Renderer);
      auto actor = vtkSmartPointer<vtkActor>::New();
      if (!style.Shading)
      {
        vtkNew<vtkCompositePolyDataMapper2> mapper;
        mapper->SetInputConnection(catalog->GetOutputPort(in.Id));
        mapper->SetScalarModeToUsePointFieldData();
        mapper->SelectColorArray("Colors");
        mapper->SetColorModeToDirectScalars();
        mapper->ScalarVisibilityOn();
        actor->SetMapper(mapper);
        ApplyStockLighting(actor);
      }
      else
      {
        // The stylized mapper draws polydata: merge the model's primitives.
        auto merge = vtkSmartPointer<vtkCompositeDataGeometryFilter>::New();
        merge->SetInputConnection(catalog->GetOutputPort(in.Id));
        vtkSmartPointer<vtkPolyDataMapper> mapper = MakeStyledMapper(style);
        mapper->SetInputConnection(merge->GetOutputPort());
        mapper->SetScalarModeToUsePointFieldData();
        mapper->SelectColorArray("Colors");
        mapper->SetColorModeToDirectScalars();
        mapper->ScalarVisibilityOn();
        actor->SetMapper(mapper);
      }
      ctx.Renderer->AddActor(actor);
      this->Actors.push_back(actor);
    }
  }
}
}
