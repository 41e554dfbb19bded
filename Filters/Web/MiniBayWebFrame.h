// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayWebFrame.h
 * @brief The east-north-up frame at a point of the WGS84 ellipsoid, the
 * frame of a 3D Tiles tileset's root `transform`. Plain C++ (GeographicLib).
 *
 * ENU meters: +x east, +y north, +z up along the ellipsoid's normal at the
 * frame's origin. Transform() is the 4 x 4 matrix, column-major as 3D Tiles
 * and glTF store it, taking ENU coordinates to Earth-centred, Earth-fixed
 * (ECEF) meters. Heights are taken as heights above the ellipsoid.
 */
#ifndef MiniBayWebFrame_h
#define MiniBayWebFrame_h

#include "MiniBayWebModule.h" // For export macro

#include <array>
#include <memory>

namespace minibay
{
class MINIBAYWEB_EXPORT WebFrame
{
public:
  /// The frame at (lon, lat, h): degrees, degrees, meters above the ellipsoid. Throws std::invalid_argument when not finite or |lat| > 90.
  WebFrame(double lon, double lat, double h);
  ~WebFrame();
  WebFrame(const WebFrame&) = delete;
  WebFrame& operator=(const WebFrame&) = delete;

  /**
   * A geographic point in this frame (meters). With `rotation` (9 values,
   * row-major), also the rotation taking vectors in the point's own ENU
   * frame to this one (for normals).
   */
  void ToLocal(double lon, double lat, double h, double local[3], double* rotation = nullptr) const;
  /// ENU coordinates of this frame back to (lon, lat, h).
  void ToGeographic(const double local[3], double lonLatH[3]) const;
  /// A geographic point in ECEF meters (WGS84).
  static void ToEcef(double lon, double lat, double h, double ecef[3]);
  /// ENU to ECEF, 16 values column-major (3D Tiles' `transform`).
  std::array<double, 16> Transform() const;

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};
}

#endif
