// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayTileSelection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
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

/// The node tree of ChooseDrawn: the selected tiles and all their ancestors up to zoom 0.
class DrawTree
{
public:
  DrawTree(const std::vector<TileKey>& selected, const std::function<bool(const TileKey&)>& isReady)
    : IsReady(isReady)
  {
    for (std::size_t i = 0; i < selected.size(); ++i)
    {
      this->Insert(selected[i], i);
    }
  }

  /// What to draw for the subtree of `key`, appended to `drawn`.
  void Draw(const TileKey& key, std::vector<TileKey>& drawn)
  {
    if (this->Complete(key))
    {
      // Every selected tile below is ready: draw them (or this tile when it is a selected leaf).
      this->DrawComplete(key, drawn);
    }
    else if (this->Ready(key))
    {
      drawn.push_back(key); // stands in for the whole subtree
    }
    else
    {
      for (const TileKey& child : this->Children[key])
      {
        this->Draw(child, drawn);
      }
    }
  }

  /// The index of the first selected tile within `key` (the order of the result).
  std::size_t Rank(const TileKey& key) const { return this->FirstIndex.at(key); }

private:
  void Insert(const TileKey& key, std::size_t index)
  {
    if (!key.IsValid())
    {
      return;
    }
    TileKey node = key;
    while (true)
    {
      auto found = this->FirstIndex.find(node);
      const bool isNew = found == this->FirstIndex.end();
      if (isNew)
      {
        this->FirstIndex.emplace(node, index);
        this->Children.emplace(node, std::vector<TileKey>());
      }
      if (!isNew || node.Z == 0)
      {
        return;
      }
      const TileKey parent = node.Parent();
      this->Children[parent].push_back(node);
      node = parent;
    }
  }

  bool Ready(const TileKey& key)
  {
    auto found = this->ReadyMemo.find(key);
    if (found != this->ReadyMemo.end())
    {
      return found->second;
    }
    const bool ready = this->IsReady(key);
    this->ReadyMemo.emplace(key, ready);
    return ready;
  }

  /// A leaf (a selected tile) is complete when ready; a node when all its children are.
  bool Complete(const TileKey& key)
  {
    auto found = this->CompleteMemo.find(key);
    if (found != this->CompleteMemo.end())
    {
      return found->second;
    }
    const std::vector<TileKey>& children = this->Children[key];
    bool complete = true;
    if (children.empty())
    {
      complete = this->Ready(key);
    }
    else
    {
      for (const TileKey& child : children)
      {
        complete = this->Complete(child) && complete;
      }
    }
    this->CompleteMemo.emplace(key, complete);
    return complete;
  }

  void DrawComplete(const TileKey& key, std::vector<TileKey>& drawn)
  {
    const std::vector<TileKey>& children = this->Children[key];
    if (children.empty())
    {
      drawn.push_back(key);
    }
    for (const TileKey& child : children)
    {
      this->DrawComplete(child, drawn);
    }
  }

  const std::function<bool(const TileKey&)>& IsReady;
  std::unordered_map<TileKey, std::size_t, TileKeyHash> FirstIndex;
  std::unordered_map<TileKey, std::vector<TileKey>, TileKeyHash> Children;
  std::unordered_map<TileKey, bool, TileKeyHash> ReadyMemo;
  std::unordered_map<TileKey, bool, TileKeyHash> CompleteMemo;
};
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
  if (selected.empty() || !isReady)
  {
    return drawn;
  }
  DrawTree tree(selected, isReady);
  const TileKey world{ 0, 0, 0 };
  bool any = false;
  for (const TileKey& key : selected)
  {
    any = any || key.IsValid();
  }
  if (!any)
  {
    return drawn;
  }
  tree.Draw(world, drawn);
  std::stable_sort(drawn.begin(), drawn.end(),
    [&tree](const TileKey& a, const TileKey& b) { return tree.Rank(a) < tree.Rank(b); });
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
