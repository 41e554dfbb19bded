// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayCarPlacement.h
 * @brief A train's cars on its track by their bogies: each car's center,
 * heading, pitch and orientation, shared by vtkMiniBayTrainSource and
 * vtkMiniBayGTFSReader.
 *
 * A train of `cars` cars (each CarGeometry::Length long, CarGeometry::Gap
 * between them) is centered on the arc length of its middle. Each car's
 * front and rear bogies, BogieSpacing apart about the car's center, sit on
 * the track (a TrackPosition: arc length in travel direction to a point);
 * the car's center is halfway between them and it points from the rear
 * bogie to the front one, so the cars follow curves rather than a straight
 * line. The orientation is the quaternion (w, x, y, z) of
 * vtkMiniBayModelPlacement::OrientationMatrix for a Z-up, +Y-forward model,
 * as vtkMiniBayTrainCars and vtkGlyph3DMapper take it.
 */
#ifndef MiniBayCarPlacement_h
#define MiniBayCarPlacement_h

#include "MiniBayModelsModule.h" // For export macro

#include <array>      // For the poses' vectors
#include <functional> // For the track position function
#include <vector>     // For the poses

namespace minibay
{
namespace train
{
/// One car's dimensions, meters.
struct CarGeometry
{
  double Length;       ///< bumper to bumper
  double Gap;          ///< between two cars
  double BogieSpacing; ///< between the car's two bogies
};

/// One car on the track.
struct CarPose
{
  std::array<double, 3> Center;      ///< halfway between the bogies
  std::array<double, 3> Forward;     ///< rear bogie to front bogie (not normalized)
  double Heading;                    ///< degrees clockwise from north, [0, 360)
  double Pitch;                      ///< degrees, up positive
  std::array<double, 4> Orientation; ///< quaternion w, x, y, z
};

/// The point of the track at arc length `s` in travel direction.
using TrackPosition = std::function<void(double s, double p[3])>;

/// Length of a train of `cars` cars, front to back.
MINIBAYMODELS_EXPORT double TrainLength(int cars, const CarGeometry& car);

/// Heading (degrees clockwise from north, [0, 360)) and pitch (degrees) of a direction.
MINIBAYMODELS_EXPORT void HeadingPitch(const double forward[3], double& heading, double& pitch);

/**
 * The `cars` cars of a train whose middle is at arc length `middle`, front
 * car first, in `poses` (resized to `cars`).
 */
MINIBAYMODELS_EXPORT void PlaceCars(const TrackPosition& at, double middle, int cars,
  const CarGeometry& car, std::vector<CarPose>& poses);

/**
 * Move a car `offset` meters to the right of its direction of travel
 * (horizontally; a vertical car does not move).
 */
MINIBAYMODELS_EXPORT void OffsetSideways(double offset, CarPose& pose);
}
}

#endif
