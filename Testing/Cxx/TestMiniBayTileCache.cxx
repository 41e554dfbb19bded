// SPDX-License-Identifier: BSD-3-Clause
// MiniBayTileCache: tiles built on worker threads under a memory budget. A
// synthetic builder whose tiles hold a fixed number of bytes, with latches
// that hold chosen tiles back, checks: Get returns null until a tile is
// built, then the tile; the parent is drawn (ChooseDrawn) every frame until
// its latched children are built, then the children; lower priority builds
// first; requests no frame asks for again are cancelled, a tile being built
// is finished; the least recently used tiles are dropped first and never
// those of the current frame; across a long flight over a large world the
// cache stays within the budget plus the current frame's tiles; a throwing
// builder gives one warning and an empty tile, never rebuilt; Wait() from
// several threads with a budget smaller than the tiles; destruction with
// queued work.
#include "MiniBayTestUtilities.h"

#include <MiniBayTileCache.h>
#include <MiniBayTileSelection.h>

#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

namespace
{
using minibay::TileKey;
using Keys = std::vector<TileKey>;
constexpr std::size_t TileBytes = 1000;

/// A builder that records what it builds and holds latched keys until opened.
class Latches
{
public:
  minibay::TileCache::Builder Builder()
  {
    return [this](const TileKey& key) { return this->Build(key); };
  }
  void Close(const TileKey& key)
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    this->Closed.insert(key);
  }
  void Open(const TileKey& key)
  {
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      this->Closed.erase(key);
    }
    this->Changed.notify_all();
  }
  void OpenAll()
  {
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      this->Closed.clear();
    }
    this->Changed.notify_all();
  }
  /// Block until `key`'s build has started.
  void AwaitStart(const TileKey& key)
  {
    std::unique_lock<std::mutex> lock(this->Mutex);
    this->Changed.wait(lock, [&] { return this->Started.count(key) > 0; });
  }
  int Builds(const TileKey& key)
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    return this->Started.count(key) ? this->Started[key] : 0;
  }
  Keys Order()
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    return this->BuildOrder;
  }
  std::size_t Finished()
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    return this->Done;
  }

  std::function<void(const TileKey&)> Hook; ///< runs in the builder (throws for broken tiles)

private:
  std::shared_ptr<minibay::TileContent> Build(const TileKey& key)
  {
    {
      std::unique_lock<std::mutex> lock(this->Mutex);
      this->Started[key] += 1;
      this->BuildOrder.push_back(key);
      this->Changed.notify_all();
      this->Changed.wait(lock, [&] { return this->Closed.count(key) == 0; });
    }
    if (this->Hook)
    {
      this->Hook(key);
    }
    auto content = std::make_shared<minibay::TileContent>();
    content->Bytes = TileBytes;
    content->GeometricError = key.Z;
    std::lock_guard<std::mutex> lock(this->Mutex);
    this->Done += 1;
    return content;
  }

  std::mutex Mutex;
  std::condition_variable Changed;
  std::set<TileKey> Closed;
  std::map<TileKey, int> Started;
  Keys BuildOrder;
  std::size_t Done = 0;
};

/// Get returns null, then the tile; Bytes measured from the layers when the builder leaves 0.
int CheckGet()
{
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(100000);
  auto builder = [&](const TileKey&) {
    auto content = std::make_shared<minibay::TileContent>();
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(points);
    content->Layers = { poly, nullptr };
    return content;
  };
  vtkNew<vtkPolyData> same;
  same->SetPoints(points);
  const std::size_t layerBytes = static_cast<std::size_t>(same->GetActualMemorySize()) * 1024;
  minibay::TileCache cache(builder, 2);
  const TileKey key{ 14, 2620, 6331 };
  MINIBAY_CHECK(cache.Get(key, 0.0) == nullptr);
  cache.Wait({ key });
  MINIBAY_CHECK(cache.IsReady(key) && cache.TakeNewTiles() && !cache.TakeNewTiles());
  const auto tile = cache.Get(key, 0.0);
  MINIBAY_CHECK(tile && tile->Layers.size() == 2 && tile->Layers[0] && !tile->Layers[1]);
  std::cout << "a tile of 100,000 points: " << tile->Bytes << " bytes\n";
  MINIBAY_CHECK(tile->Bytes == layerBytes && cache.GetBytes() == layerBytes);
  MINIBAY_CHECK(cache.GetNumberOfTiles() == 1 && cache.GetNumberOfBuilt() == 1);
  MINIBAY_CHECK(cache.GetBudget() == std::size_t(512) << 20);
  return EXIT_SUCCESS;
}

/// One frame of a viewer: ask for the selection and its ancestors, draw ChooseDrawn's choice.
Keys Frame(minibay::TileCache& cache, const Keys& selected, int rootZoom)
{
  double priority = 0.0;
  for (const TileKey& key : minibay::WithAncestors(selected, rootZoom))
  {
    cache.Get(key, priority++);
  }
  const Keys drawn =
    minibay::ChooseDrawn(selected, [&](const TileKey& k) { return cache.IsReady(k); });
  cache.EndFrame();
  return drawn;
}

/// The parent is drawn until its latched children are built, then the children.
int CheckParentUntilChildren()
{
  Latches latches;
  minibay::TileCache cache(latches.Builder(), 2);
  const TileKey parent{ 13, 1310, 3166 };
  const Keys children = { parent.Child(0), parent.Child(1), parent.Child(2), parent.Child(3) };
  latches.Close(parent);
  for (const TileKey& child : children)
  {
    latches.Close(child);
  }
  MINIBAY_CHECK(Frame(cache, children, parent.Z).empty()); // nothing built yet
  latches.Open(parent);
  cache.Wait({ parent });
  for (int frame = 0; frame < 10; ++frame)
  {
    MINIBAY_CHECK(Frame(cache, children, parent.Z) == Keys{ parent });
  }
  latches.OpenAll();
  cache.Wait(children);
  Keys drawn = Frame(cache, children, parent.Z);
  Keys sorted = children;
  std::sort(drawn.begin(), drawn.end());
  std::sort(sorted.begin(), sorted.end());
  MINIBAY_CHECK(drawn == sorted);
  for (const TileKey& child : children)
  {
    MINIBAY_CHECK(latches.Builds(child) == 1);
  }
  return EXIT_SUCCESS;
}

/// Lower priority first, a repeated Get moves a request; requests not asked again are cancelled.
int CheckQueue()
{
  Latches latches;
  const TileKey blocker{ 14, 0, 0 }, a{ 14, 1, 0 }, b{ 14, 2, 0 }, c{ 14, 3, 0 }, d{ 14, 4, 0 };
  latches.Close(blocker);
  minibay::TileCache cache(latches.Builder(), 1);
  cache.Get(blocker, 0.0);
  latches.AwaitStart(blocker);
  cache.Get(a, 5.0);
  cache.Get(b, 1.0);
  cache.Get(c, 3.0);
  cache.Get(d, 4.0);
  cache.Get(a, 0.5); // asked again, nearer
  MINIBAY_CHECK(cache.GetNumberOfQueued() == 4);
  cache.EndFrame(); // all asked for in this frame: kept
  MINIBAY_CHECK(cache.GetNumberOfQueued() == 4 && cache.GetNumberOfCancelled() == 0);
  cache.Get(a, 0.5);
  cache.Get(b, 1.0);
  cache.Get(c, 3.0);
  cache.EndFrame(); // d not asked again: cancelled; the blocker, being built, is kept
  MINIBAY_CHECK(cache.GetNumberOfQueued() == 3 && cache.GetNumberOfCancelled() == 1);
  latches.OpenAll();
  cache.Wait({ blocker, a, b, c });
  MINIBAY_CHECK(latches.Order() == (Keys{ blocker, a, b, c }));
  MINIBAY_CHECK(latches.Builds(d) == 0 && !cache.IsReady(d));
  return EXIT_SUCCESS;
}

/// Least recently used first, never the current frame's; Wait works under a tiny budget.
int CheckEviction()
{
  Latches latches;
  minibay::TileCache cache(latches.Builder(), 2);
  const TileKey a{ 14, 10, 0 }, b{ 14, 11, 0 }, c{ 14, 12, 0 }, d{ 14, 13, 0 };
  for (const Keys& frame : { Keys{ a, b }, Keys{ c }, Keys{ d } })
  {
    cache.Wait(frame);
    for (const TileKey& key : frame)
    {
      MINIBAY_CHECK(cache.Get(key, 0.0) != nullptr);
    }
    cache.EndFrame();
  }
  MINIBAY_CHECK(cache.Get(a, 0.0) != nullptr);
  cache.SetBudget(2 * TileBytes);
  cache.EndFrame(); // b (frame 1), then c (frame 2) go; a was used now, d in frame 3
  MINIBAY_CHECK(cache.IsReady(a) && !cache.IsReady(b) && !cache.IsReady(c) && cache.IsReady(d));
  MINIBAY_CHECK(cache.GetNumberOfDropped() == 2 && cache.GetBytes() == 2 * TileBytes);
  MINIBAY_CHECK(cache.GetPeakBytes() == 4 * TileBytes);
  // The current frame's tiles may exceed the budget, until the next frame.
  cache.SetBudget(TileBytes / 2);
  Keys many;
  for (int i = 0; i < 20; ++i)
  {
    many.push_back(TileKey{ 15, 100 + i, 7 });
  }
  cache.Wait(many);
  MINIBAY_CHECK(std::all_of(many.begin(), many.end(), [&](const TileKey& k) { return cache.IsReady(k); }));
  cache.EndFrame();
  MINIBAY_CHECK(std::all_of(many.begin(), many.end(), [&](const TileKey& k) { return cache.IsReady(k); }));
  cache.EndFrame();
  MINIBAY_CHECK(cache.GetBytes() <= TileBytes / 2 && cache.GetNumberOfTiles() == 0);
  return EXIT_SUCCESS;
}

/// A flight over a 512 x 512 tile world: bytes stay within the budget plus this frame's tiles.
int CheckFlight()
{
  Latches latches;
  minibay::TileCache cache(latches.Builder(), 2);
  const std::size_t budget = 60 * TileBytes;
  cache.SetBudget(budget);
  std::size_t worstBound = 0;
  for (int frame = 0; frame < 300; ++frame)
  {
    // A 8 x 5 window sliding east and south, one column every other frame.
    const int x0 = frame / 2, y0 = frame / 3;
    Keys keys;
    for (int i = 0; i < 8; ++i)
    {
      for (int j = 0; j < 5; ++j)
      {
        keys.push_back(TileKey{ 9, (x0 + i) % 512, (y0 + j) % 512 });
      }
    }
    if (frame % 4 == 0)
    {
      cache.Wait(keys);
    }
    for (std::size_t k = 0; k < keys.size(); ++k)
    {
      cache.Get(keys[k], static_cast<double>(k));
    }
    const std::size_t builtBefore = cache.GetNumberOfBuilt();
    cache.EndFrame();
    const std::size_t bytes = cache.GetBytes();
    // Tiles finished after EndFrame (counted since builtBefore) may land before GetBytes.
    const std::size_t landed = cache.GetNumberOfBuilt() - builtBefore;
    const std::size_t bound = budget + (keys.size() + landed) * TileBytes;
    worstBound = std::max(worstBound, bound);
    if (bytes > bound)
    {
      std::cerr << "frame " << frame << ": " << bytes << " bytes over " << bound << "\n";
      return EXIT_FAILURE;
    }
  }
  std::cout << "flight: " << cache.GetNumberOfBuilt() << " built, " << cache.GetNumberOfDropped()
            << " dropped, " << cache.GetNumberOfCancelled() << " cancelled, peak "
            << cache.GetPeakBytes() << " bytes for a budget of " << budget << "\n";
  MINIBAY_CHECK(cache.GetPeakBytes() > budget && cache.GetPeakBytes() <= worstBound);
  MINIBAY_CHECK(cache.GetNumberOfDropped() > 0);
  return EXIT_SUCCESS;
}

/// A throwing or empty-handed builder: one warning, an empty tile, never rebuilt.
int CheckBrokenTiles()
{
  Latches latches;
  const TileKey broken{ 12, 5, 5 }, empty{ 12, 6, 5 }, fine{ 12, 7, 5 };
  latches.Hook = [&](const TileKey& key) {
    if (key == broken)
    {
      throw std::runtime_error("12/5/5.pbf: truncated vector tile\nat byte 1234");
    }
  };
  auto builder = latches.Builder();
  minibay::TileCache cache(
    [&](const TileKey& key) { return key == empty ? nullptr : builder(key); }, 2);
  cache.SetBudget(0);
  for (int frame = 0; frame < 5; ++frame)
  {
    cache.Wait({ broken, empty, fine });
    const auto tile = cache.Get(broken, 0.0);
    MINIBAY_CHECK(tile && tile->Layers.empty() && tile->Warning == "12/5/5.pbf: truncated vector tile");
    const auto none = cache.Get(empty, 0.0);
    MINIBAY_CHECK(none && none->Layers.empty() && !none->Warning.empty());
    cache.EndFrame();
    cache.EndFrame(); // a frame without them: fine goes (budget 0), the broken stay
  }
  const std::vector<std::string> warnings = cache.TakeWarnings();
  for (const std::string& w : warnings)
  {
    std::cout << "warning: " << w << "\n";
  }
  MINIBAY_CHECK(warnings.size() == 2 && cache.TakeWarnings().empty());
  MINIBAY_CHECK(warnings[0].find("truncated vector tile") != std::string::npos ||
    warnings[1].find("truncated vector tile") != std::string::npos);
  for (const std::string& w : warnings)
  {
    MINIBAY_CHECK(w.find('\n') == std::string::npos && w.find("at byte") == std::string::npos);
  }
  MINIBAY_CHECK(latches.Builds(broken) == 1 && latches.Builds(fine) == 5);
  return EXIT_SUCCESS;
}

/// Wait from several threads at once, overlapping keys.
int CheckConcurrentWaits()
{
  Latches latches;
  minibay::TileCache cache(latches.Builder(), 3);
  cache.SetBudget(TileBytes);
  std::vector<std::thread> waiters;
  for (int t = 0; t < 4; ++t)
  {
    waiters.emplace_back([&cache, t] {
      Keys keys;
      for (int i = 0; i < 30; ++i)
      {
        keys.push_back(TileKey{ 16, 1000 + t * 10 + i, 2000 });
      }
      cache.Wait(keys);
    });
  }
  for (std::thread& w : waiters)
  {
    w.join();
  }
  for (int i = 0; i < 60; ++i)
  {
    MINIBAY_CHECK(cache.IsReady(TileKey{ 16, 1000 + i, 2000 }));
    MINIBAY_CHECK(latches.Builds(TileKey{ 16, 1000 + i, 2000 }) == 1);
  }
  MINIBAY_CHECK(cache.GetNumberOfBuilt() == 60);
  return EXIT_SUCCESS;
}

/// Destruction with a tile being built and many queued: the queue is dropped, the build finished.
int CheckDestruction()
{
  Latches latches;
  const TileKey first{ 14, 0, 0 };
  latches.Close(first);
  std::thread opener;
  {
    minibay::TileCache cache(latches.Builder(), 1);
    cache.Get(first, 0.0);
    for (int i = 1; i < 200; ++i)
    {
      cache.Get(TileKey{ 14, i, 0 }, i);
    }
    latches.AwaitStart(first);
    opener = std::thread([&latches] {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      latches.OpenAll();
    });
  } // the destructor waits for the first tile
  opener.join();
  const std::size_t started = latches.Order().size();
  std::cout << "destroyed with 199 queued: " << started << " built\n";
  MINIBAY_CHECK(started < 100 && latches.Finished() == started);
  return EXIT_SUCCESS;
}
}

int TestMiniBayTileCache(int, char*[])
{
  MINIBAY_CHECK(CheckGet() == EXIT_SUCCESS);
  MINIBAY_CHECK(CheckParentUntilChildren() == EXIT_SUCCESS);
  MINIBAY_CHECK(CheckQueue() == EXIT_SUCCESS);
  MINIBAY_CHECK(CheckEviction() == EXIT_SUCCESS);
  MINIBAY_CHECK(CheckFlight() == EXIT_SUCCESS);
  MINIBAY_CHECK(CheckBrokenTiles() == EXIT_SUCCESS);
  MINIBAY_CHECK(CheckConcurrentWaits() == EXIT_SUCCESS);
  MINIBAY_CHECK(CheckDestruction() == EXIT_SUCCESS);
  return EXIT_SUCCESS;
}
