// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayTransitSharedTrack.h
 * @brief Lines side by side where routes share track, as a transit map draws
 * them: the one rule vtkMiniBayTransitLines (the ribbons) and
 * vtkMiniBayGTFSReader (the trains on them) both follow.
 *
 * Where the lines of several routes run along the same track (within
 * Tolerance meters of each other and within 20 degrees of parallel, either
 * way), each route's line moves sideways so that the routes lie side by side
 * across the corridor, Spacing meters apart, centered on the track, in a
 * stable order: route_sort_order (routes without one after those with one),
 * then route_id. The lines of one route (both directions of travel) share
 * one place. The side is the same for every line of the corridor: across the
 * direction of its first line (lowest order, then lowest index). Where the
 * routes sharing a stretch change (a merge or a split), the offsets ramp
 * over RampFactor x Spacing meters centered on the change (the raw offsets
 * averaged over that window of arc length), so no ribbon jumps.
 *
 * Lines are resampled every max(Spacing / 2, Tolerance, total length /
 * MaxSamples) meters at most (so a long segment shared only in part is
 * offset where it is shared, and the samples stay bounded); the
 * resampled points lie on the input line, and OffsetLine::At() maps an arc
 * position on the input line (as minibay::train::Track measures it) to the
 * offset line: the reader's trains lie exactly on the ribbons' centerlines.
 *
 * Bad input: a non-finite Spacing or Tolerance, a Spacing outside [0, 1000]
 * m, a Tolerance outside [0.01, 100] m, or a line with fewer than 2 distinct
 * points throws std::runtime_error with one line naming it.
 */
#ifndef MiniBayTransitSharedTrack_h
#define MiniBayTransitSharedTrack_h

#include <array>
#include <string>
#include <vector>

class vtkPolyData;

namespace minibay
{
namespace transit
{
/// Ramp length over the spacing where offsets change.
constexpr double RampFactor = 4.0;
/// Resampled points at most, over all lines (the step grows for networks longer than 2,000 km at 1 m).
constexpr double MaxSamples = 2e6;

struct SharedTrackOptions
{
  double Spacing = 0.0;   ///< meters between neighbouring routes' lines; 0: no offsets
  double Tolerance = 5.0; ///< meters within which lines share track
};

/// One input line: its points (scene frame, meters) and its route's place in the order.
struct SharedTrackLine
{
  std::vector<std::array<double, 3>> Points;
  int Rank = 0;     ///< lines of one route share a rank (RouteRanks)
  std::string Name; ///< for messages; empty: "line <index>"
};

/// A line moved to its route's place: resampled points and their arc positions on the input line.
struct OffsetLine
{
  std::vector<std::array<double, 3>> Points;
  std::vector<double> S; ///< arc position on the input line of each point, increasing
  double Offset = 0;     ///< largest sideways move, meters (for reports)
  /// The offset line's point at arc position s of the input line (beyond its ends: the end segments' extensions, as train::Track::At).
  void At(double s, double p[3]) const;
};

/// Each route's rank by (route_sort_order, absent last; then route_id); equal keys share a rank.
std::vector<int> RouteRanks(const std::vector<int>& sortOrders, const std::vector<std::string>& ids);

/// The lines moved to their routes' places (see the file's description).
std::vector<OffsetLine> OffsetSharedTrack(
  const std::vector<SharedTrackLine>& lines, const SharedTrackOptions& options);

/**
 * OffsetSharedTrack() on a network polydata: its polylines (one per cell),
 * ranked by the cell arrays `RouteSortOrder` (int, optional) and `RouteId`
 * (string; without it every cell is its own route, in cell order).
 */
std::vector<OffsetLine> OffsetNetwork(vtkPolyData* network, const SharedTrackOptions& options);
}
}

#endif
