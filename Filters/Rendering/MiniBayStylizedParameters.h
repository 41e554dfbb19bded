// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayStylizedParameters.h
 * @brief One table of the stylized shading's numeric parameters: name, key, unit, default, range.
 *
 * Each numeric parameter of vtkMiniBayStylizedShading is one fact here,
 * read by every place that needs it: the shading's defaults and set-clamps
 * (vtkSetClampMacro with the table's Min and Max), the scene file's style
 * checks (`{"name": "edge", "threshold", "width"}`, `{"name": "pixel",
 * "size"}`) and the documentation (docs/stylized.md). The ParaView XML
 * (Plugin/MiniBayRepresentations.xml, the Stylized Surface representation)
 * is static; TestMiniBayStylizedParameters parses it and checks that each
 * property's default and range domain equal the table.
 */
#ifndef MiniBayStylizedParameters_h
#define MiniBayStylizedParameters_h

#include "MiniBayParameter.h" // For minibay::Parameter

namespace minibay
{
/// vtkMiniBayStylizedShading's numeric parameters.
namespace StylizedShadingParameters
{
constexpr Parameter EdgeThreshold{ "EdgeThreshold", "threshold", "", 0.2, 0.001, 2.0, false,
  false };
constexpr Parameter EdgeWidth{ "EdgeWidth", "width", "px", 1, 1, 16, true, false };
constexpr Parameter PixelSize{ "PixelSize", "size", "px", 10, 1, 256, true, false };

constexpr const Parameter* All[] = { &EdgeThreshold, &EdgeWidth, &PixelSize };
}
}

#endif
