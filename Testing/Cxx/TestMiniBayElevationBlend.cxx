// SPDX-License-Identifier: BSD-3-Clause
// The USGS quads (30 m) blend into SRTM (90 m) across the quads' southern
// edge without a step. Three north-south profiles cross the edge (lat
// 37.625) over land with samples 10 m apart. Between two neighbouring
// samples the blended height h = w a + (1 - w) b (a the quads, b SRTM, w the
// quads' weight) changes by at most
//   max(|da|, |db|) + |dw| |a - b|,
// and the weight, a smoothstep of the distance to the edge over the 1 km
// feather, changes by at most 1.5 x 1.1 x 10 m / 1000 m per step (1.5 the
// smoothstep's steepest slope, 1.1 the chamfer distance's worst stretch).
// Each step must stay within that bound (+1 cm): a step at the edge (a
// weight cut, or a hole) breaks it by the sources' raw difference there.
// Also the four SRTM tiles meet without a step (lon -122 and lat 38).
#include "MiniBayTestUtilities.h"

#include "MiniBayElevationModel.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
constexpr double MetersPerDegree = 3.14159265358979323846 * 6371008.8 / 180.0;

struct Profile
{
  double LargestJump = 0.0, LargestExcess = -1e9, RawStep = 0.0;
  int Samples = 0;
};

/// Samples along a meridian from lat0 to lat1 every 10 m.
Profile Walk(const minibay::ElevationModel& blend, const minibay::ElevationModel& quads,
  const minibay::ElevationModel& srtm, double lon, double lat0, double lat1, bool verbose)
{
  Profile p;
  const double dlat = 10.0 / MetersPerDegree;
  const double dwMax = 1.5 * 1.1 * 10.0 / 1000.0; // the 1 km feather
  double prev = 0.0, prevA = 0.0, prevB = 0.0;
  bool prevHasA = false;
  for (double lat = lat0; lat <= lat1; lat += dlat, ++p.Samples)
  {
    double h = 0.0, a = 0.0, b = 0.0;
    const bool hasA = quads.Height(lon, lat, a);
    srtm.Height(lon, lat, b);
    blend.Height(lon, lat, h);
    if (hasA)
    {
      p.RawStep = a - b; // the last sample inside the quads (the walk goes north into them)
      if (!prevHasA && verbose)
      {
        std::cout << "  quads start at lat " << lat << ": raw step quads - SRTM " << a - b
                  << " m\n";
      }
    }
    if (p.Samples > 0)
    {
      const double jump = std::abs(h - prev);
      double bound = std::abs(b - prevB);
      if (hasA && prevHasA)
      {
        bound = std::max(bound, std::abs(a - prevA)) +
          dwMax * std::max(std::abs(a - b), std::abs(prevA - prevB));
      }
      else if (hasA || prevHasA)
      {
        // Entering the quads: their weight is about zero here.
        bound += dwMax * std::abs(hasA ? a - b : prevA - prevB) + 1e-4 * std::abs(a - b);
      }
      p.LargestJump = std::max(p.LargestJump, jump);
      p.LargestExcess = std::max(p.LargestExcess, jump - bound);
    }
    prev = h;
    prevA = a;
    prevB = b;
    prevHasA = hasA;
  }
  return p;
}
}

int TestMiniBayElevationBlend(int argc, char* argv[])
{
  const std::string north = minibay_test::Dem(argc, argv, "sf_north.dem");
  const std::string south = minibay_test::Dem(argc, argv, "sf_south.dem");
  const std::string srtmFile = minibay_test::Env("MINIBAY_SRTM_DIR") + "/N37W123.hgt";
  if (north.empty() || south.empty() || !minibay_test::FileExists(srtmFile))
  {
    std::cerr << "DEMs or " << srtmFile << " not found (MINIBAY_DEM_DIR, MINIBAY_SRTM_DIR); skipping\n";
    return minibay_test::Skip;
  }
  minibay::ElevationModel blend, quads, srtm, hard;
  for (auto* m : { &blend, &hard })
  {
    m->AddFile(srtmFile);
    m->AddFile(north);
    m->AddFile(south);
  }
  hard.SetFeatherWidth(0.0);
  quads.AddFile(north);
  quads.AddFile(south);
  srtm.AddFile(srtmFile);
  MINIBAY_CHECK_NEAR(blend.GetFeatherWidth(), 1000.0, 0.0);

  int failures = 0;
  double hardExcess = 0.0;
  for (double lon : { -122.47, -122.44, -122.41 })
  {
    std::cout << "profile at lon " << lon << ":\n";
    const Profile p = Walk(blend, quads, srtm, lon, 37.605, 37.650, true);
    const Profile h = Walk(hard, quads, srtm, lon, 37.605, 37.650, false);
    hardExcess = std::max(hardExcess, h.LargestExcess);
    std::cout << "  " << p.Samples << " samples 10 m apart: largest jump blended " << p.LargestJump
              << " m (excess over the bound " << p.LargestExcess << " m), without the feather "
              << h.LargestJump << " m\n";
    if (p.LargestExcess > 0.01)
    {
      std::cerr << "  a step at the quads' edge\n";
      ++failures;
    }
  }

  // The check sees a step: without the feather, the same profiles break the bound.
  std::cout << "without the feather the largest excess over the bound is " << hardExcess << " m\n";
  MINIBAY_CHECK(hardExcess > 1.0);

  // The SRTM tiles share their edge posts: no step where four of them meet.
  const std::string dir = minibay_test::Env("MINIBAY_SRTM_DIR") + "/";
  minibay::ElevationModel bay;
  for (const char* tile : { "N37W123.hgt", "N37W122.hgt", "N38W123.hgt", "N38W122.hgt" })
  {
    if (!minibay_test::FileExists(dir + tile))
    {
      std::cerr << dir + tile << " not found; the SRTM seams are not checked\n";
      return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
    }
    bay.AddFile(dir + tile);
  }
  double seam = 0.0;
  const double e = 1e-7; // degrees: about a centimetre on either side
  for (int k = 0; k <= 100; ++k)
  {
    const double t = k / 100.0;
    double a, b;
    MINIBAY_CHECK(bay.Height(-122.0 - e, 37.0 + t * 2.0, a) && bay.Height(-122.0 + e, 37.0 + t * 2.0, b));
    seam = std::max(seam, std::abs(a - b));
    MINIBAY_CHECK(bay.Height(-123.0 + t * 2.0, 38.0 - e, a) && bay.Height(-123.0 + t * 2.0, 38.0 + e, b));
    seam = std::max(seam, std::abs(a - b));
  }
  std::cout << "SRTM tile seams: largest step " << seam << " m\n";
  MINIBAY_CHECK(seam <= 0.01);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
