// SPDX-License-Identifier: BSD-3-Clause
// vtkMiniBayRoadsLOD: the ribbons at least MinimumWidth wide with their cell
// data, the points shared; an input without Width fails the request.
#include "MiniBayTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkMiniBayRoadsLOD.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTestErrorObserver.h"

#include <string>

int TestMiniBayRoadsLOD(int, char*[])
{
  // Three ribbons (quads) of widths 5, 12 and 20 m.
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkDoubleArray> width;
  width->SetName("Width");
  const double widths[3] = { 5.0, 12.0, 20.0 };
  for (int r = 0; r < 3; ++r)
  {
    const vtkIdType first = points->GetNumberOfPoints();
    points->InsertNextPoint(0, 100 * r, 0);
    points->InsertNextPoint(50, 100 * r, 0);
    points->InsertNextPoint(50, 100 * r + widths[r], 0);
    points->InsertNextPoint(0, 100 * r + widths[r], 0);
    const vtkIdType quad[4] = { first, first + 1, first + 2, first + 3 };
    polys->InsertNextCell(4, quad);
    width->InsertNextValue(widths[r]);
  }
  vtkNew<vtkPolyData> ribbons;
  ribbons->SetPoints(points);
  ribbons->SetPolys(polys);
  ribbons->GetCellData()->AddArray(width);

  vtkNew<vtkMiniBayRoadsLOD> lod;
  MINIBAY_CHECK(lod->GetMinimumWidth() == 12.0);
  lod->SetInputData(ribbons);
  lod->Update();
  vtkPolyData* out = lod->GetOutput();
  MINIBAY_CHECK(out->GetNumberOfPolys() == 2 && out->GetPoints() == ribbons->GetPoints());
  vtkDataArray* kept = out->GetCellData()->GetArray("Width");
  MINIBAY_CHECK(kept && kept->GetTuple1(0) == 12.0 && kept->GetTuple1(1) == 20.0);
  lod->SetMinimumWidth(0.0);
  lod->Update();
  MINIBAY_CHECK(lod->GetOutput()->GetNumberOfPolys() == 3);
  lod->SetMinimumWidth(1e6);
  MINIBAY_CHECK(lod->GetMinimumWidth() == 1000.0);

  // Not ribbons: one error naming the array, a failed request.
  vtkNew<vtkPolyData> bare;
  bare->SetPoints(points);
  bare->SetPolys(polys);
  vtkNew<vtkMiniBayRoadsLOD> failing;
  vtkNew<vtkTest::ErrorObserver> errors;
  failing->AddObserver(vtkCommand::ErrorEvent, errors);
  failing->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  failing->SetInputData(bare);
  MINIBAY_CHECK(!failing->GetExecutive()->Update());
  MINIBAY_CHECK(errors->GetErrorMessage().find("no cell array 'Width'") != std::string::npos);
  return EXIT_SUCCESS;
}
