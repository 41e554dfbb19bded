// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayTileSelection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <unordered_set>

namespace minibay
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

std::string KeyName(const TileKey& key)
{
  return std::to_string(key.Z) + "/" + std::to_string(key.X) + "/" + std::to_string(key.Y);
}

/// One tile met during the refinement: its key, its error on screen and its distance.
struct Candidate
{
  TileKey Key;
  double Sse = 0.0;
  double Distance = 0.0;
};

/// Heap order: largest screen-space error first, then the smaller code (deterministic ties).
struct LargerErrorFirst
{
  bool operator()(const Candidate& a, const Candidate& b) const
  {
    if (a.Sse != b.Sse)
    {
      return a.Sse < b.Sse;
    }
    return b.Key < a.Key;
  }
};

/// The refinement of SelectTiles: the model's callbacks, evaluated once per tile met.
class Refinement
{
public:
  Refinement(const TileView& view, const TileErrorModel& model, double maxScreenError)
    : View(view)
    , Model(model)
    , MaxError(maxScreenError)
  {
  }

  /// Measure `key`; false when its box is outside the frustum.
  bool Evaluate(const TileKey& key, Candidate& out) const
  {
    double bounds[6];
    this->Model.Bounds(key, bounds);
    if (!BoxInFrustum(this->View.Planes, bounds))
    {
      return false;
    }
    out.Key = key;
    out.Distance = DistanceToBox(this->View.Eye, bounds);
    if (std::isnan(out.Distance))
    {
      out.Distance = std::numeric_limits<double>::infinity(); // a box with NaN: kept coarse, last
    }
    out.Sse = ScreenSpaceError(this->View, this->Model.GeometricError(key), out.Distance);
    return true;
  }

  /// Whether a measured tile must be split into its children.
  bool NeedsRefinement(const Candidate& c) const
  {
    return c.Sse > this->MaxError && c.Key.Z < TileKey::MaxZoom && this->Model.CanRefine(c.Key);
  }

private:
  const TileView& View;
  const TileErrorModel& Model;
  double MaxError;
};

void CheckModel(const TileErrorModel& model, double maxScreenError)
{
  if (!model.Bounds || !model.GeometricError || !model.CanRefine)
  {
    throw std::invalid_argument("SelectTiles: the tile error model lacks its Bounds, "
                                "GeometricError or CanRefine function");
  }
  if (!(maxScreenError > 0.0))
  {
    throw std::invalid_argument(
      "SelectTiles: maxScreenError must be a positive number of pixels");
  }
  for (const TileKey& root : model.Roots)
  {
    if (!root.IsValid())
    {
      throw std::invalid_argument("SelectTiles: root " + KeyName(root) + " is not a valid tile key");
    }
  }
}

/// isReady, asked once per key.
class ReadyMemo
{
public:
  explicit ReadyMemo(const std::function<bool(const TileKey&)>& isReady)
    : IsReady(isReady)
  {
  }
  bool operator()(const TileKey& key)
  {
    auto found = this->Memo.find(key);
    if (found == this->Memo.end())
    {
      found = this->Memo.emplace(key, this->IsReady(key)).first;
    }
    return found->second;
  }

private:
  const std::function<bool(const TileKey&)>& IsReady;
  std::unordered_map<TileKey, bool, TileKeyHash> Memo;
};

/// The tile itself when ready, else its nearest ready ancestor; false when neither exists.
bool StandIn(const TileKey& key, ReadyMemo& ready, TileKey& out)
{
  for (TileKey node = key; node.Z >= 0; node = node.Parent())
  {
    if (ready(node))
    {
      out = node;
      return true;
    }
  }
  return false;
}

/// Whether a proper ancestor of `key` is in `keys`.
bool HasAncestorIn(const TileKey& key, const std::unordered_map<TileKey, std::size_t, TileKeyHash>& keys)
{
  for (TileKey node = key; node.Z > 0;)
  {
    node = node.Parent();
    if (keys.count(node))
    {
      return true;
    }
  }
  return false;
}
}

double ScreenSpaceError(const TileView& view, double error, double distance)
{
  if (!(error > 0.0))
  {
    return 0.0;
  }
  const double pixels = error * static_cast<double>(view.Height);
  if (view.Parallel)
  {
    return view.ParallelScale > 0.0 ? pixels / (2.0 * view.ParallelScale)
                                    : std::numeric_limits<double>::infinity();
  }
  const double angle = std::min(std::max(view.ViewAngle, 1e-6), 179.0);
  const double tanHalf = std::tan(angle * Pi / 360.0);
  if (!(distance > 0.0))
  {
    return std::numeric_limits<double>::infinity();
  }
  return pixels / (2.0 * distance * tanHalf);
}

double DistanceToBox(const double eye[3], const double bounds[6])
{
  double sum = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    const double lo = bounds[2 * i];
    const double hi = bounds[2 * i + 1];
    const double d = eye[i] < lo ? lo - eye[i] : (eye[i] > hi ? eye[i] - hi : 0.0);
    sum += d * d;
  }
  return std::sqrt(sum);
}

bool BoxInFrustum(const double planes[24], const double bounds[6])
{
  // A box is outside when its 8 corners are all outside one plane; the corner
  // farthest along the plane's normal decides that for all 8 at once.
  for (int p = 0; p < 6; ++p)
  {
    const double* plane = planes + 4 * p;
    double value = plane[3];
    for (int i = 0; i < 3; ++i)
    {
      value += plane[i] * (plane[i] >= 0.0 ? bounds[2 * i + 1] : bounds[2 * i]);
    }
    if (value < 0.0)
    {
      return false;
    }
  }
  return true;
}

std::vector<TileKey> SelectTiles(
  const TileView& view, const TileErrorModel& model, double maxScreenError, std::size_t maxTiles)
{
  CheckModel(model, maxScreenError);
  const Refinement refinement(view, model, maxScreenError);
  std::priority_queue<Candidate, std::vector<Candidate>, LargerErrorFirst> open;
  std::vector<Candidate> done;
  std::unordered_set<TileKey, TileKeyHash> seen;
  auto place = [&](const Candidate& c) {
    if (refinement.NeedsRefinement(c))
    {
      open.push(c);
    }
    else
    {
      done.push_back(c);
    }
  };
  for (const TileKey& root : model.Roots)
  {
    Candidate c;
    if (seen.insert(root).second && refinement.Evaluate(root, c))
    {
      place(c);
    }
  }
  std::size_t count = open.size() + done.size();
  while (!open.empty())
  {
    const Candidate top = open.top();
    Candidate children[4];
    std::size_t visible = 0;
    for (int i = 0; i < 4; ++i)
    {
      visible += refinement.Evaluate(top.Key.Child(i), children[visible]) ? 1 : 0;
    }
    if (count - 1 + visible > maxTiles)
    {
      break; // the cap: the tiles still open stay at their level
    }
    open.pop();
    count = count - 1 + visible;
    for (std::size_t i = 0; i < visible; ++i)
    {
      place(children[i]);
    }
  }
  for (; !open.empty(); open.pop())
  {
    done.push_back(open.top());
  }
  std::sort(done.begin(), done.end(), [](const Candidate& a, const Candidate& b) {
    return a.Distance != b.Distance ? a.Distance < b.Distance : a.Key < b.Key;
  });
  std::vector<TileKey> result;
  result.reserve(std::min(done.size(), maxTiles));
  for (std::size_t i = 0; i < done.size() && i < maxTiles; ++i)
  {
    result.push_back(done[i].Key);
  }
  return result;
}

std::vector<TileKey> ChooseDrawn(
  const std::vector<TileKey>& selected, const std::function<bool(const TileKey&)>& isReady)
{
  std::vector<TileKey> drawn;
  if (!isReady)
  {
    return drawn;
  }
  // Each selected tile's stand-in (itself when ready), ranked by its first selected tile.
  ReadyMemo ready(isReady);
  std::unordered_map<TileKey, std::size_t, TileKeyHash> rank;
  for (std::size_t i = 0; i < selected.size(); ++i)
  {
    TileKey standIn;
    if (selected[i].IsValid() && StandIn(selected[i], ready, standIn))
    {
      rank.emplace(standIn, i);
    }
  }
  // A stand-in inside another is drawn by that one (which replaces all it covers).
  std::vector<std::pair<std::size_t, TileKey>> ordered;
  for (const auto& item : rank)
  {
    if (!HasAncestorIn(item.first, rank))
    {
      ordered.emplace_back(item.second, item.first);
    }
  }
  std::sort(ordered.begin(), ordered.end());
  drawn.reserve(ordered.size());
  for (const auto& item : ordered)
  {
    drawn.push_back(item.second);
  }
  return drawn;
}

std::vector<TileKey> WithAncestors(const std::vector<TileKey>& selected, int rootZoom)
{
  // Each key once, in the order its first descendant appears in `selected`
  // (nearest first), then coarsest first by a stable sort on the zoom.
  std::vector<TileKey> result;
  std::unordered_set<TileKey, TileKeyHash> seen;
  for (const TileKey& key : selected)
  {
    if (!key.IsValid())
    {
      continue;
    }
    for (TileKey node = key; seen.insert(node).second; node = node.Parent())
    {
      result.push_back(node);
      if (node.Z <= std::max(rootZoom, 0))
      {
        break;
      }
    }
  }
  std::stable_sort(
    result.begin(), result.end(), [](const TileKey& a, const TileKey& b) { return a.Z < b.Z; });
  return result;
}
}
