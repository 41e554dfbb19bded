// SPDX-License-Identifier: BSD-3-Clause
// vtkMiniBayBuildings on hostile values: one absurd height (1e30, infinite,
// negative) is ignored with a warning, so the other buildings keep their
// place and the city its bounds; a height column that OGR typed as text
// (one "abc") is parsed per value ("12", "12 m"); a NaN coordinate skips
// its footprint; a footprint of 1,000,000 vertices is simplified (with a
// warning) and extruded in seconds, not the minutes the quadratic
// triangulation takes. One warning per run.
#include "MiniBayMapTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkMath.h"
#include "vtkMiniBayBuildings.h"
#include "vtkMiniBayMapLayerReader.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTestErrorObserver.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

namespace
{
std::string Square(double lon, double lat, const std::string& height)
{
  const double d = 0.0002;
  std::ostringstream s;
  s.precision(10);
  s << R"({"type":"Feature","properties":{"render_height":)" << height
    << R"(},"geometry":{"type":"Polygon","coordinates":[[[)" << lon << "," << lat << "],[" << lon + d << "," << lat
    << "],[" << lon + d << "," << lat + d << "],[" << lon << "," << lat + d << "],[" << lon << "," << lat
    << "]]]}}";
  return s.str();
}

/// Reads a GeoJSON text and extrudes it on flat ground; warnings into `warnings`.
vtkSmartPointer<vtkMiniBayBuildings> Extrude(
  const std::string& name, const std::string& features, vtkTest::ErrorObserver* warnings)
{
  const std::string file = minibay_test::WriteTemp(
    name, R"({"type":"FeatureCollection","features":[)" + features + "]}");
  vtkNew<vtkMiniBayMapLayerReader> reader;
  reader->SetFileName(file.c_str());
  auto buildings = vtkSmartPointer<vtkMiniBayBuildings>::New();
  buildings->AddObserver(vtkCommand::WarningEvent, warnings);
  buildings->SetInputConnection(reader->GetOutputPort());
  buildings->Update();
  return buildings;
}

/// Height of each building (by BuildingId) in the output.
std::map<vtkIdType, double> Heights(vtkPolyData* out)
{
  std::map<vtkIdType, double> h;
  vtkDataArray* id = out->GetCellData()->GetArray("BuildingId");
  vtkDataArray* height = out->GetCellData()->GetArray("Height");
  for (vtkIdType c = 0; id && height && c < out->GetNumberOfCells(); ++c)
  {
    h[static_cast<vtkIdType>(id->GetTuple1(c))] = height->GetTuple1(c);
  }
  return h;
}
}

int TestMiniBayBuildingsHostileInput(int, char*[])
{
  // Absurd heights: ignored (drawn at the default), the city's bounds intact.
  {
    vtkNew<vtkTest::ErrorObserver> warnings;
    auto b = Extrude("buildings_absurd.geojson",
      Square(-122.400, 37.78, "20") + "," + Square(-122.399, 37.78, "1e30") + "," +
        Square(-122.398, 37.78, "-5") + "," + Square(-122.397, 37.78, "1e999") + "," +
        Square(-122.396, 37.78, "30"),
      warnings);
    std::cout << "warning: " << warnings->GetWarningMessage() << "\n";
    const auto h = Heights(b->GetOutput());
    MINIBAY_CHECK(b->GetNumberOfBuildings() == 5 && b->GetNumberOfSkippedBuildings() == 0);
    MINIBAY_CHECK(h.at(0) == 20.0 && h.at(4) == 30.0);
    MINIBAY_CHECK_NEAR(h.at(1), 3.66, 1e-5);
    MINIBAY_CHECK_NEAR(h.at(2), 3.66, 1e-5);
    MINIBAY_CHECK_NEAR(h.at(3), 3.66, 1e-5);
    double bounds[6];
    b->GetOutput()->GetBounds(bounds);
    MINIBAY_CHECK(bounds[5] - bounds[4] < 31.0);
    MINIBAY_CHECK(minibay_test::Count(warnings->GetWarningMessage(), "Warning: In") == 1);
    MINIBAY_CHECK(warnings->GetWarningMessage().find(
                    "3 render_height value(s) not a height in (0, 1000] m ignored, drawn at 3.66 m "
                    "(features 1, 2, 3)") != std::string::npos);
    vtkNew<vtkStringArray> lines;
    b->GetWarnings(lines);
    MINIBAY_CHECK(lines->GetNumberOfValues() == 1);
  }
  // One text value: OGR types the column as text; numbers in text are kept.
  {
    vtkNew<vtkTest::ErrorObserver> warnings;
    auto b = Extrude("buildings_text_height.geojson",
      Square(-122.400, 37.78, "20") + "," + Square(-122.399, 37.78, "\"abc\"") + "," +
        Square(-122.398, 37.78, "\"12\"") + "," + Square(-122.397, 37.78, "\" 12.5 m \"") + "," +
        Square(-122.396, 37.78, "\"\"") + "," + Square(-122.395, 37.78, "\"7 ft\""),
      warnings);
    std::cout << "warning: " << warnings->GetWarningMessage() << "\n";
    const auto h = Heights(b->GetOutput());
    MINIBAY_CHECK(b->GetNumberOfBuildings() == 6);
    MINIBAY_CHECK(h.at(0) == 20.0 && h.at(2) == 12.0 && h.at(3) == 12.5);
    MINIBAY_CHECK_NEAR(h.at(1), 3.66, 1e-5);
    MINIBAY_CHECK_NEAR(h.at(4), 3.66, 1e-5);
    MINIBAY_CHECK_NEAR(h.at(5), 3.66, 1e-5);
    MINIBAY_CHECK(minibay_test::Count(warnings->GetWarningMessage(), "Warning: In") == 1);
    MINIBAY_CHECK(warnings->GetWarningMessage().find(
                    "2 render_height value(s) not a number ignored, drawn at 3.66 m (features 1, 5)") !=
      std::string::npos);
  }
  // A NaN coordinate (not from a reader: vtkPolyData built here).
  {
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> polys;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (int k = 0; k < 2; ++k)
    {
      const double x = 100.0 * k;
      const vtkIdType ids[4] = { points->InsertNextPoint(x, 0, 0), points->InsertNextPoint(x + 10, 0, 0),
        points->InsertNextPoint(x + 10, k ? nan : 10.0, 0), points->InsertNextPoint(x, 10, 0) };
      polys->InsertNextCell(4, ids);
    }
    vtkNew<vtkPolyData> pd;
    pd->SetPoints(points);
    pd->SetPolys(polys);
    vtkNew<vtkMiniBayBuildings> b;
    vtkNew<vtkTest::ErrorObserver> warnings;
    b->AddObserver(vtkCommand::WarningEvent, warnings);
    b->SetInputData(pd);
    b->Update();
    std::cout << "warning: " << warnings->GetWarningMessage() << "\n";
    MINIBAY_CHECK(b->GetNumberOfBuildings() == 1 && b->GetNumberOfSkippedBuildings() == 1);
    MINIBAY_CHECK(warnings->GetWarningMessage().find("1 with a non-finite coordinate (feature 1)") !=
      std::string::npos);
    double bounds[6];
    b->GetOutput()->GetBounds(bounds);
    MINIBAY_CHECK(std::isfinite(bounds[0] + bounds[1] + bounds[2] + bounds[3]) && bounds[1] <= 10.0);
  }
  // A gear of 1,000,000 vertices (not convex: the triangulator's case).
  {
    const int n = 1000000;
    vtkNew<vtkPoints> points;
    points->SetNumberOfPoints(n);
    vtkNew<vtkIdList> ids;
    ids->SetNumberOfIds(n);
    for (int i = 0; i < n; ++i)
    {
      const double a = 2.0 * vtkMath::Pi() * i / n, r = (i % 2) ? 99.0 : 100.0;
      points->SetPoint(i, r * std::cos(a), r * std::sin(a), 0.0);
      ids->SetId(i, i);
    }
    vtkNew<vtkCellArray> polys;
    polys->InsertNextCell(ids);
    vtkNew<vtkDoubleArray> height;
    height->SetName("render_height");
    height->InsertNextValue(25.0);
    vtkNew<vtkPolyData> pd;
    pd->SetPoints(points);
    pd->SetPolys(polys);
    pd->GetCellData()->AddArray(height);
    vtkNew<vtkMiniBayBuildings> b;
    vtkNew<vtkTest::ErrorObserver> warnings;
    b->AddObserver(vtkCommand::WarningEvent, warnings);
    b->SetInputData(pd);
    const auto start = std::chrono::steady_clock::now();
    b->Update();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "1,000,000-vertex footprint: " << seconds << " s, " << b->GetOutput()->GetNumberOfCells()
              << " cells; warning: " << warnings->GetWarningMessage() << "\n";
    MINIBAY_CHECK(b->GetNumberOfBuildings() == 1);
    // Triangulated after simplification: walls and roof of at most 2048
    // vertices (the quadratic triangulator on a million would take hours;
    // ctest's time-out ends such a regression).
    MINIBAY_CHECK(b->GetOutput()->GetNumberOfCells() <= 3 * 2048);
    MINIBAY_CHECK(warnings->GetWarningMessage().find("1 footprint(s) of more than 2048 vertices simplified") !=
      std::string::npos);
    // The roof still covers the gear's disk (about pi 99.5^2 m^2): walls plus a full roof.
    double bounds[6];
    b->GetOutput()->GetBounds(bounds);
    MINIBAY_CHECK(bounds[1] - bounds[0] > 198.0 && bounds[5] == 25.0);
  }
  return EXIT_SUCCESS;
}
