// SPDX-License-Identifier: BSD-3-Clause
// minibay::ElevationModel on bad data: a missing file, a raster without a
// coordinate system or without a geotransform, a raster of voids only and
// a file GDAL cannot read each throw one line naming the file and the
// fault; NaN, the no-data value and heights outside [-500, 9000] m are
// voids (no height there), the valid posts around them still answer.
// The rasters are tiny GeoTIFFs written with GDAL into the test folder.
#include "MiniBayTestUtilities.h"

#include "MiniBayElevationModel.h"

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <vector>

namespace
{
/// A 4 x 4 float GeoTIFF over lon [-122.5, -122.4] (posts 0.025 degrees apart) from lat 37.8 down.
std::string WriteTiff(const std::string& name, const std::vector<float>& values, bool srs,
  bool geotransform, bool noData)
{
  GDALAllRegister();
  const std::string path = minibay_test::Temp(name);
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GTiff");
  GDALDataset* ds = driver->Create(path.c_str(), 4, 4, 1, GDT_Float32, nullptr);
  if (!ds)
  {
    return std::string();
  }
  if (geotransform)
  {
    double gt[6] = { -122.5, 0.025, 0.0, 37.8, 0.0, -0.025 };
    ds->SetGeoTransform(gt);
  }
  if (srs)
  {
    OGRSpatialReference wgs84;
    wgs84.importFromEPSG(4326);
    ds->SetSpatialRef(&wgs84);
  }
  if (noData)
  {
    ds->GetRasterBand(1)->SetNoDataValue(-9999.0);
  }
  std::vector<float> v = values;
  if (ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, 4, 4, v.data(), 4, 4, GDT_Float32, 0, 0) != CE_None)
  {
    GDALClose(ds);
    return std::string();
  }
  GDALClose(ds);
  return path;
}

/// Passes when AddFile throws one line holding every word.
bool ExpectError(const std::string& file, const std::vector<std::string>& words)
{
  minibay::ElevationModel model;
  try
  {
    model.AddFile(file);
  }
  catch (const std::runtime_error& e)
  {
    const std::string msg = e.what();
    std::cout << "-> " << msg << "\n";
    if (msg.find('\n') != std::string::npos)
    {
      std::cerr << "more than one line\n";
      return false;
    }
    for (const auto& w : words)
    {
      if (msg.find(w) == std::string::npos)
      {
        std::cerr << "error lacks '" << w << "'\n";
        return false;
      }
    }
    return model.GetNumberOfSources() == 0;
  }
  std::cerr << file << ": no error\n";
  return false;
}
}

int TestMiniBayElevationBadInput(int, char*[])
{
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<float> good(16, 10.0f);
  int failures = 0;
  auto expect = [&](const std::string& file, const std::vector<std::string>& words) {
    failures += ExpectError(file, words) ? 0 : 1;
  };
  const std::string missing = minibay_test::Temp("no_such_raster.tif");
  expect(missing, { missing, "no such file" });
  expect("", { "FileName" });
  const std::string noSRS = WriteTiff("elevation_no_srs.tif", good, false, true, false);
  MINIBAY_CHECK(!noSRS.empty());
  expect(noSRS, { noSRS, "no coordinate system" });
  const std::string noGT = WriteTiff("elevation_no_geotransform.tif", good, true, false, false);
  expect(noGT, { noGT, "no geotransform" });
  const std::string voids = WriteTiff("elevation_voids_only.tif",
    { nan, -9999, 1e6f, -600, nan, nan, nan, nan, nan, nan, nan, nan, nan, nan, nan, 9001 }, true,
    true, true);
  expect(voids, { voids, "no valid elevation post" });
  const std::string text = minibay_test::Temp("elevation_not_a_raster.tif");
  std::ofstream(text) << "not a raster\n";
  expect(text, { text, "GDAL cannot open it as a raster" });
  const std::string dem = minibay_test::Temp("elevation_broken.dem");
  std::ofstream(dem) << "too short for a Record A\n";
  expect(dem, { dem });

  // Voids: NaN (post 0), no-data (post 5), 1e6 m (post 10), -600 m (post 15).
  std::vector<float> holes(16, 0.0f);
  for (int k = 0; k < 16; ++k)
  {
    holes[k] = static_cast<float>(100 + k);
  }
  holes[0] = nan;
  holes[5] = -9999.0f;
  holes[10] = 1e6f;
  holes[15] = -600.0f;
  const std::string holey = WriteTiff("elevation_holes.tif", holes, true, true, true);
  minibay::ElevationModel model;
  model.AddFile(holey);
  for (int k = 0; k < 16; ++k)
  {
    const int c = k % 4, r = k / 4;
    // Post (c, r) at the pixel's centre.
    const double lon = -122.5 + (c + 0.5) * 0.025, lat = 37.8 - (r + 0.5) * 0.025;
    double h = -1.0;
    const bool has = model.Height(lon, lat, h);
    const bool isVoid = k == 0 || k == 5 || k == 10 || k == 15;
    if (has == isVoid || (has && std::abs(h - (100 + k)) > 1e-3))
    {
      std::cerr << "post " << k << ": " << (has ? "height " + std::to_string(h) : "no height")
                << "\n";
      ++failures;
    }
  }
  // Between valid posts only: interpolated, never NaN or a void's value.
  double h = 0.0;
  MINIBAY_CHECK(model.Height(-122.5 + 1.5 * 0.025, 37.8 - 0.5 * 0.025, h));
  MINIBAY_CHECK(std::isfinite(h) && h > 100.0 && h < 104.0);
  MINIBAY_CHECK(model.Height(-122.5 + 1.0 * 0.025, 37.8 - 1.0 * 0.025, h)); // next to void 5
  MINIBAY_CHECK(std::isfinite(h) && h > 100.0 && h < 116.0);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
