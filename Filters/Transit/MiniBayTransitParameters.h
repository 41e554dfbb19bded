// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayTransitParameters.h
 * @brief One table of the GTFS reader's numeric parameters: name, key, unit, default, range.
 *
 * Each parameter of vtkMiniBayGTFSReader is one fact here (those of every
 * train, shared with vtkMiniBayTrainSource, are MiniBayModelsParameters.h's
 * TrainParameters, which this table names), read by every place that needs
 * it: the reader's defaults and set-clamps (vtkSetClampMacro with the
 * table's Min and Max), the scene file's `transit.trains` checks (`key`, default, range) and the documentation
 * (docs/transit.md). The ParaView XML (Plugin/MiniBayTransit.xml) is
 * static; TestMiniBayTransitParameters parses it and checks that each
 * property's default and range domain equal the table.
 */
#ifndef MiniBayTransitParameters_h
#define MiniBayTransitParameters_h

#include "MiniBayModelsParameters.h" // For minibay::TrainParameters, shared with the train source
#include "MiniBayParameter.h"        // For minibay::Parameter
#include "MiniBayTransitLinesParameters.h" // For the shared-track parameters, the lines' own

namespace minibay
{
/// vtkMiniBayGTFSReader's parameters (a scene file's `transit.trains`).
namespace GTFSReaderParameters
{
constexpr Parameter NumberOfCars{ "NumberOfCars", "cars", "", 10, 1, 20, true, false };
inline constexpr const Parameter& CarLength = TrainParameters::CarLength;
inline constexpr const Parameter& CarGap = TrainParameters::CarGap;
inline constexpr const Parameter& BogieSpacing = TrainParameters::BogieSpacing;
constexpr Parameter TrackOffset{ "TrackOffset", "trackOffset", "m", 2.0, -10.0, 10.0, false,
  false };
inline constexpr const Parameter& Acceleration = TrainParameters::Acceleration;
constexpr Parameter MaxSpeed{ "MaxSpeed", "maxSpeed", "m/s", 150.0, 0.1, 150.0, false, false };
/// The lines' shared-track spacing and tolerance: trains and ribbons agree only with the same values.
inline constexpr const Parameter& SharedTrackSpacing = TransitLinesParameters::SharedTrackSpacing;
inline constexpr const Parameter& SharedTrackTolerance = TransitLinesParameters::SharedTrackTolerance;
constexpr Parameter TimeStep{ "TimeStep", nullptr, "s", 60.0, 1.0, 3600.0, false, false };

constexpr const Parameter* All[] = { &NumberOfCars, &CarLength, &CarGap, &BogieSpacing,
  &TrackOffset, &Acceleration, &MaxSpeed, &SharedTrackSpacing, &SharedTrackTolerance, &TimeStep };
}
}

#endif
