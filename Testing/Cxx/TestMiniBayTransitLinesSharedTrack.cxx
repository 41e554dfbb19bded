// SPDX-License-Identifier: BSD-3-Clause
// Lines side by side where routes share track (vtkMiniBayTransitLines'
// SharedTrackSpacing, and vtkMiniBayGTFSReader's for its trains; one rule,
// MiniBayTransitSharedTrack.h). The requirements checked:
// - two routes on one shape: ribbons centered on the track, exactly the
//   spacing apart, the lower route_sort_order on the right of the shape's
//   direction; each route's trains on its own ribbon's centerline; spacing 0
//   leaves both on the track;
// - three routes merging and splitting: offsets only where shared (two
//   routes at +-spacing/2, three at -spacing, 0, +spacing, a route alone on
//   its track), away from the ramps (RampFactor x spacing) at the changes;
// - a zero-length line, a non-finite spacing or tolerance: one clear error;
//   an absurd spacing is clamped to 1000 m;
// - BART's Transbay Tube: the four routes through it as four ribbons 120 m
//   apart (the ribbon width), centered on the tube; every train of 08:00 on
//   its route's ribbon (skipped without the feed).
#include "MiniBayGTFSTestFeed.h"
#include "MiniBayTransitSharedTrack.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkMiniBayFrame.h"
#include "vtkMiniBayGTFSReader.h"
#include "vtkMiniBayTransitLines.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTestErrorObserver.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <vector>

namespace
{
using Point = std::array<double, 3>;
using Lines = std::multimap<std::string, std::vector<Point>>; // route -> centerline

/// Each ribbon strip's centerline (the midpoints of its point pairs), by route.
Lines Centerlines(vtkPolyData* ribbons)
{
  Lines out;
  auto* ids = vtkStringArray::SafeDownCast(ribbons->GetCellData()->GetAbstractArray("RouteId"));
  vtkCellArray* strips = ribbons->GetStrips();
  vtkNew<vtkIdList> pts;
  strips->InitTraversal();
  for (vtkIdType c = 0; strips->GetNextCell(pts); ++c)
  {
    std::vector<Point> line;
    for (vtkIdType k = 0; k + 1 < pts->GetNumberOfIds(); k += 2)
    {
      double a[3], b[3];
      ribbons->GetPoint(pts->GetId(k), a);
      ribbons->GetPoint(pts->GetId(k + 1), b);
      line.push_back({ { 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2]) } });
    }
    out.emplace(ids->GetValue(c), line);
  }
  return out;
}

/// Horizontal distance from p to a polyline.
double ToLine(const Point& p, const std::vector<Point>& line)
{
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < line.size(); ++i)
  {
    const Point &a = line[i], &b = line[i + 1];
    const double dx = b[0] - a[0], dy = b[1] - a[1], l2 = dx * dx + dy * dy;
    const double f =
      l2 > 0 ? std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2, 0.0, 1.0) : 0.0;
    best = std::min(best, std::hypot(a[0] + f * dx - p[0], a[1] + f * dy - p[1]));
  }
  return best;
}

/// Horizontal distance from p to the nearest centerline of `route`.
double ToRoute(const Point& p, const Lines& lines, const std::string& route)
{
  double best = std::numeric_limits<double>::infinity();
  const auto range = lines.equal_range(route);
  for (auto it = range.first; it != range.second; ++it)
  {
    best = std::min(best, ToLine(p, it->second));
  }
  return best;
}

/// The centerline point of `route` nearest (x, y).
Point NearestOf(const Lines& lines, const std::string& route, double x, double y)
{
  Point best{ { 0, 0, 0 } };
  double d = std::numeric_limits<double>::infinity();
  const auto range = lines.equal_range(route);
  for (auto it = range.first; it != range.second; ++it)
  {
    for (const Point& p : it->second)
    {
      if (std::hypot(p[0] - x, p[1] - y) < d)
      {
        d = std::hypot(p[0] - x, p[1] - y);
        best = p;
      }
    }
  }
  return best;
}

/// Every train's point (xy) on its route's centerline, within 1 cm (the ribbons' points are
/// floats: about 1 mm at 20 km from the origin).
bool TrainsOnTheirLines(vtkPolyData* trains, const Lines& lines)
{
  auto* routes = vtkStringArray::SafeDownCast(trains->GetPointData()->GetAbstractArray("RouteId"));
  for (vtkIdType i = 0; i < trains->GetNumberOfPoints(); ++i)
  {
    Point p;
    trains->GetPoint(i, p.data());
    const double d = ToRoute(p, lines, routes->GetValue(i));
    if (!(d < 1e-2))
    {
      std::cerr << "train " << i << " of route " << routes->GetValue(i) << " is " << d
                << " m off its line\n";
      return false;
    }
  }
  return true;
}

/// Two routes, R1 (route_sort_order 2) and R2 (1), on the tiny feed's east-west shape.
minibay_test::Files TwoRoutesOneShape()
{
  minibay_test::Files f = minibay_test::TinyFeed();
  f["routes.txt"] = "route_id,route_short_name,route_type,route_color,route_sort_order\n"
                    "R1,Red,1,ff0000,2\nR2,Blue,1,0000ff,1\n";
  f["trips.txt"] = "route_id,service_id,trip_id,shape_id\nR1,WK,T1,S1\nR2,WK,T2,S1\n";
  f["stop_times.txt"] = "trip_id,arrival_time,departure_time,stop_id,stop_sequence\n"
                        "T1,08:00:00,08:00:00,A,1\nT1,08:04:00,08:04:30,B,2\nT1,08:08:00,08:08:00,C,3\n"
                        "T2,08:01:00,08:01:00,A,1\nT2,08:05:00,08:05:30,B,2\nT2,08:09:00,08:09:00,C,3\n";
  return f;
}

int TwoRoutes()
{
  const std::string dir = minibay_test::Temp("gtfs-shared-track");
  minibay_test::WriteFolder(dir, TwoRoutesOneShape());
  vtkNew<vtkMiniBayGTFSReader> reader;
  reader->SetFileName(dir.c_str());
  reader->SetServiceDate("2024-03-04");
  reader->SetTime(8 * 3600.0 + 150.0);
  MINIBAY_CHECK(reader->GetSharedTrackSpacing() == 0.0 && reader->GetSharedTrackTolerance() == 5.0);
  vtkNew<vtkMiniBayTransitLines> lines;
  MINIBAY_CHECK(lines->GetSharedTrackSpacing() == 0.0 && lines->GetSharedTrackTolerance() == 5.0);
  lines->SetInputConnection(reader->GetOutputPort(vtkMiniBayGTFSReader::NETWORK));
  lines->SetWidth(10.0);
  // Spacing 0 (default): both on the track, as before.
  lines->Update();
  Lines c = Centerlines(lines->GetOutput());
  const Point mid0 = NearestOf(c, "R1", 0.0, 0.0);
  MINIBAY_CHECK(std::abs(NearestOf(c, "R2", 0.0, 0.0)[1] - mid0[1]) < 1e-9);

  const double s = 30.0;
  reader->SetSharedTrackSpacing(s);
  lines->SetSharedTrackSpacing(s);
  lines->Update();
  c = Centerlines(lines->GetOutput());
  // The shape runs east: R2 (sort order 1) on its right (south), R1 on its left, centered.
  for (double x : { -500.0, 0.0, 500.0 })
  {
    const Point p1 = NearestOf(c, "R1", x, mid0[1]), p2 = NearestOf(c, "R2", x, mid0[1]);
    MINIBAY_CHECK_NEAR(p1[1] - mid0[1], s / 2, 1e-6);
    MINIBAY_CHECK_NEAR(p2[1] - mid0[1], -s / 2, 1e-6);
  }
  vtkPolyData* trains = reader->GetOutput(vtkMiniBayGTFSReader::TRAINS);
  MINIBAY_CHECK(trains->GetNumberOfPoints() == 2);
  MINIBAY_CHECK(TrainsOnTheirLines(trains, c));
  // Cars: TrackOffset (2 m) to the right of travel from their route's line.
  vtkPolyData* cars = reader->GetOutput(vtkMiniBayGTFSReader::CARS);
  double b[6];
  cars->GetBounds(b);
  MINIBAY_CHECK_NEAR(b[2] - mid0[1], -s / 2 - 2.0, 1e-6);
  MINIBAY_CHECK_NEAR(b[3] - mid0[1], s / 2 - 2.0, 1e-6);
  // The reader: the same clamps, and a non-finite spacing fails its request naming it.
  reader->SetSharedTrackSpacing(1e9);
  MINIBAY_CHECK(reader->GetSharedTrackSpacing() == 1000.0);
  vtkNew<vtkTest::ErrorObserver> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->SetSharedTrackSpacing(std::numeric_limits<double>::quiet_NaN());
  MINIBAY_CHECK(!reader->GetExecutive()->Update());
  MINIBAY_CHECK(errors->GetErrorMessage().find("SharedTrackSpacing: nan m is not in [0, 1000]") !=
    std::string::npos);
  return EXIT_SUCCESS;
}

/// A network of polylines (x, y pairs, every 100 m) with RouteId cell data.
vtkSmartPointer<vtkPolyData> Network(
  const std::vector<std::pair<std::string, std::vector<std::array<double, 2>>>>& routes)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkStringArray> ids;
  ids->SetName("RouteId");
  for (const auto& r : routes)
  {
    std::vector<vtkIdType> line;
    for (size_t k = 0; k + 1 < r.second.size(); ++k)
    {
      const auto &a = r.second[k], &b = r.second[k + 1];
      const int n = std::max(1, static_cast<int>(std::hypot(b[0] - a[0], b[1] - a[1]) / 100.0));
      for (int i = 0; i < n; ++i)
      {
        const double f = static_cast<double>(i) / n;
        line.push_back(points->InsertNextPoint(a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), 0));
      }
    }
    line.push_back(points->InsertNextPoint(r.second.back()[0], r.second.back()[1], 0));
    cells->InsertNextCell(static_cast<vtkIdType>(line.size()), line.data());
    ids->InsertNextValue(r.first);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetLines(cells);
  pd->GetCellData()->AddArray(ids);
  return pd;
}

int MergeAndSplit()
{
  // C along y = 0 from x = 0 to 6 km, A from -2 km to 8 km; B joins them from the south-west
  // at x = 2 km and leaves to the south-east at x = 4 km.
  auto net = Network({ { "C", { { 0, 0 }, { 6000, 0 } } },
    { "B", { { 0, -3000 }, { 2000, 0 }, { 4000, 0 }, { 6000, -3000 } } },
    { "A", { { -2000, 0 }, { 8000, 0 } } } });
  vtkNew<vtkMiniBayTransitLines> lines;
  lines->SetInputData(net);
  lines->SetWidth(5.0);
  const double s = 20.0, ramp = minibay::transit::RampFactor * s;
  lines->SetSharedTrackSpacing(s);
  lines->Update();
  const Lines c = Centerlines(lines->GetOutput());
  // A alone beyond C's ends: on its track.
  for (double x : { -1000.0, -ramp, 6000.0 + ramp, 7000.0 })
  {
    MINIBAY_CHECK_NEAR(NearestOf(c, "A", x, 0)[1], 0.0, 1e-6);
  }
  // Two routes (A, C) before the merge and after the split; A first (route_id order), on the right.
  for (double x : { ramp, 1000.0, 2000.0 - ramp, 4000.0 + ramp, 5000.0, 6000.0 - ramp })
  {
    MINIBAY_CHECK_NEAR(NearestOf(c, "A", x, 0)[1], -s / 2, 1e-6);
    MINIBAY_CHECK_NEAR(NearestOf(c, "C", x, 0)[1], s / 2, 1e-6);
  }
  // Three on the shared stretch.
  for (double x : { 2000.0 + ramp, 3000.0, 4000.0 - ramp })
  {
    MINIBAY_CHECK_NEAR(NearestOf(c, "A", x, 0)[1], -s, 1e-6);
    MINIBAY_CHECK_NEAR(NearestOf(c, "B", x, 0)[1], 0.0, 1e-6);
    MINIBAY_CHECK_NEAR(NearestOf(c, "C", x, 0)[1], s, 1e-6);
  }
  // B alone on its branches: on its track.
  for (const auto& p : { std::array<double, 2>{ { 1000, -1500 } }, { { 5000, -1500 } } })
  {
    const Point q = NearestOf(c, "B", p[0], p[1]);
    MINIBAY_CHECK(std::hypot(q[0] - p[0], q[1] - p[1]) < 100.0);
    MINIBAY_CHECK(ToLine(q, { { { 0, -3000, 0 } }, { { 2000, 0, 0 } } }) < 1e-6 ||
      ToLine(q, { { { 4000, 0, 0 } }, { { 6000, -3000, 0 } } }) < 1e-6);
  }
  return EXIT_SUCCESS;
}

int BadInput()
{
  vtkNew<vtkMiniBayTransitLines> lines;
  vtkNew<vtkTest::ErrorObserver> errors;
  lines->AddObserver(vtkCommand::ErrorEvent, errors);
  lines->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  // A line of zero length (both points at one place) among good ones.
  lines->SetInputData(Network({ { "A", { { 0, 0 }, { 1000, 0 } } }, { "Z", { { 5, 5 }, { 5, 5 } } } }));
  lines->SetSharedTrackSpacing(10.0);
  MINIBAY_CHECK(!lines->GetExecutive()->Update());
  MINIBAY_CHECK(errors->GetErrorMessage().find(
                  "cell 1 (route 'Z') has fewer than 2 distinct points (zero length)") !=
    std::string::npos);
  errors->Clear();
  // Spacing: clamped to [0, 1000] m; not finite: an error naming it. Tolerance the same.
  lines->SetInputData(Network({ { "A", { { 0, 0 }, { 1000, 0 } } } }));
  lines->SetSharedTrackSpacing(1e9);
  MINIBAY_CHECK(lines->GetSharedTrackSpacing() == 1000.0);
  lines->SetSharedTrackSpacing(-1.0);
  MINIBAY_CHECK(lines->GetSharedTrackSpacing() == 0.0);
  lines->SetSharedTrackSpacing(std::numeric_limits<double>::quiet_NaN());
  MINIBAY_CHECK(!lines->GetExecutive()->Update());
  MINIBAY_CHECK(errors->GetErrorMessage().find("SharedTrackSpacing: nan m is not in [0, 1000]") !=
    std::string::npos);
  errors->Clear();
  lines->SetSharedTrackSpacing(10.0);
  lines->SetSharedTrackTolerance(std::numeric_limits<double>::infinity());
  MINIBAY_CHECK(lines->GetSharedTrackTolerance() == 100.0);
  lines->SetSharedTrackTolerance(std::numeric_limits<double>::quiet_NaN());
  MINIBAY_CHECK(!lines->GetExecutive()->Update());
  MINIBAY_CHECK(errors->GetErrorMessage().find("SharedTrackTolerance: nan m is not in [0.01, 100]") !=
    std::string::npos);
  return EXIT_SUCCESS;
}

int TransbayTube()
{
  const std::string feed = minibay_test::BartFeed();
  if (feed.empty())
  {
    return 125;
  }
  const double width = 120.0; // the ribbons of Data/scenes/bart-gtfs.json
  vtkNew<vtkMiniBayGTFSReader> reader;
  reader->SetFileName(feed.c_str());
  reader->SetServiceDate("2019-06-12");
  reader->SetSharedTrackSpacing(width);
  vtkNew<vtkMiniBayTransitLines> lines;
  lines->SetInputConnection(reader->GetOutputPort(vtkMiniBayGTFSReader::NETWORK));
  lines->SetWidth(width);
  lines->SetSharedTrackSpacing(width);
  lines->Update();
  const Lines c = Centerlines(lines->GetOutput());
  // A point of the tube: route 01's track nearest the point 40 % of the way from Embarcadero to
  // West Oakland, and the track's direction there (over 200 m each way).
  vtkNew<vtkMiniBayFrame> frame;
  const double embr[3] = { -122.397020, 37.792874, 0 }, woak[3] = { -122.295140, 37.804872, 0 };
  double e[3], w[3];
  frame->GeographicToScene(embr, e);
  frame->GeographicToScene(woak, w);
  vtkNew<vtkMiniBayTransitLines> plain;
  plain->SetInputConnection(reader->GetOutputPort(vtkMiniBayGTFSReader::NETWORK));
  plain->Update();
  const Lines track = Centerlines(plain->GetOutput());
  const Point t = NearestOf(track, "01", e[0] + 0.4 * (w[0] - e[0]), e[1] + 0.4 * (w[1] - e[1]));
  const double px = t[0], py = t[1];
  const Point ahead = NearestOf(track, "01", px + 0.02 * (w[0] - e[0]), py + 0.02 * (w[1] - e[1]));
  const Point behind = NearestOf(track, "01", px - 0.02 * (w[0] - e[0]), py - 0.02 * (w[1] - e[1]));
  const double len = std::hypot(ahead[0] - behind[0], ahead[1] - behind[1]);
  MINIBAY_CHECK(len > 100.0);
  const double ux = (ahead[0] - behind[0]) / len, uy = (ahead[1] - behind[1]) / len;
  // The four routes' places across the tube (left of the track's direction is +).
  std::vector<std::pair<double, std::string>> across;
  for (const char* route : { "01", "05", "07", "11" })
  {
    const Point q = NearestOf(c, route, px, py);
    MINIBAY_CHECK(std::hypot(q[0] - px, q[1] - py) < 300.0);
    across.push_back({ -(q[0] - px) * uy + (q[1] - py) * ux, route });
  }
  std::sort(across.begin(), across.end());
  double mean = 0;
  for (size_t k = 0; k < across.size(); ++k)
  {
    const Point q = NearestOf(c, across[k].second, px, py);
    std::cerr << "Transbay Tube: route " << across[k].second << " at " << across[k].first << " m";
    if (k > 0)
    {
      // Neighbours' centerlines: the spacing apart (0.5 m: the tube's curvature over a sample).
      const auto range = c.equal_range(across[k - 1].second);
      double d = std::numeric_limits<double>::infinity();
      for (auto it = range.first; it != range.second; ++it)
      {
        d = std::min(d, ToLine(q, it->second));
      }
      std::cerr << ", " << d << " m from route " << across[k - 1].second;
      MINIBAY_CHECK_NEAR(d, width, 0.5);
    }
    std::cerr << "\n";
    mean += across[k].first / across.size();
  }
  // Centered on the track (1 m: the samples' spread along a gentle curve).
  MINIBAY_CHECK_NEAR(mean, 0.0, 1.0);
  // Every train of 08:00 on its route's ribbon.
  reader->SetTime(8 * 3600.0);
  reader->Update();
  vtkPolyData* trains = reader->GetOutput(vtkMiniBayGTFSReader::TRAINS);
  MINIBAY_CHECK(trains->GetNumberOfPoints() > 40);
  MINIBAY_CHECK(TrainsOnTheirLines(trains, c));
  return EXIT_SUCCESS;
}
}

int TestMiniBayTransitLinesSharedTrack(int, char*[])
{
  for (auto part : { TwoRoutes, MergeAndSplit, BadInput })
  {
    if (const int rc = part())
    {
      return rc;
    }
  }
  return TransbayTube();
}
