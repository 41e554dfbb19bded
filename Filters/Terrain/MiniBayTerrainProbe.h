// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayTerrainProbe.h
 * @brief Terrain height under a scene-frame (x, y) from a terrain mesh.
 *
 * The map filters' ground lookup (buildings, drape, ground map): the
 * terrain's triangles are flattened to z = 0 once and located with a
 * vtkStaticCellLocator, so a query is a bin lookup plus a barycentric
 * interpolation of the real heights, exact on the mesh. Queries are
 * thread-safe (pass a per-thread vtkGenericCell). Also lists the terrain's
 * own vertices near a point (the mesh's minimum over a polygon is at one of
 * them or on the polygon's boundary).
 */
#ifndef MiniBayTerrainProbe_h
#define MiniBayTerrainProbe_h

#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCellLocator.h"
#include "vtkStaticPointLocator.h"

namespace minibay
{
class TerrainProbe
{
public:
  /// Builds the locators; false if the terrain has no cells.
  bool SetTerrain(vtkPolyData* terrain);
  bool IsValid() const { return this->Terrain != nullptr; }

  /// Terrain height at (x, y); false when (x, y) is off the terrain.
  bool Height(double x, double y, double& z, vtkGenericCell* cell) const;

  /// Terrain vertices within radius of (x, y) (in plan), appended to ids.
  void VerticesNear(double x, double y, double radius, vtkIdList* ids) const;
  /// A terrain vertex's position.
  void Vertex(vtkIdType id, double xyz[3]) const { this->Terrain->GetPoint(id, xyz); }

private:
  vtkSmartPointer<vtkPolyData> Terrain;
  vtkNew<vtkPolyData> Flat;
  vtkNew<vtkStaticCellLocator> Cells;
  vtkNew<vtkStaticPointLocator> Points;
};
}

#endif
