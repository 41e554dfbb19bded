// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayClock.h"

#include <date/date.h>
#include <date/tz.h>

#include <cmath>
#include <sstream>

namespace minibay
{
namespace
{
bool ParseYMD(const std::string& text, date::year_month_day& ymd)
{
  int y, m, d;
  if (!ParseCalendarDate(text, y, m, d))
  {
    return false;
  }
  ymd = date::year_month_day{ date::year(y), date::month(static_cast<unsigned>(m)),
    date::day(static_cast<unsigned>(d)) };
  return true;
}
}

ClockFormat SceneClockFormat()
{
  ClockFormat format;
  format.MaxHours = 99;
  return format;
}

bool CheckSceneTime(double t, std::string& error)
{
  if (std::isfinite(t) && std::abs(t) <= MaxSceneTime)
  {
    return true;
  }
  std::ostringstream os;
  os << t << " is outside [" << -MaxSceneTime << ", " << MaxSceneTime
     << "] seconds (a year either side of time.date)";
  error = os.str();
  return false;
}

double ClockOrNumber(const JsonReader& reader, const nlohmann::json& obj, const char* key,
  const std::string& path, double def)
{
  if (obj.contains(key) && obj.at(key).is_string())
  {
    double s;
    const std::string text = obj.at(key).get<std::string>();
    if (!ParseClockTime(text, s, SceneClockFormat()))
    {
      reader.Fail(JsonReader::Join(path, key),
        "expected seconds or a clock time \"HH:MM:SS\", got \"" + text + "\"");
    }
    return s;
  }
  const double t = reader.Number(obj, key, path, def);
  std::string error;
  if (!CheckSceneTime(t, error))
  {
    reader.Fail(JsonReader::Join(path, key), error);
  }
  return t;
}

void CheckDateAndZone(const JsonReader& reader, const std::string& date, const std::string& zone)
{
  date::year_month_day ymd;
  if (!date.empty() && !ParseYMD(date, ymd))
  {
    reader.Fail("time.date", "expected a date YYYY-MM-DD, got \"" + date + "\"");
  }
  if (!zone.empty())
  {
    try
    {
      (void)date::locate_zone(zone);
    }
    catch (const std::exception&)
    {
      reader.Fail("time.timeZone", "unknown time zone \"" + zone + "\" (an IANA name such as \"America/Los_Angeles\")");
    }
  }
}

bool LocalToUTC(const std::string& text, double seconds, const std::string& zone, int& year,
  int& month, int& day, double& utcSeconds)
{
  date::year_month_day ymd;
  if (!ParseYMD(text, ymd) || !std::isfinite(seconds))
  {
    return false;
  }
  using date::sys_days;
  using date::sys_seconds;
  const auto whole = static_cast<long long>(std::floor(seconds));
  const double frac = seconds - static_cast<double>(whole);
  sys_seconds utc;
  try
  {
    if (zone.empty())
    {
      utc = sys_days(ymd) + std::chrono::seconds(whole);
    }
    else
    {
      // Midnight local, then elapsed seconds. GTFS times count from noon minus 12 h
      // instead (an hour off on the days clocks change); the reader converts them.
      const date::time_zone* tz = date::locate_zone(zone);
      const auto midnight = date::local_days(ymd);
      const auto info = tz->get_info(midnight);
      const sys_seconds start = (info.result == date::local_info::nonexistent)
        ? info.first.end
        : sys_seconds(midnight.time_since_epoch()) - info.first.offset;
      utc = start + std::chrono::seconds(whole);
    }
  }
  catch (const std::exception&)
  {
    return false;
  }
  const auto dp = date::floor<date::days>(utc);
  const date::year_month_day u{ dp };
  year = static_cast<int>(u.year());
  month = static_cast<int>(static_cast<unsigned>(u.month()));
  day = static_cast<int>(static_cast<unsigned>(u.day()));
  utcSeconds = static_cast<double>((utc - dp).count()) + frac;
  return true;
}
}
