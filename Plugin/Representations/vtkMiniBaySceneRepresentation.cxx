// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBaySceneRepresentation.h"

#include "vtkMiniBayCloudVolumeRepresentation.h"
#include "vtkMiniBayLabelsRepresentation.h"
#include "vtkMiniBaySceneBlock.h"
#include "vtkMiniBayStylizedRepresentation.h"
#include "vtkMiniBayStylizedShading.h"

#include <vtkAlgorithmOutput.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkCoordinate.h>
#include <vtkDataObject.h>
#include <vtkInformation.h>
#include <vtkObjectFactory.h>
#include <vtkPVRenderView.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkWeakPointer.h>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

using json = nlohmann::json;

namespace
{
/// The Stylized Surface's style index of a scene style name.
int StyleIndex(const std::string& name)
{
  const int style = vtkMiniBayStylizedShading::GetStyleFromName(name);
  if (style < 0)
  {
    throw std::runtime_error("unknown style '" + name + "'");
  }
  return style;
}

void SetStyle(vtkMiniBayStylizedRepresentation* rep, const json& style)
{
  rep->SetStyle(StyleIndex(style.at("name").get<std::string>()));
  if (!style.contains("celThresholds"))
  {
    return;
  }
  const json& t = style.at("celThresholds");
  const json& f = style.at("celFactors");
  rep->SetCelThresholds(t.at(0), t.at(1), t.at(2));
  rep->SetCelFactors(f.at(0), f.at(1), f.at(2), f.at(3));
  rep->SetEdgeThreshold(style.at("edgeThreshold"));
  rep->SetEdgeWidth(style.at("edgeWidth"));
  const json& ec = style.at("edgeColor");
  rep->SetStyleEdgeColor(ec.at(0), ec.at(1), ec.at(2));
  const json& r = style.at("outlineRange");
  rep->SetOutlineRange(r.at(0), r.at(1));
  const json& oc = style.at("outlineColor");
  rep->SetOutlineColor(oc.at(0), oc.at(1), oc.at(2));
  rep->SetPixelSize(style.at("pixelSize"));
}

void SetMaterial(vtkMiniBayStylizedRepresentation* rep, const json& p)
{
  const json& c = p.at("color");
  const json& a = p.at("ambientColor");
  const json& s = p.at("specularColor");
  rep->SetDiffuseColor(c.at(0), c.at(1), c.at(2));
  rep->SetAmbientColor(a.at(0), a.at(1), a.at(2));
  rep->SetSpecularColor(s.at(0), s.at(1), s.at(2));
  rep->SetAmbient(p.at("ambient"));
  rep->SetDiffuse(p.at("diffuse"));
  rep->SetSpecular(p.at("specular"));
  rep->SetSpecularPower(p.at("specularPower"));
  rep->SetOpacity(p.at("opacity"));
  rep->SetLineWidth(p.at("lineWidth"));
  rep->SetPointSize(p.at("pointSize"));
  rep->SetRenderLinesAsTubes(p.at("renderLinesAsTubes").get<bool>());
  rep->SetInterpolation(p.at("interpolation").get<std::string>() == "flat" ? VTK_FLAT : VTK_GOURAUD);
  if (p.at("backfaceCulling").get<int>() != 0)
  {
    rep->SetBackfaceRepresentation(vtkGeometryRepresentationWithFaces::CULL_BACKFACE);
  }
}

/// A surface object as Stylized Surface, as minibay.scene.OpenScene sets it.
void SetSurface(vtkMiniBayStylizedRepresentation* rep, const json& object, const json& haze)
{
  const json& p = object.at("property");
  const std::string kind = p.at("representation").get<std::string>();
  if (kind == "surface")
  {
    rep->SetRepresentation("Surface");
    SetStyle(rep, object.at("style"));
    rep->SetHaze(haze.at("enabled").get<bool>());
    rep->SetHazeDensity(haze.at("density"));
    const json& hc = haze.at("color");
    rep->SetHazeColor(hc.at(0), hc.at(1), hc.at(2));
    rep->SetHazeHeightFalloff(haze.at("heightFalloff"));
    const json& offset = p.at("coincidentOffset");
    rep->SetCoincidentOffset(offset.at(0), offset.at(1));
  }
  else
  {
    // Wireframe and points are ParaView's own, unstyled.
    rep->SetStyle(StyleIndex("stock"));
    rep->SetRepresentation(kind == "wireframe" ? "Wireframe" : "Points");
  }
  SetMaterial(rep, p);
  const json& coloring = object.at("coloring");
  if (coloring.is_object())
  {
    const bool cells = coloring.at("association").get<std::string>() == "cells";
    rep->SetInputArrayToProcess(0, 0, 0,
      cells ? vtkDataObject::FIELD_ASSOCIATION_CELLS : vtkDataObject::FIELD_ASSOCIATION_POINTS,
      coloring.at("array").get<std::string>().c_str());
    rep->SetMapScalars(coloring.at("mapScalars").get<bool>() ? 1 : 0);
  }
  else
  {
    rep->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "");
  }
}

/// A cloud field as Cloud Volume, with the cloud mapper's settings of the scene.
void SetCloud(vtkMiniBayCloudVolumeRepresentation* rep, const json& c)
{
  rep->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
    c.at("densityArray").get<std::string>().c_str());
  rep->SetSteps(c.at("steps"));
  rep->SetMaximumNumberOfSteps(c.at("maximumNumberOfSteps"));
  rep->SetOpacityThreshold(c.at("opacityThreshold"));
  rep->SetBoundsShape(c.at("boundsShape").get<std::string>() == "box" ? 1 : 0);
  rep->SetExtinction(c.at("extinction"));
  rep->SetUseOpacityPerVoxel(c.at("useOpacityPerVoxel").get<bool>());
  rep->SetOpacityPerVoxel(c.at("opacityPerVoxel"));
  rep->SetReferenceLength(c.at("referenceLength"));
  const json& color = c.at("color");
  const json& sky = c.at("skyColor");
  rep->SetCloudColor(color.at(0), color.at(1), color.at(2));
  rep->SetSkyColor(sky.at(0), sky.at(1), sky.at(2));
  rep->SetCloudAmbient(c.at("ambient"));
  rep->SetLightingMode(c.at("lightingMode").get<std::string>() == "physically-based" ? 1 : 0);
  rep->SetLightSteps(c.at("lightSteps"));
  rep->SetDithering(c.at("dithering").get<bool>());
  rep->SetCastShadows(c.at("castShadows").get<bool>());
  rep->SetShadowStrength(c.at("shadowStrength"));
  // 0: the scene has no shadow map; the view's resolution stays (as minibay.scene does).
  if (c.at("shadowResolution").get<int>() > 0)
  {
    rep->SetShadowResolution(c.at("shadowResolution"));
  }
}

int Horizontal(const std::string& name)
{
  return name == "left" ? VTK_TEXT_LEFT : (name == "right" ? VTK_TEXT_RIGHT : VTK_TEXT_CENTERED);
}

int Vertical(const std::string& name)
{
  return name == "bottom" ? VTK_TEXT_BOTTOM : (name == "top" ? VTK_TEXT_TOP : VTK_TEXT_CENTERED);
}

/// Labels as MiniBay Labels, with the scene's text settings.
void SetLabels(vtkMiniBayLabelsRepresentation* rep, const json& l)
{
  rep->SetMode(l.at("mode").get<std::string>() == "placed" ? 1 : 0);
  rep->SetLabelArrayName(l.at("labelArray").get<std::string>().c_str());
  rep->SetPriorityArrayName(l.at("priorityArray").get<std::string>().c_str());
  rep->SetDeclutterDistance(l.at("declutterDistance"));
  rep->SetScreenDeclutter(l.value("screenDeclutter", false));
  rep->SetFontSize(l.at("fontSize"));
  const json& c = l.at("color");
  const json& b = l.at("backgroundColor");
  rep->SetColor(c.at(0), c.at(1), c.at(2));
  rep->SetOpacity(l.at("opacity"));
  rep->SetBold(l.at("bold").get<bool>());
  rep->SetItalic(l.at("italic").get<bool>());
  rep->SetShadow(l.at("shadow").get<bool>());
  rep->SetBackgroundColor(b.at(0), b.at(1), b.at(2));
  rep->SetBackgroundOpacity(l.at("backgroundOpacity"));
  rep->SetJustification(Horizontal(l.at("justification")));
  rep->SetVerticalJustification(Vertical(l.at("verticalJustification")));
}

/// A text decoration (the map's attribution) as the command line draws it.
vtkSmartPointer<vtkTextActor> MakeText(const json& d)
{
  auto text = vtkSmartPointer<vtkTextActor>::New();
  text->SetInput(d.at("text").get<std::string>().c_str());
  vtkTextProperty* p = text->GetTextProperty();
  p->SetFontSize(d.at("fontSize"));
  const json& c = d.at("color");
  p->SetColor(c.at(0), c.at(1), c.at(2));
  p->SetOpacity(d.at("opacity"));
  if (d.contains("backgroundColor") && d.contains("backgroundOpacity"))
  {
    const json& b = d.at("backgroundColor");
    p->SetBackgroundColor(b.at(0), b.at(1), b.at(2));
    p->SetBackgroundOpacity(d.at("backgroundOpacity"));
  }
  p->SetJustification(d.at("justification").get<std::string>() == "right" ? VTK_TEXT_RIGHT
                                                                          : VTK_TEXT_LEFT);
  p->SetVerticalJustificationToBottom();
  const json& pos = d.at("position");
  text->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  text->GetPositionCoordinate()->SetValue(pos.at(0).get<double>(), pos.at(1).get<double>());
  return text;
}
}

struct vtkMiniBaySceneRepresentation::Internals
{
  struct Object
  {
    std::string Id;
    bool Visible = true;
    vtkSmartPointer<vtkMiniBaySceneBlock> Block;
    vtkSmartPointer<vtkPVDataRepresentation> Representation;
  };
  std::vector<Object> Objects;
  std::vector<vtkSmartPointer<vtkTextActor>> Texts;
  vtkSmartPointer<vtkAlgorithmOutput> Input;
  vtkWeakPointer<vtkView> View;
  vtkSmartPointer<vtkCommand> Forwarder;
};

vtkStandardNewMacro(vtkMiniBaySceneRepresentation);

vtkMiniBaySceneRepresentation::vtkMiniBaySceneRepresentation()
  : Internal(new Internals)
{
  // The proxy learns of an update through this representation's
  // UpdateDataEvent: forward the sub-representations' (as
  // vtkCompositeRepresentation does).
  auto forwarder = vtkSmartPointer<vtkCallbackCommand>::New();
  forwarder->SetClientData(this);
  forwarder->SetCallback([](vtkObject*, unsigned long event, void* self, void*) {
    static_cast<vtkMiniBaySceneRepresentation*>(self)->InvokeEvent(event);
  });
  this->Internal->Forwarder = forwarder;
}

vtkMiniBaySceneRepresentation::~vtkMiniBaySceneRepresentation()
{
  this->ClearObjects();
}

void vtkMiniBaySceneRepresentation::SetSceneDescription(const char* description)
{
  const std::string text = description ? description : "";
  if (text == this->SceneDescription)
  {
    return;
  }
  this->ClearObjects();
  this->SceneDescription = text;
  this->BuildObjects();
  this->MarkModified();
}

void vtkMiniBaySceneRepresentation::ClearObjects()
{
  Internals& in = *this->Internal;
  for (Internals::Object& object : in.Objects)
  {
    object.Representation->RemoveObserver(in.Forwarder);
    if (in.View)
    {
      in.View->RemoveRepresentation(object.Representation);
    }
  }
  auto* rview = vtkPVRenderView::SafeDownCast(in.View);
  for (vtkTextActor* text : in.Texts)
  {
    if (rview)
    {
      rview->GetRenderer()->RemoveActor2D(text);
    }
  }
  in.Objects.clear();
  in.Texts.clear();
}

namespace
{
/// The sub-representation of one object of the description, set as the object says.
vtkSmartPointer<vtkPVDataRepresentation> MakeRepresentation(const json& object, const json& haze)
{
  const std::string kind = object.at("kind").get<std::string>();
  if (kind == "cloud")
  {
    auto rep = vtkSmartPointer<vtkMiniBayCloudVolumeRepresentation>::New();
    SetCloud(rep, object.at("cloud"));
    return rep;
  }
  if (kind == "labels")
  {
    auto rep = vtkSmartPointer<vtkMiniBayLabelsRepresentation>::New();
    SetLabels(rep, object.at("labels"));
    return rep;
  }
  if (kind == "surface")
  {
    auto rep = vtkSmartPointer<vtkMiniBayStylizedRepresentation>::New();
    SetSurface(rep, object, haze);
    return rep;
  }
  throw std::runtime_error("unknown kind '" + kind + "'");
}
}

void vtkMiniBaySceneRepresentation::BuildObjects()
{
  if (this->SceneDescription.empty())
  {
    return;
  }
  Internals& in = *this->Internal;
  std::string where = "the description";
  try
  {
    const json doc = json::parse(this->SceneDescription);
    for (const json& object : doc.at("objects"))
    {
      Internals::Object o;
      o.Id = object.at("id").get<std::string>();
      where = "object '" + o.Id + "'";
      o.Visible = object.at("visible").get<bool>();
      o.Representation = MakeRepresentation(object, doc.at("haze"));
      o.Block = vtkSmartPointer<vtkMiniBaySceneBlock>::New();
      o.Block->SetBlockName(o.Id.c_str());
      o.Block->SetOutputType(object.at("kind") == "cloud" ? VTK_IMAGE_DATA : VTK_POLY_DATA);
      in.Objects.push_back(o);
    }
    where = "the decorations";
    for (const json& d : doc.at("decorations"))
    {
      if (d.at("type") == "text" && d.value("drawn", false) && !d.at("text").get<std::string>().empty())
      {
        in.Texts.push_back(MakeText(d));
      }
    }
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Scene description, " << where << ": " << e.what());
    in.Objects.clear();
    in.Texts.clear();
    return;
  }
  this->AssignIdentifiers();
  auto* rview = vtkPVRenderView::SafeDownCast(in.View);
  for (Internals::Object& o : in.Objects)
  {
    vtkPVDataRepresentation* rep = o.Representation;
    for (unsigned long event : { static_cast<unsigned long>(vtkCommand::UpdateDataEvent),
           static_cast<unsigned long>(vtkPVDataRepresentation::SkippedUpdateDataEvent),
           static_cast<unsigned long>(vtkPVDataRepresentation::UpdateTimeChangedEvent) })
    {
      rep->AddObserver(event, in.Forwarder);
    }
    if (in.Input)
    {
      o.Block->SetInputConnection(in.Input);
    }
    rep->SetInputConnection(o.Block->GetOutputPort());
    rep->SetVisibility(this->GetVisibility() && o.Visible);
    rep->SetForceUseCache(this->GetForceUseCache());
    rep->SetForcedCacheKey(this->GetForcedCacheKey());
    if (this->GetUpdateTimeValid())
    {
      rep->SetUpdateTime(this->GetUpdateTime());
    }
    if (in.View)
    {
      in.View->AddRepresentation(rep);
    }
  }
  for (vtkTextActor* text : in.Texts)
  {
    text->SetVisibility(this->GetVisibility());
    if (rview)
    {
      rview->GetRenderer()->AddActor2D(text);
    }
  }
}

unsigned int vtkMiniBaySceneRepresentation::Initialize(
  unsigned int minIdAvailable, unsigned int maxIdAvailable)
{
  const unsigned int next = this->Superclass::Initialize(minIdAvailable, maxIdAvailable);
  this->FirstChildId = next;
  this->MaxId = maxIdAvailable;
  this->AssignIdentifiers();
  return next + static_cast<unsigned int>(this->Internal->Objects.size());
}

void vtkMiniBaySceneRepresentation::AssignIdentifiers()
{
  if (this->FirstChildId == 0)
  {
    return; // not initialized yet: Initialize assigns them
  }
  unsigned int id = this->FirstChildId;
  for (Internals::Object& o : this->Internal->Objects)
  {
    if (id > this->MaxId)
    {
      vtkErrorMacro("The scene has " << this->Internal->Objects.size() << " objects, more than the "
                                     << (this->MaxId - this->FirstChildId + 1)
                                     << " representation identifiers reserved for it.");
      return;
    }
    id = o.Representation->Initialize(id, this->MaxId);
  }
}

int vtkMiniBaySceneRepresentation::GetNumberOfObjects() const
{
  return static_cast<int>(this->Internal->Objects.size());
}

vtkPVDataRepresentation* vtkMiniBaySceneRepresentation::GetObjectRepresentation(int index) const
{
  const auto& objects = this->Internal->Objects;
  return index >= 0 && index < static_cast<int>(objects.size()) ? objects[index].Representation.Get()
                                                                 : nullptr;
}

const char* vtkMiniBaySceneRepresentation::GetObjectId(int index) const
{
  const auto& objects = this->Internal->Objects;
  return index >= 0 && index < static_cast<int>(objects.size()) ? objects[index].Id.c_str()
                                                                 : nullptr;
}

void vtkMiniBaySceneRepresentation::SetVisibility(bool visible)
{
  this->Superclass::SetVisibility(visible);
  for (Internals::Object& o : this->Internal->Objects)
  {
    o.Representation->SetVisibility(visible && o.Visible);
  }
  for (vtkTextActor* text : this->Internal->Texts)
  {
    text->SetVisibility(visible);
  }
}

void vtkMiniBaySceneRepresentation::SetUpdateTime(double time)
{
  for (Internals::Object& o : this->Internal->Objects)
  {
    o.Representation->SetUpdateTime(time);
  }
  this->Superclass::SetUpdateTime(time);
}

void vtkMiniBaySceneRepresentation::SetForceUseCache(bool use)
{
  for (Internals::Object& o : this->Internal->Objects)
  {
    o.Representation->SetForceUseCache(use);
  }
  this->Superclass::SetForceUseCache(use);
}

void vtkMiniBaySceneRepresentation::SetForcedCacheKey(double key)
{
  for (Internals::Object& o : this->Internal->Objects)
  {
    o.Representation->SetForcedCacheKey(key);
  }
  this->Superclass::SetForcedCacheKey(key);
}

void vtkMiniBaySceneRepresentation::MarkModified()
{
  for (Internals::Object& o : this->Internal->Objects)
  {
    o.Representation->MarkModified();
  }
  this->Superclass::MarkModified();
}

void vtkMiniBaySceneRepresentation::SetInputConnection(int port, vtkAlgorithmOutput* input)
{
  this->Internal->Input = input;
  for (Internals::Object& o : this->Internal->Objects)
  {
    o.Block->SetInputConnection(input);
  }
  this->Superclass::SetInputConnection(port, input);
}

int vtkMiniBaySceneRepresentation::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkMultiBlockDataSet");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

int vtkMiniBaySceneRepresentation::ProcessViewRequest(
  vtkInformationRequestKey* request, vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (request == vtkPVView::REQUEST_UPDATE())
  {
    // Nothing of its own to deliver: the sub-representations, in the view
    // beside it, update and deliver the objects.
    return 0;
  }
  return this->Superclass::ProcessViewRequest(request, inInfo, outInfo);
}

bool vtkMiniBaySceneRepresentation::AddToView(vtkView* view)
{
  Internals& in = *this->Internal;
  in.View = view;
  for (Internals::Object& o : in.Objects)
  {
    view->AddRepresentation(o.Representation);
  }
  if (auto* rview = vtkPVRenderView::SafeDownCast(view))
  {
    for (vtkTextActor* text : in.Texts)
    {
      rview->GetRenderer()->AddActor2D(text);
    }
  }
  return this->Superclass::AddToView(view);
}

bool vtkMiniBaySceneRepresentation::RemoveFromView(vtkView* view)
{
  Internals& in = *this->Internal;
  for (Internals::Object& o : in.Objects)
  {
    view->RemoveRepresentation(o.Representation);
  }
  if (auto* rview = vtkPVRenderView::SafeDownCast(view))
  {
    for (vtkTextActor* text : in.Texts)
    {
      rview->GetRenderer()->RemoveActor2D(text);
    }
  }
  in.View = nullptr;
  return this->Superclass::RemoveFromView(view);
}

void vtkMiniBaySceneRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Objects: " << this->Internal->Objects.size() << "\n";
  for (const Internals::Object& o : this->Internal->Objects)
  {
    os << indent.GetNextIndent() << o.Id << ": " << o.Representation->GetClassName()
       << (o.Visible ? "" : " (hidden)") << "\n";
  }
  os << indent << "Texts: " << this->Internal->Texts.size() << "\n";
}
