// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSMMiniBaySceneRepresentationProxy.h"

#include <vtkCamera.h>
#include <vtkClientServerStream.h>
#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkSMParaViewPipelineController.h>
#include <vtkSMPropertyHelper.h>
#include <vtkSMRenderViewProxy.h>
#include <vtkSMSession.h>
#include <vtkSMSessionProxyManager.h>
#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <list>
#include <memory>
#include <stdexcept>
#include <utility>

using json = nlohmann::json;

vtkStandardNewMacro(vtkSMMiniBaySceneRepresentationProxy);

namespace
{
/// Scene descriptions parsed by this file's code, every proxy together (PrintSelf).
int ParsedDescriptions = 0;

/// The description's JSON, or a discarded value when it cannot be read.
json Parse(const std::string& description)
{
  if (description.empty())
  {
    return json(json::value_t::discarded);
  }
  ++ParsedDescriptions;
  return json::parse(description, nullptr, /*allow_exceptions=*/false);
}

/// The description with one object left (a reader of that object alone).
std::string OnlyObject(const std::string& description, const std::string& id)
{
  json doc = Parse(description);
  if (doc.is_discarded() || !doc.contains("objects") || !doc["objects"].is_array())
  {
    return description;
  }
  json kept = json::array();
  for (const json& o : doc["objects"])
  {
    if (o.is_object() && o.value("id", "") == id)
    {
      kept.push_back(o);
    }
  }
  doc["objects"] = kept;
  return doc.dump();
}

/// A camera as a scene description gives it.
struct CameraSettings
{
  double Position[3], FocalPoint[3], ViewUp[3];
  double ViewAngle, ParallelScale;
  bool Parallel;
};

/// What ApplyViewSettings sets, every field read and checked before any is set.
struct ViewSettings
{
  std::string ViewError;   ///< the first unusable background or sun field; empty: usable
  std::string CameraError; ///< the first unusable camera field; empty: usable
  double Bottom[3], Top[3];
  double SunDirection[3], SunColor[3], SunIntensity;
  CameraSettings Camera;
};

/// doc[section] as an object; throws naming the field.
const json& Section(const json& doc, const char* section)
{
  if (!doc.contains(section) || !doc.at(section).is_object())
  {
    throw std::runtime_error(std::string(section) + " is missing or not an object");
  }
  return doc.at(section);
}

/// s[key] as a finite number in [lo, hi]; throws naming the field.
double Number(const json& s, const char* section, const char* key, double lo, double hi)
{
  const std::string field = std::string(section) + "." + key;
  if (!s.contains(key) || !s.at(key).is_number())
  {
    throw std::runtime_error(field + " is missing or not a number");
  }
  const double v = s.at(key).get<double>();
  if (!std::isfinite(v) || v < lo || v > hi)
  {
    throw std::runtime_error(field + " (" + std::to_string(v) + ") is out of range");
  }
  return v;
}

/// s[key] as 3 finite numbers, not all 0 when `nonZero`; throws naming the field.
void Vector(const json& s, const char* section, const char* key, double out[3], bool nonZero)
{
  const std::string field = std::string(section) + "." + key;
  const json* v = s.contains(key) ? &s.at(key) : nullptr;
  if (!v || !v->is_array() || v->size() != 3 ||
    !std::all_of(v->begin(), v->end(), [](const json& x) { return x.is_number(); }))
  {
    throw std::runtime_error(field + " is missing or not 3 numbers");
  }
  for (int i = 0; i < 3; ++i)
  {
    out[i] = (*v)[i].get<double>();
  }
  if (!std::all_of(out, out + 3, [](double x) { return std::isfinite(x); }) ||
    (nonZero && out[0] == 0.0 && out[1] == 0.0 && out[2] == 0.0))
  {
    throw std::runtime_error(field + " is not a finite" + (nonZero ? ", nonzero" : "") + " vector");
  }
}

void ReadCamera(const json& doc, CameraSettings& c)
{
  const json& s = Section(doc, "camera");
  Vector(s, "camera", "position", c.Position, false);
  Vector(s, "camera", "focalPoint", c.FocalPoint, false);
  Vector(s, "camera", "viewUp", c.ViewUp, true);
  if (std::equal(c.Position, c.Position + 3, c.FocalPoint))
  {
    throw std::runtime_error("camera.position equals camera.focalPoint");
  }
  c.ViewAngle = Number(s, "camera", "viewAngle", 1e-6, 179.0);
  c.ParallelScale = Number(s, "camera", "parallelScale", 1e-12, VTK_DOUBLE_MAX);
  if (!s.contains("parallel") || !s.at("parallel").is_boolean())
  {
    throw std::runtime_error("camera.parallel is missing or not true or false");
  }
  c.Parallel = s.at("parallel").get<bool>();
}

void ReadBackgroundAndSun(const json& doc, ViewSettings& v)
{
  const json& bg = Section(doc, "background");
  Vector(bg, "background", "bottom", v.Bottom, false);
  Vector(bg, "background", "top", v.Top, false);
  const json& sun = Section(doc, "sun");
  Vector(sun, "sun", "direction", v.SunDirection, true);
  Vector(sun, "sun", "color", v.SunColor, false);
  v.SunIntensity = Number(sun, "sun", "intensity", 0.0, VTK_DOUBLE_MAX);
}

/// The description's view settings, read and checked whole.
std::shared_ptr<const ViewSettings> ReadSettings(const std::string& description)
{
  auto v = std::make_shared<ViewSettings>();
  const json doc = Parse(description);
  if (doc.is_discarded() || !doc.is_object())
  {
    v->ViewError = v->CameraError = "JSON cannot be parsed as an object";
    return v;
  }
  try
  {
    ReadBackgroundAndSun(doc, *v);
  }
  catch (const std::exception& e)
  {
    v->ViewError = e.what();
  }
  try
  {
    ReadCamera(doc, v->Camera);
  }
  catch (const std::exception& e)
  {
    v->CameraError = e.what();
  }
  return v;
}

/**
 * The settings of a description, parsed once: the last few descriptions
 * (each view's pushes and camera resets ask again with the same text) are
 * kept, keyed by their text.
 */
std::shared_ptr<const ViewSettings> Settings(const std::string& description)
{
  using Entry = std::pair<std::string, std::shared_ptr<const ViewSettings>>;
  static std::list<Entry> cache; // most recent first
  constexpr size_t capacity = 4;
  auto it = std::find_if(
    cache.begin(), cache.end(), [&](const Entry& e) { return e.first == description; });
  if (it == cache.end())
  {
    cache.emplace_front(description, ReadSettings(description));
    if (cache.size() > capacity)
    {
      cache.pop_back();
    }
  }
  else if (it != cache.begin())
  {
    cache.splice(cache.begin(), cache, it);
  }
  return cache.front().second;
}

/// One clear line for a description that leaves the view as it was.
void ReportUnusable(vtkSMProxy* view, const std::string& error)
{
  vtkErrorWithObjectMacro(
    view, "MiniBay Scene: the scene description's " << error << ": the view is left as it was.");
}

void SetVector(vtkSMProxy* proxy, const char* name, const double v[3])
{
  vtkSMPropertyHelper(proxy, name).Set(v, 3);
}

/// The client's camera (the view pushes it to the servers each render, and
/// copies it into its properties after).
void SetCamera(vtkCamera* camera, const CameraSettings& c)
{
  camera->SetPosition(c.Position);
  camera->SetFocalPoint(c.FocalPoint);
  camera->SetViewUp(c.ViewUp);
  camera->SetViewAngle(c.ViewAngle);
  camera->SetParallelProjection(c.Parallel ? 1 : 0);
  camera->SetParallelScale(c.ParallelScale);
}

/// The view's camera properties.
void SetCameraProperties(vtkSMProxy* view, const CameraSettings& c)
{
  SetVector(view, "CameraPosition", c.Position);
  SetVector(view, "CameraFocalPoint", c.FocalPoint);
  SetVector(view, "CameraViewUp", c.ViewUp);
  vtkSMPropertyHelper(view, "CameraViewAngle").Set(c.ViewAngle);
  vtkSMPropertyHelper(view, "CameraParallelProjection").Set(c.Parallel ? 1 : 0);
  vtkSMPropertyHelper(view, "CameraParallelScale").Set(c.ParallelScale);
}

/// The scene's sun as a directional light in scene coordinates, not yet in any view.
vtkSmartPointer<vtkSMProxy> NewSun(vtkSMProxy* view, const ViewSettings& v)
{
  vtkSmartPointer<vtkSMProxy> light;
  light.TakeReference(view->GetSessionProxyManager()->NewProxy("additional_lights", "Light"));
  if (!light)
  {
    return nullptr;
  }
  vtkNew<vtkSMParaViewPipelineController> controller;
  controller->InitializeProxy(light);
  vtkSMPropertyHelper(light, "LightType").Set(3);  // Scene
  vtkSMPropertyHelper(light, "Positional").Set(0); // Directional
  SetVector(light, "LightPosition", v.SunDirection);
  const double origin[3] = { 0.0, 0.0, 0.0 };
  SetVector(light, "FocalPoint", origin);
  SetVector(light, "DiffuseColor", v.SunColor);
  vtkSMPropertyHelper(light, "LightIntensity").Set(v.SunIntensity);
  light->UpdateVTKObjects();
  return light;
}
}

vtkSMMiniBaySceneRepresentationProxy::vtkSMMiniBaySceneRepresentationProxy() = default;

vtkSMMiniBaySceneRepresentationProxy::~vtkSMMiniBaySceneRepresentationProxy()
{
  for (ViewEntry& entry : this->Views)
  {
    if (entry.View && entry.ResetObserver)
    {
      entry.View->RemoveObserver(entry.ResetObserver);
    }
  }
}

vtkTypeUInt32 vtkSMMiniBaySceneRepresentationProxy::GetGlobalID()
{
  if (!this->HasGlobalID() && this->Session)
  {
    // This representation and one sub-representation per object.
    this->SetGlobalID(this->GetSession()->GetNextChunkGlobalUniqueIdentifier(1 + MaximumObjects));
  }
  return this->GlobalID;
}

void vtkSMMiniBaySceneRepresentationProxy::CreateVTKObjects()
{
  if (this->ObjectsCreated)
  {
    return;
  }
  this->Superclass::CreateVTKObjects();
  if (!this->ObjectsCreated || this->Location == 0)
  {
    return;
  }
  // The superclass hands out its usual few identifiers; widen to the chunk reserved above.
  vtkClientServerStream stream;
  stream << vtkClientServerStream::Invoke << VTKOBJECT(this) << "Initialize"
         << static_cast<unsigned int>(this->GetGlobalID())
         << static_cast<unsigned int>(this->GetGlobalID() + MaximumObjects)
         << vtkClientServerStream::End;
  this->ExecuteStream(stream);
}

int vtkSMMiniBaySceneRepresentationProxy::LoadXMLState(
  vtkPVXMLElement* element, vtkSMProxyLocator* locator)
{
  this->FromState = true;
  return this->Superclass::LoadXMLState(element, locator);
}

bool vtkSMMiniBaySceneRepresentationProxy::CopyInputDescription()
{
  vtkSMProxy* input = vtkSMPropertyHelper(this, "Input", /*quiet=*/true).GetAsProxy();
  vtkSMProperty* info = input ? input->GetProperty("SceneDescription") : nullptr;
  if (!info)
  {
    return false;
  }
  input->UpdatePropertyInformation(info);
  const char* raw = vtkSMPropertyHelper(info).GetAsString();
  const char* object = vtkSMPropertyHelper(input, "ObjectName", /*quiet=*/true).GetAsString();
  const std::string objectName = object ? object : "";
  if (!raw || this->InputDescription != raw || this->InputObject != objectName)
  {
    // Filtered once per description and object, not at every push.
    this->InputDescription = raw ? raw : "";
    this->InputObject = objectName;
    this->Description = (objectName.empty() || this->InputDescription.empty())
      ? this->InputDescription
      : OnlyObject(this->InputDescription, objectName);
  }
  vtkSMPropertyHelper mine(this, "SceneDescription");
  const char* current = mine.GetAsString();
  if (this->Description.empty() || (current && this->Description == current))
  {
    return false;
  }
  mine.Set(this->Description.c_str());
  return true;
}

void vtkSMMiniBaySceneRepresentationProxy::UpdateVTKObjects()
{
  this->CopyInputDescription();
  this->Superclass::UpdateVTKObjects();
  this->SwitchSuns();
}

void vtkSMMiniBaySceneRepresentationProxy::ViewUpdated(vtkSMProxy* view)
{
  this->Superclass::ViewUpdated(view);
  if (this->CopyInputDescription())
  {
    this->Superclass::UpdateVTKObjects();
  }
}

void vtkSMMiniBaySceneRepresentationProxy::AddConsumer(vtkSMProperty* property, vtkSMProxy* proxy)
{
  this->Superclass::AddConsumer(property, proxy);
  auto* view = vtkSMRenderViewProxy::SafeDownCast(proxy);
  if (!view || this->FromState || std::any_of(this->Views.begin(), this->Views.end(),
                 [view](const ViewEntry& e) { return e.View == view; }))
  {
    return;
  }
  const char* description = vtkSMPropertyHelper(this, "SceneDescription").GetAsString();
  vtkSMProxy* sun = nullptr;
  if (!description || !ApplyViewSettings(view, description, &sun))
  {
    return;
  }
  const unsigned long observer = view->AddObserver(
    vtkCommand::ResetCameraEvent, this, &vtkSMMiniBaySceneRepresentationProxy::OnResetCamera);
  this->Views.push_back({ view, observer, sun });
  this->SwitchSuns();
}

void vtkSMMiniBaySceneRepresentationProxy::SwitchSuns()
{
  const int on = vtkSMPropertyHelper(this, "Visibility").GetAsInt() != 0 ? 1 : 0;
  for (ViewEntry& entry : this->Views)
  {
    if (entry.Sun && vtkSMPropertyHelper(entry.Sun, "LightSwitch").GetAsInt() != on)
    {
      vtkSMPropertyHelper(entry.Sun, "LightSwitch").Set(on);
      entry.Sun->UpdateVTKObjects();
    }
  }
}

void vtkSMMiniBaySceneRepresentationProxy::RemoveConsumer(
  vtkSMProperty* property, vtkSMProxy* proxy)
{
  for (auto it = this->Views.begin(); it != this->Views.end(); ++it)
  {
    if (it->View == proxy)
    {
      if (it->ResetObserver)
      {
        proxy->RemoveObserver(it->ResetObserver);
      }
      if (it->Sun)
      {
        // The scene leaves the view: its sun goes out (the light stays listed).
        vtkSMPropertyHelper(it->Sun, "LightSwitch").Set(0);
        it->Sun->UpdateVTKObjects();
      }
      this->Views.erase(it);
      break;
    }
  }
  this->Superclass::RemoveConsumer(property, proxy);
}

void vtkSMMiniBaySceneRepresentationProxy::OnResetCamera(vtkObject* caller, unsigned long, void*)
{
  // The scene's camera is the view's home: fitting the scene's bounds (its
  // sea plane reaches far beyond the camera's view) is no view of it.
  auto* view = vtkSMRenderViewProxy::SafeDownCast(caller);
  vtkCamera* camera = view ? view->GetActiveCamera() : nullptr;
  if (!camera || vtkSMPropertyHelper(this, "Visibility").GetAsInt() == 0)
  {
    return;
  }
  const char* description = vtkSMPropertyHelper(this, "SceneDescription").GetAsString();
  const auto settings = Settings(description ? description : "");
  if (settings->CameraError.empty())
  {
    SetCamera(camera, settings->Camera);
  }
}

bool vtkSMMiniBaySceneRepresentationProxy::ApplyCamera(
  vtkSMProxy* view, const std::string& description)
{
  if (!view || description.empty())
  {
    return false;
  }
  const auto settings = Settings(description);
  if (!settings->CameraError.empty())
  {
    ReportUnusable(view, settings->CameraError);
    return false;
  }
  SetCameraProperties(view, settings->Camera);
  view->UpdateVTKObjects();
  return true;
}

bool vtkSMMiniBaySceneRepresentationProxy::ApplyViewSettings(
  vtkSMProxy* view, const std::string& description, vtkSMProxy** sunOut)
{
  if (!view || !view->GetProperty("AdditionalLights") || description.empty())
  {
    return false;
  }
  // Everything is read and checked first: a bad field sets nothing.
  const auto settings = Settings(description);
  const ViewSettings& v = *settings;
  const std::string& error = v.ViewError.empty() ? v.CameraError : v.ViewError;
  if (!error.empty())
  {
    ReportUnusable(view, error);
    return false;
  }
  vtkSmartPointer<vtkSMProxy> sun = NewSun(view, v);
  if (!sun)
  {
    ReportUnusable(view, "sun cannot be made a light (no Light proxy)");
    return false;
  }
  // The command line draws neither axes nor depth-peeled translucency
  // (the labels' text is blended in draw order).
  vtkSMPropertyHelper(view, "OrientationAxesVisibility").Set(0);
  vtkSMPropertyHelper(view, "DepthPeeling").Set(0);
  vtkSMPropertyHelper(view, "UseColorPaletteForBackground").Set(0);
  vtkSMPropertyHelper(view, "BackgroundColorMode").Set(1); // Gradient
  SetVector(view, "Background", v.Bottom);
  SetVector(view, "Background2", v.Top);
  // The sun is the view's only light.
  vtkSMPropertyHelper(view, "UseLight").Set(0);
  vtkSMPropertyHelper(view, "KeyLightIntensity").Set(0.0);
  vtkNew<vtkSMParaViewPipelineController> controller;
  controller->RegisterLightProxy(sun, view, nullptr);
  vtkSMPropertyHelper(view, "AdditionalLights").Add(sun);
  SetCameraProperties(view, v.Camera);
  view->UpdateVTKObjects();
  if (sunOut)
  {
    *sunOut = sun; // held by the proxy manager and the view
  }
  return true;
}

void vtkSMMiniBaySceneRepresentationProxy::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Views: " << this->Views.size() << "\n";
  os << indent << "Descriptions parsed (every MiniBay Scene proxy): " << ParsedDescriptions << "\n";
}
