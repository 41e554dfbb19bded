// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayDEMMosaic.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

namespace minibay
{
bool DEMDatum(int code, geodesy::Datum& datum)
{
  switch (code)
  {
    case 0:
    case 1:
      datum = geodesy::Datum::NAD27;
      return true;
    case 3:
      datum = geodesy::Datum::WGS84;
      return true;
    case 4:
      datum = geodesy::Datum::NAD83;
      return true;
    default:
      return false; // WGS72 has no shift here
  }
}

namespace
{
/// All DEMs share the first's UTM zone, datum and post spacing.
bool SameGrid(const std::vector<const USGSDEM*>& dems, geodesy::Datum& datum, std::string& error)
{
  std::ostringstream msg;
  const USGSDEM& ref = *dems[0];
  datum = geodesy::Datum::NAD27;
  DEMDatum(ref.HorizontalDatum, datum);
  for (const USGSDEM* d : dems)
  {
    geodesy::Datum own;
    if (!DEMDatum(d->HorizontalDatum, own))
    {
      msg << d->FileName << ": Record A horizontal datum " << d->DatumName()
          << " is not supported (NAD27, WGS84, NAD83 are).";
      error = msg.str();
      return false;
    }
    if (d->Zone != ref.Zone || own != datum ||
      std::abs(d->Resolution[0] - ref.Resolution[0]) > 1e-6 ||
      std::abs(d->Resolution[1] - ref.Resolution[1]) > 1e-6)
    {
      msg << d->FileName << ": zone " << d->Zone << ", datum " << d->DatumName() << ", spacing "
          << d->Resolution[0] << " m differ from " << ref.FileName << " (zone " << ref.Zone << ", "
          << ref.DatumName() << ", " << ref.Resolution[0] << " m): cannot mosaic them.";
      error = msg.str();
      return false;
    }
  }
  return true;
}

/// The grid indices the profiles' posts span (each first post on the grid).
bool PostExtent(const std::vector<const USGSDEM*>& dems, double dx, double dy, long long& imin,
  long long& imax, long long& jmin, long long& jmax, std::string& error)
{
  imin = std::numeric_limits<long long>::max();
  imax = std::numeric_limits<long long>::min();
  jmin = imin;
  jmax = imax;
  for (const USGSDEM* d : dems)
  {
    for (const auto& p : d->Profiles)
    {
      const double fi = p.X / dx, fj = p.Y / dy;
      if (std::abs(fi - std::round(fi)) > 1e-3 || std::abs(fj - std::round(fj)) > 1e-3)
      {
        std::ostringstream msg;
        msg << d->FileName << ": Record B profile " << p.Column << " first post (" << p.X << ", "
            << p.Y << ") is not on the " << dx << " m post grid: cannot mosaic.";
        error = msg.str();
        return false;
      }
      const long long i = std::llround(fi), j = std::llround(fj);
      imin = std::min(imin, i);
      imax = std::max(imax, i);
      jmin = std::min(jmin, j);
      jmax = std::max(jmax, j + static_cast<long long>(p.Elevations.size()) - 1);
    }
  }
  return true;
}

/**
 * The mosaic's size, bounded by the posts actually present: quads are nearly
 * rectangles in UTM, so their bounding grid holds little more than their
 * posts. Profiles scattered far apart (a corrupt file) would otherwise ask
 * for gigabytes of empty grid. The arithmetic is overflow-checked, although
 * the parser's coordinate ranges keep indices below 1e9.
 */
bool MosaicSize(const std::vector<const USGSDEM*>& dems, long long imin, long long imax,
  long long jmin, long long jmax, long long& nx, long long& ny, std::string& error)
{
  long long posts = 0;
  for (const USGSDEM* d : dems)
  {
    for (const auto& p : d->Profiles)
    {
      posts += static_cast<long long>(p.Elevations.size());
    }
  }
  long long cells = 0;
  nx = ny = 0;
  if (__builtin_sub_overflow(imax, imin, &nx) || __builtin_add_overflow(nx, 1LL, &nx) ||
    __builtin_sub_overflow(jmax, jmin, &ny) || __builtin_add_overflow(ny, 1LL, &ny) ||
    __builtin_mul_overflow(nx, ny, &cells) || nx < 1 || ny < 1 ||
    cells > MosaicPostsPerPost * std::max(posts, 1024LL) || cells > MaxMosaicPosts)
  {
    std::ostringstream msg;
    msg << dems[0]->FileName << (dems.size() > 1 ? " (and the other DEMs)" : "")
        << ": Record B profile positions span a mosaic of " << nx << " x " << ny
        << " posts for the " << posts << " posts present (at most " << MosaicPostsPerPost
        << " times as many, and " << MaxMosaicPosts
        << "): profiles scattered far apart (corrupt first-post coordinates?).";
    error = msg.str();
    return false;
  }
  return true;
}

/// Every profile's posts into the grid: the first valid copy of a post
/// wins, a second is counted (SharedPosts, SharedPostMaxDifference).
void PlaceProfiles(const std::vector<const USGSDEM*>& dems, DEMMosaic& mosaic)
{
  const double dx = mosaic.Spacing[0], dy = mosaic.Spacing[1];
  std::vector<float>& z = mosaic.Elevation;
  std::vector<unsigned char>& state = mosaic.State;
  for (const USGSDEM* d : dems)
  {
    for (const auto& p : d->Profiles)
    {
      const long long i = std::llround(p.X / dx) - mosaic.IMin;
      const long long j0 = std::llround(p.Y / dy) - mosaic.JMin;
      for (size_t k = 0; k < p.Elevations.size(); ++k)
      {
        const size_t idx = mosaic.Index(i, j0 + static_cast<long long>(k));
        const double e = p.Elevations[k];
        if (state[idx] == DEMMosaic::VALID_POST)
        {
          ++mosaic.SharedPosts;
          if (!std::isnan(e))
          {
            mosaic.SharedPostMaxDifference =
              std::max(mosaic.SharedPostMaxDifference, std::abs(e - z[idx]));
          }
          continue;
        }
        if (std::isnan(e))
        {
          if (state[idx] == DEMMosaic::NO_POST)
          {
            state[idx] = DEMMosaic::VOID_POST;
          }
          continue;
        }
        state[idx] = DEMMosaic::VALID_POST;
        z[idx] = static_cast<float>(e);
      }
    }
  }
}
}

bool BuildDEMMosaic(const std::vector<const USGSDEM*>& dems, DEMMosaic& mosaic, std::string& error)
{
  mosaic = DEMMosaic();
  if (dems.empty())
  {
    error = "FileNames: no DEM file given.";
    return false;
  }
  // All files must share one post grid.
  geodesy::Datum datum;
  long long imin, imax, jmin, jmax, nx, ny;
  const USGSDEM& ref = *dems[0];
  const double dx = ref.Resolution[0], dy = ref.Resolution[1];
  if (!SameGrid(dems, datum, error) || !PostExtent(dems, dx, dy, imin, imax, jmin, jmax, error) ||
    !MosaicSize(dems, imin, imax, jmin, jmax, nx, ny, error))
  {
    return false;
  }
  mosaic.Zone = ref.Zone;
  mosaic.Datum = datum;
  mosaic.Spacing[0] = dx;
  mosaic.Spacing[1] = dy;
  mosaic.IMin = imin;
  mosaic.JMin = jmin;
  mosaic.NX = nx;
  mosaic.NY = ny;
  mosaic.Elevation.assign(static_cast<size_t>(nx * ny), 0.0f);
  mosaic.State.assign(static_cast<size_t>(nx * ny), DEMMosaic::NO_POST);
  PlaceProfiles(dems, mosaic);
  return true;
}

void FillSeamGaps(DEMMosaic& mosaic)
{
  // Where two quads meet, a post can fall between the last post of one
  // file's profile and the first of the other's: a gap of one or two posts
  // inside a column is filled like a void, so the mosaic has no crack.
  std::vector<unsigned char>& state = mosaic.State;
  for (long long i = 0; i < mosaic.NX; ++i)
  {
    long long lastValid = -1;
    for (long long j = 0; j < mosaic.NY; ++j)
    {
      if (state[mosaic.Index(i, j)] == DEMMosaic::NO_POST)
      {
        continue;
      }
      if (lastValid >= 0 && j - lastValid > 1 && j - lastValid <= 3)
      {
        for (long long g = lastValid + 1; g < j; ++g)
        {
          state[mosaic.Index(i, g)] = DEMMosaic::VOID_POST;
          ++mosaic.SeamGapPosts;
        }
      }
      lastValid = j;
    }
  }
}

void FillVoids(DEMMosaic& mosaic, int maxPasses)
{
  const long long nx = mosaic.NX, ny = mosaic.NY;
  std::vector<float>& z = mosaic.Elevation;
  std::vector<unsigned char>& state = mosaic.State;
  for (int pass = 0; pass < maxPasses; ++pass)
  {
    std::vector<std::pair<size_t, float>> fills;
    for (long long j = 0; j < ny; ++j)
    {
      for (long long i = 0; i < nx; ++i)
      {
        if (state[mosaic.Index(i, j)] != DEMMosaic::VOID_POST)
        {
          continue;
        }
        double sum = 0.0;
        int count = 0;
        for (int dj = -1; dj <= 1; ++dj)
        {
          for (int di = -1; di <= 1; ++di)
          {
            const long long a = i + di, b = j + dj;
            if (a >= 0 && a < nx && b >= 0 && b < ny &&
              state[mosaic.Index(a, b)] == DEMMosaic::VALID_POST)
            {
              sum += z[mosaic.Index(a, b)];
              ++count;
            }
          }
        }
        if (count >= 3)
        {
          fills.emplace_back(mosaic.Index(i, j), static_cast<float>(sum / count));
        }
      }
    }
    if (fills.empty())
    {
      break;
    }
    for (const auto& f : fills)
    {
      state[f.first] = DEMMosaic::VALID_POST;
      z[f.first] = f.second;
      ++mosaic.FilledVoidPosts;
    }
  }
}

bool ReadDEMMosaic(
  const std::vector<std::string>& fileNames, DEMMosaic& mosaic, std::string& error)
{
  std::vector<USGSDEM> parsed(fileNames.size());
  std::vector<const USGSDEM*> dems;
  for (size_t i = 0; i < fileNames.size(); ++i)
  {
    if (!ReadUSGSDEM(fileNames[i], parsed[i], error))
    {
      return false;
    }
    dems.push_back(&parsed[i]);
  }
  if (!BuildDEMMosaic(dems, mosaic, error))
  {
    return false;
  }
  FillSeamGaps(mosaic);
  FillVoids(mosaic);
  return true;
}
}
