// SPDX-License-Identifier: BSD-3-Clause
// The terrain's TerrainColors: water blue on a water post, the hypsometric
// tint on land posts, equal to a vtkColorTransferFunction over the source's
// own table on every post; none when GenerateTerrainColors is off.
#include "MiniBayTestUtilities.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkMiniBayTerrainSource.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>

int TestMiniBayTerrainColors(int argc, char* argv[])
{
  // The table: water, then the land tint from 0 m to 400 m.
  double water[3];
  vtkMiniBayTerrainSource::GetWaterColor(water);
  MINIBAY_CHECK_NEAR(water[0], 0.17, 1e-12);
  MINIBAY_CHECK_NEAR(water[2], 0.58, 1e-12);
  MINIBAY_CHECK(vtkMiniBayTerrainSource::GetNumberOfLandColors() == 6);
  double e = 0.0, rgb[3];
  MINIBAY_CHECK(vtkMiniBayTerrainSource::GetLandColor(2, e, rgb) && e == 40.0);
  MINIBAY_CHECK(!vtkMiniBayTerrainSource::GetLandColor(6, e, rgb));
  vtkNew<vtkColorTransferFunction> land;
  for (int i = 0; vtkMiniBayTerrainSource::GetLandColor(i, e, rgb); ++i)
  {
    land->AddRGBPoint(e, rgb[0], rgb[1], rgb[2]);
  }
  // Halfway between 40 m and 140 m, below and above the table.
  vtkMiniBayTerrainSource::GetLandTint(90.0, rgb);
  MINIBAY_CHECK_NEAR(rgb[1], 0.51, 1e-12);
  vtkMiniBayTerrainSource::GetLandTint(-3.0, rgb);
  MINIBAY_CHECK_NEAR(rgb[0], 0.78, 1e-12);
  vtkMiniBayTerrainSource::GetLandTint(900.0, rgb);
  MINIBAY_CHECK_NEAR(rgb[2], 0.58, 1e-12);

  const std::string north = minibay_test::Dem(argc, argv, "sf_north.dem");
  const std::string south = minibay_test::Dem(argc, argv, "sf_south.dem");
  if (north.empty() || south.empty())
  {
    return minibay_test::Skip;
  }
  vtkNew<vtkMiniBayTerrainSource> terrain;
  terrain->AddFileName(north.c_str());
  terrain->AddFileName(south.c_str());
  MINIBAY_CHECK(terrain->GetGenerateTerrainColors());
  terrain->Update();
  vtkPolyData* mesh = terrain->GetOutput();
  auto* colors =
    vtkUnsignedCharArray::SafeDownCast(mesh->GetPointData()->GetAbstractArray("TerrainColors"));
  MINIBAY_CHECK(colors && colors->GetNumberOfComponents() == 3);
  MINIBAY_CHECK(colors->GetNumberOfTuples() == mesh->GetNumberOfPoints());
  // Elevation stays the active scalars (ParaView's default coloring).
  MINIBAY_CHECK(mesh->GetPointData()->GetScalars() == mesh->GetPointData()->GetArray("Elevation"));

  vtkDataArray* elevation = mesh->GetPointData()->GetArray("Elevation");
  vtkDataArray* isWater = mesh->GetPointData()->GetArray("Water");
  vtkIdType waterPosts = 0, landPosts = 0, highest = -1;
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    unsigned char c[3];
    colors->GetTypedTuple(i, c);
    double expect[3];
    if (isWater->GetTuple1(i) > 0)
    {
      std::copy(water, water + 3, expect);
      ++waterPosts;
    }
    else
    {
      land->GetColor(elevation->GetTuple1(i), expect);
      ++landPosts;
      if (highest < 0 || elevation->GetTuple1(i) > elevation->GetTuple1(highest))
      {
        highest = i;
      }
    }
    for (int k = 0; k < 3; ++k)
    {
      if (c[k] != static_cast<unsigned char>(expect[k] * 255.0 + 0.5))
      {
        std::cerr << "post " << i << " (" << elevation->GetTuple1(i) << " m): color "
                  << int(c[0]) << " " << int(c[1]) << " " << int(c[2]) << "\n";
        return EXIT_FAILURE;
      }
    }
  }
  std::cout << waterPosts << " water posts, " << landPosts << " land posts\n";
  MINIBAY_CHECK(waterPosts > 1000 && landPosts > 100000);
  // One water post and the highest land post (San Bruno Mountain, 400 m: the
  // table's last color), by value.
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    if (isWater->GetTuple1(i) > 0)
    {
      MINIBAY_CHECK(colors->GetValue(3 * i) == 43 && colors->GetValue(3 * i + 1) == 99 &&
        colors->GetValue(3 * i + 2) == 148);
      break;
    }
  }
  std::cout << "highest post " << elevation->GetTuple1(highest) << " m\n";
  MINIBAY_CHECK(elevation->GetTuple1(highest) >= 400.0);
  MINIBAY_CHECK(colors->GetValue(3 * highest) == 173 && colors->GetValue(3 * highest + 1) == 163 &&
    colors->GetValue(3 * highest + 2) == 148);

  terrain->GenerateTerrainColorsOff();
  terrain->Update();
  MINIBAY_CHECK(!terrain->GetOutput()->GetPointData()->GetAbstractArray("TerrainColors"));
  return EXIT_SUCCESS;
}
