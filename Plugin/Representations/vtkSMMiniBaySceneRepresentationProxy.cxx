// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSMMiniBaySceneRepresentationProxy.h"

#include <vtkCamera.h>
#include <vtkClientServerStream.h>
#include <vtkCommand.h>
#include <vtkObjectFactory.h>
#include <vtkSMParaViewPipelineController.h>
#include <vtkSMPropertyHelper.h>
#include <vtkSMRenderViewProxy.h>
#include <vtkSMSession.h>
#include <vtkSMSessionProxyManager.h>
#include <vtkSmartPointer.h>

#include <nlohmann/json.hpp>

#include <algorithm>

using json = nlohmann::json;

vtkStandardNewMacro(vtkSMMiniBaySceneRepresentationProxy);

namespace
{
/// The description's JSON, or a discarded value when it cannot be read.
json Parse(const std::string& description)
{
  return description.empty() ? json(json::value_t::discarded)
                             : json::parse(description, nullptr, /*allow_exceptions=*/false);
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

void SetVector(vtkSMProxy* proxy, const char* name, const json& values)
{
  std::vector<double> v = values.get<std::vector<double>>();
  vtkSMPropertyHelper(proxy, name).Set(v.data(), static_cast<unsigned int>(v.size()));
}

/// The client's camera (the view pushes it to the servers each render, and
/// copies it into its properties after).
void SetCamera(vtkCamera* camera, const json& c)
{
  try
  {
    const auto p = c.at("position").get<std::vector<double>>();
    const auto f = c.at("focalPoint").get<std::vector<double>>();
    const auto u = c.at("viewUp").get<std::vector<double>>();
    if (p.size() != 3 || f.size() != 3 || u.size() != 3)
    {
      return;
    }
    camera->SetPosition(p.data());
    camera->SetFocalPoint(f.data());
    camera->SetViewUp(u.data());
    camera->SetViewAngle(c.at("viewAngle").get<double>());
    camera->SetParallelProjection(c.at("parallel").get<bool>() ? 1 : 0);
    camera->SetParallelScale(c.at("parallelScale").get<double>());
  }
  catch (const std::exception& e)
  {
    vtkGenericWarningMacro("MiniBay Scene: the scene description's camera is unusable (" << e.what() << ").");
  }
}

/// The scene's sun as a directional light in scene coordinates, added to the view.
vtkSMProxy* AddSun(vtkSMProxy* view, const json& sun)
{
  vtkSMSessionProxyManager* pxm = view->GetSessionProxyManager();
  vtkSmartPointer<vtkSMProxy> light;
  light.TakeReference(pxm->NewProxy("additional_lights", "Light"));
  if (!light)
  {
    return nullptr;
  }
  vtkNew<vtkSMParaViewPipelineController> controller;
  controller->InitializeProxy(light);
  vtkSMPropertyHelper(light, "LightType").Set(3); // Scene
  vtkSMPropertyHelper(light, "Positional").Set(0); // Directional
  SetVector(light, "LightPosition", sun.at("direction"));
  const double origin[3] = { 0.0, 0.0, 0.0 };
  vtkSMPropertyHelper(light, "FocalPoint").Set(origin, 3);
  SetVector(light, "DiffuseColor", sun.at("color"));
  vtkSMPropertyHelper(light, "LightIntensity").Set(sun.at("intensity").get<double>());
  light->UpdateVTKObjects();
  controller->RegisterLightProxy(light, view, nullptr);
  vtkSMPropertyHelper(view, "AdditionalLights").Add(light);
  return light; // held by the proxy manager and the view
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
  std::string text = raw ? raw : "";
  const char* object = vtkSMPropertyHelper(input, "ObjectName", /*quiet=*/true).GetAsString();
  if (object && *object && !text.empty())
  {
    text = OnlyObject(text, object);
  }
  vtkSMPropertyHelper mine(this, "SceneDescription");
  const char* current = mine.GetAsString();
  if (text.empty() || (current && text == current))
  {
    return false;
  }
  mine.Set(text.c_str());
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
  const json doc = Parse(description ? description : "");
  if (!doc.is_discarded() && doc.contains("camera"))
  {
    SetCamera(camera, doc.at("camera"));
  }
}

bool vtkSMMiniBaySceneRepresentationProxy::ApplyCamera(
  vtkSMProxy* view, const std::string& description)
{
  const json doc = Parse(description);
  if (doc.is_discarded() || !view || !doc.contains("camera"))
  {
    return false;
  }
  try
  {
    const json& c = doc.at("camera");
    SetVector(view, "CameraPosition", c.at("position"));
    SetVector(view, "CameraFocalPoint", c.at("focalPoint"));
    SetVector(view, "CameraViewUp", c.at("viewUp"));
    vtkSMPropertyHelper(view, "CameraViewAngle").Set(c.at("viewAngle").get<double>());
    vtkSMPropertyHelper(view, "CameraParallelProjection").Set(c.at("parallel").get<bool>() ? 1 : 0);
    vtkSMPropertyHelper(view, "CameraParallelScale").Set(c.at("parallelScale").get<double>());
  }
  catch (const std::exception& e)
  {
    vtkGenericWarningMacro("MiniBay Scene: the scene description's camera is unusable (" << e.what() << ").");
    return false;
  }
  view->UpdateVTKObjects();
  return true;
}

bool vtkSMMiniBaySceneRepresentationProxy::ApplyViewSettings(
  vtkSMProxy* view, const std::string& description, vtkSMProxy** sunOut)
{
  const json doc = Parse(description);
  if (doc.is_discarded() || !view || !view->GetProperty("AdditionalLights"))
  {
    return false;
  }
  try
  {
    // The command line draws neither axes nor depth-peeled translucency
    // (the labels' text is blended in draw order).
    vtkSMPropertyHelper(view, "OrientationAxesVisibility").Set(0);
    vtkSMPropertyHelper(view, "DepthPeeling").Set(0);
    const json& bg = doc.at("background");
    vtkSMPropertyHelper(view, "UseColorPaletteForBackground").Set(0);
    vtkSMPropertyHelper(view, "BackgroundColorMode").Set(1); // Gradient
    SetVector(view, "Background", bg.at("bottom"));
    SetVector(view, "Background2", bg.at("top"));
    // The sun is the view's only light.
    vtkSMPropertyHelper(view, "UseLight").Set(0);
    vtkSMPropertyHelper(view, "KeyLightIntensity").Set(0.0);
    vtkSMProxy* sun = AddSun(view, doc.at("sun"));
    view->UpdateVTKObjects();
    if (sunOut)
    {
      *sunOut = sun;
    }
    return ApplyCamera(view, description);
  }
  catch (const std::exception& e)
  {
    vtkGenericWarningMacro("MiniBay Scene: the scene description has no usable view settings ("
      << e.what() << ").");
    return false;
  }
}

void vtkSMMiniBaySceneRepresentationProxy::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Views: " << this->Views.size() << "\n";
}
