// SPDX-License-Identifier: BSD-3-Clause
#ifndef MiniBayMercatorLimits_h
#define MiniBayMercatorLimits_h
namespace minibay
{
/// Web Mercator's latitude limit, degrees (atan(sinh(pi))).
constexpr double MaxMercatorLatitude = 85.051128779806589;
}
#endif
