// SPDX-License-Identifier: BSD-3-Clause
// vtkMiniBayMapLayerReader on bad input: a missing file, a file GDAL cannot
// read, an unknown layer, a bad attribute filter each fail with one error
// naming the file (and layer); bad features (unclosed, self-intersecting or
// two-point rings, a one-point line, non-finite coordinates, no geometry)
// are skipped and counted in one warning, the good ones kept.
#include "MiniBayMapTestUtilities.h"

#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkMiniBayMapLayerReader.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkTestErrorObserver.h"

#include <functional>

namespace
{
bool Fails(const std::function<void(vtkMiniBayMapLayerReader*)>& setup, const std::string& expect)
{
  vtkNew<vtkMiniBayMapLayerReader> reader;
  vtkNew<vtkTest::ErrorObserver> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  setup(reader);
  if (reader->GetExecutive()->Update())
  {
    std::cerr << "expected a failure mentioning '" << expect << "'\n";
    return false;
  }
  const std::string message = errors->GetErrorMessage();
  if (message.find(expect) == std::string::npos)
  {
    std::cerr << "expected '" << expect << "' in: " << message << "\n";
    return false;
  }
  std::cout << "ok: " << message.substr(message.find('\n') + 1) << "\n";
  return true;
}

const char* const Good =
  R"({"type":"Feature","properties":{"k":1},"geometry":{"type":"Polygon","coordinates":[[[-122.40,37.75],[-122.39,37.75],[-122.39,37.76],[-122.40,37.75]]]}})";
}

int TestMiniBayMapLayerReaderBadInput(int, char*[])
{
  const std::string missing = minibay_test::Temp("no_such_layer.geojson");
  MINIBAY_CHECK(Fails([&](vtkMiniBayMapLayerReader* r) { r->SetFileName(missing.c_str()); },
    missing + ": file not found"));
  const std::string garbage = minibay_test::WriteTemp("map_garbage.geojson", "{\"type\": \"FeatureColl");
  MINIBAY_CHECK(Fails([&](vtkMiniBayMapLayerReader* r) { r->SetFileName(garbage.c_str()); },
    garbage + ": cannot open as a map layer (GDAL: "));
  const std::string good = minibay_test::WriteTemp("map_good.geojson",
    std::string(R"({"type":"FeatureCollection","name":"good","features":[)") + Good + "]}");
  MINIBAY_CHECK(Fails(
    [&](vtkMiniBayMapLayerReader* r) {
      r->SetFileName(good.c_str());
      r->SetLayerName("roads");
    },
    good + ": no layer 'roads' (layers: good)"));
  MINIBAY_CHECK(Fails(
    [&](vtkMiniBayMapLayerReader* r) {
      r->SetFileName(good.c_str());
      r->SetAttributeFilter("k = = 1");
    },
    good + ": layer 'good': bad AttributeFilter 'k = = 1'"));
  MINIBAY_CHECK(Fails(
    [&](vtkMiniBayMapLayerReader* r) {
      r->SetFileName(good.c_str());
      r->SetLonLatBox(-122.3, 37.7, -122.4, 37.8);
    },
    "must be west < east"));
  const std::string osm = minibay_test::Env("MINIBAY_OSM_DIR");
  if (!osm.empty())
  {
    MINIBAY_CHECK(Fails(
      [&](vtkMiniBayMapLayerReader* r) {
        r->SetFileName((osm + "/tiles").c_str());
        r->SetLayerName("buildings");
        r->SetLonLatBox(-122.40, 37.78, -122.39, 37.79);
      },
      osm + "/tiles: no layer 'buildings'"));
  }

  // Bad features: skipped, counted once.
  const std::string bad = minibay_test::WriteTemp("map_bad_features.geojson",
    std::string(R"({"type":"FeatureCollection","name":"bad","features":[)") + Good + "," +
      // unclosed ring
      R"({"type":"Feature","properties":{},"geometry":{"type":"Polygon","coordinates":[[[-122.40,37.75],[-122.39,37.75],[-122.39,37.76],[-122.40,37.76]]]}},)"
      // self-intersecting (bow tie)
      R"({"type":"Feature","properties":{},"geometry":{"type":"Polygon","coordinates":[[[-122.40,37.75],[-122.39,37.76],[-122.39,37.75],[-122.40,37.76],[-122.40,37.75]]]}},)"
      // two distinct points
      R"({"type":"Feature","properties":{},"geometry":{"type":"Polygon","coordinates":[[[-122.40,37.75],[-122.39,37.75],[-122.40,37.75],[-122.40,37.75]]]}},)"
      // a one-point line
      R"({"type":"Feature","properties":{},"geometry":{"type":"LineString","coordinates":[[-122.40,37.75],[-122.40,37.75]]}},)"
      // a non-finite coordinate
      R"({"type":"Feature","properties":{},"geometry":{"type":"Point","coordinates":[-122.40,1e999]}},)"
      // a latitude beyond Web Mercator
      R"({"type":"Feature","properties":{},"geometry":{"type":"Point","coordinates":[-122.40,89.5]}},)"
      // no geometry
      R"({"type":"Feature","properties":{},"geometry":null},)" +
      Good + "]}");
  vtkNew<vtkMiniBayMapLayerReader> reader;
  vtkNew<vtkTest::ErrorObserver> warnings;
  reader->AddObserver(vtkCommand::WarningEvent, warnings);
  reader->SetFileName(bad.c_str());
  reader->Update();
  std::cout << "warning: " << warnings->GetWarningMessage() << "\n";
  MINIBAY_CHECK(reader->GetNumberOfFeatures() == 2);
  MINIBAY_CHECK(reader->GetNumberOfSkippedFeatures() == 7);
  MINIBAY_CHECK(minibay_test::Count(warnings->GetWarningMessage(), "Warning: In") == 1);
  MINIBAY_CHECK(warnings->GetWarningMessage().find("skipped 7 invalid feature(s)") != std::string::npos);
  MINIBAY_CHECK(warnings->GetWarningMessage().find(bad) != std::string::npos);
  MINIBAY_CHECK(reader->GetOutput()->GetNumberOfPolys() == 2);
  return EXIT_SUCCESS;
}
