// SPDX-License-Identifier: BSD-3-Clause
// Tiles deeper than the data: the four zoom-15 children of 14/2621/6331 cut
// their ancestor's features to their own bounds. Their roofs add up to the
// zoom-14 tile's roof area within 0.5 % (no building drawn twice, none
// lost: the cut only splits footprints), every child BuildingId is one of
// the zoom-14 tile's and every zoom-14 building is in at least one child.
#include "TestMiniBayCityTileCommon.h"

namespace
{
/// Roof area (faces with normal up) and the BuildingIds of a buildings output.
double RoofArea(vtkPolyData* pd, std::set<vtkIdType>& ids)
{
  vtkDataArray* normals = pd->GetPointData()->GetNormals();
  vtkDataArray* idArray = pd->GetCellData()->GetArray("BuildingId");
  double area = 0;
  vtkCellArray* polys = pd->GetPolys();
  const vtkIdType* pts;
  vtkIdType npts, cell = 0;
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts); ++cell)
  {
    ids.insert(static_cast<vtkIdType>(idArray->GetTuple1(cell)));
    if (normals->GetComponent(pts[0], 2) < 0.99)
    {
      continue;
    }
    double a = 0;
    for (vtkIdType k = 0; k < npts; ++k)
    {
      double p[3], q[3];
      pd->GetPoint(pts[k], p);
      pd->GetPoint(pts[(k + 1) % npts], q);
      a += p[0] * q[1] - q[0] * p[1];
    }
    area += 0.5 * std::abs(a);
  }
  return area;
}
}

int TestMiniBayCityTileDeep(int, char*[])
{
  const std::string folder = minibay_test::TileFolder();
  if (folder.empty())
  {
    return minibay_test::Skip;
  }
  auto parent = minibay_test::BuildTile(folder, 14, 2621, 6331);
  std::set<vtkIdType> parentIds, childIds;
  const double parentArea = RoofArea(parent->GetOutput(vtkMiniBayCityTileSource::BuildingsPort), parentIds);
  double childArea = 0;
  for (int i = 0; i < 4; ++i)
  {
    const int x = 2 * 2621 + (i & 1), y = 2 * 6331 + (i >> 1);
    auto child = minibay_test::BuildTile(folder, 15, x, y, 15.0);
    MINIBAY_CHECK(child->GetNumberOfDataTiles() == 1);
    std::set<vtkIdType> ids;
    const double a = RoofArea(child->GetOutput(vtkMiniBayCityTileSource::BuildingsPort), ids);
    std::cout << "15/" << x << "/" << y << ": " << child->GetNumberOfBuildings() << " buildings, roofs " << a
              << " m², " << child->GetNumberOfCutWalls() << " cut walls removed, "
              << child->GetNumberOfRoads() << " roads\n";
    childArea += a;
    childIds.insert(ids.begin(), ids.end());
  }
  std::cout << "roofs: zoom 14 " << parentArea << " m², zoom 15 children " << childArea << " m²; ids "
            << parentIds.size() << " vs " << childIds.size() << "\n";
  MINIBAY_CHECK(parentArea > 1e5);
  MINIBAY_CHECK(std::abs(childArea - parentArea) <= 0.005 * parentArea);
  MINIBAY_CHECK(childIds == parentIds);
  return EXIT_SUCCESS;
}
