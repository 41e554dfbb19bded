// SPDX-License-Identifier: BSD-3-Clause
// vtkMiniBayBuildings on a tilted synthetic terrain: a footprint with a
// courtyard stands at the lowest terrain point under it with its top at
// base + height; the roof keeps its hole with no needless triangle; walls
// face outward, roofs up; a raised part starts at its min height and has a
// floor; the default height is flagged; absurd heights are ignored (drawn
// at the default, with a warning), a min height above the top is skipped.
#include "MiniBayMapTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkMiniBayBuildings.h"
#include "vtkMiniBayBuildingsLOD.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolygon.h"
#include "vtkTestErrorObserver.h"
#include "vtkTriangle.h"
#include "vtkTriangleFilter.h"

#include <cmath>
#include <limits>
#include <vector>

namespace
{
double Ground(double x, double y)
{
  return 0.1 * x + 0.05 * y + 0.002 * x * y; // convex edges, minimum at a corner
}

struct Builder
{
  vtkNew<vtkPoints> Points;
  vtkNew<vtkCellArray> Polys;
  vtkNew<vtkIdTypeArray> Feature, Part, Ring;
  vtkNew<vtkDoubleArray> Height, MinHeight;
  void Ring4(vtkIdType f, int part, int ring, double x0, double y0, double x1, double y1, double h, double m)
  {
    const vtkIdType a = this->Points->InsertNextPoint(x0, y0, 0);
    const vtkIdType b = this->Points->InsertNextPoint(x1, y0, 0);
    const vtkIdType c = this->Points->InsertNextPoint(x1, y1, 0);
    const vtkIdType d = this->Points->InsertNextPoint(x0, y1, 0);
    const vtkIdType ids[4] = { a, b, c, d };
    this->Polys->InsertNextCell(4, ids);
    this->Feature->InsertNextValue(f);
    this->Part->InsertNextValue(part);
    this->Ring->InsertNextValue(ring);
    this->Height->InsertNextValue(h);
    this->MinHeight->InsertNextValue(m);
  }
  vtkSmartPointer<vtkPolyData> Get()
  {
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    pd->SetPoints(this->Points);
    pd->SetPolys(this->Polys);
    this->Feature->SetName("FeatureId");
    this->Part->SetName("PartId");
    this->Ring->SetName("RingId");
    this->Height->SetName("render_height");
    this->MinHeight->SetName("render_min_height");
    for (vtkDataArray* a : { static_cast<vtkDataArray*>(this->Feature), static_cast<vtkDataArray*>(this->Part),
           static_cast<vtkDataArray*>(this->Ring), static_cast<vtkDataArray*>(this->Height),
           static_cast<vtkDataArray*>(this->MinHeight) })
    {
      pd->GetCellData()->AddArray(a);
    }
    return pd;
  }
};
}

int TestMiniBayBuildings(int, char*[])
{
  // Terrain: 200 m square, 5 m posts.
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-100, -100, 0);
  plane->SetPoint1(100, -100, 0);
  plane->SetPoint2(-100, 100, 0);
  plane->SetResolution(40, 40);
  vtkNew<vtkTriangleFilter> tris;
  tris->SetInputConnection(plane->GetOutputPort());
  tris->Update();
  vtkNew<vtkPolyData> terrain;
  terrain->DeepCopy(tris->GetOutput());
  for (vtkIdType i = 0; i < terrain->GetNumberOfPoints(); ++i)
  {
    double p[3];
    terrain->GetPoint(i, p);
    p[2] = Ground(p[0], p[1]) - ((p[0] == 45 && p[1] == 45) ? 3.0 : 0.0);
    terrain->GetPoints()->SetPoint(i, p);
  }

  const double nan = std::numeric_limits<double>::quiet_NaN();
  Builder b;
  b.Ring4(0, 0, 0, 10, 10, 30, 30, 12.0, 0.0); // courtyard building
  b.Ring4(0, 0, 1, 20, 20, 25, 25, 12.0, 0.0); //   its hole
  b.Ring4(1, 0, 0, -40, -40, -30, -30, 8.0, 5.0); // raised part
  b.Ring4(2, 0, 0, 50, 50, 60, 60, 3.66, 0.0);     // default height
  b.Ring4(3, 0, 0, 70, 70, 75, 75, nan, nan);      // no height: default
  b.Ring4(4, 0, 0, 0, 50, 5, 55, -2.0, 0.0);       // absurd: default
  b.Ring4(5, 0, 0, 0, 60, 5, 65, std::numeric_limits<double>::infinity(), 0.0); // absurd: default
  b.Ring4(6, 0, 0, 0, 70, 5, 75, 10.0, 12.0);      // bad: min above top
  b.Ring4(7, 0, 0, 500, 500, 505, 505, 10.0, 0.0); // off the terrain
  b.Ring4(8, 0, 0, 41, 41, 49, 49, 6.0, 0.0);      // over a pit: a terrain post inside is lowest

  vtkNew<vtkMiniBayBuildings> buildings;
  vtkNew<vtkTest::ErrorObserver> warnings;
  buildings->AddObserver(vtkCommand::WarningEvent, warnings);
  buildings->SetInputData(b.Get());
  buildings->SetTerrainData(terrain);
  buildings->SetSampleSpacing(1.0);
  buildings->Update();
  vtkPolyData* out = buildings->GetOutput();
  MINIBAY_CHECK(buildings->GetNumberOfBuildings() == 7);
  MINIBAY_CHECK(buildings->GetNumberOfSkippedBuildings() == 1);
  MINIBAY_CHECK(buildings->GetNumberOfBuildingsOffTerrain() == 1);
  MINIBAY_CHECK(minibay_test::Count(warnings->GetWarningMessage(), "Warning: In") == 1);
  std::cout << warnings->GetWarningMessage() << "\n";
  MINIBAY_CHECK(warnings->GetWarningMessage().find(
                  "skipped 1 footprint(s): 1 with a min height not below the height (feature 6)") !=
    std::string::npos);
  MINIBAY_CHECK(warnings->GetWarningMessage().find("2 render_height value(s) not a height in (0, 1000] m "
                                                   "ignored, drawn at 3.66 m (features 4, 5)") != std::string::npos);

  vtkDataArray* id = out->GetCellData()->GetArray("BuildingId");
  vtkDataArray* height = out->GetCellData()->GetArray("Height");
  vtkDataArray* known = out->GetCellData()->GetArray("HeightKnown");
  vtkDataArray* normals = out->GetPointData()->GetNormals();
  MINIBAY_CHECK(id && height && known && normals && out->GetCellData()->GetArray("Base"));

  // Per building: z range, roof triangles and area, normals.
  const double lowest0 = Ground(10, 10); // the corner where the tilted terrain is lowest
  double zmin[5] = { 1e9, 1e9, 1e9, 1e9, 1e9 }, zmax[5] = { -1e9, -1e9, -1e9, -1e9, -1e9 };
  int roofTriangles = 0, floorTriangles = 0, wallQuads = 0;
  double roofArea = 0.0;
  const double center[2] = { 20, 20 };
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    const int f = static_cast<int>(id->GetTuple1(c));
    const int k = f == 0 ? 0 : f == 1 ? 1 : f == 2 ? 2 : f == 8 ? 4 : 3;
    vtkCell* cell = out->GetCell(c);
    double n[3] = { 0, 0, 0 }, centroid[3] = { 0, 0, 0 };
    for (vtkIdType i = 0; i < cell->GetNumberOfPoints(); ++i)
    {
      double p[3];
      out->GetPoint(cell->GetPointId(i), p);
      zmin[k] = std::min(zmin[k], p[2]);
      zmax[k] = std::max(zmax[k], p[2]);
      normals->GetTuple(cell->GetPointId(i), n);
      for (int j = 0; j < 3; ++j)
      {
        centroid[j] += p[j] / cell->GetNumberOfPoints();
      }
    }
    // Geometric normal from the winding agrees with the point normal.
    double wn[3];
    vtkPolygon::ComputeNormal(cell->GetPoints(), wn);
    MINIBAY_CHECK(wn[0] * n[0] + wn[1] * n[1] + wn[2] * n[2] > 0.99);
    if (f == 0)
    {
      MINIBAY_CHECK(known->GetTuple1(c) == 1 && height->GetTuple1(c) == 12.0f);
      if (cell->GetNumberOfPoints() == 3)
      {
        ++roofTriangles;
        MINIBAY_CHECK(n[2] == 1.0);
        double t0[3], t1[3], t2[3];
        out->GetPoint(cell->GetPointId(0), t0);
        out->GetPoint(cell->GetPointId(1), t1);
        out->GetPoint(cell->GetPointId(2), t2);
        roofArea += vtkTriangle::TriangleArea(t0, t1, t2);
      }
      else
      {
        ++wallQuads;
        MINIBAY_CHECK(std::abs(n[2]) < 1e-6);
        // Outer walls point away from the center, courtyard walls toward it.
        const bool courtyard = centroid[0] > 19.9 && centroid[0] < 25.1 && centroid[1] > 19.9 && centroid[1] < 25.1;
        const double cx = courtyard ? 22.5 : center[0], cy = courtyard ? 22.5 : center[1];
        const double away = n[0] * (centroid[0] - cx) + n[1] * (centroid[1] - cy);
        MINIBAY_CHECK(courtyard ? away < 0 : away > 0);
      }
    }
    if (f == 1 && cell->GetNumberOfPoints() == 3 && n[2] < 0)
    {
      ++floorTriangles;
    }
    if (f == 2 || f == 3)
    {
      MINIBAY_CHECK(known->GetTuple1(c) == 0);
      MINIBAY_CHECK_NEAR(height->GetTuple1(c), 3.66, 1e-5);
    }
  }
  std::cout << "roof triangles " << roofTriangles << ", area " << roofArea << ", walls " << wallQuads << "\n";
  MINIBAY_CHECK(roofTriangles == 8); // 4 + 4 vertices + 2 per hole - 2
  MINIBAY_CHECK_NEAR(roofArea, 400.0 - 25.0, 1e-3);
  MINIBAY_CHECK(wallQuads == 8);
  MINIBAY_CHECK(floorTriangles == 2);
  MINIBAY_CHECK_NEAR(zmin[0], lowest0, 1e-4);
  MINIBAY_CHECK_NEAR(zmax[0], lowest0 + 12.0, 1e-4);
  const double lowest1 = std::min({ Ground(-40, -40), Ground(-30, -40), Ground(-40, -30), Ground(-30, -30) });
  MINIBAY_CHECK_NEAR(zmin[1], lowest1 + 5.0, 1e-4);
  MINIBAY_CHECK_NEAR(zmax[1], lowest1 + 8.0, 1e-4);
  MINIBAY_CHECK_NEAR(zmax[2] - zmin[2], 3.66, 1e-4);
  MINIBAY_CHECK_NEAR(zmin[4], Ground(45, 45) - 3.0, 1e-4);
  MINIBAY_CHECK_NEAR(zmax[4], Ground(45, 45) + 3.0, 1e-4);

  // Distance culling: from 100 m away every building is several pixels tall;
  // from 5 km (720-pixel view, 30 degrees) the 3.66 m ones are under 1.5
  // pixels (0.98) and culled, the 12, 8 and 6 m ones stay.
  vtkNew<vtkMiniBayBuildingsLOD> lod;
  lod->SetInputConnection(buildings->GetOutputPort());
  lod->SetCameraPosition(0, 0, 100);
  lod->Update();
  MINIBAY_CHECK(lod->GetNumberOfKeptBuildings() == 7);
  MINIBAY_CHECK(lod->GetOutput()->GetNumberOfCells() == out->GetNumberOfCells());
  lod->SetCameraPosition(0, -5000, 100);
  lod->Update();
  std::cout << "kept from 5 km: " << lod->GetNumberOfKeptBuildings() << "\n";
  MINIBAY_CHECK(lod->GetNumberOfKeptBuildings() == 3);
  MINIBAY_CHECK(lod->GetOutput()->GetNumberOfPoints() == out->GetNumberOfPoints()); // points shared
  MINIBAY_CHECK(lod->GetOutput()->GetCellData()->GetArray("BuildingId")->GetNumberOfTuples() ==
    lod->GetOutput()->GetNumberOfCells());

  // Without a terrain: the ground height.
  vtkNew<vtkMiniBayBuildings> flat;
  flat->SetInputData(b.Get());
  flat->SetGroundHeight(7.0);
  flat->Update();
  MINIBAY_CHECK(flat->GetNumberOfBuildings() == 8);
  double bounds[6];
  flat->GetOutput()->GetBounds(bounds);
  MINIBAY_CHECK_NEAR(bounds[4], 7.0, 1e-6);
  MINIBAY_CHECK_NEAR(bounds[5], 19.0, 1e-6);
  return EXIT_SUCCESS;
}
