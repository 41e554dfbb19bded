// SPDX-License-Identifier: BSD-3-Clause
// The whole-Bay world's per-frame bookkeeping, on a synthetic Bay (the box
// -123.0..-121.5 E, 37.2..38.2 N, roots at z9, leaves at z16, errors as
// MiniBayWorldLayout's: width / 64 above z14, width / 256 from z14), at
// 1280x720 and 2 pixels, from three views (the whole Bay from 25 km up, the
// city from 3 km, street level looking at the horizon). Compare in one run:
// - Select/<view>: SelectTiles (largest error first, capped) against the
//   peer, a plain recursive refinement without cap or priority (the same
//   tiles when the cap is not reached), interleaved; counters: both means
//   and their ratio, tiles selected, deepest zoom;
// - ChooseDrawn/<view>: ChooseDrawn with every other tile not ready, against
//   SelectTiles of the same view (ratio: what the stand-ins add to a frame);
// - CacheFrame/<view>: a frame of TileCache::Get on every selected tile and
//   its ancestors (all built) + EndFrame, against the same lookups in a
//   plain std::unordered_map (ratio: what the lock and the stamps cost).
// Run: build/bin/BenchmarkMiniBayTileSelection
#include <MiniBayMercator.h>
#include <MiniBayTileCache.h>
#include <MiniBayTileSelection.h>

#include <vtkCamera.h>
#include <vtkNew.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <string>
#include <unordered_map>

namespace
{
namespace mercator = minibay::mercator;
using minibay::TileKey;

constexpr double Box[4] = { -123.0, 37.2, -121.5, 38.2 };
constexpr double OriginLng = -122.4375;
constexpr double OriginLat = 37.75;
constexpr int RootZoom = 9;
constexpr int LeafZoom = 16;
constexpr int Width = 1280;
constexpr int Height = 720;
constexpr double MaxError = 2.0;

double Seconds(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

minibay::TileErrorModel Bay()
{
  minibay::TileErrorModel model;
  const double scale = 1.0 / mercator::MeterInMercatorUnits(OriginLat);
  const double x0 = mercator::XFromLng(OriginLng), y0 = mercator::YFromLat(OriginLat);
  const int n = 1 << RootZoom;
  for (int x = int(mercator::XFromLng(Box[0]) * n); x <= int(mercator::XFromLng(Box[2]) * n); ++x)
  {
    for (int y = int(mercator::YFromLat(Box[3]) * n); y <= int(mercator::YFromLat(Box[1]) * n); ++y)
    {
      model.Roots.push_back(TileKey{ RootZoom, x, y });
    }
  }
  model.Bounds = [=](const TileKey& key, double b[6]) {
    double m[4];
    key.MercatorBounds(m);
    b[0] = (m[0] - x0) * scale;
    b[1] = (m[2] - x0) * scale;
    b[2] = (y0 - m[3]) * scale;
    b[3] = (y0 - m[1]) * scale;
    b[4] = -5.0;
    b[5] = 800.0;
  };
  model.GeometricError = [](const TileKey& key) {
    const double width = mercator::EarthCircumference * std::cos(OriginLat * mercator::Pi / 180.0) /
      std::ldexp(1.0, key.Z);
    return key.Z < 14 ? width / 64.0 : width / 256.0;
  };
  model.CanRefine = [](const TileKey& key) { return key.Z < LeafZoom; };
  return model;
}

minibay::TileView View(int which)
{
  static const double eyes[3][6] = {
    { 0, -60000, 25000, 0, 10000, 0 },     // the whole Bay
    { 2000, -6000, 3000, -1000, 3000, 0 }, // the city
    { 0, 0, 300, 0, 5000, 120 },           // street level, the horizon in view
  };
  vtkNew<vtkCamera> camera;
  camera->SetPosition(eyes[which][0], eyes[which][1], eyes[which][2]);
  camera->SetFocalPoint(eyes[which][3], eyes[which][4], eyes[which][5]);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(30.0);
  camera->SetClippingRange(10.0, 400000.0);
  minibay::TileView view;
  camera->GetPosition(view.Eye);
  camera->GetFrustumPlanes(double(Width) / Height, view.Planes);
  view.ViewAngle = 30.0;
  view.Height = Height;
  return view;
}

const char* ViewName(int which)
{
  static const char* names[3] = { "bay", "city", "street" };
  return names[which];
}

/// The peer: refine recursively while the error shows, no cap, no priority.
void Refine(const minibay::TileView& view, const minibay::TileErrorModel& model, const TileKey& key,
  std::vector<std::pair<double, TileKey>>& out)
{
  double b[6];
  model.Bounds(key, b);
  if (!minibay::BoxInFrustum(view.Planes, b))
  {
    return;
  }
  const double d = minibay::DistanceToBox(view.Eye, b);
  if (minibay::ScreenSpaceError(view, model.GeometricError(key), d) > MaxError && model.CanRefine(key))
  {
    for (int i = 0; i < 4; ++i)
    {
      Refine(view, model, key.Child(i), out);
    }
    return;
  }
  out.emplace_back(d, key);
}

std::vector<TileKey> PeerSelect(const minibay::TileView& view, const minibay::TileErrorModel& model)
{
  std::vector<std::pair<double, TileKey>> found;
  for (const TileKey& root : model.Roots)
  {
    Refine(view, model, root, found);
  }
  std::sort(found.begin(), found.end());
  std::vector<TileKey> keys;
  for (const auto& f : found)
  {
    keys.push_back(f.second);
  }
  return keys;
}

void BM_Select(benchmark::State& state, int which)
{
  const minibay::TileErrorModel model = Bay();
  const minibay::TileView view = View(which);
  const std::vector<TileKey> tiles = minibay::SelectTiles(view, model, MaxError);
  const std::vector<TileKey> peerTiles = PeerSelect(view, model);
  if (std::set<TileKey>(tiles.begin(), tiles.end()) != std::set<TileKey>(peerTiles.begin(), peerTiles.end()))
  {
    state.SkipWithError("the selection differs from the peer's (the cap was reached?)");
    return;
  }
  double ours = 0.0, peer = 0.0;
  for (auto _ : state)
  {
    auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(PeerSelect(view, model));
    peer += Seconds(t0);
    t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(minibay::SelectTiles(view, model, MaxError));
    const double t = Seconds(t0);
    ours += t;
    state.SetIterationTime(t);
  }
  const double n = static_cast<double>(state.iterations());
  int deepest = 0;
  for (const TileKey& key : tiles)
  {
    deepest = std::max(deepest, key.Z);
  }
  state.counters["select_us"] = 1e6 * ours / n;
  state.counters["peer_us"] = 1e6 * peer / n;
  state.counters["ratio"] = ours / peer;
  state.counters["tiles"] = static_cast<double>(tiles.size());
  state.counters["deepest_z"] = deepest;
}

void BM_ChooseDrawn(benchmark::State& state, int which)
{
  const minibay::TileErrorModel model = Bay();
  const minibay::TileView view = View(which);
  const std::vector<TileKey> tiles = minibay::SelectTiles(view, model, MaxError);
  std::unordered_map<TileKey, bool, minibay::TileKeyHash> ready;
  for (const TileKey& key : minibay::WithAncestors(tiles, RootZoom))
  {
    ready[key] = key.Z < 12 || (key.X + key.Y) % 2 == 0;
  }
  const auto isReady = [&](const TileKey& k) {
    auto it = ready.find(k);
    return it != ready.end() && it->second;
  };
  double choose = 0.0, select = 0.0;
  std::size_t drawn = 0;
  for (auto _ : state)
  {
    auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(minibay::SelectTiles(view, model, MaxError));
    select += Seconds(t0);
    t0 = std::chrono::steady_clock::now();
    drawn = minibay::ChooseDrawn(tiles, isReady).size();
    const double t = Seconds(t0);
    choose += t;
    state.SetIterationTime(t);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["choose_us"] = 1e6 * choose / n;
  state.counters["select_us"] = 1e6 * select / n;
  state.counters["ratio"] = choose / select;
  state.counters["drawn"] = static_cast<double>(drawn);
}

void BM_CacheFrame(benchmark::State& state, int which)
{
  const minibay::TileErrorModel model = Bay();
  const minibay::TileView view = View(which);
  const std::vector<TileKey> asked =
    minibay::WithAncestors(minibay::SelectTiles(view, model, MaxError), RootZoom);
  auto content = std::make_shared<minibay::TileContent>();
  content->Bytes = 1 << 20;
  minibay::TileCache cache([content](const TileKey&) { return content; }, 2);
  cache.SetBudget(std::size_t(1) << 40);
  cache.Wait(asked);
  std::unordered_map<TileKey, std::shared_ptr<const minibay::TileContent>, minibay::TileKeyHash> plain;
  for (const TileKey& key : asked)
  {
    plain[key] = content;
  }
  double ours = 0.0, peer = 0.0;
  for (auto _ : state)
  {
    auto t0 = std::chrono::steady_clock::now();
    for (const TileKey& key : asked)
    {
      benchmark::DoNotOptimize(plain.find(key)->second);
    }
    peer += Seconds(t0);
    t0 = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < asked.size(); ++i)
    {
      benchmark::DoNotOptimize(cache.Get(asked[i], static_cast<double>(i)));
    }
    cache.EndFrame();
    const double t = Seconds(t0);
    ours += t;
    state.SetIterationTime(t);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["cache_us"] = 1e6 * ours / n;
  state.counters["map_us"] = 1e6 * peer / n;
  state.counters["ratio"] = ours / peer;
  state.counters["tiles"] = static_cast<double>(asked.size());
}

int Register()
{
  for (int which = 0; which < 3; ++which)
  {
    const std::string name = ViewName(which);
    benchmark::RegisterBenchmark(("Select/" + name).c_str(), BM_Select, which)
      ->UseManualTime()
      ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("ChooseDrawn/" + name).c_str(), BM_ChooseDrawn, which)
      ->UseManualTime()
      ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("CacheFrame/" + name).c_str(), BM_CacheFrame, which)
      ->UseManualTime()
      ->Unit(benchmark::kMicrosecond);
  }
  return 0;
}
const int Registered = Register();
}

BENCHMARK_MAIN();
