// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayTerrainParameters.h
 * @brief One table of the terrain source's numeric parameters: name, key, unit, default, range.
 *
 * Each parameter of vtkMiniBayTerrainSource, vtkMiniBayTerrainLOD and
 * vtkMiniBayTerrainTileSource is one fact here, read by every
 * place that needs it: the source's defaults and set-clamps
 * (vtkSetClampMacro with the table's Min and Max), the scene file's
 * `terrain` checks (`key`, default, range) and the documentation
 * (docs/scene-format.md). The ParaView XML (Plugin/MiniBayTerrain.xml) is
 * static; TestMiniBayTerrainParameters parses it and checks that each
 * property's default and range domain equal the table.
 */
#ifndef MiniBayTerrainParameters_h
#define MiniBayTerrainParameters_h

#include "MiniBayParameter.h" // For minibay::Parameter

namespace minibay
{
/// vtkMiniBayTerrainSource's parameters (a scene file's `terrain`).
namespace TerrainSourceParameters
{
/// 0 keeps every post; a count at or above the mesh's keeps it too.
constexpr Parameter TargetTriangleCount{ "TargetTriangleCount", "triangles", "", 0, 0, 1.0e9, true,
  false };
constexpr Parameter SeaLevel{ "SeaLevel", "seaLevel", "m", 0.0, -500.0, 500.0, false, false };

constexpr const Parameter* All[] = { &TargetTriangleCount, &SeaLevel };
}

/// vtkMiniBayTerrainLOD's parameters (the coarse terrain of moving views).
namespace TerrainLODParameters
{
constexpr Parameter TargetTriangleCount{ "TargetTriangleCount", nullptr, "", 150000, 2, 1.0e9, true,
  false };

constexpr const Parameter* All[] = { &TargetTriangleCount };
}

/// vtkMiniBayTerrainTileSource's parameters (one Web Mercator terrain tile).
namespace TerrainTileSourceParameters
{
/// The tile key (MiniBayTileKey.h): zoom 0-24, column and row below 2^zoom (checked per request).
constexpr Parameter TileZ{ "TileZ", "z", "", 0, 0, 24, true, false };
constexpr Parameter TileX{ "TileX", "x", "", 0, 0, 16777215, true, false };
constexpr Parameter TileY{ "TileY", "y", "", 0, 0, 16777215, true, false };
/// Grid cells per tile side: (GridSize + 1)^2 posts.
constexpr Parameter GridSize{ "GridSize", "gridSize", "", 64, 2, 512, true, false };
/// Skirt depth below the edge posts; 0 is automatic (see vtkMiniBayTerrainTileSource).
constexpr Parameter SkirtDepth{ "SkirtDepth", "skirtDepth", "m", 0.0, 0.0, 10000.0, false, false };
constexpr Parameter SeaLevel{ "SeaLevel", "seaLevel", "m", 0.0, -500.0, 500.0, false, false };
/// Width of the blend across a finer source's edge (models built from FileNames).
constexpr Parameter FeatherWidth{ "FeatherWidth", "featherWidth", "m", 1000.0, 0.0, 1.0e5, false,
  false };

constexpr const Parameter* All[] = { &TileZ, &TileX, &TileY, &GridSize, &SkirtDepth, &SeaLevel,
  &FeatherWidth };
}
}

#endif
