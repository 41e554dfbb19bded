// SPDX-License-Identifier: BSD-3-Clause
// vtkMiniBayLabels' DeclutterDistance: of two labels closer on the ground
// than the distance the lower-priority one is dropped, farther apart both are
// kept, of equal priorities (or without the priority array) the earlier
// point wins; a label is only crowded out by one that was kept; Z does not
// count, empty text crowds no label out, the distance is a set-clamp to the
// labels' table (MiniBayLabelsParameters.h) and both kinds draw the kept
// labels. Against a plain all-pairs count on a few thousand random points.
#include "MiniBayTestUtilities.h"

#include <MiniBayLabelsParameters.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkDoubleArray.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkMiniBayLabels.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace
{
struct Point
{
  double X, Y, Z;
  std::string Text;
  int Priority;
};

/// Label anchors with a `Label` text array and, when `priorities`, an int `Priority` array.
vtkSmartPointer<vtkPolyData> MakeLabels(const std::vector<Point>& points, bool priorities)
{
  vtkNew<vtkPoints> xyz;
  vtkNew<vtkStringArray> text;
  text->SetName("Label");
  vtkNew<vtkIntArray> priority;
  priority->SetName("Priority");
  for (const Point& p : points)
  {
    xyz->InsertNextPoint(p.X, p.Y, p.Z);
    text->InsertNextValue(p.Text);
    priority->InsertNextValue(p.Priority);
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(xyz);
  data->GetPointData()->AddArray(text);
  if (priorities)
  {
    data->GetPointData()->AddArray(priority);
  }
  return data;
}

/// The ids the labels keep.
std::vector<vtkIdType> Kept(vtkMiniBayLabels* labels)
{
  vtkNew<vtkIdList> ids;
  labels->GetKeptLabels(ids);
  std::vector<vtkIdType> kept;
  for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
  {
    kept.push_back(ids->GetId(i));
  }
  return kept;
}

/// The ids kept for `points` at `distance`.
std::vector<vtkIdType> Kept(const std::vector<Point>& points, bool priorities, double distance)
{
  vtkNew<vtkMiniBayLabels> labels;
  labels->SetInputData(MakeLabels(points, priorities));
  labels->SetDeclutterDistance(distance);
  return Kept(labels);
}

/// The rule spelled out, all pairs: from the highest priority down (input order
/// among equals), a label is kept unless a kept one lies closer than `distance`.
std::vector<vtkIdType> Reference(const std::vector<Point>& points, double distance)
{
  std::vector<vtkIdType> order(points.size());
  for (size_t i = 0; i < order.size(); ++i)
  {
    order[i] = static_cast<vtkIdType>(i);
  }
  std::stable_sort(order.begin(), order.end(),
    [&](vtkIdType a, vtkIdType b) { return points[a].Priority > points[b].Priority; });
  std::vector<vtkIdType> kept;
  for (vtkIdType i : order)
  {
    bool crowded = false;
    for (vtkIdType k : kept)
    {
      crowded = crowded ||
        std::hypot(points[i].X - points[k].X, points[i].Y - points[k].Y) < distance;
    }
    if (!crowded)
    {
      kept.push_back(i);
    }
  }
  std::sort(kept.begin(), kept.end());
  return kept;
}

using Ids = std::vector<vtkIdType>;
}

int TestMiniBayLabelsDeclutter(int, char*[])
{
  namespace L = minibay::LabelsParameters;
  // Two labels 100 m apart on the ground: the higher priority stays, wherever it is in the input.
  const std::vector<Point> pair = { { 0, 0, 0, "Low", 1 }, { 60, 80, 0, "High", 5 } };
  MINIBAY_CHECK(Kept(pair, true, 150.0) == Ids({ 1 }));
  MINIBAY_CHECK(Kept({ pair[1], pair[0] }, true, 150.0) == Ids({ 0 }));
  // Farther apart than the distance (or exactly at it): both kept.
  MINIBAY_CHECK(Kept(pair, true, 99.0) == Ids({ 0, 1 }));
  MINIBAY_CHECK(Kept(pair, true, 100.0) == Ids({ 0, 1 }));
  MINIBAY_CHECK(Kept(pair, true, 0.0) == Ids({ 0, 1 }));
  // Equal priorities, or no priority array: the earlier point wins.
  const std::vector<Point> equal = { { 0, 0, 0, "A", 3 }, { 60, 80, 0, "B", 3 } };
  MINIBAY_CHECK(Kept(equal, true, 150.0) == Ids({ 0 }));
  MINIBAY_CHECK(Kept(pair, false, 150.0) == Ids({ 0 }));
  MINIBAY_CHECK(Kept({ pair[1], pair[0] }, false, 150.0) == Ids({ 0 }));
  // Only a kept label crowds another out: A 100 m from B, B 100 m from C, A
  // 200 m from C. At 150 m in input order B goes and so C stays; with B the
  // highest, A and C both go.
  const std::vector<Point> chain = { { 0, 0, 0, "A", 1 }, { 100, 0, 0, "B", 2 }, { 200, 0, 0, "C", 1 } };
  MINIBAY_CHECK(Kept(chain, false, 150.0) == Ids({ 0, 2 }));
  MINIBAY_CHECK(Kept(chain, true, 150.0) == Ids({ 1 }));
  // The ground distance: Z does not count. Empty text takes no part.
  MINIBAY_CHECK(Kept({ { 0, 0, 0, "Deep", 1 }, { 0, 0, 5000, "High", 1 } }, true, 1.0) == Ids({ 0 }));
  MINIBAY_CHECK(Kept({ { 0, 0, 0, "", 9 }, { 10, 0, 0, "Named", 1 } }, true, 50.0) == Ids({ 1 }));

  // The set-clamp follows the labels' table; the default drops nothing.
  vtkNew<vtkMiniBayLabels> labels;
  MINIBAY_CHECK(labels->GetDeclutterDistance() == L::DeclutterDistance.Default);
  labels->SetDeclutterDistance(-5.0);
  MINIBAY_CHECK(labels->GetDeclutterDistance() == L::DeclutterDistance.Min);
  labels->SetDeclutterDistance(1e9);
  MINIBAY_CHECK(labels->GetDeclutterDistance() == L::DeclutterDistance.Max);
  // NaN (which a set-clamp keeps) drops nothing.
  MINIBAY_CHECK(Kept(pair, true, std::nan("")) == Ids({ 0, 1 }));

  // Both kinds draw the kept labels; a new distance rebuilds them.
  labels->SetInputData(MakeLabels(chain, true));
  labels->SetDeclutterDistance(150.0);
  MINIBAY_CHECK(labels->GetNumberOfBillboards() == 1 && labels->GetNumberOfLabels() == 1);
  MINIBAY_CHECK(std::string(labels->GetBillboard(0)->GetInput()) == "B");
  labels->SetDeclutterDistance(50.0);
  MINIBAY_CHECK(labels->GetNumberOfBillboards() == 3);
  labels->SetModeToPlaced();
  MINIBAY_CHECK(labels->GetNumberOfLabels() == 3);
  labels->SetDeclutterDistance(150.0);
  MINIBAY_CHECK(labels->GetNumberOfLabels() == 1 && labels->GetNumberOfBillboards() == 0);

  // Thousands of random labels (far from the origin, as a scene frame's
  // corners): the same labels as the all-pairs rule, none closer than the distance.
  std::mt19937 random(20240703);
  std::uniform_real_distribution<double> ground(-20000.0, 20000.0);
  std::uniform_int_distribution<int> rank(0, 3);
  std::vector<Point> many;
  for (int i = 0; i < 3000; ++i)
  {
    many.push_back({ 5e5 + ground(random), -3e5 + ground(random), ground(random),
      "S" + std::to_string(i), rank(random) });
  }
  for (double distance : { 150.0, 1800.0, 15000.0 })
  {
    const Ids kept = Kept(many, true, distance);
    std::cout << "distance " << distance << " m: " << kept.size() << " of " << many.size()
              << " kept\n";
    MINIBAY_CHECK(kept == Reference(many, distance));
    MINIBAY_CHECK(kept.size() > 1 && kept.size() < many.size());
  }
  return EXIT_SUCCESS;
}
