// SPDX-License-Identifier: BSD-3-Clause
// A projected raster (UTM zone 10N, EPSG:32610, written with GDAL) goes
// through PROJ: its heights are a plane, northing / 100 + easting / 1000
// meters, which bilinear sampling reproduces exactly, so the model's height
// at a lon/lat must equal the plane at that point's UTM coordinates as
// GeographicLib computes them (MiniBayGeodesy), within 1 cm: 1 cm is 1 m
// of northing, and PROJ and GeographicLib agree on UTM to well under a
// millimetre. Then heights asked from many threads at once (the tiles are
// built on worker threads) equal the same heights asked one by one.
#include "MiniBayTestUtilities.h"

#include "MiniBayElevationModel.h"
#include "MiniBayGeodesy.h"
#include "vtkSMPTools.h"

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <atomic>
#include <cmath>
#include <vector>

namespace
{
constexpr double E0 = 540000.0, N0 = 4190000.0, Step = 100.0; // meters
constexpr int Size = 101;

double Plane(double e, double n)
{
  return (n - N0) / 100.0 + (e - E0) / 1000.0;
}

std::string WriteUTM(const std::string& name)
{
  GDALAllRegister();
  const std::string path = minibay_test::Temp(name);
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GTiff");
  GDALDataset* ds = driver->Create(path.c_str(), Size, Size, 1, GDT_Float32, nullptr);
  if (!ds)
  {
    return std::string();
  }
  // Pixel-is-area: post (c, r) at the pixel's centre.
  double gt[6] = { E0 - Step / 2, Step, 0.0, N0 + (Size - 1) * Step + Step / 2, 0.0, -Step };
  ds->SetGeoTransform(gt);
  OGRSpatialReference utm;
  utm.importFromEPSG(32610);
  ds->SetSpatialRef(&utm);
  std::vector<float> z(Size * Size);
  for (int r = 0; r < Size; ++r)
  {
    for (int c = 0; c < Size; ++c)
    {
      z[r * Size + c] = static_cast<float>(Plane(E0 + c * Step, N0 + (Size - 1 - r) * Step));
    }
  }
  const bool ok =
    ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, Size, Size, z.data(), Size, Size, GDT_Float32, 0, 0) == CE_None;
  GDALClose(ds);
  return ok ? path : std::string();
}
}

int TestMiniBayElevationProjected(int, char*[])
{
  const std::string path = WriteUTM("elevation_utm10.tif");
  MINIBAY_CHECK(!path.empty());
  minibay::ElevationModel model;
  model.AddFile(path);
  MINIBAY_CHECK(model.GetNumberOfSources() == 1);
  MINIBAY_CHECK_NEAR(model.GetSourceSpacing(0), Step, 1e-9);
  double box[4];
  model.GetBox(box);
  std::cout << "box " << box[0] << " " << box[1] << " " << box[2] << " " << box[3] << "\n";

  // Sample points inside the grid (away from its border by a post).
  std::vector<double> lons, lats, expected;
  for (int j = 1; j < 40; ++j)
  {
    for (int i = 1; i < 40; ++i)
    {
      const double e = E0 + Step + i * 245.3, n = N0 + Step + j * 243.7;
      double lat, lon;
      MINIBAY_CHECK(minibay::geodesy::UTMToGeographic(minibay::geodesy::Datum::WGS84, 10, true, e, n, lat, lon));
      lons.push_back(lon);
      lats.push_back(lat);
      expected.push_back(Plane(e, n));
    }
  }
  double worst = 0.0;
  std::vector<double> serial(lons.size());
  for (size_t k = 0; k < lons.size(); ++k)
  {
    MINIBAY_CHECK(model.Height(lons[k], lats[k], serial[k]));
    worst = std::max(worst, std::abs(serial[k] - expected[k]));
  }
  std::cout << lons.size() << " points: largest |model - plane| " << worst << " m\n";
  MINIBAY_CHECK(worst <= 0.01);

  // The same from many threads, many times over.
  std::atomic<int> mismatches(0);
  vtkSMPTools::For(0, static_cast<vtkIdType>(lons.size() * 20), [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType q = b; q < e; ++q)
    {
      const size_t k = static_cast<size_t>(q) % lons.size();
      double h = 0.0;
      if (!model.Height(lons[k], lats[k], h) || h != serial[k])
      {
        ++mismatches;
      }
    }
  });
  MINIBAY_CHECK(mismatches == 0);
  // Outside the raster: no height.
  double h;
  MINIBAY_CHECK(!model.Height(-122.0, 37.0, h));
  return EXIT_SUCCESS;
}
