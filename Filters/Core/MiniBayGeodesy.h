// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayGeodesy.h
 * @brief Datums and UTM on top of GeographicLib (plain C++, no VTK).
 *
 * GeographicLib's UTMUPS is WGS84-only, so UTM on other ellipsoids goes
 * through TransverseMercator(a, f, k0 = 0.9996). NAD27 to WGS84 is a
 * 3-parameter geocentric (Molodensky-style) shift with the NIMA CONUS mean
 * parameters dX = -8 m, dY = +160 m, dZ = +176 m (NIMA TR8350.2, datum
 * "NAS-C"), quoted there as +/-5 m per axis: expect a few meters of error in
 * the Bay Area, far below the DEMs' 30 m posts. No datum-shift grid (NADCON)
 * is applied.
 */
#ifndef MiniBayGeodesy_h
#define MiniBayGeodesy_h

#include <string>

namespace minibay
{
namespace geodesy
{
enum class Datum
{
  WGS84,
  NAD83, ///< treated as WGS84 (they differ by about 1 m in California)
  NAD27, ///< Clarke 1866 ellipsoid, 3-parameter shift to WGS84
};

/// Parse "WGS84", "NAD83", "NAD27" (case-insensitive). Returns false if unknown.
bool ParseDatum(const std::string& name, Datum& datum);
const char* DatumName(Datum datum);

/**
 * Geographic coordinates on a datum to WGS84 (degrees, meters above the
 * ellipsoid). Heights pass through the geocentric shift; callers that carry
 * orthometric heights (DEMs) shift horizontally only and keep their heights.
 */
void ToWGS84(Datum datum, double lat, double lon, double h, double& latOut, double& lonOut,
  double& hOut);
/// The inverse of ToWGS84.
void FromWGS84(Datum datum, double lat, double lon, double h, double& latOut, double& lonOut,
  double& hOut);

/**
 * Horizontal-only datum shift: the position on the datum's ellipsoid surface
 * (height 0) moved to WGS84, and its exact inverse (iterated so that the
 * point returns to height 0 on the source ellipsoid). Used for data whose
 * heights are orthometric (above sea level) and stay as they are.
 */
void HorizontalToWGS84(Datum datum, double lat, double lon, double& latOut, double& lonOut);
void HorizontalFromWGS84(Datum datum, double lat, double lon, double& latOut, double& lonOut);

/**
 * UTM (zone 1-60, northern or southern hemisphere) easting/northing in meters
 * on the datum's ellipsoid to geographic coordinates on the same datum.
 * Returns false for an invalid zone or non-finite input.
 */
bool UTMToGeographic(Datum datum, int zone, bool north, double easting, double northing,
  double& lat, double& lon);
/// The inverse of UTMToGeographic.
bool GeographicToUTM(Datum datum, int zone, bool north, double lat, double lon, double& easting,
  double& northing);
}
}

#endif
