// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayGTFSSchedule.h
 * @brief Plain-C++ core of vtkMiniBayGTFSReader's motion: the trips of a
 * service date, indexed by time, and each running train's place on its track.
 *
 * Build() turns every shape into a track (a polyline by arc length, in the
 * caller's frame through a projection callback, meters) and every trip into
 * a pattern: its track and its stops' arc positions on it. Stops are
 * projected onto the shape in travel order (each at or after the previous
 * one); where the feed gives `shape_dist_traveled` for the trip's stops and
 * the shape's points, the arc position is interpolated from those instead.
 * A trip without a usable shape runs on the polyline through its stops.
 *
 * SetServiceDate() picks the trips that run: those whose service runs on the
 * date (calendar days and range, calendar_dates additions and removals), and
 * those of the previous date that still run after local midnight (shifted by
 * the previous day's length: -24 h, -23 h on the day clocks spring forward,
 * -25 h on the day they fall back; MiniBayGTFSServiceDay).
 * A trip listed in frequencies.txt runs once per headway from each start_time
 * while before end_time (start_time + k * headway_secs, with exact_times 1 or
 * 0 alike), its stop times shifted so that it leaves its first stop then.
 * Times are seconds since the start of the service date ("noon minus 12 h"
 * in the time zone, local midnight except on daylight-saving change days).
 *
 * A trip runs from its first departure to its last arrival. Between stops it
 * follows minibay::train's trapezoidal speed profile (accelerate, cruise,
 * brake, never jump); at a stop it stands from arrival to departure.
 * Running() finds the trains running at a time through a start-time index
 * (binary search over the trips that start within the longest trip's
 * duration before t), so its cost follows the trains running, not the
 * feed's stop times.
 *
 * Limits (requirements on the feed, so that Build() ends in seconds):
 * matching stops to shapes costs stops x shape points for each distinct
 * pattern, and Build() refuses a feed whose patterns need more than
 * MaxMatchPairs (1e9, about ten seconds) such pairs. The runs of a date are
 * bounded by the feed's trips and Limits::FrequencyTrips.
 */
#ifndef MiniBayGTFSSchedule_h
#define MiniBayGTFSSchedule_h

#include "MiniBayGTFSFeed.h"
#include "MiniBayGTFSServiceDay.h"
#include "MiniBayTrainMotion.h"

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace minibay
{
namespace gtfs
{
class Schedule
{
public:
  /// Stop-to-shape point pairs Build() matches at most, summed over patterns.
  static constexpr double MaxMatchPairs = 1e9;

  /// Longitude, latitude (degrees) to the caller's frame (meters, z up).
  using Projection = std::function<std::array<double, 3>(double lon, double lat)>;

  /// One path a trip runs on: a track and its stops' arc positions.
  struct Pattern
  {
    int Track = -1;          ///< index into Tracks()
    std::vector<double> U;   ///< arc position of each stop, nondecreasing
  };

  /// One track: a shape's (Shape >= 0) or a stop-to-stop line's (Shape -1).
  struct TrackInfo
  {
    train::Track Geometry;
    int Shape = -1;
    int Route = -1; ///< route of the first trip on it
  };

  /// A trip as it runs on the service date.
  struct Run
  {
    int Trip;
    double Offset; ///< seconds added to the trip's stop times
    double Start, End; ///< first departure, last arrival (service-date seconds)
  };

  /// A running train at a time.
  struct Train
  {
    int Run;          ///< index into Runs()
    int Trip;         ///< index into the feed's trips
    double Distance;  ///< arc position of the train's middle on its track, meters
    double Speed;     ///< m/s
    int NextStop;     ///< index into the trip's stop times of the next stop it arrives at
  };

  /// Use a feed (kept by reference: it must outlive the schedule's use) and index its trips' stop times.
  void SetFeed(const Feed& feed);

  /**
   * Build tracks and patterns of the feed given to SetFeed(). False with a one-line message if a trip's
   * geometry cannot be built (e.g. all its stops at one place).
   */
  bool Build(const Projection& project, std::vector<std::string>* warnings,
    std::string* message);

  /// The time zone service days are counted in (IANA name); empty (default): the feed's agency's.
  void SetTimeZone(const std::string& zone) { this->Zone = zone; }

  /**
   * Select the runs of a service date; `routes` (by route index, empty for all)
   * filters them. False, with the feed's service span in the message, for a
   * date outside the feed's service (or a time zone the tzdata lacks).
   */
  bool SetServiceDate(Day day, const std::vector<bool>& routes, std::string* message);

  /// The instants of the selected service date (its start, local midnight).
  const ServiceDayTimes& DayTimes() const { return this->Day_; }

  void SetProfile(const train::Profile& p) { this->Profile = p; }
  const train::Profile& GetProfile() const { return this->Profile; }

  /// Earliest departure (not before local midnight) and latest arrival of the selected runs (0, 0 if none).
  double StartTime() const { return this->First; }
  double EndTime() const { return this->Last; }

  /// The trains running at time t (first departure <= t <= last arrival), by start time.
  void Running(double t, std::vector<Train>& out) const;
  /// How many runs Running() examined in its last call (for cost checks).
  size_t LastExamined() const { return this->Examined; }

  const std::vector<Run>& Runs() const { return this->Runs_; }
  const std::vector<TrackInfo>& Tracks() const { return this->Tracks_; }
  const Pattern& PatternOf(int trip) const { return this->Patterns[this->TripPattern[trip]]; }
  const std::vector<train::Stop>& StopsOf(int trip) const { return this->TripStops[trip]; }

  /// Position of the train of a trip at time t (service-date seconds, run offset applied by caller).
  double PositionAt(int trip, double tripTime, double* speed) const;

private:
  const Feed* F = nullptr;
  std::string Zone;
  ServiceDayTimes Day_;
  train::Profile Profile;
  std::vector<TrackInfo> Tracks_;
  std::vector<Pattern> Patterns;
  std::vector<int> TripPattern;
  std::vector<std::vector<train::Stop>> TripStops;
  std::vector<Run> Runs_; ///< sorted by Start
  double MaxDuration = 0;
  double First = 0, Last = 0;
  mutable size_t Examined = 0;
};
}
}

#endif
