// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayScene.h"

#include "MiniBayClock.h"
#include "MiniBayImageOutput.h"

#include <MiniBayInputFile.h>

#include <vtkActor.h>
#include <vtkAlgorithmOutput.h>
#include <vtkCamera.h>
#include <vtkMapper.h>
#include <vtkStringArray.h>
#include <vtkVolume.h>
#include <vtkAbstractVolumeMapper.h>
#include <vtkLight.h>
#include <vtkMath.h>
#include <vtkMiniBayFrame.h>
#include <vtkMiniBayStylizedMapper.h>
#include <vtkMiniBaySun.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPropCollection.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <new>

#ifndef MINIBAY_DEFAULT_DEM_DIR
#define MINIBAY_DEFAULT_DEM_DIR "../shared/data/usgs"
#endif

namespace minibay
{
namespace
{
/// The catalog id whose placed output a prop draws, or "".
std::string CatalogIdOf(vtkMiniBaySceneCatalog* catalog, vtkProp* prop)
{
  vtkAbstractMapper* mapper = nullptr;
  if (auto* actor = vtkActor::SafeDownCast(prop))
  {
    mapper = actor->GetMapper();
  }
  else if (auto* volume = vtkVolume::SafeDownCast(prop))
  {
    mapper = volume->GetMapper();
  }
  if (!mapper || mapper->GetNumberOfInputConnections(0) < 1)
  {
    return std::string();
  }
  vtkAlgorithmOutput* input = mapper->GetInputConnection(0, 0);
  vtkNew<vtkStringArray> ids;
  catalog->GetIds(ids);
  for (vtkIdType i = 0; i < ids->GetNumberOfValues(); ++i)
  {
    const std::string& id = ids->GetValue(i);
    if (catalog->GetOutputPort(id) == input)
    {
      return id;
    }
  }
  return std::string();
}
}

std::string ResolveDemDir(const std::string& explicitDir)
{
  if (!explicitDir.empty())
  {
    return explicitDir;
  }
  if (const char* env = std::getenv("MINIBAY_DEM_DIR"))
  {
    if (*env)
    {
      return env;
    }
  }
  return MINIBAY_DEFAULT_DEM_DIR;
}

Scene::Scene()
{
  this->Context.Frame = this->Frame;
  this->Context.Renderer = this->Renderer;
  this->Context.Sun = this->Sun;
}

Scene::~Scene() = default;

void Scene::Load(const std::string& fileName)
{
  // Every failure leaves as a SceneError naming the file (and the section).
  std::string key = "(top level)";
  try
  {
    this->LoadSections(fileName, key);
  }
  catch (const SceneError&)
  {
    throw;
  }
  catch (const nlohmann::json::exception& e)
  {
    std::string msg = e.what();
    const auto pos = msg.find("] ");
    throw SceneError(fileName + ": " + key + ": invalid value (" +
      (pos == std::string::npos ? msg : msg.substr(pos + 2)) + ")");
  }
  catch (const std::bad_alloc&)
  {
    throw SceneError(fileName + ": " + key + ": out of memory while reading the scene");
  }
  catch (const std::exception& e)
  {
    throw SceneError(JsonReader::Printable(fileName) + ": " + key + ": " +
      JsonReader::Printable(e.what(), JsonReader::MaxMessage));
  }
}

void Scene::LoadSections(const std::string& fileName, std::string& current)
{
  JsonReader reader(fileName);
  const nlohmann::json doc = reader.ParseFile();
  reader.RequireObject(doc, "");
  this->Context.SceneFile = fileName;
  this->Context.SceneDir = vtksys::SystemTools::GetFilenamePath(
    vtksys::SystemTools::CollapseFullPath(fileName));

  this->Sections = MakeSceneSections();
  for (auto it = doc.begin(); it != doc.end(); ++it)
  {
    current = it.key();
    if (!this->LoadBuiltIn(it.key(), doc, reader))
    {
      this->LoadSection(it.key(), it.value(), reader);
    }
  }
  current = "(top level)";
  if (doc.contains("world") && doc.contains("terrain"))
  {
    reader.Fail("world", "cannot be used with terrain: the world draws its own terrain (move "
                         "terrain.dems into world.terrain and drop the terrain key)");
  }
  if (!this->Frame->IsValid())
  {
    reader.Fail("origin", "invalid scene origin");
  }
  if (this->SunFromTime && this->Context.Date.empty())
  {
    reader.Fail("sun.fromTime", "needs time.date (and time.timeZone for local clock times)");
  }
  std::stable_sort(this->Sections.begin(), this->Sections.end(),
    [](const std::unique_ptr<SceneSection>& a, const std::unique_ptr<SceneSection>& b) {
      return a->Order() < b->Order();
    });
  this->Loaded = true;
}

bool Scene::LoadBuiltIn(const std::string& key, const nlohmann::json& doc, const JsonReader& reader)
{
  const nlohmann::json& v = doc.at(key);
  if (key == "origin")
  {
    double o[3];
    reader.LonLatAlt(doc, "origin", "", o);
    this->Frame->SetOrigin(o);
  }
  else if (key == "sun")
  {
    reader.CheckKeys(
      v, key, { "azimuth", "elevation", "color", "intensity", "ambient", "fromTime" });
    this->SunFromTime = reader.Bool(v, "fromTime", key, false);
    this->SunAzimuth = reader.Number(v, "azimuth", key, this->SunAzimuth, -360.0, 360.0);
    this->SunElevation = reader.Number(v, "elevation", key, this->SunElevation, -90.0, 90.0);
    this->SunIntensity = reader.Number(v, "intensity", key, this->SunIntensity, 0.0, 100.0);
    this->Ambient = reader.Number(v, "ambient", key, this->Ambient, 0.0, 1.0);
    reader.Color(v, "color", key, this->SunColor);
  }
  else if (key == "camera")
  {
    reader.CheckKeys(v, key, { "eye", "lookAt", "fov", "parallel", "parallelScale" });
    reader.LonLatAlt(v, "eye", key, this->Eye);
    reader.LonLatAlt(v, "lookAt", key, this->LookAt);
    this->ViewAngle = reader.Number(v, "fov", key, this->ViewAngle, 1.0, 170.0);
    this->Parallel = reader.Bool(v, "parallel", key, this->Parallel);
    this->ParallelScale = reader.Number(v, "parallelScale", key, this->ParallelScale, 1e-3, 1e8);
  }
  else if (key == "background")
  {
    if (v.is_array())
    {
      reader.Color(doc, "background", "", this->BackgroundTop);
      std::copy(this->BackgroundTop, this->BackgroundTop + 3, this->BackgroundBottom);
    }
    else
    {
      reader.CheckKeys(v, key, { "top", "bottom" });
      reader.Color(v, "top", key, this->BackgroundTop);
      reader.Color(v, "bottom", key, this->BackgroundBottom);
    }
  }
  else if (key == "time")
  {
    this->LoadTime(v, reader);
  }
  else if (key != "$schema" && key != "description") // documentation only
  {
    return false;
  }
  return true;
}

void Scene::LoadTime(const nlohmann::json& v, const JsonReader& reader)
{
  const std::string key = "time";
  reader.CheckKeys(v, key, { "start", "end", "date", "timeZone" });
  // Seconds, or clock times ("07:30:00", seconds since midnight of time.date).
  this->TimeStart = ClockOrNumber(reader, v, "start", key, 0.0);
  this->TimeEnd = ClockOrNumber(reader, v, "end", key, this->TimeStart);
  this->Context.Date = reader.String(v, "date", key, "");
  this->Context.TimeZone = reader.String(v, "timeZone", key, "");
  CheckDateAndZone(reader, this->Context.Date, this->Context.TimeZone);
  if (this->TimeEnd < this->TimeStart)
  {
    reader.Fail("time.end", "must not be before time.start");
  }
}

void Scene::LoadSection(const std::string& key, const nlohmann::json& value, const JsonReader& reader)
{
  for (auto& section : this->Sections)
  {
    if (key == section->Key())
    {
      section->Parse(value, reader);
      return;
    }
  }
  std::string list = "origin, sun, camera, background, time, description";
  for (auto& section : this->Sections)
  {
    list += std::string(", ") + section->Key();
  }
  reader.Fail(key, "unknown key (expected one of: " + list + ")");
}

void Scene::CheckImageSize(int width, int height)
{
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (width < 1 || height < 1 || width > MaxImageSide || height > MaxImageSide)
  {
    throw SceneError("image size " + size + " is outside 1x1 to " + std::to_string(MaxImageSide) +
      "x" + std::to_string(MaxImageSide));
  }
  const std::uint64_t need = static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height) *
    ImageBytesPerPixel;
  const std::uint64_t limit = MemoryLimit();
  if (limit > 0 && need > limit / 2)
  {
    throw SceneError("image size " + size + " needs about " + FormatBytes(need) +
      " for its frame buffers, more than half of the " + FormatBytes(limit) + " this process may use");
  }
}

void Scene::Build(int width, int height, const std::string& demDir)
{
  if (!this->Loaded)
  {
    throw SceneError("Scene::Build: no scene loaded");
  }
  CheckImageSize(width, height);

  this->Window->SetOffScreenRendering(this->Interactive ? 0 : 1);
  if (this->Interactive)
  {
    this->Window->SetWindowName(("MiniBay - " + this->Context.SceneFile).c_str());
  }
  this->Window->SetSize(width, height);
  this->Window->SetMultiSamples(0);
  this->Window->AddRenderer(this->Renderer);
  this->Context.WindowSize[0] = width;
  this->Context.WindowSize[1] = height;
  this->Context.Windowed = true;
  this->BuildObjects(demDir);
}

void Scene::BuildObjects(const std::string& demDir)
{
  if (!this->Loaded)
  {
    throw SceneError("Scene::Build: no scene loaded");
  }
  if (this->Built)
  {
    throw SceneError("Scene::Build: the scene is already built");
  }
  this->Context.DemDir = ResolveDemDir(demDir);
  this->Renderer->GradientBackgroundOn();
  this->Renderer->SetBackground(this->BackgroundBottom);
  this->Renderer->SetBackground2(this->BackgroundTop);
  this->BuildLight();
  this->BuildSections();
  this->PlaceCamera();
  for (auto& section : this->Sections)
  {
    section->CameraPlaced(this->Context);
  }
  this->Built = true;
  this->SetTime(this->TimeStart);
}

void Scene::BuildLight()
{
  // The sun: vtkMiniBaySun, a directional scene light from azimuth (clockwise
  // from north) and elevation; +X east, +Y north, +Z up. With sun.fromTime,
  // the real sun at the scene's date and time over the origin.
  this->UpdateSunFromTime(this->TimeStart);
  this->UpdateSun();
  this->Sun->SetColor(this->SunColor);
  this->Sun->SetIntensity(this->SunIntensity);
  this->Renderer->AutomaticLightCreationOff();
  this->Renderer->RemoveAllLights();
  this->Renderer->AddLight(this->Sun);
  this->Renderer->SetAmbient(this->Ambient, this->Ambient, this->Ambient);
  vtkMiniBayAtmosphere::SetOnRenderer(this->Renderer, this->Context.Atmosphere);
}

void Scene::BuildSections()
{
  // Each section's new props are its objects, named by their catalog id when
  // they draw a catalog entry, else by the section's key.
  this->Objects.clear();
  for (auto& section : this->Sections)
  {
    std::vector<vtkProp*> before;
    {
      vtkPropCollection* props = this->Renderer->GetViewProps();
      vtkCollectionSimpleIterator it;
      props->InitTraversal(it);
      while (vtkProp* prop = props->GetNextProp(it))
      {
        before.push_back(prop);
      }
    }
    section->Build(this->Context);
    vtkPropCollection* props = this->Renderer->GetViewProps();
    vtkCollectionSimpleIterator it;
    props->InitTraversal(it);
    int count = 0;
    while (vtkProp* prop = props->GetNextProp(it))
    {
      if (std::find(before.begin(), before.end(), prop) != before.end())
      {
        continue;
      }
      Object object;
      object.Section = section->Key();
      object.Prop = prop;
      object.Id = CatalogIdOf(this->Context.Catalog, prop);
      if (object.Id.empty())
      {
        object.Id = object.Section + (count ? "-" + std::to_string(count) : std::string());
      }
      ++count;
      this->Objects.push_back(object);
    }
  }
}

void Scene::PlaceCamera()
{
  double eye[3], at[3];
  if (!this->Frame->GeographicToScene(this->Eye, eye) ||
    !this->Frame->GeographicToScene(this->LookAt, at))
  {
    throw SceneError(this->Context.SceneFile + ": camera: position outside Web Mercator");
  }
  double dir[3] = { at[0] - eye[0], at[1] - eye[1], at[2] - eye[2] };
  const double distance = vtkMath::Norm(dir);
  if (!(distance > 1e-3))
  {
    throw SceneError(this->Context.SceneFile +
      ": camera.lookAt: the same point as camera.eye (the camera needs a direction)");
  }
  vtkCamera* cam = this->Renderer->GetActiveCamera();
  cam->SetPosition(eye);
  cam->SetFocalPoint(at);
  // Up is +Z, except for a camera looking (nearly) straight up or down,
  // whose up is north: +Z there would be parallel to the view direction.
  const double horizontal = std::hypot(dir[0], dir[1]);
  if (horizontal < 1e-6 * distance)
  {
    cam->SetViewUp(0, dir[2] < 0 ? 1 : -1, 0);
  }
  else
  {
    cam->SetViewUp(0, 0, 1);
  }
  cam->SetViewAngle(this->ViewAngle);
  cam->SetParallelProjection(this->Parallel);
  cam->SetParallelScale(this->ParallelScale);
  cam->OrthogonalizeViewUp();
  this->Renderer->ResetCameraClippingRange();
}

void Scene::SetInteracting(bool interacting)
{
  if (interacting == this->Interacting || !this->Built)
  {
    return;
  }
  this->Interacting = interacting;
  for (auto& section : this->Sections)
  {
    section->SetInteracting(this->Context, interacting);
  }
}

vtkSmartPointer<vtkActor> MakeStandInActor(vtkActor* full, vtkPolyData* data, vtkRenderer* ren)
{
  vtkMapper* fullMapper = full->GetMapper();
  vtkSmartPointer<vtkPolyDataMapper> mapper;
  mapper.TakeReference(vtkPolyDataMapper::SafeDownCast(fullMapper->NewInstance()));
  mapper->ShallowCopy(fullMapper); // colors, scalar mode, selected array
  auto* stylized = vtkMiniBayStylizedMapper::SafeDownCast(fullMapper);
  if (stylized)
  {
    vtkMiniBayStylizedMapper::SafeDownCast(mapper)->SetShading(stylized->GetShading());
  }
  mapper->SetInputData(data);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->SetProperty(full->GetProperty());
  actor->SetPosition(full->GetPosition());
  actor->SetOrientation(full->GetOrientation());
  actor->SetScale(full->GetScale());
  actor->SetUserMatrix(full->GetUserMatrix());
  actor->PickableOff();
  actor->VisibilityOff();
  ren->AddActor(actor);
  return actor;
}

void Scene::UpdateSun()
{
  this->Sun->SetAzimuth(this->SunAzimuth);
  this->Sun->SetElevation(this->SunElevation);
  this->Sun->GetDirectionToSun(this->Context.SunDirection);
}

void Scene::SetTime(double t)
{
  std::string error;
  if (!CheckSceneTime(t, error))
  {
    throw SceneError(this->Context.SceneFile + ": scene time: " + error);
  }
  if (this->Built && this->UpdateSunFromTime(t))
  {
    this->UpdateSun();
  }
  for (auto& section : this->Sections)
  {
    section->SetTime(this->Context, t);
  }
}

bool Scene::UpdateSunFromTime(double t)
{
  if (!this->SunFromTime)
  {
    return false;
  }
  int y, m, d;
  double utc;
  if (!LocalToUTC(this->Context.Date, t, this->Context.TimeZone, y, m, d, utc))
  {
    throw SceneError(this->Context.SceneFile + ": sun.fromTime: cannot convert " +
      this->Context.Date + " + " + std::to_string(t) + " s in '" + this->Context.TimeZone +
      "' to UTC");
  }
  const double* o = this->Frame->GetOrigin();
  vtkMiniBaySun::ComputeSolarPosition(y, m, d, utc, o[0], o[1], this->SunAzimuth, this->SunElevation);
  return true;
}

void Scene::RenderToPNG(const std::string& fileName)
{
  if (!this->Built)
  {
    throw SceneError("Scene::RenderToPNG: scene not built");
  }
  CheckWritable(fileName, "output image");
  // The near plane follows the renderer's tolerance (ModelsSection::KeepNearPlaneClose).
  this->Renderer->ResetCameraClippingRange();
  this->Window->Render();
  WriteWindowPNG(this->Window, fileName);
}

vtkRenderWindow* Scene::GetRenderWindow() const
{
  return this->Window;
}

vtkRenderer* Scene::GetRenderer() const
{
  return this->Renderer;
}
}
