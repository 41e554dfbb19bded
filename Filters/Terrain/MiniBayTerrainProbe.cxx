// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayTerrainProbe.h"

#include "vtkCellArray.h"
#include "vtkPoints.h"

namespace minibay
{
bool TerrainProbe::SetTerrain(vtkPolyData* terrain)
{
  this->Terrain = nullptr;
  if (!terrain || terrain->GetNumberOfCells() == 0 || terrain->GetNumberOfPoints() == 0)
  {
    return false;
  }
  vtkNew<vtkPoints> flat;
  flat->SetDataTypeToDouble();
  flat->SetNumberOfPoints(terrain->GetNumberOfPoints());
  for (vtkIdType i = 0; i < terrain->GetNumberOfPoints(); ++i)
  {
    double p[3];
    terrain->GetPoint(i, p);
    p[2] = 0.0;
    flat->SetPoint(i, p);
  }
  this->Flat->Initialize();
  this->Flat->SetPoints(flat);
  this->Flat->SetPolys(terrain->GetPolys());
  this->Flat->SetStrips(terrain->GetStrips());
  this->Flat->BuildCells(); // before threads query it
  this->Cells->SetDataSet(this->Flat);
  this->Cells->BuildLocator();
  this->Points->SetDataSet(this->Flat);
  this->Points->BuildLocator();
  this->Terrain = terrain;
  return true;
}

bool TerrainProbe::Height(double x, double y, double& z, vtkGenericCell* cell) const
{
  double p[3] = { x, y, 0.0 }, pcoords[3], weights[8];
  int subId = 0;
  const vtkIdType id = this->Cells->FindCell(p, 0.0, cell, subId, pcoords, weights);
  if (id < 0)
  {
    return false;
  }
  vtkIdList* ids = cell->GetPointIds();
  z = 0.0;
  for (vtkIdType i = 0; i < ids->GetNumberOfIds() && i < 8; ++i)
  {
    double q[3];
    this->Terrain->GetPoint(ids->GetId(i), q);
    z += weights[i] * q[2];
  }
  return true;
}

void TerrainProbe::VerticesNear(double x, double y, double radius, vtkIdList* ids) const
{
  const double p[3] = { x, y, 0.0 };
  this->Points->FindPointsWithinRadius(radius, p, ids);
}
}
