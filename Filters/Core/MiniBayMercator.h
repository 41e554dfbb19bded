// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayMercator.h
 * @brief Web Mercator exactly as Mapbox GL's MercatorCoordinate.
 *
 * Plain C++ (no VTK) so the formulas can be tested on their own and shared by
 * every MiniBay class and the scene library (a public header of the module). x grows east, y grows south (Mapbox's convention), both
 * in [0, 1] over the world; z is altitude in Mercator units.
 */
#ifndef MiniBayMercator_h
#define MiniBayMercator_h

#include <cmath>
#include <cstdio>
#include <string>

namespace minibay
{
namespace mercator
{
/// Mapbox's earth radius (mean radius, meters) and circumference.
constexpr double EarthRadius = 6371008.8;
constexpr double Pi = 3.14159265358979323846;
constexpr double EarthCircumference = 2.0 * Pi * EarthRadius;
/// Web Mercator ends where y leaves [0, 1]: atan(sinh(pi)) in degrees.
/// Every MiniBay check of a latitude uses this one value.
constexpr double MaxLatitude = 85.051128779806589;

/// MaxLatitude as messages print it: "85.0511".
inline std::string MaxLatitudeText()
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.4f", MaxLatitude);
  return text;
}

inline bool ValidLatitude(double lat)
{
  return std::isfinite(lat) && std::abs(lat) <= MaxLatitude;
}

/// mercatorXfromLng
inline double XFromLng(double lng)
{
  return (180.0 + lng) / 360.0;
}

/// mercatorYfromLat
inline double YFromLat(double lat)
{
  return (180.0 - (180.0 / Pi) * std::log(std::tan(Pi / 4.0 + lat * Pi / 360.0))) / 360.0;
}

/// mercatorZfromAltitude
inline double ZFromAltitude(double alt, double lat)
{
  return alt / (EarthCircumference * std::cos(lat * Pi / 180.0));
}

/// lngFromMercatorX
inline double LngFromX(double x)
{
  return x * 360.0 - 180.0;
}

/// latFromMercatorY
inline double LatFromY(double y)
{
  const double y2 = 180.0 - y * 360.0;
  return 360.0 / Pi * std::atan(std::exp(y2 * Pi / 180.0)) - 90.0;
}

/// altitudeFromMercatorZ
inline double AltitudeFromZ(double z, double y)
{
  return z * std::cos(LatFromY(y) * Pi / 180.0) * EarthCircumference;
}

/// meterInMercatorCoordinateUnits at a latitude.
inline double MeterInMercatorUnits(double lat)
{
  return 1.0 / EarthCircumference / std::cos(lat * Pi / 180.0);
}
}
}

#endif
