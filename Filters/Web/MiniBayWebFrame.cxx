// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayWebFrame.h"

#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/LocalCartesian.hpp>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace minibay
{
struct WebFrame::Internals
{
  GeographicLib::LocalCartesian Local;
  double Origin[3];
};

WebFrame::WebFrame(double lon, double lat, double h)
  : Impl(new Internals)
{
  if (!std::isfinite(lon) || !std::isfinite(lat) || !std::isfinite(h) || std::abs(lat) > 90.0)
  {
    throw std::invalid_argument("invalid frame origin (lon, lat, h)");
  }
  this->Impl->Local = GeographicLib::LocalCartesian(lat, lon, h, GeographicLib::Geocentric::WGS84());
  this->Impl->Origin[0] = lon;
  this->Impl->Origin[1] = lat;
  this->Impl->Origin[2] = h;
}

WebFrame::~WebFrame() = default;

void WebFrame::ToLocal(double lon, double lat, double h, double local[3], double* rotation) const
{
  if (rotation)
  {
    std::vector<double> m(9);
    this->Impl->Local.Forward(lat, lon, h, local[0], local[1], local[2], m);
    for (int i = 0; i < 9; ++i)
    {
      rotation[i] = m[i];
    }
    return;
  }
  this->Impl->Local.Forward(lat, lon, h, local[0], local[1], local[2]);
}

void WebFrame::ToGeographic(const double local[3], double lonLatH[3]) const
{
  this->Impl->Local.Reverse(local[0], local[1], local[2], lonLatH[1], lonLatH[0], lonLatH[2]);
}

void WebFrame::ToEcef(double lon, double lat, double h, double ecef[3])
{
  GeographicLib::Geocentric::WGS84().Forward(lat, lon, h, ecef[0], ecef[1], ecef[2]);
}

std::array<double, 16> WebFrame::Transform() const
{
  // Geocentric's M takes ENU vectors at the point to ECEF (row-major); its
  // columns are the east, north and up axes.
  std::vector<double> m(9);
  double ecef[3];
  GeographicLib::Geocentric::WGS84().Forward(
    this->Impl->Origin[1], this->Impl->Origin[0], this->Impl->Origin[2], ecef[0], ecef[1], ecef[2], m);
  std::array<double, 16> t{};
  for (int col = 0; col < 3; ++col)
  {
    for (int row = 0; row < 3; ++row)
    {
      t[4 * col + row] = m[3 * row + col];
    }
  }
  t[12] = ecef[0];
  t[13] = ecef[1];
  t[14] = ecef[2];
  t[15] = 1.0;
  return t;
}
}
