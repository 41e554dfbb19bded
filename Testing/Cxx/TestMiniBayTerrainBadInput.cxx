// SPDX-License-Identifier: BSD-3-Clause
// vtkMiniBayTerrainSource on bad input: every case fails the request with
// one error naming the file and the field, and never crashes or hangs.
#include "MiniBayFailedRequest.h"
#include "MiniBayTestUtilities.h"

#include "vtkExecutive.h"
#include "vtkMiniBayTerrainSource.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkTestErrorObserver.h"

#include <fstream>
#include <sstream>
#include <vector>

namespace
{
std::string ReadAll(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string Write(const std::string& name, const std::string& bytes)
{
  const std::string path = minibay_test::Temp(name);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
  return path;
}

/// Runs the source on the files; passes when it fails with every expected word.
bool ExpectFailure(const std::vector<std::string>& files, const std::vector<std::string>& words)
{
  vtkNew<vtkMiniBayTerrainSource> terrain;
  for (const auto& f : files)
  {
    terrain->AddFileName(f.c_str());
  }
  return minibay_test::ExpectFailedRequest(terrain, words);
}
}

int TestMiniBayTerrainBadInput(int argc, char* argv[])
{
  const std::string north = minibay_test::Dem(argc, argv, "sf_north.dem");
  const std::string south = minibay_test::Dem(argc, argv, "sf_south.dem");
  if (north.empty() || south.empty())
  {
    return minibay_test::Skip;
  }
  const std::string good = ReadAll(north);
  auto patched = [&good](size_t offset, const std::string& field) {
    std::string b = good;
    b.replace(offset, field.size(), field);
    return b;
  };

  // Missing file; no file at all.
  MINIBAY_CHECK(ExpectFailure({ "/nonexistent/sf_north.dem" }, { "/nonexistent/sf_north.dem", "not found" }));
  MINIBAY_CHECK(ExpectFailure({}, { "FileNames", "no DEM" }));
  // Empty and truncated files.
  const std::string empty = Write("empty.dem", "");
  MINIBAY_CHECK(ExpectFailure({ empty }, { empty, "truncated" }));
  const std::string shortHeader = Write("short_header.dem", good.substr(0, 600));
  MINIBAY_CHECK(ExpectFailure({ shortHeader }, { shortHeader, "Record A" }));
  const std::string truncated = Write("truncated.dem", good.substr(0, 1024 * 40));
  MINIBAY_CHECK(ExpectFailure({ truncated }, { truncated, "Record B profile", "truncated" }));
  const std::string midProfile = Write("mid_profile.dem", good.substr(0, 1024 * 2 + 300));
  MINIBAY_CHECK(ExpectFailure({ midProfile }, { midProfile, "Record B profile" }));
  // Corrupt fields.
  const std::string badZone = Write("bad_zone.dem", patched(162, "    XX"));
  MINIBAY_CHECK(ExpectFailure({ badZone }, { badZone, "Record A zone", "XX" }));
  const std::string badCorner = Write("bad_corner.dem", patched(546, "  5.4404874200000nonsense"));
  MINIBAY_CHECK(ExpectFailure({ badCorner }, { badCorner, "corner easting" }));
  const std::string badElev = Write("bad_elevation.dem", patched(1024 + 144, "abcdef"));
  MINIBAY_CHECK(ExpectFailure({ badElev }, { badElev, "Record B profile 1", "elevation" }));
  const std::string badCount = Write("bad_count.dem", patched(1024 + 12, "999999"));
  MINIBAY_CHECK(ExpectFailure({ badCount }, { badCount, "Record B profile 1" }));
  const std::string text = Write("not_a_dem.dem", std::string(2000, 'x').replace(100, 1, "\n"));
  MINIBAY_CHECK(ExpectFailure({ text }, { text, "line break" }));
  // Ground systems we do not support.
  const std::string geographic = Write("geographic.dem", patched(156, "     0"));
  MINIBAY_CHECK(ExpectFailure({ geographic }, { geographic, "geographic", "only UTM" }));
  const std::string statePlane = Write("state_plane.dem", patched(156, "     2"));
  MINIBAY_CHECK(ExpectFailure({ statePlane }, { statePlane, "State Plane" }));
  const std::string feetUTM = Write("feet_planimetric.dem", patched(528, "     1"));
  MINIBAY_CHECK(ExpectFailure({ feetUTM }, { feetUTM, "planimetric units" }));
  const std::string wgs72 = Write("wgs72.dem", patched(890, " 2"));
  MINIBAY_CHECK(ExpectFailure({ wgs72 }, { wgs72, "WGS72" }));
  // Two files that cannot be mosaicked.
  const std::string zone11 = Write("zone11.dem", patched(162, "    11"));
  MINIBAY_CHECK(ExpectFailure({ south, zone11 }, { zone11, "cannot mosaic" }));

  // The same source recovers once given good input again.
  vtkNew<vtkMiniBayTerrainSource> terrain;
  terrain->SetFileName(badZone.c_str());
  vtkNew<vtkTest::ErrorObserver> errors;
  terrain->AddObserver(vtkCommand::ErrorEvent, errors);
  terrain->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  MINIBAY_CHECK(terrain->GetExecutive()->Update() == 0);
  terrain->SetFileName(north.c_str());
  MINIBAY_CHECK(terrain->GetExecutive()->Update() == 1);
  MINIBAY_CHECK(terrain->GetOutput()->GetNumberOfPoints() > 100000);
  return EXIT_SUCCESS;
}
