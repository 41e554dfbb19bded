// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayStyle.h
 * @brief Stylized shading in scene files: parse a `style` value, pick the mapper.
 *
 * Any section whose objects take a `style` key calls ParseStyle() (or
 * ParseOptionalStyle()) from its Parse(), then MakeStyledMapper(style, context)
 * from its Build(): the object's own style wins, else the scene's top-level
 * `style` (the default), else VTK's stock mapper. A style is either a name
 * ("stock", "blinn-phong", "cel", "edge", "outline", "pixel") or an object
 * {"name": ..., parameters...}; docs/scene-format.md lists the parameters.
 * Every error names the file and the field.
 */
#ifndef MiniBayStyle_h
#define MiniBayStyle_h

#include "MiniBayJson.h"

#include <vtkMiniBayStylizedShading.h>
#include <vtkSmartPointer.h>

#include <optional>
#include <string>

class vtkPolyDataMapper;

namespace minibay
{
struct SceneContext;

/// One object's (or the scene's default) style.
struct StyleSettings
{
  /// Null for "stock" (VTK's own vtkPolyDataMapper); else the style and its parameters.
  vtkSmartPointer<vtkMiniBayStylizedShading> Shading;
  /// The name as written ("stock", "cel", ...).
  std::string Name = "stock";
};

/// Parse a style value found at `path` (e.g. "terrain.style"); throws SceneError.
StyleSettings ParseStyle(const nlohmann::json& value, const std::string& path,
  const JsonReader& reader);

/// ParseStyle(obj[key]) when obj has the key, else nothing.
std::optional<StyleSettings> ParseOptionalStyle(const nlohmann::json& obj, const char* key,
  const std::string& path, const JsonReader& reader);

/// The style that applies: `own` if given, else the scene default, else stock.
const StyleSettings& ResolveStyle(
  const std::optional<StyleSettings>& own, const SceneContext& context);

/**
 * A new mapper for a style: a vtkMiniBayStylizedMapper with a copy of the
 * style's settings, or a plain vtkPolyDataMapper for "stock".
 */
vtkSmartPointer<vtkPolyDataMapper> MakeStyledMapper(const StyleSettings& style);

/// MakeStyledMapper(ResolveStyle(own, context)).
vtkSmartPointer<vtkPolyDataMapper> MakeStyledMapper(
  const std::optional<StyleSettings>& own, const SceneContext& context);
}

#endif
