// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayTrainMotion.h
 * @brief Plain-C++ core of vtkMiniBayTrainSource: a track polyline by arc
 * length, timetables, and a train's position along the track at a time.
 *
 * Between two stops a train follows a trapezoidal speed profile: constant
 * acceleration a up to a cruise speed, cruise, then constant deceleration a
 * to a stop. A timetable generated from a departure time, a dwell and the
 * profile (MakeTimetable) and an explicit one (stop times given) use the same
 * motion: for an explicit leg of distance D and duration T the cruise speed is
 * the one that covers D in T with acceleration a (or, if T is too short for a,
 * the smallest acceleration that does, with no cruise). A cruise speed over
 * the profile's MaxSpeed becomes MaxSpeed, reached and left with the
 * acceleration that still covers D in T, wherever the leg's average speed
 * D / T is below MaxSpeed (a leg that averages more keeps the timetable).
 */
#ifndef MiniBayTrainMotion_h
#define MiniBayTrainMotion_h

#include <array>
#include <string>
#include <vector>

namespace minibay
{
namespace train
{
/// A polyline parameterized by arc length; positions beyond its ends extrapolate the end segments.
class Track
{
public:
  /// False with a message if there are fewer than 2 distinct points.
  bool Build(const std::vector<std::array<double, 3>>& points, std::string* message);
  double Length() const { return this->S.empty() ? 0.0 : this->S.back(); }
  void At(double s, double p[3]) const;
  /// Arc length of the point of the track closest to (x, y) (horizontal distance), and that distance.
  double Project(double x, double y, double* distance) const;
  const std::vector<std::array<double, 3>>& Points() const { return this->P; }

private:
  std::vector<std::array<double, 3>> P;
  std::vector<double> S;
};

struct Stop
{
  double Arrive;
  double Depart;
};

struct Profile
{
  double MaxSpeed = 22.0;    ///< m/s: generated timetables' cruise, every leg's top speed
  double Acceleration = 1.0; ///< m/s^2, used for acceleration and braking
};

/// Running time over distance d from stop to stop.
double RunTime(double d, const Profile& profile);

/// Stop times for stations at increasing arc positions u (travel order).
std::vector<Stop> MakeTimetable(
  const std::vector<double>& u, double departure, double dwell, const Profile& profile);

/**
 * Check that stop times are finite and in order (arrive <= depart, and each
 * arrival after the previous departure). On failure `message` names the stop
 * index (0-based) and both times.
 */
bool CheckTimetable(const std::vector<Stop>& stops, std::string* message);

/**
 * Position (arc length in travel direction) of the train's middle at time t,
 * and its speed. Before the first departure the train is at the first stop;
 * after the last arrival at the last.
 */
double PositionAt(const std::vector<double>& u, const std::vector<Stop>& stops,
  const Profile& profile, double t, double* speed = nullptr);
}
}

#endif
