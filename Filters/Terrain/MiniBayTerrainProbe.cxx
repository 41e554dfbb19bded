// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayTerrainProbe.h"

#include "MiniBayElevationModel.h"
#include "vtkMiniBayFrame.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkPoints.h"

#include <algorithm>
#include <cmath>

#include <map>
#include <mutex>
#include <utility>

namespace minibay
{
std::shared_ptr<const TerrainProbe> TerrainProbe::For(vtkPolyData* terrain)
{
  if (!terrain || terrain->GetNumberOfPolys() + terrain->GetNumberOfStrips() == 0)
  {
    return nullptr;
  }
  // Probes in use, by terrain and modification time. A live probe keeps
  // nothing of its terrain alive, so an address can come back for another
  // object: the modification time (a global counter) tells them apart.
  static std::mutex mutex;
  static std::map<std::pair<const void*, vtkMTimeType>, std::weak_ptr<const TerrainProbe>> probes;
  const auto key = std::make_pair(static_cast<const void*>(terrain), terrain->GetMTime());
  std::lock_guard<std::mutex> lock(mutex);
  for (auto it = probes.begin(); it != probes.end();)
  {
    it = it->second.expired() ? probes.erase(it) : std::next(it);
  }
  auto found = probes.find(key);
  if (found != probes.end())
  {
    return found->second.lock();
  }
  auto probe = std::make_shared<TerrainProbe>();
  if (!probe->SetTerrain(terrain))
  {
    return nullptr;
  }
  probes[key] = probe;
  return probe;
}

bool TerrainProbe::SetTerrain(vtkPolyData* terrain)
{
  this->Z.clear();
  if (!terrain || terrain->GetNumberOfCells() == 0 || terrain->GetNumberOfPoints() == 0)
  {
    return false;
  }
  const vtkIdType n = terrain->GetNumberOfPoints();
  std::vector<double> z(static_cast<size_t>(n));
  vtkNew<vtkPoints> flat;
  flat->SetDataTypeToDouble();
  flat->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    terrain->GetPoint(i, p);
    z[static_cast<size_t>(i)] = p[2];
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
  this->PointsBuilt = std::make_unique<std::once_flag>();
  this->Z = std::move(z);
  // A stamped model answers the heights (with the frame to place them).
  this->Model = ElevationModel::FromFieldData(terrain);
  if (this->Model && !vtkMiniBayFrame::ReadFieldData(terrain, this->Origin))
  {
    this->Model.reset();
  }
  vtkDataArray* sea = terrain->GetFieldData()->GetArray("SeaLevel");
  this->HasSeaLevel = this->Model && sea && sea->GetNumberOfTuples() == 1 &&
    sea->GetNumberOfComponents() == 1 && std::isfinite(sea->GetTuple1(0));
  this->SeaLevel = this->HasSeaLevel ? sea->GetTuple1(0) : 0.0;
  return true;
}

bool TerrainProbe::ModelHeight(double x, double y, double& z) const
{
  const double xyz[3] = { x, y, 0.0 };
  double lla[3];
  if (!vtkMiniBayFrame::SceneToGeographic(this->Origin, xyz, lla))
  {
    return false;
  }
  double h = 0.0;
  if (!this->Model->Height(lla[0], lla[1], h) || !std::isfinite(h))
  {
    if (!this->HasSeaLevel)
    {
      return false;
    }
    h = this->SeaLevel;
  }
  if (this->HasSeaLevel)
  {
    h = std::max(h, this->SeaLevel);
  }
  lla[2] = h;
  double placed[3];
  if (!vtkMiniBayFrame::GeographicToScene(this->Origin, lla, placed))
  {
    return false;
  }
  z = placed[2];
  return true;
}

bool TerrainProbe::Height(double x, double y, double& z, vtkGenericCell* cell) const
{
  if (this->Z.empty())
  {
    return false;
  }
  if (this->Model && this->ModelHeight(x, y, z))
  {
    return true;
  }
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
    z += weights[i] * this->Z[static_cast<size_t>(ids->GetId(i))];
  }
  return true;
}

bool TerrainProbe::Height(double x, double y, double& z) const
{
  vtkNew<vtkGenericCell> cell;
  return this->Height(x, y, z, cell);
}

void TerrainProbe::VerticesNear(double x, double y, double radius, vtkIdList* ids) const
{
  if (this->Z.empty())
  {
    return;
  }
  vtkStaticPointLocator* points = this->Points;
  vtkPolyData* flat = this->Flat;
  std::call_once(*this->PointsBuilt, [points, flat]() {
    points->SetDataSet(flat);
    points->BuildLocator();
  });
  const double p[3] = { x, y, 0.0 };
  this->Points->FindPointsWithinRadius(radius, p, ids);
}

void TerrainProbe::Vertex(vtkIdType id, double xyz[3]) const
{
  this->Flat->GetPoint(id, xyz);
  xyz[2] = this->Z[static_cast<size_t>(id)];
}
}
