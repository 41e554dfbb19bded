// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayModelsParameters.h
 * @brief One table of the models' and trains' numeric parameters: name, key, unit, default, range.
 *
 * Each parameter of vtkMiniBayModelPlacement, vtkMiniBayTrainSource and
 * vtkMiniBayTrainCars is one fact here (those of every train, shared with
 * vtkMiniBayGTFSReader, in TrainParameters), read by every place that needs it:
 * the classes' defaults and set-clamps (vtkSetClampMacro with the table's
 * Min and Max) or execution checks, the scene file's `models` and `trains`
 * checks (`key`, default, range) and the documentation (docs/models.md).
 * The ParaView XML (Plugin/MiniBayModels.xml) is static;
 * TestMiniBayModelsParameters parses it and checks that each property's
 * default and range domain equal the table.
 *
 * The placement is checked when the request runs, not clamped
 * (vtkMiniBayModelPlacement::CheckPlacement): a position out of range fails
 * with an error naming it. Heading and roll take any finite value and have
 * no entry.
 */
#ifndef MiniBayModelsParameters_h
#define MiniBayModelsParameters_h

#include "MiniBayMercator.h"  // For mercator::MaxLatitude
#include "MiniBayParameter.h" // For minibay::Parameter

#include <limits>

namespace minibay
{
/// vtkMiniBayModelPlacement's parameters (checked at execution, not clamped).
namespace ModelPlacementParameters
{
constexpr Parameter Longitude{ "Longitude", "lon", "deg", -122.4375, -180.0, 180.0, false,
  false };
constexpr Parameter Latitude{ "Latitude", "lat", "deg", 37.75, -mercator::MaxLatitude,
  mercator::MaxLatitude, false, false };
constexpr Parameter Altitude{ "Altitude", "alt", "m", 0.0, -1.0e6, 1.0e6, false, false };
constexpr Parameter Pitch{ "Pitch", "pitch", "deg", 0.0, -90.0, 90.0, false, false };
constexpr Parameter Scale{ "Scale", "scale", "m per model unit", 1.0, 0.0, 1.0e6, false, true };

constexpr const Parameter* All[] = { &Longitude, &Latitude, &Altitude, &Pitch, &Scale };
}

/**
 * The parameters of every train, whichever class runs it: its cars'
 * dimensions and its acceleration. vtkMiniBayTrainSource's table
 * (TrainSourceParameters) and vtkMiniBayGTFSReader's
 * (GTFSReaderParameters, MiniBayTransitParameters.h) name these entries, so
 * both classes have the same names, keys, defaults and ranges (inline: one
 * object, the same one in every table that names it).
 */
namespace TrainParameters
{
inline constexpr Parameter CarLength{ "CarLength", "carLength", "m", 21.3, 1.0, 100.0, false,
  false };
inline constexpr Parameter CarGap{ "CarGap", "carGap", "m", 1.0, 0.0, 10.0, false, false };
inline constexpr Parameter BogieSpacing{ "BogieSpacing", "bogieSpacing", "m", 15.0, 0.1, 100.0,
  false, false };
inline constexpr Parameter Acceleration{ "Acceleration", "acceleration", "m/s^2", 1.0, 0.01, 10.0,
  false, false };

constexpr const Parameter* All[] = { &CarLength, &CarGap, &BogieSpacing, &Acceleration };
}

/// vtkMiniBayTrainSource's parameters (a `trains.lines[i]` entry of the scene file).
namespace TrainSourceParameters
{
constexpr Parameter ClampSpacing{ "ClampSpacing", nullptr, "m", 10.0, 0.5, 1000.0, false, false };
constexpr Parameter StationTolerance{ "StationTolerance", nullptr, "m", 150.0, 0.0, 1.0e5, false,
  false };
constexpr Parameter NumberOfCars{ "NumberOfCars", "cars", "", 8, 1, 20, true, false };
inline constexpr const Parameter& CarLength = TrainParameters::CarLength;
inline constexpr const Parameter& CarGap = TrainParameters::CarGap;
inline constexpr const Parameter& BogieSpacing = TrainParameters::BogieSpacing;
constexpr Parameter MaxSpeed{ "MaxSpeed", "maxSpeed", "m/s", 22.0, 0.1, 150.0, false, false };
inline constexpr const Parameter& Acceleration = TrainParameters::Acceleration;
constexpr Parameter DwellTime{ "DwellTime", "dwell", "s", 30.0, 0.0, 3600.0, false, false };

constexpr const Parameter* All[] = { &ClampSpacing, &StationTolerance, &NumberOfCars, &CarLength,
  &CarGap, &BogieSpacing, &MaxSpeed, &Acceleration, &DwellTime };
}

/// vtkMiniBayTrainCars's parameters (checked at execution, not clamped).
namespace TrainCarsParameters
{
constexpr Parameter Scale{ "Scale", nullptr, "m per model unit", 1.0, 0.0,
  std::numeric_limits<double>::max(), false, true };

constexpr const Parameter* All[] = { &Scale };
}
}

#endif
