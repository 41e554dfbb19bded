// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayTileSelection.h
 * @brief Which tiles of the world's quadtree a view needs, by screen-space
 * error, and which of them can be drawn now. Plain C++, no VTK.
 *
 * A tile's geometric error is the largest distance, in meters, between what
 * it draws and the full-detail world (TileErrorModel). Seen from distance d
 * (the eye to the nearest point of the tile's box) in a perspective view of
 * vertical angle fov and height H pixels, that error covers
 *
 *     sse = error * H / (2 d tan(fov / 2))   pixels
 *
 * (a parallel view: error * H / (2 * ParallelScale)). SelectTiles starts at
 * the root tiles, drops tiles outside the view frustum, and refines a tile
 * into its four children while its sse exceeds MaxScreenError and it is not
 * a leaf. The result depends only on the view, never on what is loaded, so
 * a still frame is the same on every run.
 *
 * Refinement goes largest sse first (a priority queue; a child's box lies
 * inside its parent's, so with errors that shrink with depth a child errs
 * less on screen than its parent), so when the maxTiles cap stops it the
 * tiles left coarse are the ones that erred least. Ties break on the tile code: the result is
 * deterministic. The result is sorted by distance, nearest first.
 *
 * ChooseDrawn then replaces what is not ready: a selected tile that is not
 * built yet is stood in for by its nearest built ancestor, and such an
 * ancestor is drawn instead of all its selected descendants (a subtree is
 * drawn at its selected level only when every selected tile in it is
 * ready), so nothing is drawn twice (no tile together with one of its
 * descendants) and no hole opens while children load. Where a tile has no
 * built ancestor only the ready selected tiles are drawn.
 *
 * Cost: SelectTiles calls Bounds once per tile met (the selected tiles,
 * their ancestors and their culled siblings), GeometricError once per tile
 * in the frustum, CanRefine once per tile whose sse exceeds the maximum; ChooseDrawn asks isReady at
 * most once per key (selected tiles and ancestors).
 */
#ifndef MiniBayTileSelection_h
#define MiniBayTileSelection_h

#include "MiniBayTileKey.h"
#include "MiniBayWorldModule.h" // For export macro

#include <functional>
#include <vector>

namespace minibay
{
/// The view a selection is made for, in the scene frame (meters, z up).
struct TileView
{
  double Eye[3] = { 0, 0, 0 };
  /// The frustum's six planes a x + b y + c z + d >= 0 inside (vtkCamera::GetFrustumPlanes order).
  double Planes[24] = {};
  double ViewAngle = 30.0;    ///< vertical, degrees (perspective)
  bool Parallel = false;
  double ParallelScale = 1.0; ///< half the view's height, meters (parallel)
  int Height = 720;           ///< the viewport's height in pixels
};

/// Where tiles are and how much they err: the world's side of the selection.
struct TileErrorModel
{
  /// The tiles the quadtree starts from (they cover the world's box).
  std::vector<TileKey> Roots;
  /// A tile's box in the scene frame: xmin, xmax, ymin, ymax, zmin, zmax.
  std::function<void(const TileKey&, double bounds[6])> Bounds;
  /// A tile's geometric error, meters (>= 0).
  std::function<double(const TileKey&)> GeometricError;
  /// Whether a tile has children worth drawing (false: a leaf).
  std::function<bool(const TileKey&)> CanRefine;
};

/// Screen-space error of `error` meters at distance `distance` (meters) in `view`; infinite at distance 0 (perspective), 0 for no error.
MINIBAYWORLD_EXPORT double ScreenSpaceError(const TileView& view, double error, double distance);

/// Distance from the eye to the nearest point of a box (0 inside it).
MINIBAYWORLD_EXPORT double DistanceToBox(const double eye[3], const double bounds[6]);

/**
 * Whether a box is at least partly inside the frustum: false only when all 8
 * corners are outside one plane (conservative: may keep a box just outside,
 * near the frustum's edges).
 */
MINIBAYWORLD_EXPORT bool BoxInFrustum(const double planes[24], const double bounds[6]);

/**
 * The tiles the view needs (each at most maxScreenError pixels off, unless a
 * leaf), nearest first; no tile of the result lies inside another. At most
 * maxTiles tiles: refinement, largest error first, stops at the first tile
 * whose visible children would exceed the cap (the rest stay as they are).
 * Throws std::invalid_argument naming what is wrong when maxScreenError is
 * not positive, a root key is invalid or a model function is missing.
 */
MINIBAYWORLD_EXPORT std::vector<TileKey> SelectTiles(const TileView& view,
  const TileErrorModel& model, double maxScreenError, std::size_t maxTiles = 4096);

/**
 * What to draw for `selected` when only the tiles for which isReady is true
 * are built (see the file's description). Every key returned is ready; no
 * key returned lies inside another.
 */
MINIBAYWORLD_EXPORT std::vector<TileKey> ChooseDrawn(const std::vector<TileKey>& selected,
  const std::function<bool(const TileKey&)>& isReady);

/**
 * `selected` and every ancestor of its tiles up to zoom rootZoom, each once,
 * coarsest first, within a zoom in the order of `selected` (what to load so
 * a stand-in exists).
 */
MINIBAYWORLD_EXPORT std::vector<TileKey> WithAncestors(const std::vector<TileKey>& selected, int rootZoom);
}

#endif
