// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayCloudRendering.h
 * @brief The `rendering` object of a scene's clouds: vtkMiniBayCloudMapper settings.
 *
 * ```json
 * "rendering": { "steps": 100, "maxSteps": 8192, "lighting": "densityDrop",
 *                "dithering": true, "bounds": "sphere" }
 * ```
 * docs/scene-format.md documents each field.
 */
#ifndef MiniBayCloudRendering_h
#define MiniBayCloudRendering_h

#include "MiniBayJson.h"

#include <MiniBayCloudMapperParameters.h>

#include <string>

class vtkMiniBayCloudMapper;

namespace minibay
{
struct CloudRenderSettings
{
  /// Steps across a cloud's diameter (vtkMiniBayCloudMapper::SetSteps; the mapper's default).
  int Steps = CloudMapperParameters::Steps.IntDefault();
  /// MaximumNumberOfSteps: the scene file's own default, above the mapper's
  /// (a field's rays cross many clouds).
  int MaxSteps = 8192;
  bool PhysicallyBased = false;
  bool Dithering = true;
  bool Box = false;

  /// Parse `value` (an object) at `path`; throws SceneError naming file and field.
  void Parse(const nlohmann::json& value, const JsonReader& reader, const std::string& path);
  /// Apply to a mapper; `radius` is a typical cloud radius (meters), the mapper's reference length.
  void Apply(vtkMiniBayCloudMapper* mapper, double radius) const;
};
}

#endif
