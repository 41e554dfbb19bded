// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayTrainMotion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace minibay
{
namespace train
{
bool Track::Build(const std::vector<std::array<double, 3>>& points, std::string* message)
{
  this->P.clear();
  this->S.clear();
  for (const auto& p : points)
  {
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      if (message)
      {
        *message = "route: point " + std::to_string(this->P.size()) + " is not finite";
      }
      return false;
    }
    if (!this->P.empty())
    {
      const auto& q = this->P.back();
      const double d = std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
      if (d < 1e-9)
      {
        continue; // repeated point
      }
      this->S.push_back(this->S.back() + d);
    }
    else
    {
      this->S.push_back(0.0);
    }
    this->P.push_back(p);
  }
  if (this->P.size() < 2)
  {
    if (message)
    {
      *message = "route: needs at least 2 distinct points, got " + std::to_string(this->P.size());
    }
    this->P.clear();
    this->S.clear();
    return false;
  }
  return true;
}

void Track::At(double s, double p[3]) const
{
  const size_t n = this->P.size();
  size_t i; // segment [i, i+1]
  if (s <= 0.0)
  {
    i = 0;
  }
  else if (s >= this->S.back())
  {
    i = n - 2;
  }
  else
  {
    i = static_cast<size_t>(std::upper_bound(this->S.begin(), this->S.end(), s) - this->S.begin()) - 1;
    i = std::min(i, n - 2);
  }
  const double len = this->S[i + 1] - this->S[i];
  const double f = (s - this->S[i]) / len;
  for (int c = 0; c < 3; ++c)
  {
    p[c] = this->P[i][c] + f * (this->P[i + 1][c] - this->P[i][c]);
  }
}

double Track::Project(double x, double y, double* distance) const
{
  double best = std::numeric_limits<double>::infinity(), bestS = 0.0;
  for (size_t i = 0; i + 1 < this->P.size(); ++i)
  {
    const double ax = this->P[i][0], ay = this->P[i][1];
    const double dx = this->P[i + 1][0] - ax, dy = this->P[i + 1][1] - ay;
    const double len2 = dx * dx + dy * dy;
    double f = len2 > 0 ? ((x - ax) * dx + (y - ay) * dy) / len2 : 0.0;
    f = std::clamp(f, 0.0, 1.0);
    const double d = std::hypot(ax + f * dx - x, ay + f * dy - y);
    if (d < best)
    {
      best = d;
      bestS = this->S[i] + f * (this->S[i + 1] - this->S[i]);
    }
  }
  if (distance)
  {
    *distance = best;
  }
  return bestS;
}

double RunTime(double d, const Profile& pr)
{
  const double v = pr.MaxSpeed, a = pr.Acceleration;
  return d >= v * v / a ? d / v + v / a : 2.0 * std::sqrt(d / a);
}

std::vector<Stop> MakeTimetable(
  const std::vector<double>& u, double departure, double dwell, const Profile& profile)
{
  std::vector<Stop> stops(u.size());
  double t = departure;
  for (size_t i = 0; i < u.size(); ++i)
  {
    if (i > 0)
    {
      t += RunTime(u[i] - u[i - 1], profile);
    }
    stops[i].Arrive = i == 0 ? departure - dwell : t;
    stops[i].Depart = i == 0 ? departure : t + dwell;
    t = stops[i].Depart;
  }
  return stops;
}

bool CheckTimetable(const std::vector<Stop>& stops, std::string* message)
{
  std::ostringstream os;
  for (size_t i = 0; i < stops.size(); ++i)
  {
    if (!std::isfinite(stops[i].Arrive) || !std::isfinite(stops[i].Depart))
    {
      os << "stop " << i << ": times must be finite";
    }
    else if (stops[i].Depart < stops[i].Arrive)
    {
      os << "stop " << i << ": departs (" << stops[i].Depart << " s) before it arrives ("
         << stops[i].Arrive << " s)";
    }
    else if (i > 0 && !(stops[i].Arrive > stops[i - 1].Depart))
    {
      os << "stop " << i << ": arrives (" << stops[i].Arrive
         << " s) no later than the previous stop departs (" << stops[i - 1].Depart
         << " s); the timetable is out of order";
    }
    if (!os.str().empty())
    {
      if (message)
      {
        *message = os.str();
      }
      return false;
    }
  }
  return true;
}

namespace
{
/**
 * Distance covered tau seconds into a leg of length d and duration T, with
 * acceleration a and top speed vmax.
 */
double LegDistance(double d, double T, double a, double vmax, double tau, double* speed)
{
  if (T <= 0.0 || d <= 0.0)
  {
    *speed = 0.0;
    return tau <= 0.0 ? 0.0 : d;
  }
  double v;
  if (T * T >= 4.0 * d / a)
  {
    v = a * (T - std::sqrt(T * T - 4.0 * d / a)) / 2.0;
  }
  else
  {
    a = 4.0 * d / (T * T); // too little time for a: brake and accelerate harder
    v = a * T / 2.0;
  }
  if (v > vmax && d < vmax * T)
  {
    // Faster than vmax where the leg leaves time for it: cruise at vmax, reached
    // and left with the acceleration that still covers d in T (then v / a <= T / 2).
    a = vmax * vmax / (vmax * T - d);
    v = vmax;
  }
  const double ta = v / a;
  tau = std::clamp(tau, 0.0, T);
  if (tau < ta)
  {
    *speed = a * tau;
    return 0.5 * a * tau * tau;
  }
  if (tau <= T - ta)
  {
    *speed = v;
    return 0.5 * a * ta * ta + v * (tau - ta);
  }
  const double rem = T - tau;
  *speed = a * rem;
  return d - 0.5 * a * rem * rem;
}
}

double PositionAt(const std::vector<double>& u, const std::vector<Stop>& stops,
  const Profile& profile, double t, double* speed)
{
  double v = 0.0;
  double pos = u.front();
  if (t >= stops.back().Arrive)
  {
    pos = u.back();
  }
  else
  {
    for (size_t i = 0; i + 1 < stops.size(); ++i)
    {
      if (t <= stops[i].Depart)
      {
        pos = u[i];
        break;
      }
      if (t < stops[i + 1].Arrive)
      {
        pos = u[i] +
          LegDistance(u[i + 1] - u[i], stops[i + 1].Arrive - stops[i].Depart,
            profile.Acceleration, profile.MaxSpeed, t - stops[i].Depart, &v);
        break;
      }
    }
  }
  if (speed)
  {
    *speed = v;
  }
  return pos;
}
}
}
