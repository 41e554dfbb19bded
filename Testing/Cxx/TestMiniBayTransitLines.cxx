// SPDX-License-Identifier: BSD-3-Clause
// vtkMiniBayTransitLines on a line that turns back on itself (east 200 m,
// then back west): two pieces, each a ribbon (or a tube) Width across,
// lifted Height, in its route color as active cell scalars, the frame
// origin passed; a non-finite Width fails the request.
#include "MiniBayTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkMiniBayFrame.h"
#include "vtkMiniBayTransitLines.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTestErrorObserver.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <limits>

namespace
{
/// One route (red) along y = 0: 0 -> 100 -> 200 m east, then back to 50 m.
vtkSmartPointer<vtkPolyData> UTurn()
{
  vtkNew<vtkPoints> points;
  for (double x : { 0.0, 100.0, 200.0, 50.0 })
  {
    points->InsertNextPoint(x, 0.0, 10.0);
  }
  const vtkIdType ids[] = { 0, 1, 2, 3 };
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(4, ids);
  vtkNew<vtkUnsignedCharArray> color;
  color->SetName("RouteColor");
  color->SetNumberOfComponents(3);
  const unsigned char red[3] = { 255, 0, 0 };
  color->InsertNextTypedTuple(red);
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetLines(lines);
  pd->GetCellData()->AddArray(color);
  const double origin[3] = { -122.4375, 37.75, 0.0 };
  vtkMiniBayFrame::StampFieldData(pd, origin);
  return pd;
}

/// Every cell of `out` red, `RouteColor` active, the frame origin kept.
bool RedWithFrame(vtkPolyData* out)
{
  auto* scalars = vtkUnsignedCharArray::SafeDownCast(out->GetCellData()->GetScalars());
  if (!scalars || std::string(scalars->GetName()) != "RouteColor" ||
    scalars->GetNumberOfTuples() != out->GetNumberOfCells())
  {
    return false;
  }
  for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
  {
    if (scalars->GetValue(3 * i) != 255 || scalars->GetValue(3 * i + 1) != 0)
    {
      return false;
    }
  }
  double origin[3];
  return vtkMiniBayFrame::ReadFieldData(out, origin) && origin[1] == 37.75;
}
}

int TestMiniBayTransitLines(int, char*[])
{
  vtkNew<vtkMiniBayTransitLines> lines;
  MINIBAY_CHECK(lines->GetStyle() == vtkMiniBayTransitLines::RIBBON);
  MINIBAY_CHECK(lines->GetWidth() == minibay::TransitLinesParameters::Width.Default);
  MINIBAY_CHECK(lines->GetHeight() == minibay::TransitLinesParameters::Height.Default);
  lines->SetInputData(UTurn());
  lines->SetWidth(8.0);
  lines->SetHeight(3.0);
  lines->Update();

  // Ribbons: one strip per piece, split at the U-turn; 8 m wide, 3 m up.
  vtkPolyData* out = lines->GetOutput();
  MINIBAY_CHECK(out->GetNumberOfStrips() == 2 && out->GetNumberOfPolys() == 0);
  double b[6];
  out->GetBounds(b);
  MINIBAY_CHECK(std::abs(b[0]) < 1e-9 && std::abs(b[1] - 200.0) < 1e-9);
  MINIBAY_CHECK(std::abs(b[2] + 4.0) < 1e-9 && std::abs(b[3] - 4.0) < 1e-9);
  MINIBAY_CHECK(std::abs(b[4] - 13.0) < 1e-9 && std::abs(b[5] - 13.0) < 1e-9);
  MINIBAY_CHECK(RedWithFrame(out));

  // Tubes: 8 m across; per piece a strip for each of the 8 sides and each cap.
  lines->SetStyleToTube();
  lines->Update();
  out = lines->GetOutput();
  MINIBAY_CHECK(out->GetNumberOfStrips() == 2 * (8 + 2) && out->GetNumberOfPolys() == 0);
  out->GetBounds(b);
  MINIBAY_CHECK(b[5] - b[4] > 7.3 && b[5] - b[4] < 8.0 + 1e-6); // 8 sides: at least cos(22.5 deg)
  MINIBAY_CHECK(std::abs(0.5 * (b[4] + b[5]) - 13.0) < 1e-6);
  MINIBAY_CHECK(RedWithFrame(out));

  // Clamps, and a non-finite width fails the request with one error.
  lines->SetWidth(0.0);
  MINIBAY_CHECK(lines->GetWidth() == minibay::TransitLinesParameters::Width.Min);
  lines->SetHeight(1e9);
  MINIBAY_CHECK(lines->GetHeight() == minibay::TransitLinesParameters::Height.Max);
  vtkNew<vtkTest::ErrorObserver> errors;
  lines->AddObserver(vtkCommand::ErrorEvent, errors);
  lines->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  lines->SetWidth(std::numeric_limits<double>::quiet_NaN());
  MINIBAY_CHECK(!lines->GetExecutive()->Update());
  MINIBAY_CHECK(errors->GetErrorMessage().find("Width and Height must be finite") != std::string::npos);
  return EXIT_SUCCESS;
}
