// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayTiles.h
 * @brief XYZ (slippy-map) tile arithmetic for a lon/lat box: which tiles a
 * box needs and each tile's lon/lat bounds. Plain C++, no VTK.
 */
#ifndef MiniBayTiles_h
#define MiniBayTiles_h

#include "MiniBayMercator.h"

#include <algorithm>
#include <cmath>

namespace minibay
{
struct TileRange
{
  int Zoom = 0;
  int XMin = 0, XMax = -1, YMin = 0, YMax = -1; ///< inclusive; empty when XMax < XMin
  int Count() const { return (XMax < XMin || YMax < YMin) ? 0 : (XMax - XMin + 1) * (YMax - YMin + 1); }
};

/// Tile column of a longitude at a zoom (clamped to the world).
inline int TileX(double lon, int zoom)
{
  const int n = 1 << zoom;
  const int x = static_cast<int>(std::floor((lon + 180.0) / 360.0 * n));
  return std::min(std::max(x, 0), n - 1);
}

/// Tile row of a latitude at a zoom (XYZ scheme: row 0 at the north; clamped).
inline int TileY(double lat, int zoom)
{
  const int n = 1 << zoom;
  lat = std::min(std::max(lat, -mercator::MaxLatitude), mercator::MaxLatitude);
  const double r = lat * M_PI / 180.0;
  const int y = static_cast<int>(std::floor((1.0 - std::asinh(std::tan(r)) / M_PI) / 2.0 * n));
  return std::min(std::max(y, 0), n - 1);
}

/// The tiles that cover box (west, south, east, north), degrees.
inline TileRange TilesForBox(const double box[4], int zoom)
{
  TileRange r;
  r.Zoom = zoom;
  r.XMin = TileX(box[0], zoom);
  r.XMax = TileX(box[2], zoom);
  r.YMin = TileY(box[3], zoom); // north edge: smallest row
  r.YMax = TileY(box[1], zoom);
  return r;
}

/// Lon/lat bounds of tile (x, y): west, south, east, north.
inline void TileBounds(int x, int y, int zoom, double box[4])
{
  const double n = static_cast<double>(1 << zoom);
  auto lat = [n](double row) { return std::atan(std::sinh(M_PI * (1.0 - 2.0 * row / n))) * 180.0 / M_PI; };
  box[0] = x / n * 360.0 - 180.0;
  box[2] = (x + 1) / n * 360.0 - 180.0;
  box[3] = lat(y);
  box[1] = lat(y + 1);
}
}

#endif
