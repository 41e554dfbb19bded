// SPDX-License-Identifier: BSD-3-Clause
// The transit section on the project's tiny feed (Testing/Data/Input/gtfs/tiny,
// at sea level, no DEMs): station label sizes take the labels' table range
// (MiniBayLabelsParameters.h), and cars enlarged by trains.scale (10, as
// Data/scenes/bart-gtfs.json) never overlap: the reader clamps the scaled car
// length to 100 m, and the drawn cars (the model, or the plain box without
// one) follow the length it uses.
#include "MiniBayScene.h"
#include "MiniBayTestUtilities.h"
#include "MiniBayTransitSection.h"

#include <MiniBayLabelsParameters.h>
#include <vtkActor.h>
#include <vtkDataArray.h>
#include <vtkGlyph3DMapper.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>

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

/// transit.trains.maxSpeed reaches the GTFS reader; values beyond its table's range fail.
int CheckMaxSpeed()
{
  minibay::Scene scene;
  scene.Load(WriteScene("TransitMaxSpeed", "\"trains\": {\"maxSpeed\": 12.5}"));
  scene.BuildObjects();
  auto* transit = scene.FindSection<minibay::TransitSection>();
  MINIBAY_CHECK(transit && transit->GetReader()->GetMaxSpeed() == 12.5);
  MINIBAY_CHECK(LoadFails(WriteScene("TransitMaxSpeedHuge", "\"trains\": {\"maxSpeed\": 200}"),
    "transit.trains.maxSpeed: 200 is outside [0.1, 150]"));
  return EXIT_SUCCESS;
}

/// The drawn cars' extent along the track (+Y of the glyphs), the union of the parts'.
void DrawnExtent(minibay::TransitSection* transit, double& lo, double& hi)
{
  lo = HUGE_VAL;
  hi = -HUGE_VAL;
  for (const auto& actor : transit->GetCarActors())
  {
    // Only glyph cars have a source; the far level's line segments do not.
    auto* glyphs = vtkGlyph3DMapper::SafeDownCast(actor->GetMapper());
    if (!glyphs || !glyphs->GetSource())
    {
      continue;
    }
    double b[6];
    glyphs->GetSource()->GetBounds(b);
    lo = std::min(lo, b[2]);
    hi = std::max(hi, b[3]);
  }
}

/// A train of 10 cars standing at Beta at trains.scale 10: successive cars apart.
int CheckCarsApart(const std::string& name, const std::string& model)
{
  minibay::Scene scene;
  scene.Load(WriteScene(name, "\"trains\": {" + model + "\"cars\": 10, \"scale\": 10}"));
  scene.BuildObjects();
  scene.SetTime(8 * 3600.0 + 255.0); // 08:04:15, standing at Beta
  auto* transit = scene.FindSection<minibay::TransitSection>();
  MINIBAY_CHECK(transit && !transit->GetCarActors().empty());
  vtkPolyData* cars = transit->GetReader()->GetOutput(vtkMiniBayGTFSReader::CARS);
  MINIBAY_CHECK(cars->GetNumberOfPoints() == 10);
  vtkDataArray* index = cars->GetPointData()->GetArray("CarIndex");
  double lo, hi;
  DrawnExtent(transit, lo, hi);
  std::cout << name << ": cars drawn " << hi - lo << " m long, the reader's "
            << transit->GetReader()->GetCarLength() << " m\n";
  // 21.3 m x 10 is clamped to the reader's largest car, 100 m.
  MINIBAY_CHECK(transit->GetReader()->GetCarLength() == 100.0);
  for (vtkIdType i = 1; i < cars->GetNumberOfPoints(); ++i)
  {
    MINIBAY_CHECK(index->GetTuple1(i) == index->GetTuple1(i - 1) + 1);
    double a[3], b[3];
    cars->GetPoint(i - 1, a);
    cars->GetPoint(i, b);
    const double apart = std::hypot(b[0] - a[0], b[1] - a[1]);
    if (apart < hi - lo)
    {
      std::cerr << name << ": cars " << i - 1 << " and " << i << " are " << apart
                << " m apart but drawn " << hi - lo << " m long: they overlap\n";
      return EXIT_FAILURE;
    }
  }
  return EXIT_SUCCESS;
}
}

int TestMiniBayTransitScene(int, char*[])
{
  MINIBAY_CHECK(CheckLabelSizes() == EXIT_SUCCESS);
  MINIBAY_CHECK(CheckMaxSpeed() == EXIT_SUCCESS);
  MINIBAY_CHECK(CheckCarsApart("TransitScaledModel", "\"model\": \"car\", ") == EXIT_SUCCESS);
  MINIBAY_CHECK(CheckCarsApart("TransitScaledBox", "") == EXIT_SUCCESS);
  return EXIT_SUCCESS;
}
