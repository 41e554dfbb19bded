// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayLabels.h"

#include "vtkActor.h"
#include "vtkActor2D.h"
#include "vtkBillboardTextActor3D.h"
#include "vtkBoundingBox.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkLabelPlacementMapper.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSetToLabelHierarchy.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPropCollection.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkStringArray.h"
#include "vtkTextRenderer.h"
#include "vtkWindow.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <unordered_map>
#include <utility>

vtkStandardNewMacro(vtkMiniBayLabels);

namespace
{
/**
 * Whether a billboard's anchor lies in the view frustum of `viewport`: the
 * labels drawn are those whose anchor is in view, as VTK's frustum culler
 * picks billboards that are props of their own (before their first render a
 * billboard's bounds are its anchor, and a culled one never gets its text).
 */
bool AnchorInView(vtkBillboardTextActor3D* label, vtkViewport* viewport)
{
  auto* ren = vtkRenderer::SafeDownCast(viewport);
  if (!ren || !ren->GetActiveCamera())
  {
    return true;
  }
  double aspect[2];
  ren->GetAspect(aspect);
  double planes[24];
  ren->GetActiveCamera()->GetFrustumPlanes(aspect[0] / aspect[1], planes);
  const double* p = label->GetPosition();
  for (int i = 0; i < 6; ++i)
  {
    if (planes[4 * i] * p[0] + planes[4 * i + 1] * p[1] + planes[4 * i + 2] * p[2] + planes[4 * i + 3] < 0.0)
    {
      return false;
    }
  }
  return true;
}

/**
 * The kept labels' ground points in square cells of a side a little over the
 * declutter distance, so that a point closer than the distance to a kept one
 * finds it in its own cell or one of the eight around it.
 */
class KeptGrid
{
public:
  /// `extent`: the largest |x| or |y| of the points (the cells keep their indices small).
  KeptGrid(double distance, double extent)
    : Distance(distance)
    , Cell(std::max(distance * (1.0 + 1e-6), extent * 1e-6))
  {
  }

  /// Whether a kept point lies closer than the distance to `p` (in X and Y).
  bool Crowded(const double p[3]) const
  {
    const Key c = this->CellOf(p);
    for (long long dx = -1; dx <= 1; ++dx)
    {
      for (long long dy = -1; dy <= 1; ++dy)
      {
        auto it = this->Cells.find({ c.first + dx, c.second + dy });
        if (it == this->Cells.end())
        {
          continue;
        }
        for (const auto& q : it->second)
        {
          if (std::hypot(p[0] - q[0], p[1] - q[1]) < this->Distance)
          {
            return true;
          }
        }
      }
    }
    return false;
  }

  void Add(const double p[3]) { this->Cells[this->CellOf(p)].push_back({ { p[0], p[1] } }); }

private:
  using Key = std::pair<long long, long long>;
  Key CellOf(const double p[3]) const
  {
    return { static_cast<long long>(std::floor(p[0] / this->Cell)),
      static_cast<long long>(std::floor(p[1] / this->Cell)) };
  }

  double Distance;
  double Cell;
  std::map<Key, std::vector<std::array<double, 2>>> Cells;
};
/**
 * The drawn labels' screen boxes in square cells of CellSize pixels: a box
 * is tested only against the boxes of the cells it covers (within the
 * viewport's cells and one around them: what lies beyond is not seen).
 */
class ScreenGrid
{
public:
  static constexpr double CellSize = 64.0;

  ScreenGrid(const int size[2])
    : Columns(static_cast<long long>(std::ceil(size[0] / CellSize)) + 2)
    , Rows(static_cast<long long>(std::ceil(size[1] / CellSize)) + 2)
  {
  }

  /// Whether `box` (x0, y0, x1, y1) overlaps a box added before (touching is not overlapping).
  bool Overlaps(const std::vector<double>& box) const
  {
    bool hit = false;
    this->ForCells(box, [&](long long cell) {
      auto it = this->Cells.find(cell);
      for (size_t k = 0; !hit && it != this->Cells.end() && k < it->second.size(); ++k)
      {
        const auto& o = this->Boxes[it->second[k]];
        hit = box[0] < o[2] && o[0] < box[2] && box[1] < o[3] && o[1] < box[3];
      }
    });
    return hit;
  }

  void Add(const std::vector<double>& box)
  {
    const size_t index = this->Boxes.size();
    this->Boxes.push_back(box);
    this->ForCells(box, [&](long long cell) { this->Cells[cell].push_back(index); });
  }

private:
  template <typename F>
  void ForCells(const std::vector<double>& box, F&& f) const
  {
    auto clampCell = [](double v, long long n) {
      return std::min(std::max(static_cast<long long>(std::floor(v / CellSize)), -1LL), n - 2);
    };
    for (long long y = clampCell(box[1], this->Rows); y <= clampCell(box[3], this->Rows); ++y)
    {
      for (long long x = clampCell(box[0], this->Columns); x <= clampCell(box[2], this->Columns);
           ++x)
      {
        f((y + 1) * this->Columns + (x + 1));
      }
    }
  }

  long long Columns, Rows;
  std::vector<std::vector<double>> Boxes;
  std::unordered_map<long long, std::vector<size_t>> Cells;
};
}

//------------------------------------------------------------------------------
vtkMiniBayLabels::vtkMiniBayLabels() = default;

//------------------------------------------------------------------------------
vtkMiniBayLabels::~vtkMiniBayLabels() = default;

//------------------------------------------------------------------------------
bool vtkMiniBayLabels::Settings::operator==(const Settings& o) const
{
  return this->Mode == o.Mode && this->Input == o.Input && this->InputTime == o.InputTime &&
    this->LabelArray == o.LabelArray && this->PriorityArray == o.PriorityArray &&
    this->DeclutterDistance == o.DeclutterDistance && this->TextTime == o.TextTime;
}

//------------------------------------------------------------------------------
void vtkMiniBayLabels::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << (this->Mode == Placed ? "Placed" : "Billboard") << "\n";
  os << indent << "Input: " << this->Input.Get() << "\n";
  os << indent << "LabelArrayName: " << this->LabelArrayName << "\n";
  os << indent << "PriorityArrayName: " << this->PriorityArrayName << "\n";
  os << indent << "DeclutterDistance: " << this->DeclutterDistance << "\n";
  os << indent << "ScreenDeclutter: " << this->ScreenDeclutter << "\n";
  os << indent << "TextProperty:\n";
  this->TextProperty->PrintSelf(os, indent.GetNextIndent());
}

//------------------------------------------------------------------------------
void vtkMiniBayLabels::SetInputData(vtkPolyData* input)
{
  if (this->Input != input)
  {
    this->Input = input;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkPolyData* vtkMiniBayLabels::GetInput() const
{
  return this->Input;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkMiniBayLabels::GetMTime()
{
  vtkMTimeType t = std::max(this->Superclass::GetMTime(), this->TextProperty->GetMTime());
  return this->Input ? std::max(t, this->Input->GetMTime()) : t;
}

//------------------------------------------------------------------------------
void vtkMiniBayLabels::Update()
{
  // What the props are made from (not this prop's MTime: render passes touch
  // it, setting their keys, and the labels' text must survive a frame).
  const Settings now{ this->Mode, this->Input.Get(), this->Input ? this->Input->GetMTime() : 0,
    this->LabelArrayName, this->PriorityArrayName, this->Distance(), this->TextProperty->GetMTime() };
  if (this->Built && now == *this->Built)
  {
    return;
  }
  this->Built.reset(new Settings(now));
  ++this->Builds;
  this->Shown.clear();
  this->ScreenBoxes.clear();
  this->DrawnLabels.clear();
  this->Billboards.clear();
  this->Overlay = nullptr;
  this->Candidates = 0;
  this->Kept.clear();
  auto* text = this->Input
    ? vtkStringArray::SafeDownCast(
        this->Input->GetPointData()->GetAbstractArray(this->LabelArrayName.c_str()))
    : nullptr;
  if (!text)
  {
    return;
  }
  const vtkIdType n = std::min(this->Input->GetNumberOfPoints(), text->GetNumberOfValues());
  this->Kept = this->Declutter(text, n);
  if (this->Mode == Placed)
  {
    this->BuildPlaced(n);
  }
  else
  {
    this->BuildBillboards(text);
  }
}

//------------------------------------------------------------------------------
std::vector<vtkIdType> vtkMiniBayLabels::Declutter(vtkStringArray* text, vtkIdType n) const
{
  std::vector<vtkIdType> order;
  double extent = 0.0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (!text->GetValue(i).empty())
    {
      order.push_back(i);
      const double* p = this->Input->GetPoint(i);
      for (int c = 0; c < 2; ++c)
      {
        extent = std::isfinite(p[c]) ? std::max(extent, std::abs(p[c])) : extent;
      }
    }
  }
  const double distance = this->Distance();
  if (distance <= 0.0)
  {
    return order;
  }
  // From the highest priority down, equal ones (and all without the array) in input order.
  if (vtkDataArray* priority = this->Input->GetPointData()->GetArray(this->PriorityArrayName.c_str()))
  {
    std::vector<double> rank(static_cast<size_t>(n), 0.0);
    for (vtkIdType i : order)
    {
      const double v = priority->GetComponent(i, 0);
      rank[i] = std::isnan(v) ? -std::numeric_limits<double>::infinity() : v;
    }
    std::stable_sort(
      order.begin(), order.end(), [&rank](vtkIdType a, vtkIdType b) { return rank[a] > rank[b]; });
  }
  // A label is kept unless a kept one lies closer on the ground (a point off
  // the finite plane is never crowded and crowds none).
  KeptGrid grid(distance, extent);
  std::vector<vtkIdType> kept;
  for (vtkIdType i : order)
  {
    const double* p = this->Input->GetPoint(i);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]))
    {
      kept.push_back(i);
    }
    else if (!grid.Crowded(p))
    {
      grid.Add(p);
      kept.push_back(i);
    }
  }
  std::sort(kept.begin(), kept.end());
  return kept;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> vtkMiniBayLabels::PlacedInput() const
{
  if (this->Distance() <= 0.0 || !this->Input->GetPoints())
  {
    return this->Input;
  }
  auto kept = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataType(this->Input->GetPoints()->GetDataType());
  points->SetNumberOfPoints(static_cast<vtkIdType>(this->Kept.size()));
  vtkPointData* from = this->Input->GetPointData();
  vtkPointData* to = kept->GetPointData();
  to->CopyAllocate(from, static_cast<vtkIdType>(this->Kept.size()));
  for (size_t i = 0; i < this->Kept.size(); ++i)
  {
    const auto k = static_cast<vtkIdType>(i);
    points->SetPoint(k, this->Input->GetPoint(this->Kept[i]));
    to->CopyData(from, this->Kept[i], k);
  }
  kept->SetPoints(points);
  return kept;
}

//------------------------------------------------------------------------------
void vtkMiniBayLabels::BuildPlaced(vtkIdType n)
{
  vtkSmartPointer<vtkPolyData> input = this->PlacedInput();
  this->Candidates = static_cast<int>(this->Distance() <= 0.0 ? n : input->GetNumberOfPoints());
  vtkNew<vtkPointSetToLabelHierarchy> hierarchy;
  hierarchy->SetInputData(input);
  hierarchy->SetLabelArrayName(this->LabelArrayName.c_str());
  if (input->GetPointData()->GetArray(this->PriorityArrayName.c_str()))
  {
    hierarchy->SetPriorityArrayName(this->PriorityArrayName.c_str());
  }
  hierarchy->SetTextProperty(this->TextProperty);
  vtkNew<vtkLabelPlacementMapper> placement;
  placement->SetInputConnection(hierarchy->GetOutputPort());
  placement->SetPlaceAllLabels(false); // declutter: a label overlapping a higher-priority one is dropped
  placement->SetMaximumLabelFraction(1.0);
  placement->UseDepthBufferOff();
  this->Overlay = vtkSmartPointer<vtkActor2D>::New();
  this->Overlay->SetMapper(placement);
}

//------------------------------------------------------------------------------
void vtkMiniBayLabels::BuildBillboards(vtkStringArray* text)
{
  for (vtkIdType i : this->Kept)
  {
    auto label = vtkSmartPointer<vtkBillboardTextActor3D>::New();
    label->SetInput(text->GetValue(i).c_str());
    label->SetPosition(this->Input->GetPoint(i));
    label->SetTextProperty(this->TextProperty);
    // The label's quad is an actor of its own: unlit, so the sun does not darken the text.
    vtkNew<vtkPropCollection> quads;
    label->GetActors(quads);
    quads->InitTraversal();
    while (vtkProp* prop = quads->GetNextProp())
    {
      if (auto* quad = vtkActor::SafeDownCast(prop))
      {
        quad->GetProperty()->LightingOff();
      }
    }
    this->Billboards.push_back(label);
  }
  this->Candidates = static_cast<int>(this->Billboards.size());
}

//------------------------------------------------------------------------------
int vtkMiniBayLabels::GetNumberOfLabels()
{
  this->Update();
  return this->Candidates;
}

//------------------------------------------------------------------------------
void vtkMiniBayLabels::GetKeptLabels(vtkIdList* ids)
{
  this->Update();
  if (!ids)
  {
    return;
  }
  ids->SetNumberOfIds(static_cast<vtkIdType>(this->Kept.size()));
  for (size_t i = 0; i < this->Kept.size(); ++i)
  {
    ids->SetId(static_cast<vtkIdType>(i), this->Kept[i]);
  }
}

//------------------------------------------------------------------------------
int vtkMiniBayLabels::GetNumberOfBillboards()
{
  this->Update();
  return static_cast<int>(this->Billboards.size());
}

//------------------------------------------------------------------------------
vtkBillboardTextActor3D* vtkMiniBayLabels::GetBillboard(int i)
{
  this->Update();
  return i >= 0 && i < static_cast<int>(this->Billboards.size()) ? this->Billboards[i].Get() : nullptr;
}

//------------------------------------------------------------------------------
double* vtkMiniBayLabels::GetBounds()
{
  this->Update();
  // Overlay labels take no room in the scene (as a vtkActor2D); billboards do.
  vtkBoundingBox box;
  for (const auto& label : this->Billboards)
  {
    if (const double* b = label->GetBounds())
    {
      if (vtkMath::AreBoundsInitialized(b))
      {
        box.AddBounds(b);
      }
    }
  }
  if (!box.IsValid())
  {
    return nullptr;
  }
  box.GetBounds(this->Bounds);
  return this->Bounds;
}

//------------------------------------------------------------------------------
void vtkMiniBayLabels::UpdateScreen(vtkViewport* viewport)
{
  auto* ren = vtkRenderer::SafeDownCast(viewport);
  vtkCamera* camera = ren ? ren->GetActiveCamera() : nullptr;
  if (!camera)
  {
    return;
  }
  const int* size = ren->GetSize();
  if (this->Shown.size() == this->Billboards.size() && this->ScreenStamp[0] == camera->GetMTime() &&
    this->ScreenStamp[1] == this->Builds && this->ScreenSize[0] == size[0] &&
    this->ScreenSize[1] == size[1])
  {
    return;
  }
  this->ScreenStamp[0] = camera->GetMTime();
  this->ScreenStamp[1] = this->Builds;
  this->ScreenSize[0] = size[0];
  this->ScreenSize[1] = size[1];
  const size_t n = this->Billboards.size();
  this->Shown.assign(n, 0);
  this->ScreenBoxes.assign(n, std::vector<double>(4, 0.0));
  this->DrawnLabels.clear();
  // From the highest priority down, equal ones in input order.
  std::vector<size_t> order(n);
  std::vector<double> rank(n, 0.0);
  vtkDataArray* priority = this->Input->GetPointData()->GetArray(this->PriorityArrayName.c_str());
  for (size_t i = 0; i < n; ++i)
  {
    order[i] = i;
    const double v = priority ? priority->GetComponent(this->Kept[i], 0) : 0.0;
    rank[i] = std::isnan(v) ? -std::numeric_limits<double>::infinity() : v;
  }
  std::stable_sort(order.begin(), order.end(), [&rank](size_t a, size_t b) { return rank[a] > rank[b]; });
  vtkTextRenderer* text = vtkTextRenderer::GetInstance();
  const int dpi = ren->GetVTKWindow() ? ren->GetVTKWindow()->GetDPI() : 72;
  ScreenGrid grid(size);
  for (size_t i : order)
  {
    vtkBillboardTextActor3D* label = this->Billboards[i];
    const double* p = label->GetPosition();
    ren->SetWorldPoint(p[0], p[1], p[2], 1.0);
    ren->WorldToDisplay();
    const double* d = ren->GetDisplayPoint();
    int bbox[4] = { 0, -1, 0, -1 };
    if (!AnchorInView(label, ren) || !text ||
      !text->GetBoundingBox(this->TextProperty, label->GetInput(), bbox, dpi))
    {
      continue;
    }
    std::vector<double>& box = this->ScreenBoxes[i];
    box = { d[0] + bbox[0], d[1] + bbox[2], d[0] + bbox[1] + 1.0, d[1] + bbox[3] + 1.0 };
    if (!grid.Overlaps(box))
    {
      grid.Add(box);
      this->Shown[i] = 1;
      this->DrawnLabels.push_back(static_cast<vtkIdType>(i));
    }
  }
  std::sort(this->DrawnLabels.begin(), this->DrawnLabels.end());
}

//------------------------------------------------------------------------------
int vtkMiniBayLabels::GetNumberOfDrawnLabels() const
{
  return static_cast<int>(this->DrawnLabels.size());
}

//------------------------------------------------------------------------------
vtkIdType vtkMiniBayLabels::GetDrawnLabel(int i, double box[4]) const
{
  if (i < 0 || i >= static_cast<int>(this->DrawnLabels.size()))
  {
    std::fill(box, box + 4, 0.0);
    return -1;
  }
  const auto b = static_cast<size_t>(this->DrawnLabels[i]);
  std::copy(this->ScreenBoxes[b].begin(), this->ScreenBoxes[b].end(), box);
  return this->Kept[b];
}

//------------------------------------------------------------------------------
int vtkMiniBayLabels::Forward(vtkViewport* viewport, int (vtkProp::*render)(vtkViewport*))
{
  this->Update();
  const bool screen = this->ScreenDeclutter && this->Mode == Billboard;
  if (screen)
  {
    this->UpdateScreen(viewport);
  }
  int rendered = 0;
  for (size_t i = 0; i < this->Billboards.size(); ++i)
  {
    const auto& label = this->Billboards[i];
    if (screen ? (i < this->Shown.size() && this->Shown[i]) : AnchorInView(label, viewport))
    {
      // The labels share this prop's keys (depth peeling and other passes).
      label->SetPropertyKeys(this->GetPropertyKeys());
      rendered += (label.Get()->*render)(viewport);
    }
  }
  if (this->Overlay)
  {
    this->Overlay->SetPropertyKeys(this->GetPropertyKeys());
    rendered += (this->Overlay.Get()->*render)(viewport);
  }
  return rendered;
}

//------------------------------------------------------------------------------
int vtkMiniBayLabels::RenderOpaqueGeometry(vtkViewport* viewport)
{
  return this->Forward(viewport, &vtkProp::RenderOpaqueGeometry);
}

//------------------------------------------------------------------------------
int vtkMiniBayLabels::RenderTranslucentPolygonalGeometry(vtkViewport* viewport)
{
  return this->Forward(viewport, &vtkProp::RenderTranslucentPolygonalGeometry);
}

//------------------------------------------------------------------------------
int vtkMiniBayLabels::RenderOverlay(vtkViewport* viewport)
{
  return this->Forward(viewport, &vtkProp::RenderOverlay);
}

//------------------------------------------------------------------------------
vtkTypeBool vtkMiniBayLabels::HasTranslucentPolygonalGeometry()
{
  this->Update();
  for (const auto& label : this->Billboards)
  {
    if (label->HasTranslucentPolygonalGeometry())
    {
      return 1;
    }
  }
  return this->Overlay ? this->Overlay->HasTranslucentPolygonalGeometry() : 0;
}

//------------------------------------------------------------------------------
void vtkMiniBayLabels::ReleaseGraphicsResources(vtkWindow* window)
{
  for (const auto& label : this->Billboards)
  {
    label->ReleaseGraphicsResources(window);
  }
  if (this->Overlay)
  {
    this->Overlay->ReleaseGraphicsResources(window);
  }
}

//------------------------------------------------------------------------------
void vtkMiniBayLabels::GetActors(vtkPropCollection* actors)
{
  this->Update();
  for (const auto& label : this->Billboards)
  {
    label->GetActors(actors);
  }
}
