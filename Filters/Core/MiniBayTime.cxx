// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayTime.h"

#include <date/date.h>

#include <algorithm>

namespace minibay
{
namespace
{
/// Whether text[from, from + n) is n decimal digits.
bool Digits(const std::string& text, std::size_t from, std::size_t n)
{
  return from + n <= text.size() &&
    std::all_of(text.begin() + from, text.begin() + from + n, [](char c) { return c >= '0' && c <= '9'; });
}

/// The value of n digits at text[from] (checked by Digits; n <= 4).
int Value(const std::string& text, std::size_t from, std::size_t n)
{
  int v = 0;
  for (std::size_t i = from; i < from + n; ++i)
  {
    v = 10 * v + (text[i] - '0');
  }
  return v;
}

/// Digits alone as a clock: H, HH, HMM, HHMM, HMMSS, HHMMSS to "HH:MM[:SS]".
std::string DigitsToClock(const std::string& text)
{
  const std::string t = text.size() % 2 ? "0" + text : text;
  std::string clock = t.substr(0, 2) + ":" + (t.size() > 2 ? t.substr(2, 2) : std::string("00"));
  return t.size() > 4 ? clock + ":" + t.substr(4, 2) : clock;
}
}

bool ParseClockTime(const std::string& text, double& seconds, const ClockFormat& format)
{
  const bool digitsOnly = !text.empty() && text.size() <= 6 && Digits(text, 0, text.size());
  const std::string clock = format.AllowDigitsOnly && digitsOnly ? DigitsToClock(text) : text;
  const std::size_t colon = clock.find(':');
  if (colon == std::string::npos || colon < 1 || colon > 3)
  {
    return false;
  }
  const bool withSeconds = clock.size() == colon + 6 && clock[colon + 3] == ':';
  const bool withoutSeconds = clock.size() == colon + 3;
  if (!(withSeconds || (withoutSeconds && !format.RequireSeconds)) || !Digits(clock, 0, colon) ||
    !Digits(clock, colon + 1, 2) || (withSeconds && !Digits(clock, colon + 4, 2)))
  {
    return false;
  }
  const int h = Value(clock, 0, colon);
  const int m = Value(clock, colon + 1, 2);
  const int s = withSeconds ? Value(clock, colon + 4, 2) : 0;
  if (h > format.MaxHours || m > 59 || s > 59)
  {
    return false;
  }
  seconds = h * 3600.0 + m * 60.0 + s;
  return true;
}

bool ParseCalendarDate(const std::string& text, int& year, int& month, int& day, bool allowCompact)
{
  // Where month and day start: YYYY-MM-DD, or YYYYMMDD.
  std::size_t m = 5, d = 8;
  if (allowCompact && text.size() == 8 && Digits(text, 0, 8))
  {
    m = 4;
    d = 6;
  }
  else if (text.size() != 10 || text[4] != '-' || text[7] != '-' || !Digits(text, 0, 4) ||
    !Digits(text, 5, 2) || !Digits(text, 8, 2))
  {
    return false;
  }
  const int y = Value(text, 0, 4), mo = Value(text, m, 2), dd = Value(text, d, 2);
  const date::year_month_day ymd{ date::year(y), date::month(static_cast<unsigned>(mo)),
    date::day(static_cast<unsigned>(dd)) };
  if (!ymd.ok())
  {
    return false;
  }
  year = y;
  month = mo;
  day = dd;
  return true;
}
}
