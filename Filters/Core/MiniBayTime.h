// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayTime.h
 * @brief The one parser of clock times and calendar dates: the scene's
 * `time.start` ("07:30:00") and `time.date`, `minibay render --time`, GTFS
 * stop times (which pass 24:00:00) and service dates, and the clock the
 * viewer's keyboard enters.
 *
 * A clock time is `H:MM` or `H:MM:SS`: hours of one to three digits, at most
 * ClockFormat::MaxHours; minutes and seconds of two digits, at most 59;
 * nothing else (no sign, no space). A date is `YYYY-MM-DD` (or, where
 * allowed, GTFS's `YYYYMMDD`) naming a real day of the proleptic Gregorian
 * calendar (the `date` library checks it).
 */
#ifndef MiniBayTime_h
#define MiniBayTime_h

#include "MiniBayCoreModule.h" // For export macro

#include <string>

namespace minibay
{
/// Which clock times a caller takes (see ParseClockTime).
struct ClockFormat
{
  /// The largest hour: 23 for a time of day, more where times run past midnight (GTFS).
  int MaxHours = 23;
  /// Whether the seconds are required ("H:MM" refused).
  bool RequireSeconds = false;
  /// Whether digits alone are a clock ("8", "0830", "083015": H, HMM, HHMM, HHMMSS).
  bool AllowDigitsOnly = false;
};

/// Seconds since midnight of a clock time in `format`; false (seconds untouched) if malformed.
MINIBAYCORE_EXPORT bool ParseClockTime(
  const std::string& text, double& seconds, const ClockFormat& format = ClockFormat());

/**
 * Year, month (1-12) and day (1-31) of a `YYYY-MM-DD` date (and, with
 * allowCompact, `YYYYMMDD`); false (the outputs untouched) if malformed or
 * not a real day (2023-02-29).
 */
MINIBAYCORE_EXPORT bool ParseCalendarDate(
  const std::string& text, int& year, int& month, int& day, bool allowCompact = false);
}

#endif
