// SPDX-License-Identifier: BSD-3-Clause
// vtkMiniBayGroundMap's land color modes on a synthetic terrain (21 x 21
// posts 10 m apart, every post its own TerrainColors, the two westmost
// columns DEM water) with a land polygon (a square with a hole: map water),
// a grass polygon and a lake:
// - TERRAIN_COLORS: a land post keeps its input color exactly; a grass post
//   is base + 0.6 (grass tint - base) within 1/255 per channel; a post the
//   DEM has as water and the map as land takes the hypsometric tint at
//   SeaLevel + LandLift within 1/255; water posts are WaterColor; posts
//   beyond the map keep their input color; LandCoverOpacity 0 and 1 give
//   the base and the tint;
// - LAND_COLOR (the default): land is LandColor, grass its tint, exactly as
//   before the modes existed; the same water and classes in both modes.
#include "MiniBayTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkMiniBayFrame.h"
#include "vtkMiniBayGroundMap.h"
#include "vtkMiniBayTerrainSource.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <cstdlib>
#include <initializer_list>
#include <iostream>
#include <vector>

namespace
{
constexpr int N = 21;           ///< posts per side
constexpr double Spacing = 10.; ///< m
constexpr double Lift = 0.3;    ///< the default LandLift (m)

double PostX(int i)
{
  return -100.0 + Spacing * i;
}

/// The terrain: heights rising east, the two westmost columns water at 0 m.
vtkSmartPointer<vtkPolyData> Terrain()
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkFloatArray> elevation;
  vtkNew<vtkUnsignedCharArray> water, colors;
  elevation->SetName("Elevation");
  water->SetName("Water");
  colors->SetName("TerrainColors");
  colors->SetNumberOfComponents(3);
  for (int j = 0; j < N; ++j)
  {
    for (int i = 0; i < N; ++i)
    {
      const bool wet = i < 2;
      const double z = wet ? 0.0 : 5.0 + 20.0 * i;
      points->InsertNextPoint(PostX(i), PostX(j), z);
      elevation->InsertNextValue(static_cast<float>(z));
      water->InsertNextValue(wet ? 1 : 0);
      colors->InsertNextTuple3(40 + 10 * i, 60 + 9 * j, 200 - 5 * i - 3 * j);
    }
  }
  vtkNew<vtkCellArray> verts;
  for (vtkIdType k = 0; k < N * N; ++k)
  {
    verts->InsertNextCell(1, &k);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetVerts(verts);
  pd->GetPointData()->AddArray(elevation);
  pd->GetPointData()->AddArray(water);
  pd->GetPointData()->AddArray(colors);
  double origin[3];
  vtkMiniBayFrame::GetDefaultOrigin(origin);
  vtkMiniBayFrame::StampFieldData(pd, origin);
  return pd;
}

/// Axis-aligned rectangles (x0, y0, x1, y1) as polygons, with a `class` cell array when named.
vtkSmartPointer<vtkPolyData> Rectangles(
  std::initializer_list<std::vector<double>> boxes, const char* className = nullptr)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkStringArray> classes;
  classes->SetName("class");
  for (const auto& b : boxes)
  {
    const vtkIdType first = points->GetNumberOfPoints();
    points->InsertNextPoint(b[0], b[1], 0);
    points->InsertNextPoint(b[2], b[1], 0);
    points->InsertNextPoint(b[2], b[3], 0);
    points->InsertNextPoint(b[0], b[3], 0);
    const vtkIdType ids[4] = { first, first + 1, first + 2, first + 3 };
    polys->InsertNextCell(4, ids);
    classes->InsertNextValue(className ? className : "");
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetPolys(polys);
  if (className)
  {
    pd->GetCellData()->AddArray(classes);
  }
  double origin[3];
  vtkMiniBayFrame::GetDefaultOrigin(origin);
  vtkMiniBayFrame::StampFieldData(pd, origin);
  return pd;
}

/// The ground map of the scene with `mode` (-1: the default) and `opacity` (< 0: the default).
vtkSmartPointer<vtkPolyData> Paint(vtkPolyData* terrain, int mode, double opacity = -1.0)
{
  // Land: x, y in [-95, 95] but for the hole [-25, 25]^2 (even-odd: map water).
  auto land = Rectangles({ { -95, -95, 95, 95 }, { -25, -25, 25, 25 } });
  auto grass = Rectangles({ { 35, 35, 75, 75 } }, "grass");
  auto lake = Rectangles({ { -75, 45, -45, 75 } });
  vtkNew<vtkMiniBayGroundMap> ground;
  ground->SetInputData(0, terrain);
  ground->SetInputData(1, land);
  ground->SetInputData(2, grass);
  ground->SetInputData(3, lake);
  if (mode >= 0)
  {
    ground->SetLandColorMode(mode);
  }
  if (opacity >= 0.0)
  {
    ground->SetLandCoverOpacity(opacity);
  }
  ground->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(ground->GetOutput());
  return out;
}

/// The largest per-channel difference (of 255) between a post's color and rgb in [0, 1].
double Off(vtkDataArray* colors, vtkIdType i, const double rgb[3])
{
  double worst = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    worst = std::max(worst, std::abs(colors->GetComponent(i, k) - 255.0 * rgb[k]));
  }
  return worst;
}

double Input(vtkDataArray* colors, vtkIdType i, int k)
{
  return colors->GetComponent(i, k) / 255.0;
}

/// Worst error per kind of post in TERRAIN_COLORS mode at `opacity`.
struct Errors
{
  double Land = 0, Grass = 0, Lifted = 0, Water = 0, Beyond = 0;
  int NLand = 0, NGrass = 0, NLifted = 0, NWater = 0, NBeyond = 0;
};

Errors CheckTerrainColors(vtkPolyData* terrain, double opacity)
{
  using G = vtkMiniBayGroundMap;
  vtkNew<G> reference;
  auto out = Paint(terrain, G::TERRAIN_COLORS, opacity);
  vtkDataArray* in = terrain->GetPointData()->GetArray("TerrainColors");
  vtkDataArray* inWater = terrain->GetPointData()->GetArray("Water");
  vtkDataArray* colors = out->GetPointData()->GetArray("TerrainColors");
  vtkDataArray* cls = out->GetPointData()->GetArray("MapClass");
  double tint[3], water[3], lifted[3];
  reference->GetClassColor(G::GRASS, tint);
  reference->GetWaterColor(water);
  vtkMiniBayTerrainSource::GetLandTint(Lift, lifted);
  Errors e;
  for (vtkIdType i = 0; i < terrain->GetNumberOfPoints(); ++i)
  {
    const int c = static_cast<int>(cls->GetTuple1(i));
    double base[3], want[3];
    for (int k = 0; k < 3; ++k)
    {
      base[k] = Input(in, i, k);
      want[k] = base[k] + opacity * (tint[k] - base[k]); // the documented blend
    }
    if (c == G::WATER)
    {
      e.Water = std::max(e.Water, Off(colors, i, water)), ++e.NWater;
    }
    else if (c == G::BEYOND_MAP)
    {
      e.Beyond = std::max(e.Beyond, Off(colors, i, base)), ++e.NBeyond;
    }
    else if (c == G::LAND && inWater->GetTuple1(i) > 0)
    {
      e.Lifted = std::max(e.Lifted, Off(colors, i, lifted)), ++e.NLifted;
    }
    else if (c == G::LAND)
    {
      e.Land = std::max(e.Land, Off(colors, i, base)), ++e.NLand;
    }
    else if (c == G::GRASS)
    {
      e.Grass = std::max(e.Grass, Off(colors, i, want)), ++e.NGrass;
    }
  }
  std::cout << "TERRAIN_COLORS, opacity " << opacity << ": land " << e.NLand << " posts (worst "
            << e.Land << "/255), grass " << e.NGrass << " (" << e.Grass << "), lifted " << e.NLifted
            << " (" << e.Lifted << "), water " << e.NWater << " (" << e.Water << "), beyond the map "
            << e.NBeyond << " (" << e.Beyond << ")\n";
  return e;
}

/// LAND_COLOR (the default): land LandColor, grass its tint, water WaterColor, exactly.
int CheckLandColor(vtkPolyData* terrain)
{
  using G = vtkMiniBayGroundMap;
  vtkNew<G> reference;
  MINIBAY_CHECK(reference->GetLandColorMode() == G::LAND_COLOR);
  auto out = Paint(terrain, -1);
  auto other = Paint(terrain, G::TERRAIN_COLORS);
  vtkDataArray* colors = out->GetPointData()->GetArray("TerrainColors");
  vtkDataArray* in = terrain->GetPointData()->GetArray("TerrainColors");
  int wrong = 0, land = 0;
  for (vtkIdType i = 0; i < terrain->GetNumberOfPoints(); ++i)
  {
    const int c = static_cast<int>(out->GetPointData()->GetArray("MapClass")->GetTuple1(i));
    double rgb[3], base[3] = { Input(in, i, 0), Input(in, i, 1), Input(in, i, 2) };
    reference->GetClassColor(c == G::BEYOND_MAP ? -1 : c, rgb);
    const double* want = c == G::BEYOND_MAP ? base : rgb;
    double err = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      // Exactly: the byte of round(255 v).
      err = std::max(err, std::abs(colors->GetComponent(i, k) - std::floor(want[k] * 255.0 + 0.5)));
    }
    wrong += err > 0 ? 1 : 0;
    land += c == G::LAND ? 1 : 0;
    // The modes differ only in colors.
    for (const char* name : { "Water", "MapClass" })
    {
      wrong += out->GetPointData()->GetArray(name)->GetTuple1(i) !=
          other->GetPointData()->GetArray(name)->GetTuple1(i)
        ? 1
        : 0;
    }
    double p[3], q[3];
    out->GetPoint(i, p);
    other->GetPoint(i, q);
    wrong += (p[2] != q[2]) ? 1 : 0;
  }
  std::cout << "LAND_COLOR: " << land << " land posts, " << wrong << " posts off\n";
  MINIBAY_CHECK(land > 100 && wrong == 0);
  return EXIT_SUCCESS;
}
}

int TestMiniBayGroundMapTerrainColors(int, char*[])
{
  using G = vtkMiniBayGroundMap;
  auto terrain = Terrain();
  const Errors e = CheckTerrainColors(terrain, 0.6);
  MINIBAY_CHECK(e.NLand > 100 && e.NGrass >= 9 && e.NLifted >= 10 && e.NWater >= 9 + 16 &&
    e.NBeyond >= 2 * N);
  MINIBAY_CHECK(e.Land == 0.0); // the input's bytes
  MINIBAY_CHECK(e.Grass <= 1.0 && e.Lifted <= 1.0 && e.Water <= 0.5 && e.Beyond == 0.0);
  for (double opacity : { 0.0, 1.0 })
  {
    const Errors o = CheckTerrainColors(terrain, opacity);
    MINIBAY_CHECK(o.Grass <= 1.0 && o.Land == 0.0);
  }
  // The default opacity is 0.6; both properties clamp to the table's ranges.
  vtkNew<G> ground;
  MINIBAY_CHECK(ground->GetLandCoverOpacity() == 0.6);
  ground->SetLandCoverOpacity(2.0);
  MINIBAY_CHECK(ground->GetLandCoverOpacity() == 1.0);
  ground->SetLandColorMode(7);
  MINIBAY_CHECK(ground->GetLandColorMode() == G::TERRAIN_COLORS);
  ground->SetLandColorModeToLandColor();
  MINIBAY_CHECK(ground->GetLandColorMode() == G::LAND_COLOR);
  double base[3] = { 0.2, 0.4, 0.6 }, rgb[3], tint[3];
  ground->SetLandCoverOpacity(0.6);
  ground->GetClassColor(G::WOOD, tint);
  ground->BlendClassColor(G::WOOD, base, rgb);
  for (int k = 0; k < 3; ++k)
  {
    MINIBAY_CHECK_NEAR(rgb[k], base[k] + 0.6 * (tint[k] - base[k]), 1e-12);
  }
  ground->BlendClassColor(G::LAND, base, rgb);
  MINIBAY_CHECK(rgb[0] == base[0] && rgb[1] == base[1] && rgb[2] == base[2]);
  return CheckLandColor(terrain);
}
