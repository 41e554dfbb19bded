// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayLabelsParameters.h
 * @brief One table of the labels' numeric text settings: name, unit, default, range.
 *
 * The text settings of vtkMiniBayLabels (its vtkTextProperty) that the
 * MiniBay Labels representation exposes: the representation's setters
 * clamp to these ranges, and TestMiniBayStylizedParameters checks the
 * ParaView XML (Plugin/MiniBayRepresentations.xml, "Label" + the name)
 * against them. The scene file sizes its labels from the view (see the map
 * and transit sections), so none has a scene-file key.
 */
#ifndef MiniBayLabelsParameters_h
#define MiniBayLabelsParameters_h

#include "MiniBayParameter.h" // For minibay::Parameter

namespace minibay
{
/// The MiniBay Labels representation's numeric text settings.
namespace LabelsParameters
{
constexpr Parameter FontSize{ "FontSize", nullptr, "px", 12, 1, 512, true, false };
constexpr Parameter Opacity{ "Opacity", nullptr, "", 1.0, 0.0, 1.0, false, false };
constexpr Parameter BackgroundOpacity{ "BackgroundOpacity", nullptr, "", 0.0, 0.0, 1.0, false,
  false };

constexpr const Parameter* All[] = { &FontSize, &Opacity, &BackgroundOpacity };
}
}

#endif
