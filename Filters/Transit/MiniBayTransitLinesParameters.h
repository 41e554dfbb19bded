// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayTransitLinesParameters.h
 * @brief One table of vtkMiniBayTransitLines' numeric parameters: name, key, unit, default, range.
 *
 * Read by the filter's defaults and set-clamps, the scene file's
 * `transit.lines` checks and docs/transit.md; TestMiniBayTransitParameters
 * checks the ParaView XML (Plugin/MiniBayTransit.xml, proxy
 * MiniBayTransitLines) against it.
 */
#ifndef MiniBayTransitLinesParameters_h
#define MiniBayTransitLinesParameters_h

#include "MiniBayParameter.h" // For minibay::Parameter

namespace minibay
{
/// vtkMiniBayTransitLines' parameters (a scene file's `transit.lines`).
namespace TransitLinesParameters
{
constexpr Parameter Width{ "Width", "width", "m", 30.0, 0.1, 10000.0, false, false };
constexpr Parameter Height{ "Height", "height", "m", 2.0, -100.0, 10000.0, false, false };

/**
 * Meters between neighbouring routes' lines where they share track
 * (MiniBayTransitSharedTrack.h); 0 (default) draws every line on its track,
 * as before. vtkMiniBayGTFSReader takes the same value for its trains.
 */
constexpr Parameter SharedTrackSpacing{ "SharedTrackSpacing", "sharedTrackSpacing", "m", 0.0, 0.0,
  1000.0, false, false };
/// Meters within which two routes' lines share track.
constexpr Parameter SharedTrackTolerance{ "SharedTrackTolerance", "sharedTrackTolerance", "m", 5.0,
  0.01, 100.0, false, false };

constexpr const Parameter* All[] = { &Width, &Height, &SharedTrackSpacing, &SharedTrackTolerance };
}
}

#endif
