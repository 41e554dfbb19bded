// SPDX-License-Identifier: BSD-3-Clause
// Data/scenes/golden-gate.json, the Marin Headlands across the Gate: the
// USGS quads end at 37.875 N, so a terrain of the quads alone stops there in
// a straight cliff with sky above it. With the whole Bay's terrain the
// Headlands and Mount Tamalpais go on north of it: land (over 5 m above sea
// level) north of 37.88 N, measured from the depth buffer, is a visible
// band of the picture (at least 0.5 %, 288 pixels at 320 x 180) where the
// same camera over the quads alone draws none (under 0.1 %; a sea-level
// fill beyond the quads is not land).
#include "TestMiniBayWorldSceneUtilities.h"

int TestMiniBayWorldSceneGoldenGate(int, char*[])
{
  using namespace minibay_test;
  if (!HaveWorldData())
  {
    return Skip;
  }
  constexpr double QuadsNorth = 37.88; // the quads' edge, 37.875 N, and 550 m of margin
  auto bay = BuildWorldScene(SceneFile("golden-gate.json"), 320, 180);
  auto quads =
    BuildWorldScene(Env("MINIBAY_TEST_INPUT_DIR") + "/world/golden-gate-quads.json", 320, 180);
  if (!bay || !quads)
  {
    return EXIT_FAILURE;
  }
  const double whole = FractionNorthOf(*bay, QuadsNorth, 5.0);
  const double alone = FractionNorthOf(*quads, QuadsNorth, 5.0);
  std::cout << "land north of " << QuadsNorth << " N: " << 100.0 * whole
            << " % of the picture with the whole Bay's terrain, " << 100.0 * alone
            << " % with the quads alone\n";
  vtkRenderer* renderer = bay->GetRenderer();
  const bool credit = FindCredit(renderer) != nullptr;
  if (!(whole >= 0.005) || !(alone < 0.001) || !credit)
  {
    std::cerr << "golden-gate.json: a check failed" << (credit ? "" : " (no OpenStreetMap credit)")
              << "\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
