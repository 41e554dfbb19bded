// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayGeodesy.h"

#include <GeographicLib/Constants.hpp>
#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/TransverseMercator.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>

namespace minibay
{
namespace geodesy
{
namespace
{
// Clarke 1866 (NAD27's ellipsoid).
constexpr double ClarkeA = 6378206.4;
constexpr double ClarkeInvF = 294.978698214;
// NIMA TR8350.2 NAD27 CONUS mean shift to WGS84, meters.
constexpr double Nad27Shift[3] = { -8.0, 160.0, 176.0 };

const GeographicLib::Geocentric& Clarke1866()
{
  static const GeographicLib::Geocentric g(ClarkeA, 1.0 / ClarkeInvF);
  return g;
}

const GeographicLib::TransverseMercator& UTM(Datum datum)
{
  static const GeographicLib::TransverseMercator clarke(
    ClarkeA, 1.0 / ClarkeInvF, GeographicLib::Constants::UTM_k0());
  return datum == Datum::NAD27 ? clarke : GeographicLib::TransverseMercator::UTM();
}
}

bool ParseDatum(const std::string& name, Datum& datum)
{
  std::string n;
  for (char c : name)
  {
    if (c != ' ' && c != '-' && c != '_')
    {
      n += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    }
  }
  if (n == "WGS84")
  {
    datum = Datum::WGS84;
  }
  else if (n == "NAD83")
  {
    datum = Datum::NAD83;
  }
  else if (n == "NAD27")
  {
    datum = Datum::NAD27;
  }
  else
  {
    return false;
  }
  return true;
}

const char* DatumName(Datum datum)
{
  switch (datum)
  {
    case Datum::WGS84:
      return "WGS84";
    case Datum::NAD83:
      return "NAD83";
    case Datum::NAD27:
      return "NAD27";
  }
  return "unknown";
}

void ToWGS84(Datum datum, double lat, double lon, double h, double& latOut, double& lonOut,
  double& hOut)
{
  if (datum != Datum::NAD27)
  {
    latOut = lat;
    lonOut = lon;
    hOut = h;
    return;
  }
  double X, Y, Z;
  Clarke1866().Forward(lat, lon, h, X, Y, Z);
  GeographicLib::Geocentric::WGS84().Reverse(
    X + Nad27Shift[0], Y + Nad27Shift[1], Z + Nad27Shift[2], latOut, lonOut, hOut);
}

void FromWGS84(Datum datum, double lat, double lon, double h, double& latOut, double& lonOut,
  double& hOut)
{
  if (datum != Datum::NAD27)
  {
    latOut = lat;
    lonOut = lon;
    hOut = h;
    return;
  }
  double X, Y, Z;
  GeographicLib::Geocentric::WGS84().Forward(lat, lon, h, X, Y, Z);
  Clarke1866().Reverse(
    X - Nad27Shift[0], Y - Nad27Shift[1], Z - Nad27Shift[2], latOut, lonOut, hOut);
}

void HorizontalToWGS84(Datum datum, double lat, double lon, double& latOut, double& lonOut)
{
  double h;
  ToWGS84(datum, lat, lon, 0.0, latOut, lonOut, h);
}

void HorizontalFromWGS84(Datum datum, double lat, double lon, double& latOut, double& lonOut)
{
  // Find the WGS84 height at which the inverse lands on height 0 of the
  // source ellipsoid; dh/dh is 1 to first order, so a few steps suffice.
  double hw = 0.0, h = 0.0;
  latOut = lat;
  lonOut = lon;
  for (int i = 0; i < 4; ++i)
  {
    FromWGS84(datum, lat, lon, hw, latOut, lonOut, h);
    if (std::abs(h) < 1e-6)
    {
      break;
    }
    hw -= h;
  }
}

bool UTMToGeographic(Datum datum, int zone, bool north, double easting, double northing,
  double& lat, double& lon)
{
  if (zone < 1 || zone > 60 || !std::isfinite(easting) || !std::isfinite(northing))
  {
    return false;
  }
  const double lon0 = 6.0 * zone - 183.0;
  const double x = easting - 500000.0;
  const double y = north ? northing : northing - 10000000.0;
  UTM(datum).Reverse(lon0, x, y, lat, lon);
  return std::isfinite(lat) && std::isfinite(lon);
}

bool GeographicToUTM(Datum datum, int zone, bool north, double lat, double lon, double& easting,
  double& northing)
{
  if (zone < 1 || zone > 60 || !std::isfinite(lat) || !std::isfinite(lon))
  {
    return false;
  }
  const double lon0 = 6.0 * zone - 183.0;
  double x, y;
  UTM(datum).Forward(lon0, lat, lon, x, y);
  easting = x + 500000.0;
  northing = north ? y : y + 10000000.0;
  return true;
}
}
}
