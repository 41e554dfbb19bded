// SPDX-License-Identifier: BSD-3-Clause
// MiniBayTileSelection: the tiles a view needs by screen-space error. A flat
// Web Mercator world whose tile (z, x, y) errs C / 2^z / 64 meters (a 64-cell
// grid per tile, C the Earth's circumference), seen by vtkCamera from several
// heights and angles. Every selected tile errs at most the maximum on screen
// or is a leaf, every parent of one erred more, nothing selected lies behind
// the camera or inside another tile, the ground seen through the viewport is
// covered, a closer view goes deeper and a smaller maximum takes more tiles.
#include "MiniBayTestUtilities.h"

#include <MiniBayTileSelection.h>

#include <vtkCamera.h>
#include <vtkNew.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <set>
#include <stdexcept>

namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr double Circumference = 2.0 * Pi * 6371008.8;
constexpr int Leaf = 22;
constexpr double Aspect = 16.0 / 9.0;

void Box(const minibay::TileKey& key, double b[6])
{
  double m[4];
  key.MercatorBounds(m);
  b[0] = (m[0] - 0.5) * Circumference;
  b[1] = (m[2] - 0.5) * Circumference;
  b[2] = (0.5 - m[3]) * Circumference;
  b[3] = (0.5 - m[1]) * Circumference;
  b[4] = 0.0;
  b[5] = 10.0;
}

double Error(const minibay::TileKey& key)
{
  return Circumference / std::ldexp(1.0, key.Z) / 64.0;
}

minibay::TileErrorModel FlatWorld()
{
  minibay::TileErrorModel model;
  model.Roots = { minibay::TileKey{ 0, 0, 0 } };
  model.Bounds = Box;
  model.GeometricError = Error;
  model.CanRefine = [](const minibay::TileKey& key) { return key.Z < Leaf; };
  return model;
}

/// A camera at `height` over (0, 0) looking north, `pitch` degrees below the horizon.
struct Shot
{
  double Height;
  double Pitch;
};

void Camera(const Shot& shot, vtkCamera* camera, minibay::TileView& view)
{
  const double p = shot.Pitch * Pi / 180.0;
  camera->SetPosition(0.0, 0.0, shot.Height);
  camera->SetFocalPoint(0.0, std::cos(p) * 1000.0, shot.Height - std::sin(p) * 1000.0);
  camera->SetViewUp(0.0, shot.Pitch > 89.0 ? 1.0 : 0.0, shot.Pitch > 89.0 ? 0.0 : 1.0);
  camera->OrthogonalizeViewUp();
  camera->SetViewAngle(30.0);
  camera->SetClippingRange(1.0, 1e8);
  camera->GetPosition(view.Eye);
  camera->GetFrustumPlanes(Aspect, view.Planes);
  view.ViewAngle = 30.0;
  view.Height = 720;
}

/// The screen-space error computed here, apart from the library.
double Sse(const minibay::TileView& view, const minibay::TileKey& key)
{
  double b[6];
  Box(key, b);
  double sum = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    const double d = std::max({ b[2 * i] - view.Eye[i], view.Eye[i] - b[2 * i + 1], 0.0 });
    sum += d * d;
  }
  return Error(key) * view.Height / (2.0 * std::sqrt(sum) * std::tan(view.ViewAngle * Pi / 360.0));
}

bool Nested(const std::vector<minibay::TileKey>& tiles)
{
  const std::set<minibay::TileKey> all(tiles.begin(), tiles.end());
  for (const minibay::TileKey& key : tiles)
  {
    for (minibay::TileKey a = key; a.Z > 0;)
    {
      a = a.Parent();
      if (all.count(a))
      {
        return true;
      }
    }
  }
  return all.size() != tiles.size();
}

/// The selected tile holding ground point (x, y), or Z = -1.
minibay::TileKey Holder(const std::set<minibay::TileKey>& all, double x, double y)
{
  const double scale = std::ldexp(1.0, Leaf);
  minibay::TileKey key{ Leaf, static_cast<int>((x / Circumference + 0.5) * scale),
    static_cast<int>((0.5 - y / Circumference) * scale) };
  for (; key.Z >= 0; key = key.Parent())
  {
    if (all.count(key))
    {
      return key;
    }
  }
  return key;
}

/// The ground (z = 5, inside every box) seen through a 9 x 9 grid of the viewport is covered.
int CheckCoverage(vtkCamera* camera, const std::vector<minibay::TileKey>& tiles)
{
  const std::set<minibay::TileKey> all(tiles.begin(), tiles.end());
  double eye[3], dir[3], up[3], right[3];
  camera->GetPosition(eye);
  camera->GetDirectionOfProjection(dir);
  camera->GetViewUp(up);
  right[0] = dir[1] * up[2] - dir[2] * up[1];
  right[1] = dir[2] * up[0] - dir[0] * up[2];
  right[2] = dir[0] * up[1] - dir[1] * up[0];
  const double t = std::tan(15.0 * Pi / 180.0);
  for (int i = 0; i < 9; ++i)
  {
    for (int j = 0; j < 9; ++j)
    {
      const double sx = (i / 4.0 - 1.0) * 0.98 * t * Aspect, sy = (j / 4.0 - 1.0) * 0.98 * t;
      double ray[3];
      for (int k = 0; k < 3; ++k)
      {
        ray[k] = dir[k] + sx * right[k] + sy * up[k];
      }
      const double along = ray[2] < 0.0 ? (5.0 - eye[2]) / ray[2] : -1.0;
      if (along <= 0.0 || along * std::sqrt(ray[0] * ray[0] + ray[1] * ray[1]) > 1e7)
      {
        continue; // sky, or beyond the far plane
      }
      if (Holder(all, eye[0] + along * ray[0], eye[1] + along * ray[1]).Z < 0)
      {
        std::cerr << "ground seen at pixel grid (" << i << ", " << j << ") is not covered\n";
        return EXIT_FAILURE;
      }
    }
  }
  return EXIT_SUCCESS;
}

/// The invariants of one view's selection at `maxError` pixels.
int CheckView(const Shot& shot, double maxError, std::vector<minibay::TileKey>& tiles)
{
  vtkNew<vtkCamera> camera;
  minibay::TileView view;
  Camera(shot, camera, view);
  const std::size_t cap = 100000;
  tiles = minibay::SelectTiles(view, FlatWorld(), maxError, cap);
  std::cout << "height " << shot.Height << " m, pitch " << shot.Pitch << ": " << tiles.size()
            << " tiles at " << maxError << " px\n";
  MINIBAY_CHECK(!tiles.empty() && tiles.size() < cap);
  MINIBAY_CHECK(!Nested(tiles));
  MINIBAY_CHECK(tiles == minibay::SelectTiles(view, FlatWorld(), maxError, cap));
  double dir[3];
  camera->GetDirectionOfProjection(dir);
  double last = 0.0;
  for (const minibay::TileKey& key : tiles)
  {
    const double sse = Sse(view, key);
    MINIBAY_CHECK(sse <= maxError || key.Z == Leaf);
    MINIBAY_CHECK(key.Z == 0 || Sse(view, key.Parent()) > maxError);
    double b[6];
    Box(key, b);
    // Some corner of the box lies in front of the eye.
    double ahead = -1e300;
    for (int c = 0; c < 8; ++c)
    {
      const double p[3] = { b[c & 1], b[2 + ((c >> 1) & 1)], b[4 + ((c >> 2) & 1)] };
      ahead = std::max(ahead,
        (p[0] - view.Eye[0]) * dir[0] + (p[1] - view.Eye[1]) * dir[1] + (p[2] - view.Eye[2]) * dir[2]);
    }
    MINIBAY_CHECK(ahead > 0.0);
    const double distance = minibay::DistanceToBox(view.Eye, b);
    MINIBAY_CHECK(distance >= last);
    last = distance;
  }
  return CheckCoverage(camera, tiles);
}

int DeepestZoom(const std::vector<minibay::TileKey>& tiles)
{
  int z = 0;
  for (const minibay::TileKey& key : tiles)
  {
    z = std::max(z, key.Z);
  }
  return z;
}

int CheckFormulas()
{
  minibay::TileView view;
  view.ViewAngle = 90.0;
  view.Height = 720;
  MINIBAY_CHECK_NEAR(minibay::ScreenSpaceError(view, 10.0, 1000.0), 3.6, 1e-12);
  MINIBAY_CHECK(std::isinf(minibay::ScreenSpaceError(view, 10.0, 0.0)));
  MINIBAY_CHECK(minibay::ScreenSpaceError(view, 0.0, 0.0) == 0.0);
  view.Parallel = true;
  view.ParallelScale = 500.0;
  MINIBAY_CHECK_NEAR(minibay::ScreenSpaceError(view, 10.0, 1e6), 7.2, 1e-12);
  const double box[6] = { 0, 1, 0, 1, 0, 1 };
  const double inside[3] = { 0.5, 0.5, 0.5 }, corner[3] = { 4, 5, 1 };
  MINIBAY_CHECK(minibay::DistanceToBox(inside, box) == 0.0);
  MINIBAY_CHECK_NEAR(minibay::DistanceToBox(corner, box), 5.0, 1e-12);
  // The unit cube against x >= 0.5 (straddles) and x >= 2 (outside).
  double planes[24] = {};
  for (int p = 0; p < 6; ++p)
  {
    planes[4 * p + 3] = 1.0; // 0 x + 1 >= 0: always inside
  }
  planes[0] = 1.0;
  planes[3] = -0.5;
  MINIBAY_CHECK(minibay::BoxInFrustum(planes, box));
  planes[3] = -2.0;
  MINIBAY_CHECK(!minibay::BoxInFrustum(planes, box));
  // Two planes whose insides do not meet (y >= x + 0.25, x >= y + 0.25),
  // each cutting the cube: kept, the test being conservative as documented.
  const double wedge[8] = { -1, 1, 0, -0.25, 1, -1, 0, -0.25 };
  std::copy(wedge, wedge + 8, planes);
  MINIBAY_CHECK(minibay::BoxInFrustum(planes, box));
  return EXIT_SUCCESS;
}

/// The cap: at most maxTiles, refined largest error first, still covering the view.
int CheckCap(const Shot& shot, double maxError, std::size_t cap)
{
  vtkNew<vtkCamera> camera;
  minibay::TileView view;
  Camera(shot, camera, view);
  const std::vector<minibay::TileKey> tiles = minibay::SelectTiles(view, FlatWorld(), maxError, cap);
  MINIBAY_CHECK(tiles.size() <= cap && !Nested(tiles));
  MINIBAY_CHECK(tiles == minibay::SelectTiles(view, FlatWorld(), maxError, cap));
  double refined = 1e300, open = -1.0;
  for (const minibay::TileKey& key : tiles)
  {
    if (Sse(view, key) > maxError && key.Z < Leaf)
    {
      open = std::max(open, Sse(view, key));
    }
    for (minibay::TileKey a = key; a.Z > 0;)
    {
      a = a.Parent();
      refined = std::min(refined, Sse(view, a));
    }
  }
  std::cout << "cap " << cap << ": " << tiles.size() << " tiles, largest error left " << open
            << " px, smallest refined " << refined << " px\n";
  MINIBAY_CHECK(open > maxError);     // the cap stopped the refinement
  MINIBAY_CHECK(open <= refined);     // and what it left coarse erred least
  return CheckCoverage(camera, tiles);
}

int CheckBadInput()
{
  minibay::TileErrorModel model = FlatWorld();
  minibay::TileView view;
  for (double bad : { 0.0, -1.0, std::nan("") })
  {
    try
    {
      minibay::SelectTiles(view, model, bad);
      std::cerr << "maxScreenError " << bad << " should be refused\n";
      return EXIT_FAILURE;
    }
    catch (const std::invalid_argument& e)
    {
      MINIBAY_CHECK(std::string(e.what()).find("maxScreenError") != std::string::npos);
    }
  }
  // A model that answers NaN (boxes from z3, errors at z2): a selection all the same.
  {
    minibay::TileErrorModel broken = FlatWorld();
    broken.Bounds = [](const minibay::TileKey& key, double b[6]) {
      Box(key, b);
      if (key.Z >= 3)
      {
        std::fill(b, b + 6, std::nan(""));
      }
    };
    broken.GeometricError = [](const minibay::TileKey& key) { return key.Z == 2 && key.X == 1 ? std::nan("") : Error(key); };
    vtkNew<vtkCamera> camera;
    Camera({ 1000.0, 90.0 }, camera, view);
    const std::vector<minibay::TileKey> tiles = minibay::SelectTiles(view, broken, 2.0);
    MINIBAY_CHECK(!tiles.empty() && !Nested(tiles));
  }
  model.Roots = { minibay::TileKey{ 2, 4, 0 } };
  try
  {
    minibay::SelectTiles(view, model, 2.0);
    return EXIT_FAILURE;
  }
  catch (const std::invalid_argument& e)
  {
    MINIBAY_CHECK(std::string(e.what()).find("2/4/0") != std::string::npos);
  }
  return EXIT_SUCCESS;
}
}

int TestMiniBayTileSelection(int, char*[])
{
  MINIBAY_CHECK(CheckFormulas() == EXIT_SUCCESS);
  MINIBAY_CHECK(CheckBadInput() == EXIT_SUCCESS);
  std::vector<minibay::TileKey> near, far, tilted, horizon, high, half;
  MINIBAY_CHECK(CheckView({ 1000.0, 90.0 }, 2.0, near) == EXIT_SUCCESS);
  MINIBAY_CHECK(CheckView({ 10000.0, 90.0 }, 2.0, far) == EXIT_SUCCESS);
  MINIBAY_CHECK(CheckView({ 300.0, 45.0 }, 2.0, tilted) == EXIT_SUCCESS);
  MINIBAY_CHECK(CheckView({ 100.0, 5.0 }, 2.0, horizon) == EXIT_SUCCESS);
  MINIBAY_CHECK(CheckView({ 3000.0, 30.0 }, 2.0, high) == EXIT_SUCCESS);
  MINIBAY_CHECK(CheckView({ 3000.0, 30.0 }, 1.0, half) == EXIT_SUCCESS);
  MINIBAY_CHECK(CheckCap({ 100.0, 5.0 }, 2.0, 60) == EXIT_SUCCESS);
  MINIBAY_CHECK(CheckCap({ 100.0, 5.0 }, 1.0, 500) == EXIT_SUCCESS);
  // Ten times closer: at least floor(log2(10)) = 3 levels deeper.
  std::cout << "deepest zoom at 1 km " << DeepestZoom(near) << ", at 10 km " << DeepestZoom(far) << "\n";
  MINIBAY_CHECK(DeepestZoom(near) >= DeepestZoom(far) + 3);
  // Half the error: more tiles.
  MINIBAY_CHECK(half.size() > high.size());
  return EXIT_SUCCESS;
}
