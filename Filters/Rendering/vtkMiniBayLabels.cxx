// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayLabels.h"

#include "vtkActor.h"
#include "vtkActor2D.h"
#include "vtkBillboardTextActor3D.h"
#include "vtkBoundingBox.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkLabelPlacementMapper.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSetToLabelHierarchy.h"
#include "vtkPolyData.h"
#include "vtkPropCollection.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkStringArray.h"

#include <algorithm>

vtkStandardNewMacro(vtkMiniBayLabels);

namespace
{
/**
 * Whether a billboard's anchor lies in the view frustum of `viewport`: the
 * labels drawn are those whose anchor is in view, as VTK's frustum culler
 * picks billboards that are props of their own (before their first render a
 * billboard's bounds are its anchor, and a culled one never gets its text).
 */
bool AnchorInView(vtkBillboardTextActor3D* label, vtkViewport* viewport)
{
  auto* ren = vtkRenderer::SafeDownCast(viewport);
  if (!ren || !ren->GetActiveCamera())
  {
    return true;
  }
  double aspect[2];
  ren->GetAspect(aspect);
  double planes[24];
  ren->GetActiveCamera()->GetFrustumPlanes(aspect[0] / aspect[1], planes);
  const double* p = label->GetPosition();
  for (int i = 0; i < 6; ++i)
  {
    if (planes[4 * i] * p[0] + planes[4 * i + 1] * p[1] + planes[4 * i + 2] * p[2] + planes[4 * i + 3] < 0.0)
    {
      return false;
    }
  }
  return true;
}
}

//------------------------------------------------------------------------------
vtkMiniBayLabels::vtkMiniBayLabels() = default;

//------------------------------------------------------------------------------
vtkMiniBayLabels::~vtkMiniBayLabels() = default;

//------------------------------------------------------------------------------
bool vtkMiniBayLabels::Settings::operator==(const Settings& o) const
{
  return this->Mode == o.Mode && this->Input == o.Input && this->InputTime == o.InputTime &&
    this->LabelArray == o.LabelArray && this->PriorityArray == o.PriorityArray &&
    this->TextTime == o.TextTime;
}

//------------------------------------------------------------------------------
void vtkMiniBayLabels::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << (this->Mode == Placed ? "Placed" : "Billboard") << "\n";
  os << indent << "Input: " << this->Input.Get() << "\n";
  os << indent << "LabelArrayName: " << this->LabelArrayName << "\n";
  os << indent << "PriorityArrayName: " << this->PriorityArrayName << "\n";
  os << indent << "TextProperty:\n";
  this->TextProperty->PrintSelf(os, indent.GetNextIndent());
}

//------------------------------------------------------------------------------
void vtkMiniBayLabels::SetInputData(vtkPolyData* input)
{
  if (this->Input != input)
  {
    this->Input = input;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkPolyData* vtkMiniBayLabels::GetInput() const
{
  return this->Input;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkMiniBayLabels::GetMTime()
{
  vtkMTimeType t = std::max(this->Superclass::GetMTime(), this->TextProperty->GetMTime());
  return this->Input ? std::max(t, this->Input->GetMTime()) : t;
}

//------------------------------------------------------------------------------
void vtkMiniBayLabels::Update()
{
  // What the props are made from (not this prop's MTime: render passes touch
  // it, setting their keys, and the labels' text must survive a frame).
  const Settings now{ this->Mode, this->Input.Get(), this->Input ? this->Input->GetMTime() : 0,
    this->LabelArrayName, this->PriorityArrayName, this->TextProperty->GetMTime() };
  if (this->Built && now == *this->Built)
  {
    return;
  }
  this->Built.reset(new Settings(now));
  this->Billboards.clear();
  this->Overlay = nullptr;
  this->Candidates = 0;
  auto* text = this->Input
    ? vtkStringArray::SafeDownCast(
        this->Input->GetPointData()->GetAbstractArray(this->LabelArrayName.c_str()))
    : nullptr;
  if (!text)
  {
    return;
  }
  const vtkIdType n = std::min(this->Input->GetNumberOfPoints(), text->GetNumberOfValues());
  if (this->Mode == Placed)
  {
    this->Candidates = static_cast<int>(n);
    vtkNew<vtkPointSetToLabelHierarchy> hierarchy;
    hierarchy->SetInputData(this->Input);
    hierarchy->SetLabelArrayName(this->LabelArrayName.c_str());
    if (this->Input->GetPointData()->GetArray(this->PriorityArrayName.c_str()))
    {
      hierarchy->SetPriorityArrayName(this->PriorityArrayName.c_str());
    }
    hierarchy->SetTextProperty(this->TextProperty);
    vtkNew<vtkLabelPlacementMapper> placement;
    placement->SetInputConnection(hierarchy->GetOutputPort());
    placement->SetPlaceAllLabels(false); // declutter: a label overlapping a higher-priority one is dropped
    placement->SetMaximumLabelFraction(1.0);
    placement->UseDepthBufferOff();
    this->Overlay = vtkSmartPointer<vtkActor2D>::New();
    this->Overlay->SetMapper(placement);
    return;
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (text->GetValue(i).empty())
    {
      continue;
    }
    auto label = vtkSmartPointer<vtkBillboardTextActor3D>::New();
    label->SetInput(text->GetValue(i).c_str());
    label->SetPosition(this->Input->GetPoint(i));
    label->SetTextProperty(this->TextProperty);
    // The label's quad is an actor of its own: unlit, so the sun does not darken the text.
    vtkNew<vtkPropCollection> quads;
    label->GetActors(quads);
    quads->InitTraversal();
    while (vtkProp* prop = quads->GetNextProp())
    {
      if (auto* quad = vtkActor::SafeDownCast(prop))
      {
        quad->GetProperty()->LightingOff();
      }
    }
    this->Billboards.push_back(label);
  }
  this->Candidates = static_cast<int>(this->Billboards.size());
}

//------------------------------------------------------------------------------
int vtkMiniBayLabels::GetNumberOfLabels()
{
  this->Update();
  return this->Candidates;
}

//------------------------------------------------------------------------------
int vtkMiniBayLabels::GetNumberOfBillboards()
{
  this->Update();
  return static_cast<int>(this->Billboards.size());
}

//------------------------------------------------------------------------------
vtkBillboardTextActor3D* vtkMiniBayLabels::GetBillboard(int i)
{
  this->Update();
  return i >= 0 && i < static_cast<int>(this->Billboards.size()) ? this->Billboards[i].Get() : nullptr;
}

//------------------------------------------------------------------------------
double* vtkMiniBayLabels::GetBounds()
{
  this->Update();
  // Overlay labels take no room in the scene (as a vtkActor2D); billboards do.
  vtkBoundingBox box;
  for (const auto& label : this->Billboards)
  {
    if (const double* b = label->GetBounds())
    {
      if (vtkMath::AreBoundsInitialized(b))
      {
        box.AddBounds(b);
      }
    }
  }
  if (!box.IsValid())
  {
    return nullptr;
  }
  box.GetBounds(this->Bounds);
  return this->Bounds;
}

//------------------------------------------------------------------------------
int vtkMiniBayLabels::Forward(vtkViewport* viewport, int (vtkProp::*render)(vtkViewport*))
{
  this->Update();
  int rendered = 0;
  for (const auto& label : this->Billboards)
  {
    if (AnchorInView(label, viewport))
    {
      // The labels share this prop's keys (depth peeling and other passes).
      label->SetPropertyKeys(this->GetPropertyKeys());
      rendered += (label.Get()->*render)(viewport);
    }
  }
  if (this->Overlay)
  {
    this->Overlay->SetPropertyKeys(this->GetPropertyKeys());
    rendered += (this->Overlay.Get()->*render)(viewport);
  }
  return rendered;
}

//------------------------------------------------------------------------------
int vtkMiniBayLabels::RenderOpaqueGeometry(vtkViewport* viewport)
{
  return this->Forward(viewport, &vtkProp::RenderOpaqueGeometry);
}

//------------------------------------------------------------------------------
int vtkMiniBayLabels::RenderTranslucentPolygonalGeometry(vtkViewport* viewport)
{
  return this->Forward(viewport, &vtkProp::RenderTranslucentPolygonalGeometry);
}

//------------------------------------------------------------------------------
int vtkMiniBayLabels::RenderOverlay(vtkViewport* viewport)
{
  return this->Forward(viewport, &vtkProp::RenderOverlay);
}

//------------------------------------------------------------------------------
vtkTypeBool vtkMiniBayLabels::HasTranslucentPolygonalGeometry()
{
  this->Update();
  for (const auto& label : this->Billboards)
  {
    if (label->HasTranslucentPolygonalGeometry())
    {
      return 1;
    }
  }
  return this->Overlay ? this->Overlay->HasTranslucentPolygonalGeometry() : 0;
}

//------------------------------------------------------------------------------
void vtkMiniBayLabels::ReleaseGraphicsResources(vtkWindow* window)
{
  for (const auto& label : this->Billboards)
  {
    label->ReleaseGraphicsResources(window);
  }
  if (this->Overlay)
  {
    this->Overlay->ReleaseGraphicsResources(window);
  }
}

//------------------------------------------------------------------------------
void vtkMiniBayLabels::GetActors(vtkPropCollection* actors)
{
  this->Update();
  for (const auto& label : this->Billboards)
  {
    label->GetActors(actors);
  }
}
