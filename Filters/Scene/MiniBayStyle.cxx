// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayStyle.h"

#include "MiniBayScene.h"

#include <MiniBayStylizedParameters.h>
#include <vtkMiniBayStylizedMapper.h>
#include <vtkMiniBayStylizedShading.h>
#include <vtkPolyDataMapper.h>

namespace minibay
{
namespace
{
const std::string StyleNames = "stock, blinn-phong, cel, edge, outline, pixel";

/// The style's name: the value itself, or its "name".
std::string StyleName(const nlohmann::json& value, const std::string& path, const JsonReader& reader)
{
  if (value.is_string())
  {
    return value.get<std::string>();
  }
  if (!value.is_object())
  {
    reader.Fail(path, "expected a style name (" + StyleNames + ") or an object with \"name\"");
  }
  if (!value.contains("name") || !value.at("name").is_string())
  {
    reader.Fail(JsonReader::Join(path, "name"), "required: the style's name (" + StyleNames + ")");
  }
  return value.at("name").get<std::string>();
}

void ParseCel(const nlohmann::json& value, const std::string& path, const JsonReader& reader,
  vtkMiniBayStylizedShading* s)
{
  reader.CheckKeys(value, path, { "name", "thresholds", "factors" });
  if (value.contains("thresholds"))
  {
    double t[3];
    reader.Vector(value, "thresholds", path, t, 3);
    const std::string field = JsonReader::Join(path, "thresholds");
    for (double v : t)
    {
      if (!(v >= 0.0 && v <= 1.0))
      {
        reader.Fail(field, "each threshold must be within [0, 1]");
      }
    }
    if (!(t[0] > t[1] && t[1] > t[2]))
    {
      reader.Fail(field, "thresholds out of order: they must decrease strictly, brightest "
                         "band first (e.g. [0.8, 0.5, 0.2])");
    }
    s->SetCelThresholds(t);
  }
  if (value.contains("factors"))
  {
    double f[4];
    reader.Vector(value, "factors", path, f, 4);
    for (double v : f)
    {
      if (!(v >= 0.0 && v <= 2.0))
      {
        reader.Fail(JsonReader::Join(path, "factors"), "each factor must be within [0, 2]");
      }
    }
    s->SetCelFactors(f);
  }
}

void ParseEdge(const nlohmann::json& value, const std::string& path, const JsonReader& reader,
  vtkMiniBayStylizedShading* s)
{
  reader.CheckKeys(value, path, { "name", "threshold", "width", "color" });
  s->SetEdgeThreshold(
    reader.Number(value, path, StylizedShadingParameters::EdgeThreshold, s->GetEdgeThreshold()));
  s->SetEdgeWidth(
    reader.Integer(value, path, StylizedShadingParameters::EdgeWidth, s->GetEdgeWidth()));
  double c[3] = { 0.0, 0.0, 0.0 };
  reader.Color(value, "color", path, c);
  s->SetEdgeColor(c);
}

void ParseOutline(const nlohmann::json& value, const std::string& path, const JsonReader& reader,
  vtkMiniBayStylizedShading* s)
{
  reader.CheckKeys(value, path, { "name", "range", "color" });
  if (value.contains("range"))
  {
    double r[2];
    reader.Vector(value, "range", path, r, 2);
    const std::string field = JsonReader::Join(path, "range");
    if (!(r[0] >= 0.0 && r[1] <= 1.0))
    {
      reader.Fail(field, "both edges must be within [0, 1]");
    }
    if (!(r[0] < r[1]))
    {
      reader.Fail(field, "range out of order: edge0 must be below edge1 (e.g. [0.2, 0.4])");
    }
    s->SetOutlineRange(r[0], r[1]);
  }
  double c[3] = { 0.0, 0.0, 0.0 };
  reader.Color(value, "color", path, c);
  s->SetOutlineColor(c);
}

/// A style object's parameters, by style.
void ParseParameters(const nlohmann::json& value, const std::string& path,
  const JsonReader& reader, vtkMiniBayStylizedShading* s)
{
  switch (s->GetStyle())
  {
    case vtkMiniBayStylizedShading::BLINN_PHONG:
      reader.CheckKeys(value, path, { "name" });
      break;
    case vtkMiniBayStylizedShading::CEL:
      ParseCel(value, path, reader, s);
      break;
    case vtkMiniBayStylizedShading::EDGE:
      ParseEdge(value, path, reader, s);
      break;
    case vtkMiniBayStylizedShading::OUTLINE:
      ParseOutline(value, path, reader, s);
      break;
    case vtkMiniBayStylizedShading::PIXEL:
      reader.CheckKeys(value, path, { "name", "size" });
      s->SetPixelSize(
        reader.Integer(value, path, StylizedShadingParameters::PixelSize, s->GetPixelSize()));
      break;
    default:
      break;
  }
}
}

StyleSettings ParseStyle(const nlohmann::json& value, const std::string& path,
  const JsonReader& reader)
{
  StyleSettings style;
  style.Name = StyleName(value, path, reader);
  const std::string& name = style.Name;
  const int id = vtkMiniBayStylizedShading::GetStyleFromName(name);
  if (name == "stock")
  {
    if (value.is_object())
    {
      reader.CheckKeys(value, path, { "name" });
    }
    return style;
  }
  if (id < 0)
  {
    reader.Fail(value.is_object() ? JsonReader::Join(path, "name") : path,
      "unknown style '" + name + "' (expected one of: " + StyleNames + ")");
  }
  style.Shading = vtkSmartPointer<vtkMiniBayStylizedShading>::New();
  style.Shading->SetStyle(id);
  if (value.is_object())
  {
    ParseParameters(value, path, reader, style.Shading);
  }
  return style;
}

std::optional<StyleSettings> ParseOptionalStyle(const nlohmann::json& obj, const char* key,
  const std::string& path, const JsonReader& reader)
{
  if (!obj.is_object() || !obj.contains(key))
  {
    return std::nullopt;
  }
  return ParseStyle(obj.at(key), JsonReader::Join(path, key), reader);
}

const StyleSettings& ResolveStyle(
  const std::optional<StyleSettings>& own, const SceneContext& context)
{
  static const StyleSettings stock;
  if (own)
  {
    return *own;
  }
  return context.DefaultStyle ? *context.DefaultStyle : stock;
}

vtkSmartPointer<vtkPolyDataMapper> MakeStyledMapper(const StyleSettings& style)
{
  if (!style.Shading)
  {
    // VTK's own lighting, through the stylized mapper so that the scene's
    // atmosphere (cloud shadows, haze) reaches stock objects too.
    auto stock = vtkSmartPointer<vtkMiniBayStylizedMapper>::New();
    stock->SetStyle(vtkMiniBayStylizedShading::STOCK);
    return stock;
  }
  auto mapper = vtkSmartPointer<vtkMiniBayStylizedMapper>::New();
  mapper->GetShading()->DeepCopy(style.Shading);
  return mapper;
}

vtkSmartPointer<vtkPolyDataMapper> MakeStyledMapper(
  const std::optional<StyleSettings>& own, const SceneContext& context)
{
  return MakeStyledMapper(ResolveStyle(own, context));
}
}
