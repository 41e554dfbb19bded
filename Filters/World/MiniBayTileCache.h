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

  /// The tile if built (marked used in this frame), else null; queues it unless queued. Lower priority builds first.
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
  std::size_t GetPeakBytes() const;       ///< largest GetBytes() seen at an EndFrame
  ///@}
  /// Warnings of broken tiles not taken yet, one line each.
  std::vector<std::string> TakeWarnings();

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};
}

#endif
