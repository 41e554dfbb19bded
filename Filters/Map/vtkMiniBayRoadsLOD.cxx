// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayRoadsLOD.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkMiniBayRoadsLOD);

//------------------------------------------------------------------------------
int vtkMiniBayRoadsLOD::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkDataArray* width = input->GetCellData()->GetArray("Width");
  if (!width)
  {
    vtkErrorMacro("input has no cell array 'Width' (the ribbons of vtkMiniBayDrape)");
    return 0;
  }
  output->SetPoints(input->GetPoints());
  output->GetPointData()->PassData(input->GetPointData());
  output->GetFieldData()->PassData(input->GetFieldData());
  vtkCellData* inCells = input->GetCellData();
  output->GetCellData()->CopyAllocate(inCells);
  // Cell ids run over the vertices and lines before the polygons.
  const vtkIdType first = input->GetNumberOfVerts() + input->GetNumberOfLines();
  vtkCellArray* in = input->GetPolys();
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIdList> cell;
  for (vtkIdType i = 0; i < in->GetNumberOfCells(); ++i)
  {
    if (width->GetTuple1(first + i) >= this->MinimumWidth)
    {
      in->GetCellAtId(i, cell);
      output->GetCellData()->CopyData(inCells, first + i, polys->InsertNextCell(cell));
    }
  }
  output->SetPolys(polys);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMiniBayRoadsLOD::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MinimumWidth: " << this->MinimumWidth << "\n";
}
