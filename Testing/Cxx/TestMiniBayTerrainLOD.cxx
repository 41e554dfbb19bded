// SPDX-License-Identifier: BSD-3-Clause
// vtkMiniBayTerrainLOD on a synthetic terrain (a 200 x 200 post grid, a
// hill): about TargetTriangleCount triangles, the heights kept within a bin's
// relief, each vertex with the point data of its nearest post, normals
// recomputed, the field data passed; an empty input passes through.
#include "MiniBayTestUtilities.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkMiniBayTerrainLOD.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTriangleFilter.h"

#include <cmath>

namespace
{
double Hill(double x, double y)
{
  return 100.0 * std::exp(-(x * x + y * y) / (2.0 * 1500.0 * 1500.0));
}
}

int TestMiniBayTerrainLOD(int, char*[])
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-5000, -5000, 0);
  plane->SetPoint1(5000, -5000, 0);
  plane->SetPoint2(-5000, 5000, 0);
  plane->SetResolution(199, 199);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(plane->GetOutputPort());
  triangles->Update();
  vtkNew<vtkPolyData> terrain;
  terrain->DeepCopy(triangles->GetOutput());
  vtkNew<vtkFloatArray> elevation;
  elevation->SetName("Elevation");
  for (vtkIdType i = 0; i < terrain->GetNumberOfPoints(); ++i)
  {
    double p[3];
    terrain->GetPoint(i, p);
    p[2] = Hill(p[0], p[1]);
    terrain->GetPoints()->SetPoint(i, p);
    elevation->InsertNextValue(static_cast<float>(p[2]));
  }
  terrain->GetPointData()->AddArray(elevation);
  vtkNew<vtkDoubleArray> stamp;
  stamp->SetName("Stamp");
  stamp->InsertNextValue(1.0);
  terrain->GetFieldData()->AddArray(stamp);
  MINIBAY_CHECK(terrain->GetNumberOfPolys() == 2 * 199 * 199);

  vtkNew<vtkMiniBayTerrainLOD> lod;
  lod->SetInputData(terrain);
  lod->SetTargetTriangleCount(5000);
  lod->Update();
  vtkPolyData* coarse = lod->GetOutput();
  const vtkIdType n = coarse->GetNumberOfPolys();
  MINIBAY_CHECK(n > 2500 && n < 7500);
  vtkDataArray* z = coarse->GetPointData()->GetArray("Elevation");
  MINIBAY_CHECK(z && coarse->GetPointData()->GetNormals() && coarse->GetFieldData()->GetArray("Stamp"));
  for (vtkIdType i = 0; i < coarse->GetNumberOfPoints(); ++i)
  {
    double p[3];
    coarse->GetPoint(i, p);
    // A bin is about 200 m: the hill's slope is at most 0.04, so a few meters.
    MINIBAY_CHECK_NEAR(p[2], Hill(p[0], p[1]), 10.0);
    MINIBAY_CHECK_NEAR(z->GetTuple1(i), Hill(p[0], p[1]), 10.0);
  }

  // The largest target (1e9) asks for no more than the input has: the input
  // itself, without 5e8 clustering bins.
  lod->SetTargetTriangleCount(static_cast<vtkIdType>(1e9));
  lod->Update();
  MINIBAY_CHECK(lod->GetOutput()->GetNumberOfPolys() == terrain->GetNumberOfPolys());

  vtkNew<vtkPolyData> empty;
  lod->SetInputData(empty);
  lod->Update();
  MINIBAY_CHECK(lod->GetOutput()->GetNumberOfPoints() == 0);
  return EXIT_SUCCESS;
}
