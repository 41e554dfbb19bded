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

  // Shape tracks (built on first use).
  std::vector<int> shapeTrack(feed.Shapes.size(), -2); // -2 unbuilt, -1 unusable
  std::vector<std::vector<std::array<double, 3>>> shapePts(feed.Shapes.size());
  std::vector<std::vector<double>> shapeS(feed.Shapes.size());
  std::map<std::string, int> patternIndex;
  double pairs = 0; // stop-to-shape point pairs matched so far (MaxMatchPairs)

  for (size_t ti = 0; ti < feed.Trips.size(); ++ti)
  {
    const Trip& trip = feed.Trips[ti];
    int shape = trip.Shape;
    if (shape >= 0 && shapeTrack[shape] == -2)
    {
      auto& pts = shapePts[shape];
      for (const auto& p : feed.Shapes[shape].Points)
      {
        pts.push_back(project(p.Lon, p.Lat));
      }
      TrackInfo info;
      info.Shape = shape;
      info.Route = trip.Route;
      std::string m;
      if (info.Geometry.Build(pts, &m))
      {
        shapeTrack[shape] = static_cast<int>(this->Tracks_.size());
        shapeS[shape] = ArcLengths(pts);
        this->Tracks_.push_back(std::move(info));
      }
      else
      {
        shapeTrack[shape] = -1;
        if (warnings)
        {
          warnings->push_back("shapes.txt: shape '" + feed.Shapes[shape].Id +
            "' has fewer than 2 distinct points; its trips run on the line through their stops");
        }
      }
    }
    if (shape >= 0 && shapeTrack[shape] < 0)
    {
      shape = -1;
    }
    // The pattern: track and stop positions, shared by trips with the same stops.
    std::ostringstream key;
    key << shape;
    bool dists = shape >= 0;
    for (const auto& st : trip.StopTimes)
    {
      key << ' ' << st.Stop;
      dists = dists && st.Dist >= 0;
    }
    if (dists)
    {
      for (const auto& p : feed.Shapes[shape].Points)
      {
        dists = dists && p.Dist >= 0;
      }
    }
    if (dists)
    {
      for (const auto& st : trip.StopTimes)
      {
        key << ' ' << st.Dist;
      }
    }
    const auto found = patternIndex.find(key.str());
    if (found != patternIndex.end())
    {
      this->TripPattern[ti] = found->second;
      continue;
    }
    if (shape >= 0)
    {
      // Matching a pattern's stops to its shape costs stops x shape points.
      const size_t points = feed.Shapes[shape].Points.size();
      pairs += static_cast<double>(trip.StopTimes.size()) * static_cast<double>(points);
      if (pairs > MaxMatchPairs)
      {
        if (message)
        {
          *message = "stop_times.txt:" + std::to_string(trip.StopTimes[0].Line) + ": trip '" +
            trip.Id + "': " + std::to_string(trip.StopTimes.size()) + " stops on shape '" +
            feed.Shapes[shape].Id + "' of " + std::to_string(points) +
            " points take the feed's stop-to-shape matching past its limit of 1e9 point pairs";
        }
        return false;
      }
    }
    Pattern pattern;
    if (shape < 0)
    {
      // The line through the stops.
      std::vector<std::array<double, 3>> pts;
      for (const auto& st : trip.StopTimes)
      {
        pts.push_back(project(feed.Stops[st.Stop].Lon, feed.Stops[st.Stop].Lat));
      }
      TrackInfo info;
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
      const auto s = ArcLengths(pts);
      pattern.U = s;
      pattern.Track = static_cast<int>(this->Tracks_.size());
      this->Tracks_.push_back(std::move(info));
    }
    else
    {
      pattern.Track = shapeTrack[shape];
      const auto& pts = shapePts[shape];
      const auto& S = shapeS[shape];
      const auto& sp = feed.Shapes[shape].Points;
      double prevS = 0.0;
      size_t seg = 0;
      for (const auto& st : trip.StopTimes)
      {
        double s = 0.0;
        if (dists)
        {
          // Interpolate the stop's shape_dist_traveled among the shape's points.
          size_t j = 0;
          while (j + 2 < sp.size() && sp[j + 1].Dist < st.Dist)
          {
            ++j;
          }
          const double span = sp[j + 1].Dist - sp[j].Dist;
          const double f = span > 0 ? std::clamp((st.Dist - sp[j].Dist) / span, 0.0, 1.0) : 0.0;
          s = S[j] + f * (S[j + 1] - S[j]);
        }
        else
        {
          // Nearest point of the shape at or after the previous stop; among
          // near-ties the earliest, so loops are taken in order.
          const auto xyz = project(feed.Stops[st.Stop].Lon, feed.Stops[st.Stop].Lat);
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
          s = cand.empty() ? prevS : cand[pick].second;
          seg += pick;
        }
        s = std::max(s, prevS);
        pattern.U.push_back(s);
        prevS = s;
      }
    }
    this->TripPattern[ti] = static_cast<int>(this->Patterns.size());
    patternIndex[key.str()] = this->TripPattern[ti];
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
    const double dayOffset = shift * 86400.0;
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
        if (end >= 0.0) // the previous day's trips only where they pass midnight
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
  this->First = std::max(this->First, 0.0);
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
