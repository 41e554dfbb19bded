// SPDX-License-Identifier: BSD-3-Clause
// The scene-file style parser: names and objects, the default style, the
// mapper each style picks, and a one-line error naming file and field for
// every kind of bad input.
#include "MiniBayScene.h"
#include "MiniBayStyle.h"
#include "MiniBayTestUtilities.h"

#include <vtkMiniBayStylizedMapper.h>
#include <vtkPolyDataMapper.h>

namespace
{
/// True when parsing `text` fails with a message containing `expected`.
bool Fails(const char* text, const std::string& expected)
{
  const minibay::JsonReader reader("scene.json");
  try
  {
    minibay::ParseStyle(nlohmann::json::parse(text), "models[2].style", reader);
  }
  catch (const minibay::SceneError& e)
  {
    const std::string msg = e.what();
    if (msg.find(expected) != std::string::npos && msg.find('\n') == std::string::npos)
    {
      return true;
    }
    std::cerr << "for " << text << ": got '" << msg << "', expected '" << expected << "'\n";
    return false;
  }
  std::cerr << "for " << text << ": no error, expected '" << expected << "'\n";
  return false;
}

minibay::StyleSettings Parse(const char* text)
{
  const minibay::JsonReader reader("scene.json");
  return minibay::ParseStyle(nlohmann::json::parse(text), "style", reader);
}
}

int TestStylizedSceneStyle(int, char*[])
{
  using minibay::StyleSettings;
  // Names and objects.
  MINIBAY_CHECK(!Parse("\"stock\"").Shading);
  MINIBAY_CHECK(!Parse("{\"name\": \"stock\"}").Shading);
  MINIBAY_CHECK(Parse("\"cel\"").Shading->GetStyle() == vtkMiniBayStylizedShading::CEL);
  MINIBAY_CHECK(Parse("\"blinn-phong\"").Shading->GetStyle() == 0);
  const StyleSettings pixel = Parse("{\"name\": \"pixel\", \"size\": 4}");
  MINIBAY_CHECK(pixel.Shading->GetStyle() == vtkMiniBayStylizedShading::PIXEL);
  MINIBAY_CHECK(pixel.Shading->GetPixelSize() == 4);
  const StyleSettings cel = Parse(
    "{\"name\": \"cel\", \"thresholds\": [0.9, 0.6, 0.3], \"factors\": [1, 0.8, 0.6, 0.4]}");
  MINIBAY_CHECK(cel.Shading->GetCelThresholds()[1] == 0.6);
  MINIBAY_CHECK(cel.Shading->GetCelFactors()[3] == 0.4);
  const StyleSettings edge =
    Parse("{\"name\": \"edge\", \"threshold\": 0.4, \"width\": 2, \"color\": [0.1, 0.2, 0.3]}");
  MINIBAY_CHECK(edge.Shading->GetEdgeThreshold() == 0.4 && edge.Shading->GetEdgeWidth() == 2);
  MINIBAY_CHECK(edge.Shading->GetEdgeColor()[2] == 0.3);
  const StyleSettings outline =
    Parse("{\"name\": \"outline\", \"range\": [0.05, 0.1], \"color\": [1, 1, 1]}");
  MINIBAY_CHECK(outline.Shading->GetOutlineRange()[0] == 0.05);
  MINIBAY_CHECK(outline.Shading->GetOutlineColor()[0] == 1.0);

  // Bad input: each error names the file and the field.
  MINIBAY_CHECK(Fails("\"toon\"", "scene.json: models[2].style: unknown style 'toon'"));
  MINIBAY_CHECK(Fails("{\"name\": \"toon\"}", "scene.json: models[2].style.name: unknown style"));
  MINIBAY_CHECK(Fails("{\"size\": 3}", "models[2].style.name: required"));
  MINIBAY_CHECK(Fails("5", "models[2].style: expected a style name"));
  MINIBAY_CHECK(Fails("{\"name\": \"pixel\", \"size\": 0}", "models[2].style.size"));
  MINIBAY_CHECK(Fails("{\"name\": \"pixel\", \"size\": 2.5}", "models[2].style.size"));
  MINIBAY_CHECK(Fails("{\"name\": \"cel\", \"thresholds\": [0.2, 0.5, 0.8]}",
    "models[2].style.thresholds: thresholds out of order"));
  MINIBAY_CHECK(Fails("{\"name\": \"cel\", \"thresholds\": [0.9, 0.5]}", "models[2].style.thresholds"));
  MINIBAY_CHECK(Fails("{\"name\": \"cel\", \"thresholds\": [1.5, 0.5, 0.2]}",
    "models[2].style.thresholds: each threshold must be within [0, 1]"));
  MINIBAY_CHECK(Fails("{\"name\": \"cel\", \"factors\": [1, 1, 1, -1]}", "models[2].style.factors"));
  MINIBAY_CHECK(Fails("{\"name\": \"outline\", \"range\": [0.5, 0.2]}",
    "models[2].style.range: range out of order"));
  MINIBAY_CHECK(Fails("{\"name\": \"edge\", \"width\": 0}", "models[2].style.width"));
  MINIBAY_CHECK(Fails("{\"name\": \"edge\", \"threshold\": -1}", "models[2].style.threshold"));
  MINIBAY_CHECK(Fails("{\"name\": \"edge\", \"color\": [0, 0, 2]}", "models[2].style.color[2]"));
  MINIBAY_CHECK(Fails("{\"name\": \"pixel\", \"thresholds\": [0.9, 0.5, 0.2]}", "thresholds"));
  MINIBAY_CHECK(Fails("{\"name\": \"stock\", \"size\": 3}", "size"));

  // Resolution: own style, else the scene default, else stock.
  minibay::SceneContext context;
  MINIBAY_CHECK(!minibay::ResolveStyle(std::nullopt, context).Shading);
  context.DefaultStyle = std::make_shared<const StyleSettings>(pixel);
  MINIBAY_CHECK(minibay::ResolveStyle(std::nullopt, context).Shading == pixel.Shading);
  MINIBAY_CHECK(minibay::ResolveStyle(cel, context).Shading == cel.Shading);

  // Mappers: stock keeps VTK's own lighting (the stylized mapper's stock style,
  // which adds only the scene's atmosphere); a style gets a stylized mapper
  // with a copy of the settings.
  vtkSmartPointer<vtkPolyDataMapper> stock = minibay::MakeStyledMapper(Parse("\"stock\""));
  auto* stockMapper = vtkMiniBayStylizedMapper::SafeDownCast(stock);
  MINIBAY_CHECK(stockMapper && stockMapper->GetStyle() == vtkMiniBayStylizedShading::STOCK);
  vtkSmartPointer<vtkPolyDataMapper> defaultMapper = minibay::MakeStyledMapper(std::nullopt, context);
  auto* pixelMapper = vtkMiniBayStylizedMapper::SafeDownCast(defaultMapper);
  MINIBAY_CHECK(pixelMapper && pixelMapper->GetStyle() == vtkMiniBayStylizedShading::PIXEL);
  MINIBAY_CHECK(pixelMapper->GetShading()->GetPixelSize() == 4);
  MINIBAY_CHECK(pixelMapper->GetShading() != pixel.Shading.Get());
  return EXIT_SUCCESS;
}
