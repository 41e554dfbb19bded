// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayTransitSharedTrack.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <unordered_map>

namespace minibay
{
namespace transit
{
namespace
{
using Point = std::array<double, 3>;

/// cos(20 degrees): lines this close to parallel (either way) can share track.
constexpr double ParallelCos = 0.9396926207859084;

/// A line resampled on its own points: positions, arc positions, horizontal unit tangents.
struct Sampled
{
  std::vector<Point> P;
  std::vector<double> S;
  std::vector<std::array<double, 2>> T;
  int Rank = 0;
};

/// The input line without repeated points and its arc lengths (as train::Track measures them).
void Dedupe(const std::vector<Point>& in, std::vector<Point>& pts, std::vector<double>& s)
{
  for (const Point& p : in)
  {
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      throw std::runtime_error("has a point that is not finite");
    }
    if (!pts.empty())
    {
      const Point& q = pts.back();
      const double d = std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
      if (d < 1e-9)
      {
        continue;
      }
      s.push_back(s.back() + d);
    }
    else
    {
      s.push_back(0.0);
    }
    pts.push_back(p);
  }
  if (pts.size() < 2)
  {
    throw std::runtime_error("has fewer than 2 distinct points (zero length)");
  }
}

/// Unit horizontal direction from a to b; (0, 0) if vertical.
std::array<double, 2> Direction(const Point& a, const Point& b)
{
  const double dx = b[0] - a[0], dy = b[1] - a[1], l = std::hypot(dx, dy);
  return l > 0 ? std::array<double, 2>{ { dx / l, dy / l } } : std::array<double, 2>{ { 0, 0 } };
}

Sampled Resample(const SharedTrackLine& line, double step)
{
  std::vector<Point> pts;
  std::vector<double> s;
  Dedupe(line.Points, pts, s);
  Sampled out;
  out.Rank = line.Rank;
  for (size_t j = 0; j + 1 < pts.size(); ++j)
  {
    const double len = s[j + 1] - s[j];
    const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
    for (int k = 0; k < n; ++k)
    {
      const double f = static_cast<double>(k) / n;
      out.P.push_back({ { pts[j][0] + f * (pts[j + 1][0] - pts[j][0]),
        pts[j][1] + f * (pts[j + 1][1] - pts[j][1]), pts[j][2] + f * (pts[j + 1][2] - pts[j][2]) } });
      out.S.push_back(k == 0 ? s[j] : s[j] + f * len);
    }
  }
  out.P.push_back(pts.back());
  out.S.push_back(s.back());
  // Tangents: the mean of the adjacent segments' directions (the incoming one at a reversal).
  const size_t n = out.P.size();
  out.T.resize(n);
  for (size_t i = 0; i < n; ++i)
  {
    const auto in = i > 0 ? Direction(out.P[i - 1], out.P[i]) : Direction(out.P[0], out.P[1]);
    const auto on = i + 1 < n ? Direction(out.P[i], out.P[i + 1]) : in;
    const double x = in[0] + on[0], y = in[1] + on[1], l = std::hypot(x, y);
    out.T[i] = l > 1e-6 ? std::array<double, 2>{ { x / l, y / l } } : in;
  }
  return out;
}

/// A uniform grid of segments (line, first point index), for the neighbours of a point.
class SegmentGrid
{
public:
  SegmentGrid(const std::vector<Sampled>& lines, double cell, double pad)
    : Cell(cell)
  {
    for (size_t l = 0; l < lines.size(); ++l)
    {
      for (size_t i = 0; i + 1 < lines[l].P.size(); ++i)
      {
        const Point &a = lines[l].P[i], &b = lines[l].P[i + 1];
        for (auto x = Index(std::min(a[0], b[0]) - pad); x <= Index(std::max(a[0], b[0]) + pad); ++x)
        {
          for (auto y = Index(std::min(a[1], b[1]) - pad); y <= Index(std::max(a[1], b[1]) + pad);
               ++y)
          {
            this->Cells[Key(x, y)].push_back({ static_cast<int>(l), static_cast<int>(i) });
          }
        }
      }
    }
  }
  const std::vector<std::array<int, 2>>* At(double x, double y) const
  {
    const auto it = this->Cells.find(Key(Index(x), Index(y)));
    return it == this->Cells.end() ? nullptr : &it->second;
  }

private:
  std::int64_t Index(double v) const { return static_cast<std::int64_t>(std::floor(v / this->Cell)); }
  static std::int64_t Key(std::int64_t x, std::int64_t y) { return x * 73856093LL ^ (y + (1LL << 40)); }
  double Cell;
  std::unordered_map<std::int64_t, std::vector<std::array<int, 2>>> Cells;
};

/// Horizontal distance from p to segment [a, b].
double Distance(const Point& p, const Point& a, const Point& b)
{
  const double dx = b[0] - a[0], dy = b[1] - a[1], l2 = dx * dx + dy * dy;
  const double f = l2 > 0 ? std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2, 0.0, 1.0) : 0.0;
  return std::hypot(a[0] + f * dx - p[0], a[1] + f * dy - p[1]);
}

/// The raw offset of point i of line l, along its own left normal: its route's slot in the corridor.
double RawOffset(const std::vector<Sampled>& lines, const SegmentGrid& grid, size_t l, size_t i,
  const SharedTrackOptions& o)
{
  const Sampled& line = lines[l];
  const Point& p = line.P[i];
  const auto& t = line.T[i];
  std::vector<int> ranks{ line.Rank };
  std::array<double, 3> leader{ { static_cast<double>(line.Rank), static_cast<double>(l), 1.0 } };
  if (const auto* cell = grid.At(p[0], p[1]))
  {
    for (const auto& seg : *cell)
    {
      const Sampled& m = lines[seg[0]];
      if (static_cast<size_t>(seg[0]) == l || Distance(p, m.P[seg[1]], m.P[seg[1] + 1]) > o.Tolerance)
      {
        continue;
      }
      const auto d = Direction(m.P[seg[1]], m.P[seg[1] + 1]);
      const double c = d[0] * t[0] + d[1] * t[1];
      if (std::abs(c) < ParallelCos)
      {
        continue;
      }
      ranks.push_back(m.Rank);
      const std::array<double, 3> cand{ { static_cast<double>(m.Rank), static_cast<double>(seg[0]),
        c < 0 ? -1.0 : 1.0 } };
      if (cand[0] < leader[0] || (cand[0] == leader[0] && cand[1] < leader[1]))
      {
        leader = cand;
      }
    }
  }
  std::sort(ranks.begin(), ranks.end());
  ranks.erase(std::unique(ranks.begin(), ranks.end()), ranks.end());
  const auto slot = std::lower_bound(ranks.begin(), ranks.end(), line.Rank) - ranks.begin();
  return leader[2] * (static_cast<double>(slot) - (ranks.size() - 1) / 2.0) * o.Spacing;
}

/// The mean of a piecewise-linear signal v(S) over [s - w/2, s + w/2] clipped to the line, at each S.
std::vector<double> WindowMean(const std::vector<double>& S, const std::vector<double>& v, double w)
{
  const size_t n = S.size();
  std::vector<double> I(n, 0.0); // integral from 0 to S[i]
  for (size_t i = 1; i < n; ++i)
  {
    I[i] = I[i - 1] + 0.5 * (v[i - 1] + v[i]) * (S[i] - S[i - 1]);
  }
  auto integral = [&](double s) {
    const size_t j = std::min<size_t>(
      n - 2, std::max<ptrdiff_t>(0, std::upper_bound(S.begin(), S.end(), s) - S.begin() - 1));
    const double len = S[j + 1] - S[j], f = std::clamp((s - S[j]) / len, 0.0, 1.0);
    const double vs = v[j] + f * (v[j + 1] - v[j]);
    return I[j] + 0.5 * (v[j] + vs) * f * len;
  };
  std::vector<double> out(n);
  for (size_t i = 0; i < n; ++i)
  {
    const double a = std::max(S.front(), S[i] - w / 2), b = std::min(S.back(), S[i] + w / 2);
    out[i] = b > a ? (integral(b) - integral(a)) / (b - a) : v[i];
  }
  return out;
}

void CheckOptions(const SharedTrackOptions& o)
{
  if (!std::isfinite(o.Spacing) || o.Spacing < 0 || o.Spacing > 1000)
  {
    throw std::runtime_error(
      "SharedTrackSpacing: " + std::to_string(o.Spacing) + " m is not in [0, 1000]");
  }
  if (!std::isfinite(o.Tolerance) || o.Tolerance < 0.01 || o.Tolerance > 100)
  {
    throw std::runtime_error(
      "SharedTrackTolerance: " + std::to_string(o.Tolerance) + " m is not in [0.01, 100]");
  }
}
}

void OffsetLine::At(double s, double p[3]) const
{
  const size_t n = this->S.size();
  const auto up = std::upper_bound(this->S.begin(), this->S.end(), s) - this->S.begin();
  const size_t j = std::min(n - 2, static_cast<size_t>(std::max<std::ptrdiff_t>(0, up - 1)));
  const double f = (s - this->S[j]) / (this->S[j + 1] - this->S[j]);
  for (int c = 0; c < 3; ++c)
  {
    p[c] = this->Points[j][c] + f * (this->Points[j + 1][c] - this->Points[j][c]);
  }
}

std::vector<int> RouteRanks(const std::vector<int>& sortOrders, const std::vector<std::string>& ids)
{
  std::vector<size_t> order(ids.size());
  std::iota(order.begin(), order.end(), 0);
  auto key = [&](size_t i) {
    return std::make_pair(sortOrders[i] < 0 ? std::numeric_limits<long long>::max()
                                            : static_cast<long long>(sortOrders[i]),
      std::cref(ids[i]));
  };
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return key(a) < key(b); });
  std::vector<int> rank(ids.size(), 0);
  for (size_t k = 1; k < order.size(); ++k)
  {
    rank[order[k]] = rank[order[k - 1]] + (key(order[k - 1]) < key(order[k]) ? 1 : 0);
  }
  return rank;
}

std::vector<OffsetLine> OffsetSharedTrack(
  const std::vector<SharedTrackLine>& lines, const SharedTrackOptions& options)
{
  CheckOptions(options);
  // The step keeps the resampled points within MaxSamples (the network's length / MaxSamples).
  double length = 0;
  for (const auto& line : lines)
  {
    for (size_t i = 0; i + 1 < line.Points.size(); ++i)
    {
      const auto &a = line.Points[i], &b = line.Points[i + 1];
      length += std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
    }
  }
  const double step = std::max(
    { options.Spacing / 2.0, options.Tolerance, length / static_cast<double>(MaxSamples) });
  std::vector<Sampled> sampled;
  for (size_t l = 0; l < lines.size(); ++l)
  {
    try
    {
      sampled.push_back(Resample(lines[l], options.Spacing > 0 ? step : 1e300));
    }
    catch (const std::runtime_error& e)
    {
      const std::string name =
        lines[l].Name.empty() ? "line " + std::to_string(l) : lines[l].Name;
      throw std::runtime_error(name + " " + e.what());
    }
  }
  const SegmentGrid grid(sampled, std::max(step, 10.0 * options.Tolerance), options.Tolerance);
  std::vector<OffsetLine> out(sampled.size());
  for (size_t l = 0; l < sampled.size(); ++l)
  {
    const Sampled& line = sampled[l];
    std::vector<double> raw(line.P.size(), 0.0);
    for (size_t i = 0; options.Spacing > 0 && i < raw.size(); ++i)
    {
      raw[i] = RawOffset(sampled, grid, l, i, options);
    }
    const auto v = options.Spacing > 0 ? WindowMean(line.S, raw, RampFactor * options.Spacing) : raw;
    out[l].S = line.S;
    out[l].Points = line.P;
    for (size_t i = 0; i < v.size(); ++i)
    {
      out[l].Points[i][0] -= v[i] * line.T[i][1];
      out[l].Points[i][1] += v[i] * line.T[i][0];
      out[l].Offset = std::max(out[l].Offset, std::abs(v[i]));
    }
  }
  return out;
}

std::vector<OffsetLine> OffsetNetwork(vtkPolyData* network, const SharedTrackOptions& options)
{
  auto* ids = vtkStringArray::SafeDownCast(network->GetCellData()->GetAbstractArray("RouteId"));
  vtkDataArray* order = network->GetCellData()->GetArray("RouteSortOrder");
  const vtkIdType n = network->GetNumberOfCells();
  std::vector<int> orders(n, -1);
  std::vector<std::string> keys(n);
  std::vector<SharedTrackLine> lines(n);
  vtkNew<vtkIdList> pts;
  for (vtkIdType c = 0; c < n; ++c)
  {
    orders[c] = order ? static_cast<int>(order->GetTuple1(c)) : -1;
    keys[c] = ids ? ids->GetValue(c) : std::to_string(c);
    network->GetCellPoints(c, pts);
    for (vtkIdType k = 0; k < pts->GetNumberOfIds(); ++k)
    {
      Point p;
      network->GetPoint(pts->GetId(k), p.data());
      lines[c].Points.push_back(p);
    }
  }
  if (!ids)
  {
    std::iota(orders.begin(), orders.end(), 0);
  }
  const std::vector<int> ranks = RouteRanks(orders, keys);
  for (vtkIdType c = 0; c < n; ++c)
  {
    lines[c].Rank = ranks[c];
    lines[c].Name = "cell " + std::to_string(c) + (ids ? " (route '" + keys[c] + "')" : "");
  }
  return OffsetSharedTrack(lines, options);
}
}
}
