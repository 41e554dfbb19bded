// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayTileCache.h"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <limits>
#include <mutex>
#include <set>
#include <thread>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

namespace minibay
{
namespace
{
constexpr int MaxThreads = 256;

std::string FirstLine(const std::string& text)
{
  const std::string line = text.substr(0, text.find_first_of("\r\n"));
  return line.empty() ? std::string("unknown error") : line;
}

std::string KeyName(const TileKey& key)
{
  return std::to_string(key.Z) + "/" + std::to_string(key.X) + "/" + std::to_string(key.Y);
}

/// Run the builder; a throw or a null result gives an empty tile with the warning.
std::shared_ptr<TileContent> BuildTile(const TileCache::Builder& builder, const TileKey& key)
{
  std::shared_ptr<TileContent> content;
  std::string failure;
  try
  {
    content = builder(key);
    if (!content)
    {
      failure = "the tile builder returned no tile";
    }
  }
  catch (const std::exception& e)
  {
    failure = FirstLine(e.what());
  }
  catch (...)
  {
    failure = "unknown error";
  }
  if (!failure.empty())
  {
    content = std::make_shared<TileContent>();
    content->Warning = failure;
    return content;
  }
  if (!content->Warning.empty())
  {
    content->Warning = FirstLine(content->Warning);
  }
  if (content->Bytes == 0)
  {
    for (const auto& layer : content->Layers)
    {
      content->Bytes += layer ? static_cast<std::size_t>(layer->GetActualMemorySize()) * 1024 : 0;
    }
    // Empty tiles count their own size, so that the budget bounds their number too.
    content->Bytes = std::max(content->Bytes, sizeof(TileContent));
  }
  return content;
}

enum class State
{
  Queued,
  Building,
  Built
};

/// The queue's order: lower priority first, then first asked first.
using QueueItem = std::tuple<double, std::uint64_t, TileKey>;

struct Entry
{
  State Status = State::Queued;
  std::shared_ptr<const TileContent> Content;
  QueueItem Item;               ///< its place in the queue while queued
  bool InQueue = false;         ///< whether Item is in the queue
  std::size_t RequestFrame = 0; ///< the last frame that asked for it
  std::size_t Stamp = 0;        ///< the last frame that used it (built tiles)
  int Pins = 0;                 ///< Wait() calls holding it
  bool Failed = false;          ///< built with a failure: kept, never rebuilt
};
}

struct TileCache::Internals
{
  Builder Build;
  mutable std::mutex Mutex;
  std::condition_variable WorkReady;
  std::condition_variable TileBuilt;
  std::vector<std::thread> Workers;
  bool Stop = false;

  std::unordered_map<TileKey, Entry, TileKeyHash> Entries;
  std::set<QueueItem> Queue;
  std::uint64_t Sequence = 0;
  std::size_t Frame = 1;
  std::size_t Budget = std::size_t(512) << 20;
  std::size_t Bytes = 0;
  std::size_t Tiles = 0;
  std::size_t Built = 0;
  std::size_t Dropped = 0;
  std::size_t Cancelled = 0;
  std::size_t Peak = 0;
  bool NewTiles = false;
  std::vector<std::string> Warnings;
  std::unordered_set<TileKey, TileKeyHash> Warned;

  ~Internals()
  {
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      this->Stop = true;
      this->Queue.clear();
    }
    this->WorkReady.notify_all();
    this->TileBuilt.notify_all();
    for (std::thread& worker : this->Workers)
    {
      worker.join();
    }
  }

  /// Queue `entry` (under the lock) at `priority`, or move it there when queued already.
  void Enqueue(const TileKey& key, Entry& entry, double priority)
  {
    if (std::isnan(priority))
    {
      priority = std::numeric_limits<double>::infinity();
    }
    if (entry.Status != State::Queued || (entry.InQueue && std::get<0>(entry.Item) == priority))
    {
      return;
    }
    if (entry.InQueue)
    {
      this->Queue.erase(entry.Item);
    }
    entry.InQueue = true;
    entry.Item = QueueItem(priority, this->Sequence++, key);
    this->Queue.insert(entry.Item);
    this->WorkReady.notify_one();
  }

  /// The entry of `key`, queued at `priority` when the cache had none.
  Entry& Request(const TileKey& key, double priority)
  {
    auto found = this->Entries.find(key);
    if (found == this->Entries.end())
    {
      found = this->Entries.emplace(key, Entry()).first;
    }
    Entry& entry = found->second;
    entry.RequestFrame = this->Frame;
    this->Enqueue(key, entry, priority);
    return entry;
  }

  void Finish(const TileKey& key, std::shared_ptr<TileContent> content)
  {
    Entry& entry = this->Entries.at(key);
    entry.Status = State::Built;
    entry.Failed = content->Layers.empty() && !content->Warning.empty();
    entry.Stamp = entry.RequestFrame;
    this->Bytes += content->Bytes;
    this->Tiles += 1;
    this->Built += 1;
    this->NewTiles = true;
    if (!content->Warning.empty() && this->Warned.insert(key).second)
    {
      this->Warnings.push_back("tile " + KeyName(key) + ": " + content->Warning);
    }
    entry.Content = std::move(content);
  }

  void Work()
  {
    std::unique_lock<std::mutex> lock(this->Mutex);
    while (true)
    {
      this->WorkReady.wait(lock, [this] { return this->Stop || !this->Queue.empty(); });
      if (this->Stop)
      {
        return;
      }
      const TileKey key = std::get<2>(*this->Queue.begin());
      this->Queue.erase(this->Queue.begin());
      Entry& entry = this->Entries.at(key);
      entry.Status = State::Building;
      entry.InQueue = false;
      lock.unlock();
      std::shared_ptr<TileContent> content = BuildTile(this->Build, key);
      lock.lock();
      this->Finish(key, std::move(content));
      this->TileBuilt.notify_all();
    }
  }

  /// Cancel the queued requests no frame asked for since the last EndFrame.
  void Cancel()
  {
    for (auto it = this->Entries.begin(); it != this->Entries.end();)
    {
      const Entry& entry = it->second;
      if (entry.Status == State::Queued && entry.RequestFrame < this->Frame && entry.Pins == 0)
      {
        this->Queue.erase(entry.Item);
        this->Cancelled += 1;
        it = this->Entries.erase(it);
      }
      else
      {
        ++it;
      }
    }
  }

  /// Drop built tiles, least recently used first, while over the budget; their contents go to `dropped`.
  void Evict(std::vector<std::shared_ptr<const TileContent>>& dropped)
  {
    if (this->Bytes <= this->Budget)
    {
      return;
    }
    std::vector<std::pair<std::size_t, TileKey>> candidates;
    for (const auto& item : this->Entries)
    {
      const Entry& entry = item.second;
      if (entry.Status == State::Built && !entry.Failed && entry.Pins == 0 &&
        entry.Stamp < this->Frame)
      {
        candidates.emplace_back(entry.Stamp, item.first);
      }
    }
    std::sort(candidates.begin(), candidates.end());
    for (std::size_t i = 0; i < candidates.size() && this->Bytes > this->Budget; ++i)
    {
      auto found = this->Entries.find(candidates[i].second);
      this->Bytes -= found->second.Content->Bytes;
      this->Tiles -= 1;
      this->Dropped += 1;
      dropped.push_back(std::move(found->second.Content));
      this->Entries.erase(found);
    }
  }
};

TileCache::TileCache(Builder builder, int threads)
  : Impl(new Internals)
{
  this->Impl->Build = std::move(builder);
  if (!this->Impl->Build)
  {
    this->Impl->Build = [](const TileKey&) -> std::shared_ptr<TileContent> { return nullptr; };
  }
  const int count = std::min(std::max(threads, 1), MaxThreads);
  for (int i = 0; i < count; ++i)
  {
    Internals* impl = this->Impl.get();
    this->Impl->Workers.emplace_back([impl] { impl->Work(); });
  }
}

TileCache::~TileCache() = default;

void TileCache::SetBudget(std::size_t bytes)
{
  std::lock_guard<std::mutex> lock(this->Impl->Mutex);
  this->Impl->Budget = bytes;
}

std::size_t TileCache::GetBudget() const
{
  std::lock_guard<std::mutex> lock(this->Impl->Mutex);
  return this->Impl->Budget;
}

std::shared_ptr<const TileContent> TileCache::Get(const TileKey& key, double priority)
{
  std::lock_guard<std::mutex> lock(this->Impl->Mutex);
  Entry& entry = this->Impl->Request(key, priority);
  if (entry.Status != State::Built)
  {
    return nullptr;
  }
  entry.Stamp = this->Impl->Frame;
  return entry.Content;
}

bool TileCache::IsReady(const TileKey& key) const
{
  std::lock_guard<std::mutex> lock(this->Impl->Mutex);
  auto found = this->Impl->Entries.find(key);
  return found != this->Impl->Entries.end() && found->second.Status == State::Built;
}

void TileCache::Wait(const std::vector<TileKey>& keys)
{
  Internals& impl = *this->Impl;
  std::unique_lock<std::mutex> lock(impl.Mutex);
  std::vector<TileKey> unique(keys);
  std::sort(unique.begin(), unique.end());
  unique.erase(std::unique(unique.begin(), unique.end()), unique.end());
  // Pinned entries are neither cancelled nor dropped, so every wait ends.
  for (const TileKey& key : unique)
  {
    impl.Request(key, -std::numeric_limits<double>::infinity()).Pins += 1;
  }
  impl.TileBuilt.wait(lock, [&] {
    return impl.Stop || std::all_of(unique.begin(), unique.end(), [&](const TileKey& key) {
      return impl.Entries.at(key).Status == State::Built;
    });
  });
  for (const TileKey& key : unique)
  {
    Entry& entry = impl.Entries.at(key);
    entry.Pins -= 1;
    entry.Stamp = std::max(entry.Stamp, impl.Frame);
  }
}

void TileCache::EndFrame()
{
  // Dropped tiles are freed after the lock is released, so workers and Get() do not wait for it.
  std::vector<std::shared_ptr<const TileContent>> dropped;
  std::lock_guard<std::mutex> lock(this->Impl->Mutex);
  this->Impl->Cancel();
  this->Impl->Peak = std::max(this->Impl->Peak, this->Impl->Bytes);
  this->Impl->Evict(dropped);
  this->Impl->Frame += 1;
}

bool TileCache::TakeNewTiles()
{
  std::lock_guard<std::mutex> lock(this->Impl->Mutex);
  const bool any = this->Impl->NewTiles;
  this->Impl->NewTiles = false;
  return any;
}

std::size_t TileCache::GetBytes() const
{
  std::lock_guard<std::mutex> lock(this->Impl->Mutex);
  return this->Impl->Bytes;
}

std::size_t TileCache::GetNumberOfTiles() const
{
  std::lock_guard<std::mutex> lock(this->Impl->Mutex);
  return this->Impl->Tiles;
}

std::size_t TileCache::GetNumberOfQueued() const
{
  std::lock_guard<std::mutex> lock(this->Impl->Mutex);
  return this->Impl->Queue.size();
}

std::size_t TileCache::GetNumberOfBuilt() const
{
  std::lock_guard<std::mutex> lock(this->Impl->Mutex);
  return this->Impl->Built;
}

std::size_t TileCache::GetNumberOfDropped() const
{
  std::lock_guard<std::mutex> lock(this->Impl->Mutex);
  return this->Impl->Dropped;
}

std::size_t TileCache::GetNumberOfCancelled() const
{
  std::lock_guard<std::mutex> lock(this->Impl->Mutex);
  return this->Impl->Cancelled;
}

std::size_t TileCache::GetPeakBytes() const
{
  std::lock_guard<std::mutex> lock(this->Impl->Mutex);
  return this->Impl->Peak;
}

std::vector<std::string> TileCache::TakeWarnings()
{
  std::lock_guard<std::mutex> lock(this->Impl->Mutex);
  std::vector<std::string> warnings;
  warnings.swap(this->Impl->Warnings);
  return warnings;
}
}
