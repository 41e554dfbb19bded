// SPDX-License-Identifier: BSD-3-Clause
// MiniBayCarPlacement on known tracks: cars along a straight track heading
// east (centers a car length and a gap apart, the train centered on its
// middle), on a slope (pitch), on a right-angle bend (each car points from
// its rear bogie to its front one), and the sideways offset to the right.
#include "MiniBayCarPlacement.h"
#include "MiniBayTestUtilities.h"

#include <cmath>
#include <vector>

namespace train = minibay::train;

int TestMiniBayCarPlacement(int, char*[])
{
  const train::CarGeometry car{ 20.0, 1.0, 14.0 };
  MINIBAY_CHECK(train::TrainLength(3, car) == 62.0);
  std::vector<train::CarPose> poses;

  // East along x, rising 1 m in 10 m.
  auto slope = [](double s, double p[3]) {
    const double k = 1.0 / std::sqrt(1.01);
    p[0] = k * s;
    p[1] = 0.0;
    p[2] = 0.1 * k * s;
  };
  train::PlaceCars(slope, 100.0, 3, car, poses);
  MINIBAY_CHECK(poses.size() == 3);
  const double k = 1.0 / std::sqrt(1.01);
  for (int c = 0; c < 3; ++c)
  {
    const double s = 100.0 + 31.0 - 10.0 - 21.0 * c; // front car first
    MINIBAY_CHECK_NEAR(poses[c].Center[0], k * s, 1e-9);
    MINIBAY_CHECK_NEAR(poses[c].Center[2], 0.1 * k * s, 1e-9);
    MINIBAY_CHECK_NEAR(poses[c].Heading, 90.0, 1e-9);
    MINIBAY_CHECK_NEAR(poses[c].Pitch, std::atan(0.1) * 180.0 / M_PI, 1e-9);
  }

  // North along y, heading 0; offset 2 m to the right: +x.
  auto north = [](double s, double p[3]) {
    p[0] = 0.0;
    p[1] = s;
    p[2] = 0.0;
  };
  train::PlaceCars(north, 0.0, 1, car, poses);
  MINIBAY_CHECK(poses.size() == 1 && poses[0].Heading == 0.0 && poses[0].Pitch == 0.0);
  // A Z-up, +Y-forward model heading north needs no turn: the identity.
  MINIBAY_CHECK_NEAR(std::abs(poses[0].Orientation[0]), 1.0, 1e-12);
  train::OffsetSideways(2.0, poses[0]);
  MINIBAY_CHECK_NEAR(poses[0].Center[0], 2.0, 1e-12);
  MINIBAY_CHECK_NEAR(poses[0].Center[1], 0.0, 1e-12);

  // A bend: east to s = 0, then north. A car centered on the corner has its
  // bogies 7 m before and after it: heading 45 degrees, center inside the bend.
  auto bend = [](double s, double p[3]) {
    p[0] = s < 0.0 ? s : 0.0;
    p[1] = s < 0.0 ? 0.0 : s;
    p[2] = 0.0;
  };
  train::PlaceCars(bend, 0.0, 1, car, poses);
  MINIBAY_CHECK_NEAR(poses[0].Heading, 45.0, 1e-9);
  MINIBAY_CHECK_NEAR(poses[0].Center[0], -3.5, 1e-12);
  MINIBAY_CHECK_NEAR(poses[0].Center[1], 3.5, 1e-12);
  // West: heading 270, in [0, 360).
  auto west = [](double s, double p[3]) {
    p[0] = -s;
    p[1] = 0.0;
    p[2] = 0.0;
  };
  train::PlaceCars(west, 0.0, 2, car, poses);
  MINIBAY_CHECK(poses.size() == 2);
  MINIBAY_CHECK_NEAR(poses[1].Heading, 270.0, 1e-9);
  MINIBAY_CHECK_NEAR(poses[0].Center[0] - poses[1].Center[0], -21.0, 1e-12);
  return EXIT_SUCCESS;
}
