// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayPolygonMask.h
 * @brief Even-odd point-in-polygon over many rings at once (a coastline,
 * land cover), with the ring edges binned in horizontal bands so that a
 * query looks only at the edges of its band. Plain C++, no VTK.
 */
#ifndef MiniBayPolygonMask_h
#define MiniBayPolygonMask_h

#include <cstddef>
#include <vector>

namespace minibay
{
class PolygonMask
{
public:
  /// Groups beyond this are merged into the last one.
  static constexpr int MaxGroups = 32;

  /// Adds a closed ring (x, y pairs; the closing point is implicit). Group
  /// tells polygons apart: Inside() reports the group of the innermost hit.
  void AddRing(const std::vector<double>& xy, int group = 0);
  /// Bins the edges; call once after the last AddRing (band height in units of y).
  void Build(double bandHeight);
  /// Whether (x, y) is inside the union of the rings (even-odd per group);
  /// group receives the last group (in AddRing order) that contains it.
  bool Inside(double x, double y, int* group = nullptr) const;
  bool Empty() const { return this->Edges.empty(); }

private:
  struct Edge
  {
    double X0, Y0, X1, Y1;
    int Group;
  };
  std::vector<Edge> Edges;
  std::vector<std::vector<size_t>> Bands;
  double YMin = 0.0, BandHeight = 1.0;
  int Groups = 0;
};
}

#endif
