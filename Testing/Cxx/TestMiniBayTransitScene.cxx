// SPDX-License-Identifier: BSD-3-Clause
// The transit section on the project's tiny feed (Testing/Data/Input/gtfs/tiny,
// at sea level, no DEMs): station label sizes take the labels' table range
// (MiniBayLabelsParameters.h).
#include "MiniBayScene.h"
#include "MiniBayTestUtilities.h"
#include "MiniBayTransitSection.h"

#include <MiniBayLabelsParameters.h>

#include <fstream>
#include <iostream>
#include <string>

namespace
{
using namespace minibay_test;

/// A scene on the tiny feed with `transit` extra keys (JSON members after "feed").
std::string WriteScene(const std::string& name, const std::string& transit)
{
  const std::string path = Temp(name + ".json");
  std::ofstream(path) << R"({"origin": {"lon": -122.4375, "lat": 37.75, "alt": 0},
  "camera": {"eye": {"lon": -122.44, "lat": 37.735, "alt": 1500}, "lookAt": {"lon": -122.44, "lat": 37.75, "alt": 0}},
  "time": {"start": "08:04:15", "date": "2024-07-03", "timeZone": "America/Los_Angeles"},
  "models": [{"id": "car", "file": ")"
                      << Env("MINIBAY_SOURCE_DIR") << R"(/Data/models/bart_car.glb", "show": false}],
  "transit": {"feed": ")"
                      << Env("MINIBAY_TEST_INPUT_DIR") << R"(/gtfs/tiny", "altitude": "sea")"
                      << (transit.empty() ? "" : ", ") << transit << "}}\n";
  return path;
}

/// Whether loading `path` fails with a message containing `expect`.
bool LoadFails(const std::string& path, const std::string& expect)
{
  try
  {
    minibay::Scene scene;
    scene.Load(path);
  }
  catch (const minibay::SceneError& e)
  {
    if (std::string(e.what()).find(expect) != std::string::npos)
    {
      return true;
    }
    std::cerr << "expected '" << expect << "' in: " << e.what() << "\n";
    return false;
  }
  std::cerr << path << ": loaded, expected a failure mentioning '" << expect << "'\n";
  return false;
}

/// Station labels: any size of the labels' table, nothing beyond it.
int CheckLabelSizes()
{
  namespace L = minibay::LabelsParameters;
  const std::string size = "\"stations\": {\"labelSize\": ";
  minibay::Scene largest;
  largest.Load(WriteScene("TransitLabelMax", size + std::to_string(L::FontSize.IntMax()) + "}"));
  minibay::Scene smallest;
  smallest.Load(WriteScene("TransitLabelMin", size + std::to_string(L::FontSize.IntMin()) + "}"));
  MINIBAY_CHECK(LoadFails(WriteScene("TransitLabelHuge", size + "513}"),
    "transit.stations.labelSize: 513 is outside [1, 512]"));
  MINIBAY_CHECK(LoadFails(
    WriteScene("TransitLabelZero", size + "0}"), "transit.stations.labelSize: 0 is outside [1, 512]"));
  return EXIT_SUCCESS;
}
}

int TestMiniBayTransitScene(int, char*[])
{
  MINIBAY_CHECK(CheckLabelSizes() == EXIT_SUCCESS);
  return EXIT_SUCCESS;
}
