// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayBuildingsLOD.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <cmath>

vtkStandardNewMacro(vtkMiniBayBuildingsLOD);

int vtkMiniBayBuildingsLOD::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkDataArray* ids = input->GetCellData()->GetArray("BuildingId");
  vtkDataArray* heights = input->GetCellData()->GetArray("Height");
  this->NumberOfKeptBuildings = 0;
  if (this->MinPixels <= 0.0 || !ids || !heights || input->GetNumberOfVerts() + input->GetNumberOfLines() > 0)
  {
    output->ShallowCopy(input); // nothing to cull, or not buildings
    return 1;
  }
  const double focal = this->ViewHeight / (2.0 * std::tan(vtkMath::RadiansFromDegrees(this->ViewAngle) / 2.0));
  vtkCellArray* polys = input->GetPolys();
  const vtkIdType n = polys->GetNumberOfCells();
  vtkNew<vtkIdList> keep, cell;
  keep->Allocate(n);
  vtkIdType current = -1;
  bool kept = false;
  for (vtkIdType c = 0; c < n; ++c)
  {
    const vtkIdType id = static_cast<vtkIdType>(ids->GetTuple1(c));
    if (c == 0 || id != current)
    {
      // A new building: decide from its first cell (a wall at its outline).
      current = id;
      polys->GetCellAtId(c, cell);
      double p[3];
      input->GetPoint(cell->GetId(0), p);
      const double d = std::sqrt(vtkMath::Distance2BetweenPoints(p, this->CameraPosition));
      kept = heights->GetTuple1(c) * focal >= this->MinPixels * std::max(d, 1.0);
      this->NumberOfKeptBuildings += kept ? 1 : 0;
    }
    if (kept)
    {
      keep->InsertNextId(c);
    }
  }
  output->SetPoints(input->GetPoints());
  output->GetPointData()->PassData(input->GetPointData());
  output->GetFieldData()->PassData(input->GetFieldData());
  vtkNew<vtkCellArray> out;
  out->AllocateEstimate(keep->GetNumberOfIds(), 4);
  output->GetCellData()->CopyAllocate(input->GetCellData(), keep->GetNumberOfIds());
  for (vtkIdType k = 0; k < keep->GetNumberOfIds(); ++k)
  {
    polys->GetCellAtId(keep->GetId(k), cell);
    out->InsertNextCell(cell);
    output->GetCellData()->CopyData(input->GetCellData(), keep->GetId(k), k);
  }
  output->SetPolys(out);
  return 1;
}

void vtkMiniBayBuildingsLOD::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CameraPosition: " << this->CameraPosition[0] << " " << this->CameraPosition[1] << " "
     << this->CameraPosition[2] << "\n";
  os << indent << "ViewAngle: " << this->ViewAngle << "\n";
  os << indent << "ViewHeight: " << this->ViewHeight << "\n";
  os << indent << "MinPixels: " << this->MinPixels << "\n";
  os << indent << "NumberOfKeptBuildings: " << this->NumberOfKeptBuildings << "\n";
}
