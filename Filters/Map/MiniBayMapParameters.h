// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayMapParameters.h
 * @brief One table of the city's numeric parameters: name, key, unit, default, range.
 *
 * Each parameter of vtkMiniBayMapLayerReader, vtkMiniBayBuildings,
 * vtkMiniBayBuildingsLOD, vtkMiniBayDrape, vtkMiniBayGroundMap,
 * vtkMiniBayMapLabels, vtkMiniBayRoadsLOD and vtkMiniBayCityTileSource is one
 * fact here, read by every place that needs it: the classes' defaults and
 * set-clamps (vtkSetClampMacro with the table's Min and Max), the scene
 * file's `map` and `buildings` checks (`key`, default, range) and the
 * documentation (docs/city.md). The ParaView XML (Plugin/MiniBayMap.xml) is
 * static; TestMiniBayMapParameters parses it and checks that each
 * property's default and range domain equal the table.
 */
#ifndef MiniBayMapParameters_h
#define MiniBayMapParameters_h

#include "MiniBayParameter.h" // For minibay::Parameter

namespace minibay
{
/// vtkMiniBayMapLayerReader's parameters.
namespace MapLayerParameters
{
constexpr Parameter Zoom{ "Zoom", nullptr, "", 14, 0, 24, true, false };

constexpr const Parameter* All[] = { &Zoom };
}

/// vtkMiniBayBuildings's parameters.
namespace BuildingsParameters
{
constexpr Parameter DefaultHeight{ "DefaultHeight", nullptr, "m", 3.66, 0.0, 1000.0, false,
  false };
constexpr Parameter SampleSpacing{ "SampleSpacing", nullptr, "m", 2.0, 0.1, 1000.0, false,
  false };

constexpr const Parameter* All[] = { &DefaultHeight, &SampleSpacing };
}

/// vtkMiniBayBuildingsLOD's parameters (the scene file's `buildings`).
namespace BuildingsLODParameters
{
constexpr Parameter ViewAngle{ "ViewAngle", nullptr, "deg", 30.0, 0.1, 179.0, false, false };
constexpr Parameter ViewHeight{ "ViewHeight", nullptr, "px", 720, 1, 100000, true, false };
constexpr Parameter MinPixels{ "MinPixels", "minPixels", "px", 1.5, 0.0, 10000.0, false, false };

constexpr const Parameter* All[] = { &ViewAngle, &ViewHeight, &MinPixels };
}

/// vtkMiniBayDrape's parameters (the scene file's `map.roads`).
namespace DrapeParameters
{
constexpr Parameter Lift{ "Lift", nullptr, "m", 0.5, 0.0, 100.0, false, false };
constexpr Parameter SampleSpacing{ "SampleSpacing", nullptr, "m", 3.0, 0.1, 1000.0, false,
  false };
constexpr Parameter WidthScale{ "WidthScale", "widthScale", "", 1.0, 0.01, 100.0, false, false };

constexpr const Parameter* All[] = { &Lift, &SampleSpacing, &WidthScale };
}

/// vtkMiniBayGroundMap's parameters.
namespace GroundMapParameters
{
constexpr Parameter LandLift{ "LandLift", nullptr, "m", 0.3, 0.0, 100.0, false, false };
/// vtkMiniBayGroundMap::LandColorModes: 0 LAND_COLOR, 1 TERRAIN_COLORS.
constexpr Parameter LandColorMode{ "LandColorMode", nullptr, "", 0, 0, 1, true, false };
constexpr Parameter LandCoverOpacity{ "LandCoverOpacity", nullptr, "", 0.6, 0.0, 1.0, false,
  false };

constexpr const Parameter* All[] = { &LandLift, &LandColorMode, &LandCoverOpacity };
}

/// vtkMiniBayMapLabels's parameters (the scene file's `map.labels`). FontSize
/// has the labels' own range (LabelsParameters::FontSize, MiniBayLabelsParameters.h).
namespace MapLabelsParameters
{
constexpr Parameter MaximumNumberOfLabels{ "MaximumNumberOfLabels", "max", "", 60, 0, 100000, true,
  false };
constexpr Parameter Lift{ "Lift", nullptr, "m", 25.0, 0.0, 10000.0, false, false };
constexpr Parameter FontSize{ "FontSize", "size", "px", 16, 1, 512, true, false };

constexpr const Parameter* All[] = { &MaximumNumberOfLabels, &Lift, &FontSize };
}

/// vtkMiniBayCityTileSource's parameters (TileX and TileY must also be below 2^TileZ).
namespace CityTileParameters
{
constexpr Parameter TileZ{ "TileZ", nullptr, "", 14, 0, 24, true, false };
constexpr Parameter TileX{ "TileX", nullptr, "", 0, 0, 16777215, true, false };
constexpr Parameter TileY{ "TileY", nullptr, "", 0, 0, 16777215, true, false };
constexpr Parameter DataZoom{ "DataZoom", nullptr, "", 14, 0, 19, true, false };
constexpr Parameter MinimumBuildingHeight{ "MinimumBuildingHeight", nullptr, "m", 0.0, 0.0, 1000.0,
  false, false };
/// The ground's vtkMiniBayGroundMap::LandColorMode; default 1, TERRAIN_COLORS.
constexpr Parameter GroundColorMode{ "GroundColorMode", nullptr, "", 1, 0, 1, true, false };
/// Below a data tile's width (1.93 km at zoom 14 over the Bay): only the neighbouring data tiles are looked at.
constexpr Parameter CoverageFadeWidth{ "CoverageFadeWidth", nullptr, "m", 1000.0, 0.0, 1500.0,
  false, false };

constexpr const Parameter* All[] = { &TileZ, &TileX, &TileY, &DataZoom, &MinimumBuildingHeight,
  &GroundColorMode, &CoverageFadeWidth };
}

/// vtkMiniBayRoadsLOD's parameters.
namespace RoadsLODParameters
{
constexpr Parameter MinimumWidth{ "MinimumWidth", nullptr, "m", 12.0, 0.0, 1000.0, false, false };

constexpr const Parameter* All[] = { &MinimumWidth };
}
}

#endif
