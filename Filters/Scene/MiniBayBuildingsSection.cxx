// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayBuildingsSection.h"

#include "MiniBayMapSection.h"
#include "MiniBayTerrainSection.h"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkMiniBayBuildingsLOD.h>
#include <vtkMiniBayMapLayerReader.h>
#include <vtkRenderWindow.h>
#include <vtkMiniBaySceneCatalog.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtksys/SystemTools.hxx>

namespace minibay
{
void BuildingsSection::Parse(const nlohmann::json& v, const JsonReader& reader)
{
  const std::string key = "buildings";
  this->File = reader.GetFile();
  this->Present = true;
  reader.RequireObject(v, key);
  reader.CheckKeys(v, key, { "dir", "file", "box", "color", "style", "minPixels" });
  this->MinPixels = reader.Number(v, key, BuildingsLODParameters::MinPixels, this->MinPixels);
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
  if (!this->Present)
  {
    return;
  }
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
  if (ctx.Catalog->HasEntry(TerrainSection::TerrainId))
  {
    this->Filter->SetTerrainConnection(ctx.Catalog->GetOutputPort(TerrainSection::TerrainId));
  }
  UpdateOrThrow(this->Filter, this->File + ": buildings: " + file);
  // Heights ignored, footprints simplified or skipped: the user hears of it.
  vtkNew<vtkStringArray> warnings;
  this->Filter->GetWarnings(warnings);
  for (vtkIdType i = 0; i < warnings->GetNumberOfValues(); ++i)
  {
    ctx.Warnings.push_back("buildings: " + file + ": " + warnings->GetValue(i));
  }
  // One polydata, one actor for the whole city; buildings smaller than
  // minPixels on screen are culled for the camera of each render.
  vtkNew<vtkPolyData> city;
  city->ShallowCopy(this->Filter->GetOutput());
  this->LOD = vtkSmartPointer<vtkMiniBayBuildingsLOD>::New();
  this->LOD->SetInputData(city);
  this->LOD->SetMinPixels(this->MinPixels);
  vtkRenderer* renderer = ctx.Renderer;
  vtkNew<vtkCallbackCommand> follow;
  follow->SetClientData(this);
  follow->SetCallback([](vtkObject* caller, unsigned long, void* data, void*) {
    auto* ren = static_cast<vtkRenderer*>(caller);
    auto* self = static_cast<BuildingsSection*>(data);
    if (self->Interacting)
    {
      return; // frozen while the camera moves
    }
    vtkMiniBayBuildingsLOD* cull = self->LOD;
    vtkCamera* cam = ren->GetActiveCamera();
    cull->SetCameraPosition(cam->GetPosition()); // Modified only when it changed
    cull->SetViewAngle(cam->GetViewAngle());
    if (ren->GetRenderWindow())
    {
      cull->SetViewHeight(ren->GetRenderWindow()->GetSize()[1]);
    }
  });
  renderer->AddObserver(vtkCommand::StartEvent, follow);
  vtkSmartPointer<vtkPolyDataMapper> mapper = MakeStyledMapper(this->Style, ctx);
  mapper->SetInputConnection(this->LOD->GetOutputPort());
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

void BuildingsSection::SetInteracting(SceneContext&, bool interacting)
{
  this->Interacting = interacting;
  if (this->LOD)
  {
    this->LOD->SetMinPixels(interacting ? this->InteractiveMinPixels : this->MinPixels);
  }
}
}
