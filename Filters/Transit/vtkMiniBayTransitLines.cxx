// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayTransitLines.h"

#include "MiniBayTransitSharedTrack.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRibbonFilter.h>
#include <vtkSmartPointer.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkTubeFilter.h>

#include <cmath>
#include <exception>
#include <vector>

vtkStandardNewMacro(vtkMiniBayTransitLines);

namespace
{
/// Whether the track turns back at `b` (from a to b to n): more than 120 degrees in plan.
bool TurnsBack(const double a[3], const double b[3], const double n[3])
{
  const double u[2] = { b[0] - a[0], b[1] - a[1] }, v[2] = { n[0] - b[0], n[1] - b[1] };
  const double lu = std::hypot(u[0], u[1]), lv = std::hypot(v[0], v[1]);
  return lu > 0 && lv > 0 && (u[0] * v[0] + u[1] * v[1]) / (lu * lv) < -0.5;
}

/// The polylines of `in` split where the track turns back; cell data follows each piece.
vtkSmartPointer<vtkPolyData> SplitAtReversals(vtkPolyData* in)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(in->GetPoints());
  out->GetCellData()->CopyAllocate(in->GetCellData());
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < in->GetNumberOfCells(); ++c)
  {
    in->GetCellPoints(c, ids);
    std::vector<vtkIdType> piece;
    auto flush = [&]() {
      if (piece.size() >= 2)
      {
        const vtkIdType cell =
          lines->InsertNextCell(static_cast<vtkIdType>(piece.size()), piece.data());
        out->GetCellData()->CopyData(in->GetCellData(), c, cell);
      }
    };
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
    {
      piece.push_back(ids->GetId(i));
      if (i > 0 && i + 1 < ids->GetNumberOfIds())
      {
        double a[3], b[3], n[3];
        in->GetPoint(ids->GetId(i - 1), a);
        in->GetPoint(ids->GetId(i), b);
        in->GetPoint(ids->GetId(i + 1), n);
        if (TurnsBack(a, b, n))
        {
          flush();
          piece.assign(1, ids->GetId(i));
        }
      }
    }
    flush();
  }
  out->SetLines(lines);
  out->GetFieldData()->ShallowCopy(in->GetFieldData());
  return out;
}

/// The polylines of `in` moved to their routes' places where they share track; cell data kept.
vtkSmartPointer<vtkPolyData> SideBySide(vtkPolyData* in, const minibay::transit::SharedTrackOptions& o)
{
  const auto offset = minibay::transit::OffsetNetwork(in, o);
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  for (const auto& line : offset)
  {
    lines->InsertNextCell(static_cast<vtkIdType>(line.Points.size()));
    for (const auto& p : line.Points)
    {
      lines->InsertCellPoint(pts->InsertNextPoint(p.data()));
    }
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(pts);
  out->SetLines(lines);
  out->GetCellData()->ShallowCopy(in->GetCellData());
  out->GetFieldData()->ShallowCopy(in->GetFieldData());
  return out;
}

/// The filter that sweeps lines into a style's surface, `width` across.
vtkSmartPointer<vtkPolyDataAlgorithm> NewSweep(int style, double width)
{
  if (style == vtkMiniBayTransitLines::TUBE)
  {
    auto tube = vtkSmartPointer<vtkTubeFilter>::New();
    tube->SetRadius(width / 2.0);
    tube->SetNumberOfSides(8);
    tube->CappingOn();
    return tube;
  }
  auto ribbon = vtkSmartPointer<vtkRibbonFilter>::New();
  ribbon->SetWidth(width / 2.0); // vtkRibbonFilter's Width is the half-width
  ribbon->UseDefaultNormalOn();
  ribbon->SetDefaultNormal(0, 0, 1);
  return ribbon;
}
}

//------------------------------------------------------------------------------
int vtkMiniBayTransitLines::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!std::isfinite(this->Width) || !std::isfinite(this->Height))
  {
    vtkErrorMacro("Width and Height must be finite (got " << this->Width << " and "
                                                          << this->Height << ").");
    return 0;
  }
  vtkSmartPointer<vtkPolyData> lines = input;
  if (!(this->SharedTrackSpacing == 0)) // NaN included: OffsetNetwork names it
  {
    try
    {
      lines = SideBySide(input, { this->SharedTrackSpacing, this->SharedTrackTolerance });
    }
    catch (const std::exception& e)
    {
      vtkErrorMacro(<< e.what() << ".");
      return 0;
    }
  }
  vtkNew<vtkTransform> lift;
  lift->Translate(0, 0, this->Height);
  vtkNew<vtkTransformPolyDataFilter> up;
  up->SetInputData(SplitAtReversals(lines));
  up->SetTransform(lift);
  vtkSmartPointer<vtkPolyDataAlgorithm> sweep = NewSweep(this->Style, this->Width);
  sweep->SetInputConnection(up->GetOutputPort());
  sweep->Update();
  output->ShallowCopy(sweep->GetOutput());
  output->GetCellData()->SetActiveScalars("RouteColor");
  output->GetFieldData()->ShallowCopy(input->GetFieldData());
  return 1;
}

//------------------------------------------------------------------------------
void vtkMiniBayTransitLines::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Style: " << (this->Style == TUBE ? "TUBE" : "RIBBON") << "\n";
  os << indent << "Width: " << this->Width << "\n";
  os << indent << "Height: " << this->Height << "\n";
  os << indent << "SharedTrackSpacing: " << this->SharedTrackSpacing
     << " m, SharedTrackTolerance: " << this->SharedTrackTolerance << " m\n";
}
