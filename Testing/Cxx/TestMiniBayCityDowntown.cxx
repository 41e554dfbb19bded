// SPDX-License-Identifier: BSD-3-Clause
// The Financial District and SoMa from above: cel-shaded buildings cover a
// large part of the view, streets show between them, the credit is drawn.
#include "MiniBayCitySceneTest.h"

#include <vtkMiniBayStylizedMapper.h>

int TestMiniBayCityDowntown(int argc, char* argv[])
{
  return minibay_test::CityScene(argc, argv, "city_downtown.json",
    [](minibay::Scene& scene, const minibay_test::CityImage& image) {
      auto* buildings = scene.FindSection<minibay::BuildingsSection>();
      auto* cel = vtkMiniBayStylizedMapper::SafeDownCast(buildings->GetActor()->GetMapper());
      std::cout << buildings->GetFilter()->GetNumberOfBuildings() << " buildings\n";
      return cel && cel->GetStyle() == vtkMiniBayStylizedShading::CEL &&
        buildings->GetFilter()->GetNumberOfBuildings() > 1500 && image.BuildingsFraction > 0.3 &&
        image.RoadsFraction > 0.02;
    });
}
