// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayTerrainProbe.h
 * @brief Terrain height under a scene-frame (x, y): the one ground lookup of MiniBay.
 *
 * Every ground clamp goes through this probe: vtkMiniBayModelPlacement,
 * vtkMiniBayTrainSource and the GTFS reader on their terrain ports, the map
 * filters (buildings, drape, ground map), and the command line (labels, the
 * viewer's terrain clearance). The terrain's triangles are flattened to
 * z = 0 once and located with a vtkStaticCellLocator, so a query is a bin
 * lookup plus a barycentric interpolation of the real heights: exact on the
 * mesh, the same answer as a vertical ray cast, with no ray length to
 * choose. The probe keeps its own copy of the heights, so it stays
 * consistent when the terrain it was built from changes later.
 *
 * Queries are thread-safe (pass a per-thread vtkGenericCell, or use the
 * overload that makes one). For() shares one probe among all its users of
 * the same terrain (same data object, same modification time), so the
 * locators are built once per terrain, not once per filter.
 *
 * Also lists the terrain's own vertices near a point (the mesh's minimum
 * over a polygon is at one of them or on the polygon's boundary).
 *
 * A terrain stamped with an elevation model (MiniBayElevationModel.h:
 * vtkMiniBayTerrainTileSource's tiles) and a frame is answered from the
 * model instead, anywhere the model reaches: (x, y) to lon/lat through the
 * terrain's frame, the model's height clamped to the stamped `SeaLevel`
 * (sea level where no source has data), then to scene z by the frame's
 * altitude scale, exactly as the tiles place their posts. Without a
 * `SeaLevel` array the height is not clamped and points without data fall
 * back to the mesh. VerticesNear and Vertex keep using the mesh's points.
 */
#ifndef MiniBayTerrainProbe_h
#define MiniBayTerrainProbe_h

#include "MiniBayTerrainModule.h" // For export macro
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkStaticCellLocator.h"
#include "vtkStaticPointLocator.h"

#include <memory>
#include <mutex>
#include <vector>

namespace minibay
{
class ElevationModel;

class MINIBAYTERRAIN_EXPORT TerrainProbe
{
public:
  /**
   * The shared probe of a terrain: built on first use, reused while the
   * terrain is unchanged; null when the terrain is null or has no polygons
   * or strips.
   */
  static std::shared_ptr<const TerrainProbe> For(vtkPolyData* terrain);

  /// Builds the locators; false if the terrain has no cells.
  bool SetTerrain(vtkPolyData* terrain);
  bool IsValid() const { return !this->Z.empty(); }

  /// Terrain height at (x, y); false when (x, y) is off the terrain.
  bool Height(double x, double y, double& z, vtkGenericCell* cell) const;
  /// The same with a cell of its own (for a few queries; loops pass one).
  bool Height(double x, double y, double& z) const;

  /// Terrain vertices within radius of (x, y) (in plan), appended to ids.
  void VerticesNear(double x, double y, double radius, vtkIdList* ids) const;
  /// A terrain vertex's position.
  void Vertex(vtkIdType id, double xyz[3]) const;

  /// Whether heights come from a stamped elevation model.
  bool UsesElevationModel() const { return this->Model != nullptr; }

private:
  bool ModelHeight(double x, double y, double& z) const;

  std::shared_ptr<const ElevationModel> Model; ///< the stamped model, or null
  double Origin[3] = { 0.0, 0.0, 0.0 };        ///< the terrain's frame (with Model)
  bool HasSeaLevel = false;
  double SeaLevel = 0.0;
  std::vector<double> Z; ///< the terrain's heights, per vertex
  vtkNew<vtkPolyData> Flat;
  vtkNew<vtkStaticCellLocator> Cells;
  // Built on the first VerticesNear (only the buildings ask), once.
  std::unique_ptr<std::once_flag> PointsBuilt = std::make_unique<std::once_flag>();
  vtkNew<vtkStaticPointLocator> Points;
};
}

#endif
