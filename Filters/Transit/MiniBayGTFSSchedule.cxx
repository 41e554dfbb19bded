// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayGTFSSchedule.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <sstream>

namespace minibay
{
namespace gtfs
{
namespace
{
/// Arc length along `pts` (as train::Track measures it) at each point.
std::vector<double> ArcLengths(const std::vector<std::array<double, 3>>& pts)
{
  std::vector<double> s(pts.size(), 0.0);
  for (size_t i = 1; i < pts.size(); ++i)
  {
    const auto &a = pts[i - 1], &b = pts[i];
    const double d = std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
    s[i] = s[i - 1] + (d < 1e-9 ? 0.0 : d);
  }
  return s;
}

/// Horizontal distance from (x, y) to segment [a, b] and the fraction along it.
double SegmentDistance(const std::array<double, 3>& a, const std::array<double, 3>& b, double x,
  double y, double* fraction)
{
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double len2 = dx * dx + dy * dy;
  double f = len2 > 0 ? ((x - a[0]) * dx + (y - a[1]) * dy) / len2 : 0.0;
  f = std::clamp(f, 0.0, 1.0);
  *fraction = f;
  return std::hypot(a[0] + f * dx - x, a[1] + f * dy - y);
}

/// Shapes' tracks, built on first use.
struct ShapeTracks
{
  explicit ShapeTracks(size_t n)
    : Track(n, -2)
    , Points(n)
    , S(n)
  {
  }
  std::vector<int> Track; ///< index into the tracks; -2 unbuilt, -1 unusable
  std::vector<std::vector<std::array<double, 3>>> Points;
  std::vector<std::vector<double>> S; ///< arc length at each point
};

/// The trip's shape, its track built on first use; -1 when it has none or it is unusable.
int UsableShape(const Feed& feed, const Trip& trip, const Schedule::Projection& project,
  ShapeTracks& shapes, std::vector<Schedule::TrackInfo>& tracks,
  std::vector<std::string>* warnings)
{
  const int shape = trip.Shape;
  if (shape >= 0 && shapes.Track[shape] == -2)
  {
    auto& pts = shapes.Points[shape];
    for (const auto& p : feed.Shapes[shape].Points)
    {
      pts.push_back(project(p.Lon, p.Lat));
    }
    Schedule::TrackInfo info;
    info.Shape = shape;
    info.Route = trip.Route;
    std::string m;
    if (info.Geometry.Build(pts, &m))
    {
      shapes.Track[shape] = static_cast<int>(tracks.size());
      shapes.S[shape] = ArcLengths(pts);
      tracks.push_back(std::move(info));
    }
    else
    {
      shapes.Track[shape] = -1;
      if (warnings)
      {
        warnings->push_back("shapes.txt: shape '" + feed.Shapes[shape].Id +
          "' has fewer than 2 distinct points; its trips run on the line through their stops");
      }
    }
  }
  return shape >= 0 && shapes.Track[shape] < 0 ? -1 : shape;
}

/// Whether the trip's stops and its shape's points all give shape_dist_traveled.
bool HasDistances(const Feed& feed, const Trip& trip, int shape)
{
  if (shape < 0)
  {
    return false;
  }
  const auto& sp = feed.Shapes[shape].Points;
  return std::all_of(trip.StopTimes.begin(), trip.StopTimes.end(),
           [](const StopTime& st) { return st.Dist >= 0; }) &&
    std::all_of(sp.begin(), sp.end(), [](const ShapePoint& p) { return p.Dist >= 0; });
}

/// The key of a trip's pattern, shared by trips with the same shape, stops (and distances).
std::string PatternKey(const Trip& trip, int shape, bool dists)
{
  std::ostringstream key;
  key << shape;
  for (const auto& st : trip.StopTimes)
  {
    key << ' ' << st.Stop;
  }
  if (dists)
  {
    for (const auto& st : trip.StopTimes)
    {
      key << ' ' << st.Dist;
    }
  }
  return key.str();
}

/// Add a new pattern's stop-to-shape point pairs; false with a message past MaxMatchPairs.
bool WithinMatchBudget(
  const Feed& feed, const Trip& trip, int shape, double& pairs, std::string* message)
{
  const size_t points = feed.Shapes[shape].Points.size();
  pairs += static_cast<double>(trip.StopTimes.size()) * static_cast<double>(points);
  if (pairs <= Schedule::MaxMatchPairs)
  {
    return true;
  }
  if (message)
  {
    *message = "stop_times.txt:" + std::to_string(trip.StopTimes[0].Line) + ": trip '" +
      trip.Id + "': " + std::to_string(trip.StopTimes.size()) + " stops on shape '" +
      feed.Shapes[shape].Id + "' of " + std::to_string(points) +
      " points take the feed's stop-to-shape matching past its limit of 1e9 point pairs";
  }
  return false;
}

/// A shapeless trip's pattern: a new track, the line through its stops.
bool StopLinePattern(const Feed& feed, const Trip& trip, const Schedule::Projection& project,
  std::vector<Schedule::TrackInfo>& tracks, Schedule::Pattern& pattern, std::string* message)
{
  std::vector<std::array<double, 3>> pts;
  for (const auto& st : trip.StopTimes)
  {
    pts.push_back(project(feed.Stops[st.Stop].Lon, feed.Stops[st.Stop].Lat));
  }
  Schedule::TrackInfo info;
  info.Route = trip.Route;
  std::string m;
  if (!info.Geometry.Build(pts, &m))
  {
    if (message)
    {
      *message = "stop_times.txt:" + std::to_string(trip.StopTimes[0].Line) + ": trip '" +
        trip.Id + "' has no shape and all its stops at one place";
    }
    return false;
  }
  pattern.U = ArcLengths(pts);
  pattern.Track = static_cast<int>(tracks.size());
  tracks.push_back(std::move(info));
  return true;
}

/// The arc position of a shape_dist_traveled, interpolated among the shape's points.
double ArcOfDistance(const std::vector<ShapePoint>& sp, const std::vector<double>& S, double dist)
{
  size_t j = 0;
  while (j + 2 < sp.size() && sp[j + 1].Dist < dist)
  {
    ++j;
  }
  const double span = sp[j + 1].Dist - sp[j].Dist;
  const double f = span > 0 ? std::clamp((dist - sp[j].Dist) / span, 0.0, 1.0) : 0.0;
  return S[j] + f * (S[j + 1] - S[j]);
}

/**
 * The arc position of the shape's point nearest a stop, at or after the
 * previous stop (segment `seg`, arc `prevS`); among near-ties the earliest,
 * so loops are taken in order. Advances `seg` to the chosen segment.
 */
double NearestArc(const std::vector<std::array<double, 3>>& pts, const std::vector<double>& S,
  const std::array<double, 3>& xyz, double prevS, size_t& seg)
{
  double best = std::numeric_limits<double>::infinity();
  std::vector<std::pair<double, double>> cand; // (distance, s) per segment
  for (size_t j = seg; j + 1 < pts.size(); ++j)
  {
    double f;
    const double d = SegmentDistance(pts[j], pts[j + 1], xyz[0], xyz[1], &f);
    double sj = S[j] + f * (S[j + 1] - S[j]);
    if (j == seg && sj < prevS)
    {
      sj = prevS;
    }
    cand.push_back({ d, sj });
    best = std::min(best, d);
  }
  size_t pick = 0;
  for (size_t k = 0; k < cand.size(); ++k)
  {
    if (cand[k].first <= best + 25.0)
    {
      // Walk to the local minimum of this stretch.
      pick = k;
      while (pick + 1 < cand.size() && cand[pick + 1].first < cand[pick].first)
      {
        ++pick;
      }
      break;
    }
  }
  seg += pick;
  return cand.empty() ? prevS : cand[pick].second;
}

/// The arc positions of a trip's stops on its shape, nondecreasing.
std::vector<double> ShapeArcs(const Feed& feed, const Trip& trip, int shape,
  const ShapeTracks& shapes, const Schedule::Projection& project, bool dists)
{
  const auto& pts = shapes.Points[shape];
  const auto& S = shapes.S[shape];
  const auto& sp = feed.Shapes[shape].Points;
  std::vector<double> U;
  double prevS = 0.0;
  size_t seg = 0;
  for (const auto& st : trip.StopTimes)
  {
    const double s = dists
      ? ArcOfDistance(sp, S, st.Dist)
      : NearestArc(pts, S, project(feed.Stops[st.Stop].Lon, feed.Stops[st.Stop].Lat), prevS, seg);
    prevS = std::max(s, prevS);
    U.push_back(prevS);
  }
  return U;
}
}

void Schedule::SetFeed(const Feed& feed)
{
  this->F = &feed;
  this->Tracks_.clear();
  this->Patterns.clear();
  this->TripPattern.assign(feed.Trips.size(), -1);
  this->TripStops.assign(feed.Trips.size(), {});
  this->Runs_.clear();
  this->MaxDuration = this->First = this->Last = 0;
  for (size_t ti = 0; ti < feed.Trips.size(); ++ti)
  {
    for (const auto& st : feed.Trips[ti].StopTimes)
    {
      this->TripStops[ti].push_back({ st.Arrive, st.Depart });
    }
  }
}

bool Schedule::Build(
  const Projection& project, std::vector<std::string>* warnings, std::string* message)
{
  if (!this->F)
  {
    if (message)
    {
      *message = "no feed";
    }
    return false;
  }
  const Feed& feed = *this->F;
  this->Tracks_.clear();
  this->Patterns.clear();
  this->TripPattern.assign(feed.Trips.size(), -1);
  ShapeTracks shapes(feed.Shapes.size());
  std::map<std::string, int> patternIndex;
  double pairs = 0; // stop-to-shape point pairs matched so far (MaxMatchPairs)
  for (size_t ti = 0; ti < feed.Trips.size(); ++ti)
  {
    const Trip& trip = feed.Trips[ti];
    const int shape = UsableShape(feed, trip, project, shapes, this->Tracks_, warnings);
    const bool dists = HasDistances(feed, trip, shape);
    const std::string key = PatternKey(trip, shape, dists);
    const auto found = patternIndex.find(key);
    if (found != patternIndex.end())
    {
      this->TripPattern[ti] = found->second;
      continue;
    }
    Pattern pattern;
    if (shape < 0)
    {
      if (!StopLinePattern(feed, trip, project, this->Tracks_, pattern, message))
      {
        return false;
      }
    }
    else
    {
      // Matching a pattern's stops to its shape costs stops x shape points.
      if (!WithinMatchBudget(feed, trip, shape, pairs, message))
      {
        return false;
      }
      pattern.Track = shapes.Track[shape];
      pattern.U = ShapeArcs(feed, trip, shape, shapes, project, dists);
    }
    this->TripPattern[ti] = static_cast<int>(this->Patterns.size());
    patternIndex[key] = this->TripPattern[ti];
    this->Patterns.push_back(std::move(pattern));
  }
  return true;
}

bool Schedule::SetServiceDate(Day day, const std::vector<bool>& routes, std::string* message)
{
  this->Runs_.clear();
  this->MaxDuration = 0;
  this->First = this->Last = 0;
  if (!this->F)
  {
    return false;
  }
  const Feed& feed = *this->F;
  Day first, last;
  feed.ServiceSpan(first, last);
  if (day < first || day > last)
  {
    if (message)
    {
      *message = "ServiceDate " + FormatDate(day) + " is outside the feed's service (" +
        FormatDate(first) + " to " + FormatDate(last) + ")";
    }
    return false;
  }
  if (!ServiceDayClock(day, this->Zone.empty() ? feed.TimeZone() : this->Zone, this->Day_, message))
  {
    return false;
  }
  const double midnight = this->Day_.MidnightTime();
  std::vector<std::vector<const Frequency*>> freq(feed.Trips.size());
  for (const auto& f : feed.Frequencies)
  {
    freq[f.Trip].push_back(&f);
  }
  for (int shift = -1; shift <= 0; ++shift)
  {
    std::vector<bool> runs(feed.Services.size());
    for (size_t s = 0; s < feed.Services.size(); ++s)
    {
      runs[s] = feed.Services[s].RunsOn(day + shift);
    }
    const double dayOffset = shift < 0 ? this->Day_.PreviousDayShift() : 0.0;
    for (size_t ti = 0; ti < feed.Trips.size(); ++ti)
    {
      const Trip& trip = feed.Trips[ti];
      if (!runs[trip.Service] ||
        (!routes.empty() && (trip.Route >= static_cast<int>(routes.size()) || !routes[trip.Route])))
      {
        continue;
      }
      const auto& stops = this->TripStops[ti];
      const double d0 = stops.front().Depart, a1 = stops.back().Arrive;
      auto add = [&](double offset) {
        const double start = d0 + offset, end = a1 + offset;
        if (shift == 0 || end >= midnight) // the previous day's trips only where they pass midnight
        {
          this->Runs_.push_back({ static_cast<int>(ti), offset, start, end });
        }
      };
      if (freq[ti].empty())
      {
        add(dayOffset);
        continue;
      }
      for (const Frequency* f : freq[ti])
      {
        // Counted, not stepped: the count is bounded by the feed's check (Limits::FrequencyTrips).
        const std::uint64_t n = f->Count();
        for (std::uint64_t k = 0; k < n; ++k)
        {
          add(dayOffset + f->Start + static_cast<double>(k) * f->Headway - d0);
        }
      }
    }
  }
  std::sort(this->Runs_.begin(), this->Runs_.end(), [](const Run& a, const Run& b) {
    return a.Start < b.Start || (a.Start == b.Start && a.Trip < b.Trip);
  });
  for (size_t i = 0; i < this->Runs_.size(); ++i)
  {
    const Run& r = this->Runs_[i];
    this->MaxDuration = std::max(this->MaxDuration, r.End - r.Start);
    this->First = i == 0 ? r.Start : std::min(this->First, r.Start);
    this->Last = i == 0 ? r.End : std::max(this->Last, r.End);
  }
  this->First = std::max(this->First, this->Runs_.empty() ? 0.0 : midnight);
  return true;
}

double Schedule::PositionAt(int trip, double tripTime, double* speed) const
{
  return train::PositionAt(
    this->PatternOf(trip).U, this->TripStops[trip], this->Profile, tripTime, speed);
}

void Schedule::Running(double t, std::vector<Train>& out) const
{
  out.clear();
  const auto lo = std::lower_bound(this->Runs_.begin(), this->Runs_.end(), t - this->MaxDuration,
    [](const Run& r, double v) { return r.Start < v; });
  const auto hi = std::upper_bound(
    lo, this->Runs_.end(), t, [](double v, const Run& r) { return v < r.Start; });
  this->Examined = static_cast<size_t>(hi - lo);
  for (auto it = lo; it != hi; ++it)
  {
    if (it->End < t)
    {
      continue;
    }
    Train train;
    train.Run = static_cast<int>(it - this->Runs_.begin());
    train.Trip = it->Trip;
    const double tt = t - it->Offset;
    train.Distance = this->PositionAt(it->Trip, tt, &train.Speed);
    const auto& stops = this->TripStops[it->Trip];
    int next = static_cast<int>(stops.size()) - 1;
    for (size_t i = 0; i < stops.size(); ++i)
    {
      if (stops[i].Arrive > tt)
      {
        next = static_cast<int>(i);
        break;
      }
    }
    train.NextStop = next;
    out.push_back(train);
  }
}
}
}
