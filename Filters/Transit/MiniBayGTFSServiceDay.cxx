// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayGTFSServiceDay.h"

#include <date/date.h>
#include <date/tz.h>

#include <chrono>

namespace minibay
{
namespace gtfs
{
namespace
{
/// UTC seconds of a wall-clock time: a skipped one is the instant of the change, a repeated one its first.
double Instant(const date::time_zone* tz, date::local_seconds t)
{
  const date::local_info info = tz->get_info(t);
  if (info.result == date::local_info::nonexistent)
  {
    return static_cast<double>(info.first.end.time_since_epoch().count());
  }
  return static_cast<double>((t.time_since_epoch() - info.first.offset).count());
}
}

bool ServiceDayClock(Day day, const std::string& zone, ServiceDayTimes& out, std::string* message)
{
  using std::chrono::hours;
  const date::local_seconds midnight{ date::local_days{ date::days{ day } } };
  if (zone.empty())
  {
    out.Midnight = out.Start = static_cast<double>(midnight.time_since_epoch().count());
    out.PreviousStart = out.Start - 86400.0;
    return true;
  }
  try
  {
    const date::time_zone* tz = date::locate_zone(zone);
    out.Midnight = Instant(tz, midnight);
    out.Start = Instant(tz, midnight + hours(12)) - 12 * 3600.0;
    out.PreviousStart = Instant(tz, midnight - hours(12)) - 12 * 3600.0;
  }
  catch (const std::exception&)
  {
    if (message)
    {
      *message = "time zone '" + zone + "' is not in the system's tzdata";
    }
    return false;
  }
  return true;
}
}
}
