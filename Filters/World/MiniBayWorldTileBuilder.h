// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayWorldTileBuilder.h
 * @brief What one tile of vtkMiniBayWorld draws, built on a worker thread
 * (private to vtkMiniBayWorld).
 *
 * Each call makes fresh pipeline objects (the terrain tile source, then the
 * city tile source when the world has a tile folder), so calls on several
 * threads share nothing but the const elevation model.
 */
#ifndef MiniBayWorldTileBuilder_h
#define MiniBayWorldTileBuilder_h

#include "MiniBayTileCache.h"
#include "MiniBayTileKey.h"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <functional>
#include <memory>
#include <string>

namespace minibay
{
class ElevationModel;

/// What the tiles are built from.
struct WorldTileSources
{
  std::shared_ptr<const ElevationModel> Model;
  double Origin[3] = { 0, 0, 0 };
  int GridSize = 64;      ///< cells per tile side
  std::string TileFolder; ///< empty: terrain only
  std::string LandFile;   ///< empty: the terrain's own water
  /// Whether the tile folder has data for a tile (the city is built only there; thread-safe).
  std::function<bool(const TileKey&)> HasCity;
};

/// One tile's terrain mesh in the scene frame, stamped with the frame. Throws std::runtime_error.
vtkSmartPointer<vtkPolyData> BuildTerrainTile(const WorldTileSources& sources, const TileKey& key);

/// One tile's layers (vtkMiniBayWorld::Layer order; null where empty). Throws std::runtime_error.
std::shared_ptr<TileContent> BuildWorldTile(const WorldTileSources& sources, const TileKey& key);
}

#endif
