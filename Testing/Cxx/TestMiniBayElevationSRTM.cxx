// SPDX-License-Identifier: BSD-3-Clause
// SRTM alone (the four 3-arc-second tiles through GDAL's SRTMHGT driver):
// the heights the data's README gives for its checks. Mount Diablo 1,159 m
// at the post nearest the summit, Mount Tamalpais 783 m as the highest post
// within 6 posts of the summit, Twin Peaks 251 m at its nearest post. The
// posts are whole meters and the model returns a post's own value at the
// post, so the tolerance is 0.5 m (rounding, nothing else). The sources are
// geographic WGS84: the fast path, without PROJ.
#include "MiniBayTestUtilities.h"

#include "MiniBayElevationModel.h"

#include <cmath>

namespace
{
/// The post nearest (lon, lat) on the 3-arc-second grid.
double Post(double degrees)
{
  return std::round(degrees * 1200.0) / 1200.0;
}

/// The highest post within `posts` posts of (lon, lat).
double Highest(const minibay::ElevationModel& m, double lon, double lat, int posts)
{
  double best = -1e9;
  for (int j = -posts; j <= posts; ++j)
  {
    for (int i = -posts; i <= posts; ++i)
    {
      double h;
      if (i * i + j * j <= posts * posts &&
        m.Height(Post(lon) + i / 1200.0, Post(lat) + j / 1200.0, h))
      {
        best = std::max(best, h);
      }
    }
  }
  return best;
}
}

int TestMiniBayElevationSRTM(int, char*[])
{
  const std::string dir = minibay_test::Env("MINIBAY_SRTM_DIR");
  minibay::ElevationModel model;
  for (const char* tile : { "N37W123.hgt", "N37W122.hgt", "N38W123.hgt", "N38W122.hgt" })
  {
    const std::string path = dir + "/" + tile;
    if (!minibay_test::FileExists(path))
    {
      std::cerr << path << " not found (set MINIBAY_SRTM_DIR); skipping\n";
      return minibay_test::Skip;
    }
    model.AddFile(path);
  }
  MINIBAY_CHECK(model.GetNumberOfSources() == 4);
  double box[4];
  model.GetBox(box);
  std::cout << "box " << box[0] << " " << box[1] << " " << box[2] << " " << box[3] << ", spacing "
            << model.GetSourceSpacing(0) << " m, memory " << model.GetMemorySize() / 1e6 << " MB\n";
  MINIBAY_CHECK_NEAR(box[0], -123.0, 1e-9);
  MINIBAY_CHECK_NEAR(box[1], 37.0, 1e-9);
  MINIBAY_CHECK_NEAR(box[2], -121.0, 1e-9);
  MINIBAY_CHECK_NEAR(box[3], 39.0, 1e-9);
  // 3 arc-seconds of latitude are 92.7 m; of longitude at 38.5 N, 72.5 m.
  MINIBAY_CHECK_NEAR(model.GetSourceSpacing(0), 92.66, 0.05);

  double h = 0.0;
  // Mount Diablo, 37.8817 N 121.9142 W.
  MINIBAY_CHECK(model.Height(Post(-121.9142), Post(37.8817), h));
  std::cout << "Mount Diablo " << h << " m (README: 1159 m)\n";
  MINIBAY_CHECK_NEAR(h, 1159.0, 0.5);
  // Mount Tamalpais (East Peak), 37.9236 N 122.5961 W.
  h = Highest(model, -122.5961, 37.9236, 6);
  std::cout << "Mount Tamalpais " << h << " m (README: 783 m)\n";
  MINIBAY_CHECK_NEAR(h, 783.0, 0.5);
  // Twin Peaks, 37.7544 N 122.4477 W.
  MINIBAY_CHECK(model.Height(Post(-122.4477), Post(37.7544), h));
  std::cout << "Twin Peaks " << h << " m (README: 251 m)\n";
  MINIBAY_CHECK_NEAR(h, 251.0, 0.5);
  // Off the tiles: no height; the Bay (no bathymetry): 0.
  MINIBAY_CHECK(!model.Height(-123.5, 37.5, h));
  MINIBAY_CHECK(model.Height(-122.35, 37.80, h));
  MINIBAY_CHECK_NEAR(h, 0.0, 0.5);
  MINIBAY_CHECK(model.Resolution(-123.5, 37.5) == 0.0);
  return EXIT_SUCCESS;
}
