// SPDX-License-Identifier: BSD-3-Clause
// MiniBayTime: the one clock and date parser. Clock times H:MM[:SS] (hours of
// up to three digits, at most the caller's MaxHours; two-digit minutes and
// seconds), digits alone where the viewer's keyboard allows them; dates
// YYYY-MM-DD (and GTFS's YYYYMMDD where allowed) naming a real day.
#include "MiniBayTestUtilities.h"

#include <MiniBayTime.h>

#include <initializer_list>
#include <iostream>
#include <string>

namespace
{
/// Seconds of text in format, or -1 if refused.
double Clock(const std::string& text, const minibay::ClockFormat& format = minibay::ClockFormat())
{
  double seconds = -1.0;
  return minibay::ParseClockTime(text, seconds, format) ? seconds : -1.0;
}
}

int TestMiniBayTime(int, char*[])
{
  // A time of day.
  MINIBAY_CHECK(Clock("07:30") == 7 * 3600 + 30 * 60);
  MINIBAY_CHECK(Clock("7:30:15") == 7 * 3600 + 30 * 60 + 15);
  MINIBAY_CHECK(Clock("00:00:00") == 0);
  MINIBAY_CHECK(Clock("23:59:59") == 86399);
  for (const char* bad : { "", "24:00", "7", "7:5", "7:30:5", "07:60", "07:30:60", "-1:00", "+7:30",
         " 7:30", "7:30 ", "7:30:", "7::30", "1000:00:00", "07h30", "0x7:30", "7:30:15:00" })
  {
    if (Clock(bad) >= 0)
    {
      std::cerr << "'" << bad << "' should be refused\n";
      return EXIT_FAILURE;
    }
  }
  // Past midnight (GTFS trips, scene times): up to MaxHours; seconds required where asked.
  minibay::ClockFormat gtfs;
  gtfs.MaxHours = 999;
  gtfs.RequireSeconds = true;
  MINIBAY_CHECK(Clock("25:10:00", gtfs) == 25 * 3600 + 600);
  MINIBAY_CHECK(Clock("123:00:00", gtfs) == 123 * 3600);
  MINIBAY_CHECK(Clock("25:10", gtfs) < 0);
  MINIBAY_CHECK(Clock("25:61:00", gtfs) < 0);
  minibay::ClockFormat scene;
  scene.MaxHours = 99;
  MINIBAY_CHECK(Clock("99:59:59", scene) == 99 * 3600 + 59 * 60 + 59);
  MINIBAY_CHECK(Clock("100:00", scene) < 0);
  // Digits alone (the viewer's entry): H, HH, HMM, HHMM, HMMSS, HHMMSS.
  minibay::ClockFormat entry;
  entry.MaxHours = 47;
  entry.AllowDigitsOnly = true;
  MINIBAY_CHECK(Clock("8", entry) == 8 * 3600);
  MINIBAY_CHECK(Clock("830", entry) == 8 * 3600 + 30 * 60);
  MINIBAY_CHECK(Clock("0830", entry) == 8 * 3600 + 30 * 60);
  MINIBAY_CHECK(Clock("083015", entry) == 8 * 3600 + 30 * 60 + 15);
  MINIBAY_CHECK(Clock("08:30:15", entry) == 8 * 3600 + 30 * 60 + 15);
  MINIBAY_CHECK(Clock("4700", entry) == 47 * 3600);
  MINIBAY_CHECK(Clock("4800", entry) < 0);
  MINIBAY_CHECK(Clock("0860", entry) < 0);
  MINIBAY_CHECK(Clock("0830151", entry) < 0);
  MINIBAY_CHECK(Clock("0830") < 0); // not without AllowDigitsOnly

  // Dates.
  int y = 0, m = 0, d = 0;
  MINIBAY_CHECK(minibay::ParseCalendarDate("2024-02-29", y, m, d) && y == 2024 && m == 2 && d == 29);
  MINIBAY_CHECK(minibay::ParseCalendarDate("20240315", y, m, d, true) && y == 2024 && m == 3 && d == 15);
  MINIBAY_CHECK(!minibay::ParseCalendarDate("20240315", y, m, d));
  for (const char* bad : { "", "2023-02-29", "2024-13-01", "2024-00-10", "2024-04-31", "2024-4-05",
         "2024/04/05", "24-04-05", "2024-04-05 ", "+024-04-05", "2024-04-0x", "202404051" })
  {
    y = m = d = -1;
    if (minibay::ParseCalendarDate(bad, y, m, d, true) || y != -1 || m != -1 || d != -1)
    {
      std::cerr << "date '" << bad << "' should be refused, outputs untouched\n";
      return EXIT_FAILURE;
    }
  }
  std::cout << "TestMiniBayTime passed\n";
  return 0;
}
