// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayCarPlacement.h"

#include "vtkMiniBayModelPlacement.h"

#include "vtkMath.h"

#include <cmath>

namespace minibay
{
namespace train
{
double TrainLength(int cars, const CarGeometry& car)
{
  return cars * car.Length + (cars - 1) * car.Gap;
}

void HeadingPitch(const double f[3], double& heading, double& pitch)
{
  heading = vtkMath::DegreesFromRadians(std::atan2(f[0], f[1]));
  if (heading < 0)
  {
    heading += 360.0;
  }
  pitch = vtkMath::DegreesFromRadians(std::atan2(f[2], std::hypot(f[0], f[1])));
}

void PlaceCars(const TrackPosition& at, double middle, int cars, const CarGeometry& car,
  std::vector<CarPose>& poses)
{
  poses.resize(cars > 0 ? static_cast<size_t>(cars) : 0);
  const double front = middle + TrainLength(cars, car) / 2.0;
  for (int c = 0; c < cars; ++c)
  {
    CarPose& pose = poses[c];
    const double center = front - c * (car.Length + car.Gap) - car.Length / 2.0;
    double pf[3], pr[3];
    at(center + car.BogieSpacing / 2.0, pf);
    at(center - car.BogieSpacing / 2.0, pr);
    for (int k = 0; k < 3; ++k)
    {
      pose.Center[k] = 0.5 * (pf[k] + pr[k]);
      pose.Forward[k] = pf[k] - pr[k];
    }
    HeadingPitch(pose.Forward.data(), pose.Heading, pose.Pitch);
    double m[3][3];
    vtkMiniBayModelPlacement::OrientationMatrix(
      pose.Heading, pose.Pitch, 0.0, vtkMiniBayModelPlacement::Z_UP, m);
    vtkMath::Matrix3x3ToQuaternion(m, pose.Orientation.data());
  }
}

void OffsetSideways(double offset, CarPose& pose)
{
  const auto& f = pose.Forward;
  const double horizontal = std::hypot(f[0], f[1]);
  if (horizontal > 0)
  {
    pose.Center[0] += offset * f[1] / horizontal; // to the right of travel
    pose.Center[1] -= offset * f[0] / horizontal;
  }
}
}
}
