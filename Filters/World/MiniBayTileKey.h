// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayTileKey.h
 * @brief One Web Mercator (XYZ, slippy-map) tile: its key, parent, children
 * and bounds in normalized Mercator units. Plain C++, no VTK.
 *
 * Mercator units are MiniBayMercator.h's: x east and y south, both in [0, 1]
 * over the world, as Mapbox GL's MercatorCoordinate. Tile (z, x, y) covers
 * x in [x / 2^z, (x + 1) / 2^z] and y in [y / 2^z, (y + 1) / 2^z]; row 0 is
 * at the north, as the map tiles' folders (z/x/y.pbf) number them, so the
 * terrain and the map tiles of one key cover the same ground.
 */
#ifndef MiniBayTileKey_h
#define MiniBayTileKey_h

#include <cstddef>
#include <cstdint>
#include <functional>

namespace minibay
{
struct TileKey
{
  int Z = 0;
  int X = 0;
  int Y = 0;

  /// Deepest zoom a key may have (2^24 tiles a side, about 2.4 m at the equator).
  static constexpr int MaxZoom = 24;

  bool IsValid() const
  {
    return this->Z >= 0 && this->Z <= MaxZoom && this->X >= 0 && this->Y >= 0 &&
      this->X < (1 << this->Z) && this->Y < (1 << this->Z);
  }
  TileKey Parent() const { return { this->Z - 1, this->X >> 1, this->Y >> 1 }; }
  /// Child i in 0..3: i & 1 adds one column (east), i & 2 one row (south).
  TileKey Child(int i) const { return { this->Z + 1, 2 * this->X + (i & 1), 2 * this->Y + ((i >> 1) & 1) }; }
  /// Whether this tile is `other` or lies inside it.
  bool IsWithin(const TileKey& other) const
  {
    if (this->Z < other.Z)
    {
      return false;
    }
    const int shift = this->Z - other.Z;
    return (this->X >> shift) == other.X && (this->Y >> shift) == other.Y;
  }
  /// Bounds in Mercator units: west, north (smaller y), east, south (larger y).
  void MercatorBounds(double bounds[4]) const
  {
    const double size = 1.0 / static_cast<double>(std::uint64_t(1) << this->Z);
    bounds[0] = this->X * size;
    bounds[1] = this->Y * size;
    bounds[2] = (this->X + 1) * size;
    bounds[3] = (this->Y + 1) * size;
  }
  /// A stable 64-bit code (zoom in the top bits), for maps and sorting.
  std::uint64_t Code() const
  {
    return (std::uint64_t(this->Z) << 56) | (std::uint64_t(this->X) << 28) | std::uint64_t(this->Y);
  }
  bool operator==(const TileKey& o) const { return this->Z == o.Z && this->X == o.X && this->Y == o.Y; }
  bool operator!=(const TileKey& o) const { return !(*this == o); }
  bool operator<(const TileKey& o) const { return this->Code() < o.Code(); }
};

struct TileKeyHash
{
  std::size_t operator()(const TileKey& k) const { return std::hash<std::uint64_t>()(k.Code()); }
};
}

#endif
