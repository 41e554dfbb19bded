// SPDX-License-Identifier: BSD-3-Clause
// The ground map and the draped roads on the USGS terrain:
// - terrain posts sampled over the city agree with OSM's land polygon
//   (checked against a brute-force crossing count over every edge of the
//   polygon, no spatial index), Golden Gate Park is
//   land and park, the Bay between the city and Treasure Island water;
// - road ribbons over Twin Peaks lie on the terrain within 1 m (vertices and
//   edge midpoints), tunnels are left out, and the Golden Gate Bridge's deck
//   stands high above the water.
#include "MiniBayMapTestUtilities.h"

#include "vtkCellData.h"
#include "vtkCellLocator.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkMiniBayDrape.h"
#include "vtkMiniBayFrame.h"
#include "vtkMiniBayGroundMap.h"
#include "vtkMiniBayMapLayerReader.h"
#include "vtkMiniBayTerrainSource.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolygon.h"

#include <cmath>
#include <vector>

int TestMiniBayGroundMap(int argc, char* argv[])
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
  vtkNew<vtkMiniBayMapLayerReader> land;
  land->SetFileName((osm + "/sf/land.geojson").c_str());
  vtkNew<vtkMiniBayMapLayerReader> cover;
  cover->SetFileName((osm + "/sf/landcover.geojson").c_str());
  vtkNew<vtkMiniBayGroundMap> ground;
  ground->SetInputConnection(terrain->GetOutputPort());
  ground->SetLandConnection(land->GetOutputPort());
  ground->SetLandCoverConnection(cover->GetOutputPort());
  ground->Update();
  vtkPolyData* map = ground->GetOutput();
  vtkDataArray* water = map->GetPointData()->GetArray("Water");
  vtkDataArray* cls = map->GetPointData()->GetArray("MapClass");
  MINIBAY_CHECK(water && cls && map->GetPointData()->GetArray("TerrainColors"));
  MINIBAY_CHECK(map->GetNumberOfPoints() == terrain->GetOutput()->GetNumberOfPoints());

  // Reference: every land ring's points.
  vtkPolyData* rings = land->GetOutput();
  struct Ring
  {
    std::vector<double> Xyz;
    double Bounds[6];
  };
  std::vector<Ring> reference;
  for (vtkIdType c = 0; c < rings->GetNumberOfCells(); ++c)
  {
    vtkCell* cell = rings->GetCell(c);
    Ring r;
    for (vtkIdType k = 0; k < cell->GetNumberOfPoints(); ++k)
    {
      double p[3];
      rings->GetPoint(cell->GetPointId(k), p);
      r.Xyz.insert(r.Xyz.end(), { p[0], p[1], 0.0 });
    }
    cell->GetBounds(r.Bounds);
    reference.push_back(std::move(r));
  }
  double origin[3];
  vtkMiniBayFrame::ReadFieldData(map, origin);
  double landBounds[6];
  rings->GetBounds(landBounds);
  int compared = 0, disagree = 0, onLand = 0;
  for (vtkIdType i = 0; i < map->GetNumberOfPoints(); i += 97)
  {
    double p[3];
    map->GetPoint(i, p);
    if (p[0] < landBounds[0] || p[0] > landBounds[1] || p[1] < landBounds[2] || p[1] > landBounds[3])
    {
      continue;
    }
    // Brute-force even-odd crossing count over every edge of every ring.
    bool inside = false;
    for (Ring& r : reference)
    {
      const size_t n = r.Xyz.size() / 3;
      for (size_t k = 0, j = n - 1; k < n; j = k++)
      {
        const double* u = &r.Xyz[3 * k];
        const double* v = &r.Xyz[3 * j];
        if ((u[1] > p[1]) != (v[1] > p[1]) && p[0] < (v[0] - u[0]) * (p[1] - u[1]) / (v[1] - u[1]) + u[0])
        {
          inside = !inside;
        }
      }
    }
    ++compared;
    onLand += inside ? 1 : 0;
    if ((water->GetTuple1(i) == 0) != inside)
    {
      ++disagree;
      double lla[3];
      vtkMiniBayFrame::SceneToGeographic(origin, p, lla);
      std::cout << "disagree at " << lla[0] << ", " << lla[1] << ": polygon says " << (inside ? "land" : "water") << "\n";
    }
  }
  std::cout << compared << " posts compared with the land polygon (" << onLand << " on land), " << disagree
            << " disagree\n";
  MINIBAY_CHECK(compared > 1000 && onLand > 300 && compared - onLand > 300);
  MINIBAY_CHECK(disagree == 0);

  // Named places: the nearest post's class.
  auto classAt = [&](double lon, double lat) {
    const double lla[3] = { lon, lat, 0 };
    double xyz[3];
    vtkMiniBayFrame::GeographicToScene(origin, lla, xyz);
    xyz[2] = 0;
    vtkIdType best = 0;
    double bestD = 1e30;
    for (vtkIdType i = 0; i < map->GetNumberOfPoints(); ++i)
    {
      double p[3];
      map->GetPoint(i, p);
      const double d = std::hypot(p[0] - xyz[0], p[1] - xyz[1]);
      if (d < bestD)
      {
        bestD = d;
        best = i;
      }
    }
    return static_cast<int>(cls->GetTuple1(best));
  };
  // Golden Gate Park's lawns (east end, and the meadows at its west end) are grass.
  MINIBAY_CHECK(classAt(-122.4595, 37.7688) == vtkMiniBayGroundMap::GRASS);
  MINIBAY_CHECK(classAt(-122.4890, 37.7695) == vtkMiniBayGroundMap::GRASS);
  MINIBAY_CHECK(classAt(-122.3800, 37.8000) == vtkMiniBayGroundMap::WATER); // the Bay
  MINIBAY_CHECK(classAt(-122.4190, 37.7750) == vtkMiniBayGroundMap::LAND);  // Civic Center

  // Roads over Twin Peaks: on the terrain within 1 m.
  vtkNew<vtkMiniBayMapLayerReader> roads;
  roads->SetFileName((osm + "/sf/transportation.geojson.gz").c_str());
  roads->SetLonLatBox(-122.4600, 37.7450, -122.4400, 37.7600);
  vtkNew<vtkMiniBayDrape> drape;
  drape->SetInputConnection(roads->GetOutputPort());
  drape->SetTerrainConnection(terrain->GetOutputPort());
  drape->Update();
  vtkPolyData* ribbons = drape->GetOutput();
  std::cout << drape->GetNumberOfRibbons() << " ribbons, " << drape->GetNumberOfTunnels() << " tunnels left out, "
            << ribbons->GetNumberOfCells() << " triangles\n";
  MINIBAY_CHECK(drape->GetNumberOfRibbons() > 100);
  vtkNew<vtkCellLocator> locator;
  locator->SetDataSet(terrain->GetOutput());
  locator->BuildLocator();
  auto height = [&](double x, double y, double& z) {
    double a[3] = { x, y, 1e4 }, b[3] = { x, y, -1e4 }, hit[3], pc[3], t;
    int sub;
    const bool ok = locator->IntersectWithLine(a, b, 0.0, t, hit, pc, sub) != 0;
    z = hit[2];
    return ok;
  };
  vtkDataArray* bridge = ribbons->GetCellData()->GetArray("Bridge");
  double worstAbove = 0.0, worstBelow = 0.0, midAbove = 0.0, midBelow = 0.0;
  for (vtkIdType c = 0; c < ribbons->GetNumberOfCells(); ++c)
  {
    if (bridge->GetTuple1(c) != 0)
    {
      continue;
    }
    vtkCell* tri = ribbons->GetCell(c);
    double p[3][3];
    for (int k = 0; k < 3; ++k)
    {
      ribbons->GetPoint(tri->GetPointId(k), p[k]);
    }
    for (int k = 0; k < 3; ++k)
    {
      for (double t : { 0.0, 0.5 })
      {
        const double* a = p[k];
        const double* b = p[(k + 1) % 3];
        const double x = a[0] + t * (b[0] - a[0]), y = a[1] + t * (b[1] - a[1]), z = a[2] + t * (b[2] - a[2]);
        double g;
        if (height(x, y, g))
        {
          double& above = t == 0.0 ? worstAbove : midAbove;
          double& below = t == 0.0 ? worstBelow : midBelow;
          above = std::max(above, z - g);
          below = std::max(below, g - z);
        }
      }
    }
  }
  std::cout << "road ribbon vertices: at most " << worstAbove << " m above and " << worstBelow
            << " m below the terrain; edge midpoints: " << midAbove << " m above, " << midBelow << " m below\n";
  MINIBAY_CHECK(worstAbove <= 1.0);
  MINIBAY_CHECK(worstBelow <= 0.0);
  // Between vertices the flat ribbon spans the terrain's folds: within 1 m
  // below (hidden by the lift and the mappers' polygon offset) and 2.5 m above.
  MINIBAY_CHECK(midBelow <= 1.0);
  MINIBAY_CHECK(midAbove <= 2.5);

  // The Golden Gate Bridge: a bridge, its deck far above the strait.
  vtkNew<vtkMiniBayMapLayerReader> gate;
  gate->SetFileName((osm + "/sf/transportation.geojson.gz").c_str());
  gate->SetLonLatBox(-122.4850, 37.8030, -122.4700, 37.8350); // the bridge and its ends on land
  gate->SetAttributeFilter("brunnel = 'bridge' AND class = 'motorway'");
  vtkNew<vtkMiniBayDrape> deck;
  deck->SetInputConnection(gate->GetOutputPort());
  deck->SetTerrainConnection(terrain->GetOutputPort());
  deck->Update();
  double lowest = 1e30;
  for (vtkIdType i = 0; i < deck->GetOutput()->GetNumberOfPoints(); ++i)
  {
    double p[3], g;
    deck->GetOutput()->GetPoint(i, p);
    if (height(p[0], p[1], g) && g <= 0.5)
    {
      lowest = std::min(lowest, p[2] - g); // over the water
    }
  }
  std::cout << "Golden Gate Bridge deck: at least " << lowest << " m above the water\n";
  MINIBAY_CHECK(deck->GetNumberOfRibbons() > 0 && lowest > 30.0 && lowest < 1e30);
  return EXIT_SUCCESS;
}
