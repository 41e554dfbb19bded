// SPDX-License-Identifier: BSD-3-Clause
// San Francisco's buildings on the USGS terrain, from North Beach and
// Telegraph Hill down to SoMa: every building's base is within 0.5 m of the
// lowest terrain point under its footprint (sampled densely here, 0.5 m
// along the rings and on a 1 m grid inside, with no use of the terrain's
// vertices) and its top at base + height within 0.01 m (max errors
// reported); the tallest is Salesforce Tower at its place
// (326 m), and Coit Tower (64 m) and the Transamerica Pyramid (175.68 m in
// this data) stand at theirs with their heights.
#include "MiniBayMapTestUtilities.h"

#include "vtkCellData.h"
#include "vtkGenericCell.h"
#include "vtkStaticCellLocator.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkPoints.h"
#include "vtkMiniBayBuildings.h"
#include "vtkMiniBayFrame.h"
#include "vtkMiniBayMapLayerReader.h"
#include "vtkMiniBayTerrainSource.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolygon.h"
#include "vtkTimerLog.h"

#include <cmath>
#include <map>
#include <vector>

namespace
{
struct Range
{
  double ZMin = 1e30, ZMax = -1e30, Height = 0, MinHeight = 0, X = 0, Y = 0;
  int N = 0;
};

struct Landmark
{
  const char* Name;
  double Lon, Lat, Height, Tolerance;
};
}

int TestMiniBayBuildingsOnTerrain(int argc, char* argv[])
{
  const std::string north = minibay_test::Dem(argc, argv, "sf_north.dem");
  const std::string south = minibay_test::Dem(argc, argv, "sf_south.dem");
  const std::string osm = minibay_test::OsmDir();
  if (north.empty() || south.empty() || osm.empty())
  {
    return minibay_test::Skip;
  }
  vtkNew<vtkMiniBayTerrainSource> terrain;
  terrain->AddFileName(north.c_str());
  terrain->AddFileName(south.c_str());
  vtkNew<vtkMiniBayMapLayerReader> reader;
  reader->SetFileName((osm + "/sf/building.geojson.gz").c_str());
  reader->SetLonLatBox(-122.4120, 37.7850, -122.3930, 37.8040);
  vtkNew<vtkMiniBayBuildings> buildings;
  buildings->SetInputConnection(reader->GetOutputPort());
  buildings->SetTerrainConnection(terrain->GetOutputPort());
  terrain->Update();
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  reader->Update();
  timer->StopTimer();
  const double readTime = timer->GetElapsedTime();
  timer->StartTimer();
  buildings->Update();
  timer->StopTimer();
  vtkPolyData* out = buildings->GetOutput();
  std::cout << reader->GetNumberOfFeatures() << " footprints read in " << readTime << " s, "
            << buildings->GetNumberOfBuildings() << " buildings extruded in " << timer->GetElapsedTime()
            << " s, " << out->GetNumberOfCells() << " cells\n";
  MINIBAY_CHECK(buildings->GetNumberOfBuildings() > 1000);
  MINIBAY_CHECK(buildings->GetNumberOfSkippedBuildings() * 1000 <= buildings->GetNumberOfBuildings()); // real data: a few degenerate parts

  // Per building (footprint polygon): z range of its geometry.
  std::map<long long, Range> ranges;
  vtkCellData* cd = out->GetCellData();
  vtkDataArray* id = cd->GetArray("BuildingId");
  vtkDataArray* height = cd->GetArray("Height");
  vtkDataArray* minHeight = cd->GetArray("MinHeight");
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    Range& r = ranges[static_cast<long long>(id->GetTuple1(c))];
    r.Height = height->GetTuple1(c);
    r.MinHeight = minHeight->GetTuple1(c);
    vtkCell* cell = out->GetCell(c);
    for (vtkIdType k = 0; k < cell->GetNumberOfPoints(); ++k)
    {
      double p[3];
      out->GetPoint(cell->GetPointId(k), p);
      r.ZMin = std::min(r.ZMin, p[2]);
      r.ZMax = std::max(r.ZMax, p[2]);
      r.X += p[0];
      r.Y += p[1];
      ++r.N;
    }
  }

  // Reference ground: the terrain sampled every 0.5 m along each footprint's
  // rings and on a 1 m grid inside (an over-estimate of the minimum by at
  // most slope x 0.7 m), located on a flattened copy of the terrain's
  // triangles and interpolated from their real heights.
  vtkPolyData* mesh = terrain->GetOutput();
  vtkNew<vtkPolyData> flat;
  {
    vtkNew<vtkPoints> pts;
    pts->SetDataTypeToDouble();
    pts->SetNumberOfPoints(mesh->GetNumberOfPoints());
    for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
    {
      double p[3];
      mesh->GetPoint(i, p);
      pts->SetPoint(i, p[0], p[1], 0.0);
    }
    flat->SetPoints(pts);
    flat->SetPolys(mesh->GetPolys());
  }
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(flat);
  locator->BuildLocator();
  vtkNew<vtkGenericCell> gencell;
  auto ground = [&](double x, double y, double& z) {
    double p[3] = { x, y, 0.0 }, pc[3], w[3];
    int sub;
    const vtkIdType c = locator->FindCell(p, 0.0, gencell, sub, pc, w);
    if (c < 0)
    {
      return false;
    }
    z = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      z += w[k] * mesh->GetPoint(gencell->GetPointId(k))[2];
    }
    return true;
  };
  vtkPolyData* fp = reader->GetOutput();
  vtkDataArray* fid = fp->GetCellData()->GetArray("FeatureId");
  vtkDataArray* ring = fp->GetCellData()->GetArray("RingId");
  std::map<long long, double> reference;
  for (vtkIdType c = 0; c < fp->GetNumberOfCells(); ++c)
  {
    if (ring->GetTuple1(c) != 0)
    {
      continue; // sampling the outer ring and its inside (courtyards included: a slight under-estimate)
    }
    vtkCell* cell = fp->GetCell(c);
    double& ref = reference.emplace(static_cast<long long>(fid->GetTuple1(c)), 1e30).first->second;
    double bounds[6];
    cell->GetBounds(bounds);
    const vtkIdType n = cell->GetNumberOfPoints();
    for (vtkIdType k = 0; k < n; ++k)
    {
      double p[3], q[3], z;
      fp->GetPoint(cell->GetPointId(k), p);
      fp->GetPoint(cell->GetPointId((k + 1) % n), q);
      const int steps = std::max(1, static_cast<int>(std::ceil(std::hypot(q[0] - p[0], q[1] - p[1]) / 0.5)));
      for (int s = 0; s < steps; ++s)
      {
        const double t = static_cast<double>(s) / steps;
        if (ground(p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]), z))
        {
          ref = std::min(ref, z);
        }
      }
    }
    auto* polygon = vtkPolygon::SafeDownCast(cell);
    auto* coords = polygon ? vtkDoubleArray::SafeDownCast(polygon->GetPoints()->GetData()) : nullptr;
    double normal[3] = { 0, 0, 1 };
    for (double x = std::floor(bounds[0]) + 0.5; x < bounds[1]; x += 1.0)
    {
      for (double y = std::floor(bounds[2]) + 0.5; y < bounds[3]; y += 1.0)
      {
        double p[3] = { x, y, 0 }, z;
        if (coords && vtkPolygon::PointInPolygon(p, n, coords->GetPointer(0), bounds, normal) == 1 &&
          ground(x, y, z))
        {
          ref = std::min(ref, z);
        }
      }
    }
  }

  double maxBase = 0.0, maxTop = 0.0;
  for (const auto& [fid2, r] : ranges)
  {
    const double base = r.ZMin - r.MinHeight;
    const auto found = reference.find(fid2);
    MINIBAY_CHECK(found != reference.end());
    maxBase = std::max(maxBase, std::abs(base - found->second));
    maxTop = std::max(maxTop, std::abs(r.ZMax - (base + r.Height)));
  }
  std::cout << "max |base - lowest terrain under the footprint| = " << maxBase
            << " m, max |top - (base + height)| = " << maxTop << " m over " << ranges.size() << " buildings\n";
  MINIBAY_CHECK(maxBase <= 0.5);
  MINIBAY_CHECK(maxTop <= 0.01);

  // Landmarks: the tallest building within 80 m of each place.
  double origin[3];
  vtkMiniBayFrame::ReadFieldData(out, origin);
  const Landmark landmarks[] = {
    { "Salesforce Tower", -122.3975, 37.7897, 326.0, 1.0 },
    // The map's height is 48 levels x 3.66 m (the tile builder's per-level
    // height), not the 260 m of the spire: the test holds the data's value.
    { "Transamerica Pyramid", -122.4028, 37.7952, 175.68, 0.5 },
    { "Coit Tower", -122.4058, 37.8024, 64.0, 1.0 },
  };
  double tallest = 0.0, tallestX = 0, tallestY = 0;
  for (const auto& [fid2, r] : ranges)
  {
    if (r.Height > tallest)
    {
      tallest = r.Height;
      tallestX = r.X / r.N;
      tallestY = r.Y / r.N;
    }
  }
  for (const Landmark& l : landmarks)
  {
    const double lla[3] = { l.Lon, l.Lat, 0 };
    double xyz[3];
    vtkMiniBayFrame::GeographicToScene(origin, lla, xyz);
    double best = 0.0, distance = 0.0;
    for (const auto& [fid2, r] : ranges)
    {
      const double d = std::hypot(r.X / r.N - xyz[0], r.Y / r.N - xyz[1]);
      if (d < 80.0 && r.Height > best)
      {
        best = r.Height;
        distance = d;
      }
    }
    std::cout << l.Name << ": " << best << " m, " << distance << " m from its place\n";
    MINIBAY_CHECK_NEAR(best, l.Height, l.Tolerance);
    if (l.Height == 326.0)
    {
      MINIBAY_CHECK(best == tallest);
      MINIBAY_CHECK(std::hypot(tallestX - xyz[0], tallestY - xyz[1]) < 80.0);
    }
  }
  return EXIT_SUCCESS;
}
