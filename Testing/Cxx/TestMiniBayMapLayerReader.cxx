// SPDX-License-Identifier: BSD-3-Clause
// vtkMiniBayMapLayerReader: points, lines, polygons with holes and
// multipolygons from a small GeoJSON, with their attributes; the real SF
// layers through a lon/lat box and an attribute filter; the vector-tile
// folder for a box reads each feature once (no tile-buffer duplicates) and
// agrees with the GeoJSON.
#include "MiniBayMapTestUtilities.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkMiniBayFrame.h"
#include "vtkMiniBayMapLayerReader.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace
{
const char* const Small = R"({"type":"FeatureCollection","name":"small","features":[
{"type":"Feature","properties":{"name":"peak","rank":3},"geometry":{"type":"Point","coordinates":[-122.4,37.75]}},
{"type":"Feature","properties":{"name":"road","class":"primary"},"geometry":{"type":"LineString","coordinates":[[-122.4,37.75],[-122.41,37.76],[-122.42,37.76]]}},
{"type":"Feature","properties":{"name":"courtyard","height":12.5},"geometry":{"type":"Polygon","coordinates":[
  [[-122.40,37.75],[-122.39,37.75],[-122.39,37.76],[-122.40,37.76],[-122.40,37.75]],
  [[-122.398,37.752],[-122.398,37.758],[-122.392,37.758],[-122.392,37.752],[-122.398,37.752]]]}},
{"type":"Feature","properties":{"name":"twin","height":3},"geometry":{"type":"MultiPolygon","coordinates":[
  [[[-122.43,37.75],[-122.42,37.75],[-122.42,37.76],[-122.43,37.75]]],
  [[[-122.45,37.75],[-122.44,37.75],[-122.44,37.76],[-122.45,37.75]]]]}}
]})";
}

namespace
{
/// Outer rings that repeat another's points exactly (rounded to 0.1 m).
vtkIdType DuplicateFootprints(vtkPolyData* out)
{
  vtkDataArray* ring = out->GetCellData()->GetArray("RingId");
  std::set<std::vector<long long>> seen;
  vtkIdType duplicates = 0;
  const vtkIdType first = out->GetNumberOfVerts() + out->GetNumberOfLines();
  for (vtkIdType c = first; c < out->GetNumberOfCells(); ++c)
  {
    if (ring->GetTuple1(c) != 0)
    {
      continue;
    }
    std::vector<long long> key;
    vtkCell* cell = out->GetCell(c);
    for (vtkIdType k = 0; k < cell->GetNumberOfPoints(); ++k)
    {
      double p[3];
      out->GetPoint(cell->GetPointId(k), p);
      key.push_back(std::llround(p[0] * 10.0));
      key.push_back(std::llround(p[1] * 10.0));
    }
    std::sort(key.begin(), key.end());
    duplicates += seen.insert(key).second ? 0 : 1;
  }
  return duplicates;
}
}

int TestMiniBayMapLayerReader(int, char*[])
{
  // Geometry kinds, rings, attributes.
  {
    vtkNew<vtkMiniBayMapLayerReader> reader;
    reader->SetFileName(minibay_test::WriteTemp("map_small.geojson", Small).c_str());
    reader->Update();
    vtkPolyData* out = reader->GetOutput();
    MINIBAY_CHECK(reader->GetNumberOfFeatures() == 4);
    MINIBAY_CHECK(reader->GetNumberOfSkippedFeatures() == 0);
    MINIBAY_CHECK(out->GetNumberOfVerts() == 1);
    MINIBAY_CHECK(out->GetNumberOfLines() == 1);
    MINIBAY_CHECK(out->GetNumberOfPolys() == 4); // outer + hole, two outers
    vtkCellData* cd = out->GetCellData();
    vtkDataArray* feature = cd->GetArray("FeatureId");
    vtkDataArray* part = cd->GetArray("PartId");
    vtkDataArray* ring = cd->GetArray("RingId");
    vtkDataArray* height = cd->GetArray("height");
    auto* name = vtkStringArray::SafeDownCast(cd->GetAbstractArray("name"));
    MINIBAY_CHECK(feature && part && ring && height && name);
    // Cells: vertex, line, then the polygon rings in order.
    MINIBAY_CHECK(name->GetValue(0) == "peak" && name->GetValue(1) == "road");
    MINIBAY_CHECK(feature->GetTuple1(2) == 2 && ring->GetTuple1(2) == 0 && ring->GetTuple1(3) == 1);
    MINIBAY_CHECK(feature->GetTuple1(4) == 3 && part->GetTuple1(4) == 0 && part->GetTuple1(5) == 1);
    MINIBAY_CHECK(ring->GetTuple1(4) == 0 && ring->GetTuple1(5) == 0);
    MINIBAY_CHECK(height->GetTuple1(2) == 12.5 && std::isnan(height->GetTuple1(0)));
    MINIBAY_CHECK(out->GetCell(2)->GetNumberOfPoints() == 4); // closing point dropped
    // Scene frame: the point at (-122.4, 37.75) and the frame stamped.
    double origin[3], expect[3], p[3];
    MINIBAY_CHECK(vtkMiniBayFrame::ReadFieldData(out, origin));
    const double lla[3] = { -122.4, 37.75, 0.0 };
    vtkMiniBayFrame::GeographicToScene(origin, lla, expect);
    out->GetPoint(out->GetCell(0)->GetPointId(0), p);
    MINIBAY_CHECK_NEAR(p[0], expect[0], 1e-6);
    MINIBAY_CHECK_NEAR(p[1], expect[1], 1e-6);
    // An attribute filter.
    reader->SetAttributeFilter("height > 5");
    reader->Update();
    MINIBAY_CHECK(reader->GetNumberOfFeatures() == 1 && reader->GetOutput()->GetNumberOfPolys() == 2);
  }

  const std::string osm = minibay_test::OsmDir();
  if (osm.empty())
  {
    return minibay_test::Skip;
  }
  // A box of downtown from the GeoJSON and from the vector tiles.
  const double box[4] = { -122.4040, 37.7880, -122.3940, 37.7960 };
  vtkNew<vtkMiniBayMapLayerReader> json;
  json->SetFileName((osm + "/sf/transportation.geojson.gz").c_str());
  json->SetLonLatBox(box[0], box[1], box[2], box[3]);
  json->SetAttributeFilter("class = 'primary'");
  json->Update();
  std::cout << "primary roads in the box: " << json->GetNumberOfFeatures() << "\n";
  MINIBAY_CHECK(json->GetNumberOfFeatures() >= 5);
  auto* cls = vtkStringArray::SafeDownCast(json->GetOutput()->GetCellData()->GetAbstractArray("class"));
  MINIBAY_CHECK(cls);
  for (vtkIdType i = 0; i < cls->GetNumberOfValues(); ++i)
  {
    MINIBAY_CHECK(cls->GetValue(i) == "primary");
  }

  vtkNew<vtkMiniBayMapLayerReader> tiles;
  tiles->SetFileName((osm + "/tiles").c_str());
  tiles->SetLayerName("building");
  // The box spans a tile corner (x 2620/2621, y 6331/6332 at zoom 14: -122.40967, 37.78808).
  const double corner[4] = { -122.4140, 37.7850, -122.4055, 37.7910 };
  tiles->SetLonLatBox(corner[0], corner[1], corner[2], corner[3]);
  tiles->Update();
  std::cout << "tiles read: " << tiles->GetNumberOfTiles() << ", buildings: " << tiles->GetNumberOfFeatures()
            << "\n";
  MINIBAY_CHECK(tiles->GetNumberOfTiles() == 4);
  MINIBAY_CHECK(tiles->GetNumberOfFeatures() > 100);
  // The same box from the GeoJSON: about the same buildings (tile pieces of
  // a building cut by a tile edge count once each in the tiles).
  vtkNew<vtkMiniBayMapLayerReader> buildings;
  buildings->SetFileName((osm + "/sf/building.geojson.gz").c_str());
  buildings->SetLonLatBox(corner[0], corner[1], corner[2], corner[3]);
  buildings->Update();
  std::cout << "GeoJSON buildings: " << buildings->GetNumberOfFeatures() << "\n";
  // No duplicates from the tile buffers: repeated outlines only where the
  // map itself repeats them (a building and its part drawn the same).
  const vtkIdType tileDuplicates = DuplicateFootprints(tiles->GetOutput());
  const vtkIdType jsonDuplicates = DuplicateFootprints(buildings->GetOutput());
  std::cout << "repeated outlines: tiles " << tileDuplicates << ", GeoJSON " << jsonDuplicates << "\n";
  MINIBAY_CHECK(tileDuplicates <= jsonDuplicates);
  const double ratio = static_cast<double>(tiles->GetNumberOfFeatures()) / buildings->GetNumberOfFeatures();
  MINIBAY_CHECK(ratio > 0.9 && ratio < 1.15);
  return EXIT_SUCCESS;
}
