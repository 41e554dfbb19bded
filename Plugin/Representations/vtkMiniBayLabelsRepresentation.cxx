// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayLabelsRepresentation.h"

#include "MiniBayLabelsParameters.h"

#include "vtkAlgorithmOutput.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkMiniBayLabels.h"
#include "vtkObjectFactory.h"
#include "vtkPVRenderView.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"
#include "vtkTextProperty.h"

#include <algorithm>

vtkStandardNewMacro(vtkMiniBayLabelsRepresentation);

//------------------------------------------------------------------------------
vtkMiniBayLabelsRepresentation::vtkMiniBayLabelsRepresentation()
{
  this->Labels->SetInputData(this->Data);
  this->Labels->SetVisibility(this->GetVisibility());
}

//------------------------------------------------------------------------------
vtkMiniBayLabelsRepresentation::~vtkMiniBayLabelsRepresentation() = default;

//------------------------------------------------------------------------------
void vtkMiniBayLabelsRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Labels:\n";
  this->Labels->PrintSelf(os, indent.GetNextIndent());
}

//------------------------------------------------------------------------------
void vtkMiniBayLabelsRepresentation::SetVisibility(bool visible)
{
  this->Superclass::SetVisibility(visible);
  this->Labels->SetVisibility(visible);
}

//------------------------------------------------------------------------------
int vtkMiniBayLabelsRepresentation::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkMiniBayLabelsRepresentation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkNew<vtkPolyData> copy;
  if (inputVector[0]->GetNumberOfInformationObjects() == 1)
  {
    if (auto* input = vtkPolyData::GetData(inputVector[0], 0))
    {
      copy->ShallowCopy(input);
    }
  }
  this->Data->ShallowCopy(copy);
  this->Data->Modified();
  return this->Superclass::RequestData(request, inputVector, outputVector);
}

//------------------------------------------------------------------------------
int vtkMiniBayLabelsRepresentation::ProcessViewRequest(
  vtkInformationRequestKey* request, vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (!this->Superclass::ProcessViewRequest(request, inInfo, outInfo))
  {
    return 0;
  }
  if (request == vtkPVView::REQUEST_UPDATE())
  {
    vtkPVView::SetPiece(inInfo, this, this->Data);
    double bounds[6];
    this->Data->GetBounds(bounds);
    if (this->Labels->GetMode() == vtkMiniBayLabels::Billboard && this->Data->GetNumberOfPoints() > 0 &&
      vtkMath::AreBoundsInitialized(bounds))
    {
      vtkPVRenderView::SetGeometryBounds(inInfo, this, bounds);
    }
  }
  else if (request == vtkPVView::REQUEST_RENDER())
  {
    auto* piece = vtkPolyData::SafeDownCast(vtkPVView::GetPiece(inInfo, this));
    this->Labels->SetInputData(piece ? piece : this->Data.Get());
  }
  return 1;
}

//------------------------------------------------------------------------------
bool vtkMiniBayLabelsRepresentation::AddToView(vtkView* view)
{
  auto* rview = vtkPVRenderView::SafeDownCast(view);
  if (!rview)
  {
    return false;
  }
  rview->GetRenderer()->AddViewProp(this->Labels);
  return this->Superclass::AddToView(view);
}

//------------------------------------------------------------------------------
bool vtkMiniBayLabelsRepresentation::RemoveFromView(vtkView* view)
{
  auto* rview = vtkPVRenderView::SafeDownCast(view);
  if (!rview)
  {
    return false;
  }
  rview->GetRenderer()->RemoveViewProp(this->Labels);
  return this->Superclass::RemoveFromView(view);
}

//------------------------------------------------------------------------------
void vtkMiniBayLabelsRepresentation::SetMode(int mode)
{
  this->Labels->SetMode(mode);
  this->MarkModified();
}

void vtkMiniBayLabelsRepresentation::SetLabelArrayName(const char* name)
{
  this->Labels->SetLabelArrayName(name ? name : "");
}

void vtkMiniBayLabelsRepresentation::SetPriorityArrayName(const char* name)
{
  this->Labels->SetPriorityArrayName(name ? name : "");
}

void vtkMiniBayLabelsRepresentation::SetDeclutterDistance(double distance)
{
  this->Labels->SetDeclutterDistance(distance); // clamped there, to the labels' table
}

void vtkMiniBayLabelsRepresentation::SetScreenDeclutter(bool declutter)
{
  this->Labels->SetScreenDeclutter(declutter);
}

void vtkMiniBayLabelsRepresentation::SetFontSize(int size)
{
  const minibay::Parameter& p = minibay::LabelsParameters::FontSize;
  this->Labels->GetTextProperty()->SetFontSize(std::max(p.IntMin(), std::min(size, p.IntMax())));
}

void vtkMiniBayLabelsRepresentation::SetColor(double r, double g, double b)
{
  this->Labels->GetTextProperty()->SetColor(r, g, b);
}

void vtkMiniBayLabelsRepresentation::SetOpacity(double opacity)
{
  const minibay::Parameter& p = minibay::LabelsParameters::Opacity;
  this->Labels->GetTextProperty()->SetOpacity(std::max(p.Min, std::min(opacity, p.Max)));
}

void vtkMiniBayLabelsRepresentation::SetBold(bool bold)
{
  this->Labels->GetTextProperty()->SetBold(bold);
}

void vtkMiniBayLabelsRepresentation::SetItalic(bool italic)
{
  this->Labels->GetTextProperty()->SetItalic(italic);
}

void vtkMiniBayLabelsRepresentation::SetShadow(bool shadow)
{
  this->Labels->GetTextProperty()->SetShadow(shadow);
}

void vtkMiniBayLabelsRepresentation::SetBackgroundColor(double r, double g, double b)
{
  this->Labels->GetTextProperty()->SetBackgroundColor(r, g, b);
}

void vtkMiniBayLabelsRepresentation::SetBackgroundOpacity(double opacity)
{
  const minibay::Parameter& p = minibay::LabelsParameters::BackgroundOpacity;
  this->Labels->GetTextProperty()->SetBackgroundOpacity(std::max(p.Min, std::min(opacity, p.Max)));
}

void vtkMiniBayLabelsRepresentation::SetJustification(int justification)
{
  this->Labels->GetTextProperty()->SetJustification(justification);
}

void vtkMiniBayLabelsRepresentation::SetVerticalJustification(int justification)
{
  this->Labels->GetTextProperty()->SetVerticalJustification(justification);
}
