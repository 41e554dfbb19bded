// SPDX-License-Identifier: BSD-3-Clause
// The Embarcadero piers from the Bay: water where OSM's land polygon says
// water, between the piers too, pier sheds standing on the piers.
#include "MiniBayCitySceneTest.h"

int TestMiniBayCityPiers(int argc, char* argv[])
{
  return minibay_test::CityScene(argc, argv, "city_piers.json",
    [](minibay::Scene&, const minibay_test::CityImage& image) {
      const double water = image.Fraction([](int r, int, int b) { return b > r + 50; });
      std::cout << "water pixels: " << 100.0 * water << " %\n";
      return water > 0.15 && image.BuildingsFraction > 0.1 && image.RoadsFraction > 0.005;
    });
}
