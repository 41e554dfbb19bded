// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayBuildingsSection.h"

#include "MiniBayMapSection.h"

#include <vtkMiniBayMapLayerReader.h>
#include <vtkMiniBaySceneCatalog.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtksys/SystemTools.hxx>

namespace minibay
{
void BuildingsSection::Parse(const nlohmann::json& v, const JsonReader& reader)
{
  const std::string key = "buildings";
  this->File = reader.GetFile();
  reader.RequireObject(v, key);
  reader.CheckKeys(v, key, { "dir", "file", "box", "color", "style" });
  this->Dir = reader.String(v, "dir", key, "");
  this->Source = reader.String(v, "file", key, this->Source);
  ParseLonLatBox(v, "box", key, reader, this->Box);
  if (v.contains("color"))
  {
    reader.Color(v, "color", key, this->Color);
  }
  this->Style = ParseOptionalStyle(v, "style", key, reader);
}

void BuildingsSection::Build(SceneContext& ctx)
{
  const std::string dir = ResolveOsmDir(this->Dir, ctx);
  const std::string file = vtksys::SystemTools::FileIsFullPath(this->Source) ? this->Source : dir + "/" + this->Source;
  if (!vtksys::SystemTools::FileExists(file, true))
  {
    ctx.Warnings.push_back("buildings: " + file +
      " not found (set MINIBAY_OSM_DIR or buildings.dir). Rendering the rest of the scene.");
    return;
  }
  const double* origin = ctx.Frame->GetOrigin();
  vtkNew<vtkMiniBayMapLayerReader> reader;
  reader->SetFileName(file.c_str());
  reader->SetOrigin(origin[0], origin[1], origin[2]);
  reader->SetLonLatBox(this->Box[0], this->Box[1], this->Box[2], this->Box[3]);
  this->Filter = vtkSmartPointer<vtkMiniBayBuildings>::New();
  this->Filter->SetInputConnection(reader->GetOutputPort());
  if (ctx.Catalog->HasEntry("terrain"))
  {
    this->Filter->SetTerrainConnection(ctx.Catalog->GetOutputPort("terrain"));
  }
  UpdateOrThrow(this->Filter, this->File + ": buildings: " + file);
  // One polydata, one actor for the whole city.
  vtkNew<vtkPolyData> city;
  city->ShallowCopy(this->Filter->GetOutput());
  vtkSmartPointer<vtkPolyDataMapper> mapper = MakeStyledMapper(this->Style, ctx);
  mapper->SetInputData(city);
  mapper->ScalarVisibilityOff();
  this->Actor = vtkSmartPointer<vtkActor>::New();
  this->Actor->SetMapper(mapper);
  vtkProperty* p = this->Actor->GetProperty();
  p->SetColor(this->Color);
  p->SetAmbient(0.55);
  p->SetDiffuse(0.75);
  p->SetSpecular(0.05);
  ctx.Renderer->AddActor(this->Actor);
  AddMapAttribution(ctx);
}
}
