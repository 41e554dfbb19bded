// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayLabelsParameters.h
 * @brief One table of the labels' numeric settings: name, unit, default, range.
 *
 * The numeric settings of vtkMiniBayLabels (its DeclutterDistance and its
 * vtkTextProperty) that the MiniBay Labels representation exposes:
 * vtkMiniBayLabels' set-clamp and the representation's setters clamp to
 * these ranges, and TestMiniBayStylizedParameters checks the ParaView XML
 * (Plugin/MiniBayRepresentations.xml, "Label" + the name) against them. The
 * scene file sizes its labels from the view and names the distance per
 * section (transit.stations.labelSpacing), so none has a scene-file key.
 */
#ifndef MiniBayLabelsParameters_h
#define MiniBayLabelsParameters_h

#include "MiniBayParameter.h" // For minibay::Parameter

namespace minibay
{
/// The MiniBay Labels representation's numeric settings.
namespace LabelsParameters
{
/// Ground (XY) distance below which the lower-priority label of two is dropped; 0 keeps all.
constexpr Parameter DeclutterDistance{ "DeclutterDistance", nullptr, "m", 0.0, 0.0, 1e6, false,
  false };
constexpr Parameter FontSize{ "FontSize", nullptr, "px", 12, 1, 512, true, false };
constexpr Parameter Opacity{ "Opacity", nullptr, "", 1.0, 0.0, 1.0, false, false };
constexpr Parameter BackgroundOpacity{ "BackgroundOpacity", nullptr, "", 0.0, 0.0, 1.0, false,
  false };

constexpr const Parameter* All[] = { &DeclutterDistance, &FontSize, &Opacity, &BackgroundOpacity };
}
}

#endif
