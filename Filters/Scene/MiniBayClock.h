// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayClock.h
 * @brief Clock times, dates and time zones of a scene: `time.start` given as
 * "07:30:00", `time.date` and `time.timeZone`, and the UTC instant they name
 * (for the sun at the scene's date and time).
 */
#ifndef MiniBayClock_h
#define MiniBayClock_h

#include "MiniBayJson.h"

#include <MiniBayTime.h>

#include <string>

namespace minibay
{
/**
 * The range of scene times, in seconds from midnight of time.date: a year
 * either side (366 days). Times beyond it are refused, not wrapped: every
 * clock, sun and schedule computation stays in exact integer range.
 */
constexpr double MaxSceneTime = 366.0 * 86400.0;

/**
 * Whether t is a finite scene time within +/-MaxSceneTime; otherwise what
 * is wrong, in words ("1e+308 is outside [-31622400, 31622400] seconds").
 */
bool CheckSceneTime(double t, std::string& error);

/**
 * How the scene's clock times are written (time.start, time.end, `minibay
 * render --time`): "H:MM" or "HH:MM:SS", hours up to 99 (past midnight, as
 * GTFS times); parsed by ParseClockTime (MiniBayTime.h).
 */
ClockFormat SceneClockFormat();

/// A number of seconds, or a clock string (SceneClockFormat); SceneError naming the field otherwise.
double ClockOrNumber(const JsonReader& reader, const nlohmann::json& obj, const char* key,
  const std::string& path, double def);

/// Check time.date (YYYY-MM-DD, a real date: ParseCalendarDate) and time.timeZone (an IANA name) when given.
void CheckDateAndZone(const JsonReader& reader, const std::string& date, const std::string& zone);

/**
 * The UTC instant of `seconds` after local midnight of `date` in `zone`
 * (empty zone: UTC), as a civil UTC date and seconds of that day. False if
 * the date or zone is invalid.
 */
bool LocalToUTC(const std::string& date, double seconds, const std::string& zone, int& year,
  int& month, int& day, double& utcSeconds);
}

#endif
