// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayAtmosphereParameters.h
 * @brief One table of the haze's numeric parameters: name, key, unit, default, range.
 *
 * The haze parameters of vtkMiniBayAtmosphere (and so of the Stylized
 * Surface representation, which asks the view's atmosphere for haze) are
 * one fact here, read by every place that needs it: the defaults and
 * set-clamps (vtkSetClampMacro with the table's Min and Max), the scene
 * file's `haze` checks (`key`, range) and the documentation
 * (docs/atmosphere.md). The ParaView XML (Plugin/MiniBayRepresentations.xml)
 * is static; TestMiniBayStylizedParameters checks it against the table. The
 * cloud shadows' strength is in MiniBayCloudMapperParameters.h
 * (CloudShadowParameters).
 */
#ifndef MiniBayAtmosphereParameters_h
#define MiniBayAtmosphereParameters_h

#include "MiniBayParameter.h" // For minibay::Parameter

namespace minibay
{
/// vtkMiniBayAtmosphere's haze.
namespace HazeParameters
{
constexpr Parameter HazeDensity{ "HazeDensity", "density", "1/m", 2.0e-5, 0.0, 0.1, false,
  false };
constexpr Parameter HazeHeightFalloff{ "HazeHeightFalloff", "heightFalloff", "1/m", 5.0e-4, 0.0,
  0.1, false, false };

constexpr const Parameter* All[] = { &HazeDensity, &HazeHeightFalloff };
}
}

#endif
