// SPDX-License-Identifier: BSD-3-Clause
// vtkMiniBayLabels' ScreenDeclutter: 300 billboard labels scattered over
// 20 km, rendered from 2, 12 and 60 km: no two drawn labels' screen boxes
// overlap at any zoom; every label in view that is not drawn overlaps a drawn
// one of higher priority (equal: earlier in the input); labels come back as
// the camera comes closer; a drawn box holds its text's pixels.
#include "MiniBayTestUtilities.h"

#include <vtkCamera.h>
#include <vtkIntArray.h>
#include <vtkMiniBayLabels.h>
#include <vtkMinimalStandardRandomSequence.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <set>
#include <vector>

namespace
{
using Box = std::array<double, 4>;

bool Overlap(const Box& a, const Box& b)
{
  return a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3];
}

vtkSmartPointer<vtkPolyData> Labels(int n)
{
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(7);
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkStringArray> text;
  text->SetName("Label");
  vtkNew<vtkIntArray> priority;
  priority->SetName("Priority");
  for (int i = 0; i < n; ++i)
  {
    const double x = random->GetNextRangeValue(-10000, 10000);
    const double y = random->GetNextRangeValue(-10000, 10000);
    points->InsertNextPoint(x, y, 0.0);
    text->InsertNextValue("Station " + std::to_string(i));
    priority->InsertNextValue(static_cast<int>(random->GetNextRangeValue(0, 3)));
  }
  data->SetPoints(points);
  data->GetPointData()->AddArray(text);
  data->GetPointData()->AddArray(priority);
  return data;
}

/// The screen box of label `i` as the test computes it: anchor in display pixels plus the text's extent.
bool BoxOf(vtkRenderer* ren, vtkMiniBayLabels* labels, vtkIdType i, Box& box)
{
  double p[3];
  labels->GetInput()->GetPoint(i, p);
  ren->SetWorldPoint(p[0], p[1], p[2], 1.0);
  ren->WorldToDisplay();
  double d[3];
  ren->GetDisplayPoint(d);
  const int* size = ren->GetSize();
  if (d[0] < 0 || d[1] < 0 || d[0] > size[0] || d[1] > size[1])
  {
    return false; // out of view
  }
  int bb[4];
  auto* text = vtkStringArray::SafeDownCast(labels->GetInput()->GetPointData()->GetAbstractArray("Label"));
  vtkTextRenderer::GetInstance()->GetBoundingBox(
    labels->GetTextProperty(), text->GetValue(i), bb, ren->GetRenderWindow()->GetDPI());
  box = { d[0] + bb[0], d[1] + bb[2], d[0] + bb[1] + 1, d[1] + bb[3] + 1 };
  return true;
}

/// One zoom: no overlap among the drawn; each dropped label in view is crowded out by a drawn one before it.
int CheckZoom(vtkRenderWindow* win, vtkRenderer* ren, vtkMiniBayLabels* labels, double height, int& drawn)
{
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetFocalPoint(0, 0, 0);
  cam->SetPosition(0, -0.3 * height, height);
  cam->SetViewUp(0, 1, 0);
  ren->ResetCameraClippingRange();
  win->Render();
  drawn = labels->GetNumberOfDrawnLabels();
  std::vector<Box> boxes(drawn);
  std::set<vtkIdType> ids;
  vtkDataArray* priority = labels->GetInput()->GetPointData()->GetArray("Priority");
  for (int i = 0; i < drawn; ++i)
  {
    ids.insert(labels->GetDrawnLabel(i, boxes[i].data()));
    for (int j = 0; j < i; ++j)
    {
      if (Overlap(boxes[i], boxes[j]))
      {
        std::cerr << "from " << height << " m: drawn labels " << i << " and " << j << " overlap\n";
        return EXIT_FAILURE;
      }
    }
  }
  int dropped = 0;
  for (vtkIdType k = 0; k < labels->GetInput()->GetNumberOfPoints(); ++k)
  {
    Box b;
    if (ids.count(k) || !BoxOf(ren, labels, k, b))
    {
      continue;
    }
    ++dropped;
    bool crowded = false;
    for (int i = 0; i < drawn && !crowded; ++i)
    {
      double tmp[4];
      const vtkIdType o = labels->GetDrawnLabel(i, tmp);
      const double po = priority->GetTuple1(o), pk = priority->GetTuple1(k);
      crowded = Overlap(b, boxes[i]) && (po > pk || (po == pk && o < k));
    }
    if (!crowded)
    {
      std::cerr << "from " << height << " m: label " << k << " was dropped but nothing before it overlaps it\n";
      return EXIT_FAILURE;
    }
  }
  std::cout << "from " << height << " m: " << drawn << " labels drawn, " << dropped << " dropped in view\n";
  return EXIT_SUCCESS;
}

/// The drawn labels' boxes hold their text's pixels (white text on black, no shadow).
int CheckBoxHoldsText(vtkRenderWindow* win, vtkRenderer* ren, vtkMiniBayLabels* labels)
{
  vtkNew<vtkUnsignedCharArray> pixels;
  const int* size = win->GetSize();
  win->GetPixelData(0, 0, size[0] - 1, size[1] - 1, 1, pixels);
  std::vector<Box> boxes(labels->GetNumberOfDrawnLabels());
  for (int i = 0; i < labels->GetNumberOfDrawnLabels(); ++i)
  {
    labels->GetDrawnLabel(i, boxes[i].data());
  }
  int lit = 0, outside = 0;
  for (int y = 0; y < size[1]; ++y)
  {
    for (int x = 0; x < size[0]; ++x)
    {
      if (pixels->GetValue(3 * (y * size[0] + x)) < 128)
      {
        continue;
      }
      ++lit;
      // Within 1.5 px: the billboard snaps its anchor to the pixel grid (half a
      // pixel), and a glyph's antialiased edge may light one pixel more.
      const double m = 1.5;
      const bool in = std::any_of(boxes.begin(), boxes.end(), [&](const Box& b) {
        return x >= b[0] - m && x <= b[2] + m && y >= b[1] - m && y <= b[3] + m;
      });
      if (!in)
      {
        ++outside;
        double nearest = HUGE_VAL;
        for (const Box& b : boxes)
        {
          const double dx = std::max({ b[0] - x, 0.0, x - b[2] });
          const double dy = std::max({ b[1] - y, 0.0, y - b[3] });
          nearest = std::min(nearest, std::hypot(dx, dy));
        }
        std::cerr << "text pixel (" << x << ", " << y << ") " << nearest << " px from a drawn box\n";
      }
    }
  }
  std::cout << lit << " text pixels, " << outside << " outside the drawn boxes\n";
  MINIBAY_CHECK(lit > 500 && outside == 0);
  (void)ren;
  return EXIT_SUCCESS;
}
}

int TestMiniBayLabelsScreen(int, char*[])
{
  vtkNew<vtkRenderWindow> win;
  win->SetSize(800, 600);
  win->SetMultiSamples(0);
  vtkNew<vtkRenderer> ren;
  ren->SetBackground(0, 0, 0);
  win->AddRenderer(ren);
  vtkNew<vtkMiniBayLabels> labels;
  labels->SetInputData(Labels(300));
  labels->ScreenDeclutterOn();
  labels->GetTextProperty()->SetFontSize(14);
  labels->GetTextProperty()->SetColor(1, 1, 1);
  labels->GetTextProperty()->ShadowOff();
  labels->GetTextProperty()->SetJustificationToCentered();
  labels->GetTextProperty()->SetVerticalJustificationToBottom();
  ren->AddViewProp(labels);
  ren->GetActiveCamera()->SetViewAngle(45);
  int far = 0, middle = 0, near = 0;
  if (CheckZoom(win, ren, labels, 60000, far) || CheckBoxHoldsText(win, ren, labels) ||
    CheckZoom(win, ren, labels, 12000, middle) || CheckZoom(win, ren, labels, 2000, near))
  {
    return EXIT_FAILURE;
  }
  // Far away most labels are crowded out; closer, fewer are in view and more of them are drawn.
  MINIBAY_CHECK(far > 5 && far < 150);
  MINIBAY_CHECK(middle > far);
  MINIBAY_CHECK(near > 0);
  // Screen decluttering hides labels; it removes none (the ground declutter is off).
  MINIBAY_CHECK(labels->GetNumberOfBillboards() == 300);
  return EXIT_SUCCESS;
}
