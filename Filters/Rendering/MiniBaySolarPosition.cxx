// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBaySolarPosition.h"

#include <algorithm>
#include <cmath>

namespace minibay
{
namespace sun
{
namespace
{
constexpr double Pi = 3.14159265358979323846;
double Rad(double d)
{
  return d * Pi / 180.0;
}
double Deg(double r)
{
  return r * 180.0 / Pi;
}
double Wrap(double v, double m)
{
  v = std::fmod(v, m);
  return v < 0 ? v + m : v;
}
}

double JulianDay(int year, int month, int day, double utcSeconds)
{
  if (month <= 2)
  {
    year -= 1;
    month += 12;
  }
  const int a = year / 100;
  const int b = 2 - a + a / 4;
  return std::floor(365.25 * (year + 4716)) + std::floor(30.6001 * (month + 1)) + day + b -
    1524.5 + utcSeconds / 86400.0;
}

SolarPosition Compute(int year, int month, int day, double utcSeconds, double lon, double lat)
{
  const double jd = JulianDay(year, month, day, utcSeconds);
  const double t = (jd - 2451545.0) / 36525.0; // Julian centuries since J2000
  const double l0 = Wrap(280.46646 + t * (36000.76983 + t * 0.0003032), 360.0);
  const double m = 357.52911 + t * (35999.05029 - 0.0001537 * t);
  const double e = 0.016708634 - t * (0.000042037 + 0.0000001267 * t);
  const double c = std::sin(Rad(m)) * (1.914602 - t * (0.004817 + 0.000014 * t)) +
    std::sin(Rad(2 * m)) * (0.019993 - 0.000101 * t) + std::sin(Rad(3 * m)) * 0.000289;
  const double trueLong = l0 + c;
  const double omega = 125.04 - 1934.136 * t;
  const double appLong = trueLong - 0.00569 - 0.00478 * std::sin(Rad(omega));
  const double eps0 =
    23.0 + (26.0 + (21.448 - t * (46.815 + t * (0.00059 - t * 0.001813))) / 60.0) / 60.0;
  const double eps = eps0 + 0.00256 * std::cos(Rad(omega));
  const double decl = Deg(std::asin(std::sin(Rad(eps)) * std::sin(Rad(appLong))));
  const double y = std::pow(std::tan(Rad(eps / 2.0)), 2);
  const double eot = 4.0 *
    Deg(y * std::sin(2 * Rad(l0)) - 2 * e * std::sin(Rad(m)) +
      4 * e * y * std::sin(Rad(m)) * std::cos(2 * Rad(l0)) - 0.5 * y * y * std::sin(4 * Rad(l0)) -
      1.25 * e * e * std::sin(2 * Rad(m)));
  const double trueSolarMinutes = Wrap(utcSeconds / 60.0 + eot + 4.0 * lon, 1440.0);
  const double hourAngle =
    trueSolarMinutes / 4.0 < 0 ? trueSolarMinutes / 4.0 + 180.0 : trueSolarMinutes / 4.0 - 180.0;
  const double cosZenith = std::clamp(std::sin(Rad(lat)) * std::sin(Rad(decl)) +
      std::cos(Rad(lat)) * std::cos(Rad(decl)) * std::cos(Rad(hourAngle)),
    -1.0, 1.0);
  const double zenith = Deg(std::acos(cosZenith));
  double elevation = 90.0 - zenith;

  // NOAA's refraction correction (degrees).
  double refraction = 0.0;
  if (elevation <= 85.0)
  {
    const double te = std::tan(Rad(elevation));
    if (elevation > 5.0)
    {
      refraction = 58.1 / te - 0.07 / (te * te * te) + 0.000086 / std::pow(te, 5);
    }
    else if (elevation > -0.575)
    {
      refraction =
        1735.0 + elevation * (-518.2 + elevation * (103.4 + elevation * (-12.79 + elevation * 0.711)));
    }
    else
    {
      refraction = -20.772 / te;
    }
    refraction /= 3600.0;
  }

  double azimuth;
  const double denom = std::cos(Rad(lat)) * std::sin(Rad(zenith));
  if (std::abs(denom) < 1e-12)
  {
    azimuth = lat > 0 ? 180.0 : 0.0; // sun at the zenith or a pole
  }
  else
  {
    const double a = Deg(std::acos(std::clamp(
      (std::sin(Rad(lat)) * std::cos(Rad(zenith)) - std::sin(Rad(decl))) / denom, -1.0, 1.0)));
    azimuth = hourAngle > 0 ? Wrap(a + 180.0, 360.0) : Wrap(540.0 - a, 360.0);
  }
  elevation += refraction;
  return { azimuth, elevation, decl, eot };
}
}
}
