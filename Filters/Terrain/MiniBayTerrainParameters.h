// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayTerrainParameters.h
 * @brief One table of the terrain source's numeric parameters: name, key, unit, default, range.
 *
 * Each parameter of vtkMiniBayTerrainSource and vtkMiniBayTerrainLOD is one fact here, read by every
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
}

#endif
