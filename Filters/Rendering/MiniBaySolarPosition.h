// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBaySolarPosition.h
 * @brief The sun's azimuth and elevation at a UTC date and time seen from a
 * longitude and latitude: NOAA's solar calculator algorithm (Meeus'
 * Astronomical Algorithms, as in NOAA's NOAA_Solar_Calculations spreadsheet),
 * good to about 0.01 degree for 1800-2100, with NOAA's atmospheric
 * refraction correction. Plain C++, used by vtkMiniBaySun::SetDateTime.
 */
#ifndef MiniBaySolarPosition_h
#define MiniBaySolarPosition_h

namespace minibay
{
namespace sun
{
struct SolarPosition
{
  double Azimuth;        ///< degrees clockwise from true north, [0, 360)
  double Elevation;      ///< degrees above the horizon, refraction included
  double Declination;    ///< degrees
  double EquationOfTime; ///< minutes
};

/// Julian day of a proleptic Gregorian UTC date plus seconds of that day.
double JulianDay(int year, int month, int day, double utcSeconds);

/// The sun seen from (lon, lat) degrees (east and north positive) at a UTC date and time.
SolarPosition Compute(int year, int month, int day, double utcSeconds, double lon, double lat);
}
}

#endif
