// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayTerrainLOD.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkQuadricClustering.h"
#include "vtkStaticPointLocator.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkMiniBayTerrainLOD);

namespace
{
/// The terrain clustered to about `triangles`: one vertex per bin of a grid over its extent.
vtkSmartPointer<vtkPolyData> Cluster(vtkPolyData* full, vtkIdType triangles)
{
  double b[6];
  full->GetBounds(b);
  const double w = std::max(b[1] - b[0], 1.0), h = std::max(b[3] - b[2], 1.0);
  // A full grid of nx x ny bins gives about 2 nx ny triangles.
  const double bin = std::sqrt(w * h / (static_cast<double>(triangles) / 2.0));
  vtkNew<vtkQuadricClustering> cluster;
  cluster->SetInputData(full);
  cluster->AutoAdjustNumberOfDivisionsOff();
  cluster->SetNumberOfDivisions(std::max(2, static_cast<int>(std::ceil(w / bin))),
    std::max(2, static_cast<int>(std::ceil(h / bin))), 1);
  cluster->Update();
  vtkSmartPointer<vtkPolyData> coarse = cluster->GetOutput();
  return coarse;
}
}

//------------------------------------------------------------------------------
int vtkMiniBayTerrainLOD::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* full = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  // No surface to cluster, or no fewer triangles to reach: the input as it is
  // (the bins, one quadric each, are never more than the input's triangles).
  if (full->GetNumberOfPoints() == 0 || full->GetNumberOfPolys() == 0 ||
    this->TargetTriangleCount >= full->GetNumberOfPolys())
  {
    output->ShallowCopy(full);
    return 1;
  }
  vtkSmartPointer<vtkPolyData> coarse = Cluster(full, this->TargetTriangleCount);

  // Each coarse vertex takes the point data of the nearest full-mesh vertex.
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(full);
  locator->BuildLocator();
  vtkNew<vtkPolyData> sampled;
  sampled->SetPoints(coarse->GetPoints());
  sampled->SetPolys(coarse->GetPolys());
  vtkPointData* in = full->GetPointData();
  sampled->GetPointData()->CopyNormalsOff();
  sampled->GetPointData()->CopyAllocate(in, coarse->GetNumberOfPoints());
  for (vtkIdType i = 0; i < coarse->GetNumberOfPoints(); ++i)
  {
    sampled->GetPointData()->CopyData(in, locator->FindClosestPoint(coarse->GetPoint(i)), i);
  }
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(sampled);
  normals->SplittingOff();
  normals->ConsistencyOff();
  normals->ComputeCellNormalsOff();
  normals->Update();
  output->ShallowCopy(normals->GetOutput());
  output->GetFieldData()->PassData(full->GetFieldData());
  return 1;
}

//------------------------------------------------------------------------------
void vtkMiniBayTerrainLOD::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetTriangleCount: " << this->TargetTriangleCount << "\n";
}
