// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayGTFSServiceDay.h
 * @brief Plain-C++ core: where a GTFS service day begins in absolute time.
 *
 * GTFS times count from "noon minus 12 h" of the service date in the
 * agency's time zone: local midnight on most days, but 23:00 of the evening
 * before on the day clocks spring forward and 01:00 on the day they fall
 * back (America/Los_Angeles: 2019-03-10 and 2019-11-03). ServiceDayClock()
 * gives, for a date and an IANA zone (the system tzdata, through date/tz),
 * the instants the schedule and the reader need: the day's start, the
 * previous day's start (the previous day's trips past 24:00:00 are shifted
 * by their difference: 23, 24 or 25 hours), and local midnight (the origin
 * of the scene's clock, as MiniBayClock's LocalToUTC counts it: a midnight
 * the clocks skip is the instant of the change, a repeated one its first
 * occurrence).
 */
#ifndef MiniBayGTFSServiceDay_h
#define MiniBayGTFSServiceDay_h

#include "MiniBayGTFSFeed.h" // For minibay::gtfs::Day

#include <string>

namespace minibay
{
namespace gtfs
{
/// The instants of one service date, UTC seconds since 1970-01-01.
struct ServiceDayTimes
{
  double Start = 0;         ///< noon minus 12 h of the date
  double PreviousStart = 0; ///< noon minus 12 h of the date before
  double Midnight = 0;      ///< local midnight of the date

  /// Seconds to add to the previous date's stop times (-86400 on most days).
  double PreviousDayShift() const { return this->PreviousStart - this->Start; }
  /// Local midnight in seconds since the day's start (0, +3600 spring forward, -3600 fall back).
  double MidnightTime() const { return this->Midnight - this->Start; }
};

/**
 * The instants of `day` in `zone` (an IANA name; empty: UTC). False with a
 * one-line message naming the zone if the system tzdata does not know it.
 */
bool ServiceDayClock(Day day, const std::string& zone, ServiceDayTimes& out, std::string* message);
}
}

#endif
