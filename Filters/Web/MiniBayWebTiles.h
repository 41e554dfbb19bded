// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayWebTiles.h
 * @brief What vtkMiniBayWebExporter writes per tile: the world's layers of
 * one tile (vtkMiniBayTerrainTileSource painted by vtkMiniBayCityTileSource,
 * as vtkMiniBayWorld builds them) converted from the scene frame to
 * east-north-up meters on the WGS84 ellipsoid and to glTF (private).
 */
#ifndef MiniBayWebTiles_h
#define MiniBayWebTiles_h

#include "MiniBayTileKey.h"
#include "MiniBayWebFrame.h"
#include "MiniBayWebGLB.h"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_set>
#include <vector>

namespace minibay
{
class ElevationModel;

/// What the tiles are built from (shared, read-only, by the worker threads).
struct WebTileSources
{
  std::shared_ptr<const ElevationModel> Model;
  double Origin[3] = { 0, 0, 0 }; ///< the scene frame's (lon, lat, alt)
  int GridSize = 64;              ///< terrain cells per tile side, as vtkMiniBayWorld's
  std::string TileFolder;         ///< empty: terrain only
  std::string LandFile;
  /// Codes of the folder's z14 tiles and of all their ancestors.
  std::unordered_set<std::uint64_t> CityCodes;

  bool HasCity(const TileKey& key) const;
};

/// The codes of `folder`'s z14 tiles (folder/14/x/y.pbf) and their ancestors; empty when none.
std::unordered_set<std::uint64_t> ListCityCodes(const std::string& folder);

/// One tile's layers (ground, buildings, roads; null where empty). Throws std::runtime_error naming the tile.
std::array<vtkSmartPointer<vtkPolyData>, 3> BuildTileLayers(
  const WebTileSources& sources, const TileKey& key, std::string& warning);

/// A layer in east-north-up meters of `frame` (doubles), before it is centred.
struct EnuMesh
{
  std::string Name;
  std::vector<double> Points;
  std::vector<float> Normals; ///< unit, ENU
  std::vector<std::uint16_t> Colors;
  std::vector<std::uint32_t> Indices;
  float BaseColor[4] = { 1, 1, 1, 1 };
};

/**
 * A layer (scene frame at `origin`) as triangles in `frame`, colored as the
 * world draws it (layer 0 ground, 1 buildings, 2 roads) or, for layer 3
 * (transit), by `colorArray` (RGB bytes, point or cell data) when given.
 */
EnuMesh ConvertLayer(vtkPolyData* data, int layer, const double origin[3], const WebFrame& frame,
  const char* colorArray = nullptr);

/// Grows bounds (xmin, xmax, ymin, ymax, zmin, zmax) by the mesh's points.
void GrowBounds(const EnuMesh& mesh, double bounds[6]);

/// The mesh relative to `centre` (ENU) in glTF axes: (E, U, -N).
WebPrimitive ToPrimitive(const EnuMesh& mesh, const double centre[3]);
}

#endif
