// SPDX-License-Identifier: BSD-3-Clause
// The east edge of Golden Gate Park and the Panhandle: the park's lawns are
// tinted green on the terrain beside the built-up Haight, streets draped.
#include "MiniBayCitySceneTest.h"

int TestMiniBayCityParkEdge(int argc, char* argv[])
{
  return minibay_test::CityScene(argc, argv, "city_park_edge.json",
    [](minibay::Scene&, const minibay_test::CityImage& image) {
      const double green = image.Fraction([](int r, int g, int b) { return g > r + 20 && g > b + 20; });
      std::cout << "park-green pixels: " << 100.0 * green << " %\n";
      return green > 0.05 && image.BuildingsFraction > 0.1 && image.RoadsFraction > 0.02;
    });
}
