// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayWorldLayout.h
 * @brief The world's side of tile selection: its root tiles, each tile's box
 * in the scene frame, its geometric error and whether it has children worth
 * drawing. Plain C++ (private to vtkMiniBayWorld).
 *
 * Roots: the deepest zoom at which the world's box takes at most 4 x 4 tiles.
 *
 * Leaves: a tile is refined while its post spacing (its width in meters at
 * its centre divided by GridSize) is coarser than the finest elevation
 * source overlapping it, and, where the city's z14 tile folder has a tile
 * under it, down to z14 at least; never beyond z16.
 *
 * Geometric error (meters; depends on the tile and its sources, never on
 * what is loaded, so a still frame is the same on every run):
 *
 *     error = city and z < 14 ? width / 64 : 0.25 * spacing
 *
 * The terrain's is Cesium's estimate for heightmap terrain (a quarter of the
 * post spacing); a city tile coarser than z14 leaves out the buildings lower
 * than its ground width / 64 (vtkMiniBayCityTileSource's automatic
 * MinimumBuildingHeight), which it then errs by. A built tile's measured
 * error (vtkMiniBayTerrainTileSource's GeometricError) is not used, so that
 * what is loaded never changes the selection.
 *
 * Boxes: the model's heights on a 17 x 17 sample of the tile, widened by
 * 0.75 of the sample spacing (a slope up to 1:1 between samples), sea level
 * where a sample has no height, plus 400 m above where the city has
 * buildings (the Bay's tallest is 326 m), in scene units.
 */
#ifndef MiniBayWorldLayout_h
#define MiniBayWorldLayout_h

#include "MiniBayTileKey.h"
#include "MiniBayTileSelection.h"

#include <cstdint>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace minibay
{
class ElevationModel;

class WorldLayout
{
public:
  static constexpr int CityZoom = 14;
  static constexpr int MaxLeafZoom = 16;
  static constexpr int MaxRootsPerSide = 4;
  static constexpr double TerrainErrorFactor = 0.25;
  /// A coarse city tile's error: its ground width over this.
  static constexpr double CityErrorDivisor = 64.0;
  static constexpr double BuildingHeightBound = 400.0;

  /**
   * `box`: west, south, east, north (degrees); `origin`: the scene frame's
   * (lon, lat, alt); `cityTiles`: the z14 keys the tile folder holds;
   * `gridSize`: cells per tile side.
   */
  WorldLayout(std::shared_ptr<const ElevationModel> model, const double box[4],
    const double origin[3], const std::vector<TileKey>& cityTiles, int gridSize);

  const std::vector<TileKey>& GetRoots() const { return this->Roots; }
  int GetRootZoom() const { return this->RootZoom; }
  int GetGridSize() const { return this->GridSize; }

  /// The tile's width in meters at its centre, over GridSize.
  double PostSpacing(const TileKey& key) const;
  /// The finest post spacing of the sources overlapping the tile, meters; 0 where none does.
  double FinestResolution(const TileKey& key) const;
  /// Whether the city's tile folder has a z14 tile inside or around this tile.
  bool HasCity(const TileKey& key) const;
  /// Whether the tile overlaps the world's box.
  bool InWorld(const TileKey& key) const;

  bool CanRefine(const TileKey& key) const;
  double GeometricError(const TileKey& key) const;
  /// xmin, xmax, ymin, ymax, zmin, zmax in the scene frame (cached; thread-safe).
  void Bounds(const TileKey& key, double bounds[6]) const;

  /// The selection's view of this layout (it must outlive the result).
  TileErrorModel ErrorModel() const;

private:
  void ComputeBounds(const TileKey& key, double bounds[6]) const;

  std::shared_ptr<const ElevationModel> Model;
  double Box[4];
  double Origin[3];
  int GridSize;
  int RootZoom = 0;
  std::vector<TileKey> Roots;
  /// Codes of the city's z14 tiles and of all their ancestors.
  std::unordered_set<std::uint64_t> CityCodes;

  mutable std::mutex BoundsMutex;
  mutable std::unordered_map<std::uint64_t, std::vector<double>> BoundsCache;
};
}

#endif
