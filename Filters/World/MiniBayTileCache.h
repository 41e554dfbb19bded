// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayTileCache.h
 * @brief Tiles built on worker threads and kept under a memory budget, least
 * recently used dropped first.
 *
 * Get() never waits: it returns a built tile, or null after queueing the
 * tile for the workers (nearest-first by the priority the caller gives).
 * Wait() blocks until the tiles it names are built (still frames: `minibay
 * render` and test images). EndFrame() closes a frame: tiles asked for in
 * it are the most recently used and are never dropped by it; others are
 * dropped, oldest use first, while the cache holds more than the budget;
 * queued requests no frame asked for since are cancelled.
 *
 * A builder that throws or returns null gives an empty tile carrying a
 * warning (the first line of the exception's message), so a broken tile is
 * reported once and the rest of the world is drawn; it is not rebuilt.
 * The builder runs on the workers and must be thread-safe.
 *
 * Design (as cesium-native's and Mapbox GL's tile caches):
 * - One mutex guards the table of tiles and the queue; the workers wait on a
 *   condition variable for work, Wait() on another for built tiles. The
 *   builder runs outside the lock, so the caller's thread never waits for a
 *   build in Get(), IsReady() or EndFrame().
 * - The queue is ordered by (priority, order of request): lower first, ties
 *   first asked first. Get() of a queued tile moves it to its new priority.
 *   Wait() queues its tiles ahead of every Get() (priority -infinity).
 * - Frames are numbered. Get() stamps a built tile with the current frame,
 *   Wait() stamps the tiles it waited for; a tile finished by a worker
 *   carries the last frame that asked for it. EndFrame() first cancels the
 *   queued requests whose last asking frame is older (a tile being built is
 *   finished and kept), records the peak bytes, then drops built tiles in
 *   order of stamp (oldest first, ties by key) while the bytes exceed the
 *   budget, never those stamped in the frame it closes, and moves on to the
 *   next frame. After EndFrame() the cache holds at most the budget plus the
 *   tiles asked for in that frame (plus tiles workers finish afterwards).
 * - Tiles being waited for are pinned: neither cancelled nor dropped until
 *   their Wait() returns, so Wait() ends even when their bytes exceed the
 *   budget and when several threads wait at once.
 * - Bytes: TileContent::Bytes when the builder sets it, else the layers'
 *   GetActualMemorySize() (KiB) * 1024, at least sizeof(TileContent) so
 *   that the budget bounds the number of empty tiles too. Broken tiles
 *   hold 0 bytes and are never dropped (never rebuilt).
 * - Warnings read "tile Z/X/Y: message", once per tile, whether the builder
 *   failed or returned a tile with a Warning of its own.
 * - The destructor empties the queue, lets the workers finish the tiles
 *   they are building and joins them. Do not call Wait() from the builder.
 */
#ifndef MiniBayTileCache_h
#define MiniBayTileCache_h

#include "MiniBayTileKey.h"
#include "MiniBayWorldModule.h" // For export macro

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace minibay
{
/// What one tile draws: one polydata per layer of the world (null where it has none).
struct TileContent
{
  std::vector<vtkSmartPointer<vtkPolyData>> Layers;
  double GeometricError = 0.0;         ///< meters, as the builder measured it
  double ZRange[2] = { 0.0, 0.0 };     ///< lowest and highest point, scene frame
  std::string Warning;                 ///< non-empty when part of the tile could not be built
  std::size_t Bytes = 0;               ///< memory held; the cache measures it when 0
};

class MINIBAYWORLD_EXPORT TileCache
{
public:
  using Builder = std::function<std::shared_ptr<TileContent>(const TileKey&)>;

  /// `threads` workers (at least 1) running `builder`.
  TileCache(Builder builder, int threads);
  /// Cancels what is queued and joins the workers (a tile being built is finished first).
  ~TileCache();
  TileCache(const TileCache&) = delete;
  TileCache& operator=(const TileCache&) = delete;

  /// Memory budget in bytes (default 512 MiB). Tiles of the current frame may exceed it.
  void SetBudget(std::size_t bytes);
  std::size_t GetBudget() const;

  /// The tile if built (marked used in this frame), else null; queues it unless queued (NaN priority: last). Lower priority builds first.
  std::shared_ptr<const TileContent> Get(const TileKey& key, double priority);
  /// Whether the tile is built (does not queue it or mark it used).
  bool IsReady(const TileKey& key) const;
  /// Queue every key not built yet, and block until all of them are built.
  void Wait(const std::vector<TileKey>& keys);
  /// Close a frame (see the file's description).
  void EndFrame();
  /// Tiles built since the last call (a viewer re-renders when this is true).
  bool TakeNewTiles();

  ///@{
  /// Counters, for statistics and tests.
  std::size_t GetBytes() const;
  std::size_t GetNumberOfTiles() const;
  std::size_t GetNumberOfQueued() const;
  std::size_t GetNumberOfBuilt() const;   ///< since construction
  std::size_t GetNumberOfDropped() const; ///< since construction (budget evictions)
  std::size_t GetNumberOfCancelled() const; ///< since construction (queued requests no frame asked for again)
  std::size_t GetPeakBytes() const;       ///< largest GetBytes() seen at an EndFrame, before it drops tiles
  ///@}
  /// Warnings of broken tiles not taken yet, one line each.
  std::vector<std::string> TakeWarnings();

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};
}

#endif
