// SPDX-License-Identifier: BSD-3-Clause
// vtkMiniBayWeatherReader's 3-D path on the GFS sample: cloud water (CLWMR)
// on 21 pressure levels placed in height by the geopotential height (HGT)
// of the same levels, resampled onto the scene lattice. A column is checked
// against GDAL's own bands, interpolated independently; the same for a WRF
// run's cloud water with heights from its geopotential.
#include "MiniBayTestUtilities.h"
#include "vtkMiniBayFrame.h"
#include "vtkMiniBayWeatherCloudSource.h"
#include "vtkMiniBayWeatherReader.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <gdal_priv.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <vector>

namespace
{
/// Every band of `element` at cell (col, row) by level name.
std::map<std::string, double> Column(GDALDataset* ds, const char* element, int col, int row)
{
  std::map<std::string, double> out;
  for (int b = 1; b <= ds->GetRasterCount(); ++b)
  {
    GDALRasterBand* band = ds->GetRasterBand(b);
    const char* e = band->GetMetadataItem("GRIB_ELEMENT");
    const char* level = band->GetMetadataItem("GRIB_SHORT_NAME");
    float v = 0.0f;
    if (e && level && std::string(e) == element &&
      band->RasterIO(GF_Read, col, row, 1, 1, &v, 1, 1, GDT_Float32, 0, 0) == CE_None)
    {
      out[level] = v;
    }
  }
  return out;
}
}

/// One float of band `band` of the netCDF variable `var` at (x, y).
double Value(const std::string& file, const char* var, int band, int x, int y)
{
  const std::string name = "NETCDF:\"" + file + "\":" + var;
  std::unique_ptr<GDALDataset> ds(static_cast<GDALDataset*>(GDALOpen(name.c_str(), GA_ReadOnly)));
  float v = NAN;
  if (!ds || ds->GetRasterBand(band)->RasterIO(GF_Read, x, y, 1, 1, &v, 1, 1, GDT_Float32, 0, 0) != CE_None)
  {
    return NAN;
  }
  return v;
}

/**
 * WRF: QCLOUD of time 3 (21 UTC) with heights (PH + PHB) / 9.81 averaged
 * from the staggered levels; the column of cell (24, 24) (GDAL's rows from
 * the north) against the file's own values, placed by XLONG/XLAT.
 */
bool TestWrf()
{
  const std::string file = minibay_test::Env("MINIBAY_WEATHER_DIR") + "/ci_test_file.nc";
  if (!minibay_test::FileExists(file))
  {
    std::cout << "no " << file << ": WRF not checked\n";
    return true;
  }
  const int x = 24, y = 24, t = 3, L = 14;
  const double lla[3] = { Value(file, "XLONG", t + 1, x, y), Value(file, "XLAT", t + 1, x, y), 0.0 };
  vtkNew<vtkMiniBayWeatherReader> reader;
  reader->SetFileName(file.c_str());
  reader->SetVariable("QCLOUD");
  reader->SetHeightVariable("PH+PHB");
  reader->SetHeightScale(1.0 / 9.81);
  reader->SetLevel(3);
  reader->SetLonLatBox(lla[0] - 1.0, lla[1] - 1.0, lla[0] + 1.0, lla[1] + 1.0);
  reader->SetSpacing(2000.0);
  reader->SetVerticalSpacing(250.0);
  reader->SetAltitudeRange(0.0, 8000.0);
  reader->SetResampling(vtkMiniBayWeatherReader::Nearest);
  reader->Update();
  vtkImageData* out = reader->GetOutput();
  std::cout << "WRF: " << reader->GetNumberOfLevels() << " levels, valid "
            << reader->GetValidTimeString() << "\n";
  if (reader->GetNumberOfLevels() != 14 || reader->GetValidTimeString() != "2005-08-28T21:00:00Z" ||
    out->GetNumberOfPoints() == 0)
  {
    std::cerr << "WRF: wrong levels, time or empty output\n";
    return false;
  }
  std::vector<std::pair<double, double>> levels;
  for (int l = 0; l < L; ++l)
  {
    const int s0 = t * (L + 1) + l + 1; // staggered bands of time t
    const double g0 = Value(file, "PH", s0, x, y) + Value(file, "PHB", s0, x, y);
    const double g1 = Value(file, "PH", s0 + 1, x, y) + Value(file, "PHB", s0 + 1, x, y);
    levels.emplace_back(0.5 * (g0 + g1) / 9.81, Value(file, "QCLOUD", t * L + l + 1, x, y));
  }
  double origin[3], xyz[3];
  vtkMiniBayFrame::GetDefaultOrigin(origin);
  vtkMiniBayFrame::GeographicToScene(origin, lla, xyz);
  const int i = int(std::lround(xyz[0] / 2000.0)), j = int(std::lround(xyz[1] / 2000.0));
  const int* e = out->GetExtent();
  int compared = 0;
  for (int k = e[4]; k <= e[5]; ++k)
  {
    int ijk[3] = { i, j, k };
    const double got = out->GetPointData()->GetScalars()->GetComponent(out->ComputePointId(ijk), 0);
    const double p[3] = { i * 2000.0, j * 2000.0, k * 250.0 };
    double at[3];
    vtkMiniBayFrame::SceneToGeographic(origin, p, at);
    for (int l = 0; l + 1 < L; ++l)
    {
      if (at[2] >= levels[l].first && at[2] <= levels[l + 1].first)
      {
        const double f = (at[2] - levels[l].first) / (levels[l + 1].first - levels[l].first);
        const double expect = levels[l].second + f * (levels[l + 1].second - levels[l].second);
        if (!(std::abs(got - expect) <= 1e-4 * std::abs(expect) + 1e-12))
        {
          std::cerr << "WRF: at " << at[2] << " m read " << got << ", expected " << expect << "\n";
          return false;
        }
        ++compared;
      }
    }
  }
  std::cout << "WRF: " << compared << " altitudes compared at (" << lla[0] << ", " << lla[1]
            << "), levels from " << levels.front().first << " to " << levels.back().first << " m\n";
  return compared >= 10;
}

int TestMiniBayWeatherLevels(int, char*[])
{
  const std::string file =
    minibay_test::Env("MINIBAY_WEATHER_DIR") + "/gfs.t12z.pgrbf120.2p5deg.grib2";
  if (!minibay_test::FileExists(file))
  {
    std::cerr << "no " << file << " (set MINIBAY_WEATHER_DIR); skipping\n";
    return minibay_test::Skip;
  }
  vtkNew<vtkMiniBayWeatherReader> reader;
  reader->SetFileName(file.c_str());
  reader->SetVariable("CLWMR");
  reader->SetHeightVariable("HGT");
  reader->SetLonLatBox(-170.0, 30.0, -130.0, 55.0);
  reader->SetSpacing(25000.0);
  reader->SetVerticalSpacing(250.0);
  reader->SetAltitudeRange(0.0, 12000.0);
  reader->SetResampling(vtkMiniBayWeatherReader::Nearest);
  reader->Update();
  vtkImageData* out = reader->GetOutput();
  int dims[3];
  out->GetDimensions(dims);
  std::cout << "levels " << reader->GetNumberOfLevels() << ", grid " << dims[0] << " x " << dims[1]
            << " x " << dims[2] << ", valid " << reader->GetValidTimeString() << "\n";
  MINIBAY_CHECK(reader->GetNumberOfLevels() == 21);
  MINIBAY_CHECK(dims[2] >= 45 && out->GetSpacing()[2] == 250.0);
  MINIBAY_CHECK(reader->GetValidTimeString() == "2011-01-15T12:00:00Z");
  vtkDataArray* q = out->GetPointData()->GetScalars();
  double most = 0.0;
  vtkIdType cloudy = 0;
  for (vtkIdType n = 0; n < q->GetNumberOfTuples(); ++n)
  {
    const double v = q->GetComponent(n, 0);
    MINIBAY_CHECK(std::isnan(v) || v >= 0.0);
    most = std::isnan(v) ? most : std::max(most, v);
    cloudy += v > 1e-6 ? 1 : 0;
  }
  std::cout << "largest mixing ratio " << most << " kg/kg, " << cloudy << " values over 1e-6\n";
  MINIBAY_CHECK(most > 1e-5 && most < 0.01 && cloudy > 100);

  // The column at the cell centered on (-150, 40), against GDAL's bands.
  GDALAllRegister();
  std::unique_ptr<GDALDataset> ds(static_cast<GDALDataset*>(GDALOpen(file.c_str(), GA_ReadOnly)));
  MINIBAY_CHECK(ds);
  const int col = int((-150.0 + 181.25) / 2.5), row = int((91.25 - 40.0) / 2.5);
  const std::map<std::string, double> water = Column(ds.get(), "CLWMR", col, row);
  std::map<std::string, double> height = Column(ds.get(), "HGT", col, row);
  std::vector<std::pair<double, double>> levels;
  for (const auto& kv : water)
  {
    MINIBAY_CHECK(height.count(kv.first) == 1);
    levels.emplace_back(height[kv.first], kv.second);
  }
  std::sort(levels.begin(), levels.end());
  MINIBAY_CHECK(levels.size() == 21);
  double origin[3], xyz[3];
  vtkMiniBayFrame::GetDefaultOrigin(origin);
  const double center[3] = { -150.0, 40.0, 0.0 };
  vtkMiniBayFrame::GeographicToScene(origin, center, xyz);
  const int i = int(std::lround(xyz[0] / 25000.0)), j = int(std::lround(xyz[1] / 25000.0));
  const int* e = out->GetExtent();
  int compared = 0;
  for (int k = e[4]; k <= e[5]; ++k)
  {
    int ijk[3] = { i, j, k };
    const double got = q->GetComponent(out->ComputePointId(ijk), 0);
    const double p[3] = { i * 25000.0, j * 25000.0, k * 250.0 };
    double lla[3];
    vtkMiniBayFrame::SceneToGeographic(origin, p, lla);
    double expect = NAN;
    for (size_t l = 0; l + 1 < levels.size(); ++l)
    {
      if (lla[2] >= levels[l].first && lla[2] <= levels[l + 1].first)
      {
        const double t = (lla[2] - levels[l].first) / (levels[l + 1].first - levels[l].first);
        expect = levels[l].second + t * (levels[l + 1].second - levels[l].second);
        break;
      }
    }
    if (std::isnan(expect))
    {
      MINIBAY_CHECK(std::isnan(got)); // below 1000 hPa's height or above 100 hPa's
      continue;
    }
    MINIBAY_CHECK_NEAR(got, expect, 1e-6 * std::abs(expect) + 1e-12);
    ++compared;
  }
  std::cout << compared << " altitudes of the column compared, lowest level at "
            << levels.front().first << " m, highest " << levels.back().first << " m\n";
  MINIBAY_CHECK(compared >= 40);

  // The condensate as cloud density on the same lattice: at every lattice
  // point the density is q · ρ_air(alt) / 0.3 g/m³ (clamped to 1), exactly
  // (float rounding), and 0 where there is no cloud water.
  vtkNew<vtkMiniBayWeatherCloudSource> clouds;
  clouds->SetInputConnection(reader->GetOutputPort());
  clouds->SetVoxelSize(25000.0);
  clouds->SetVerticalVoxelSize(250.0);
  clouds->Update();
  vtkImageData* d = clouds->GetOutput();
  MINIBAY_CHECK(d->GetNumberOfPoints() > 0 && clouds->GetGrid());
  double worst = 0.0;
  vtkIdType matched = 0;
  for (int k = e[4]; k <= e[5]; ++k)
  {
    for (int jj = e[2]; jj <= e[3]; ++jj)
    {
      for (int ii = e[0]; ii <= e[1]; ++ii)
      {
        int ijk[3] = { ii, jj, k };
        const vtkIdType at = d->ComputePointId(ijk);
        MINIBAY_CHECK(at >= 0);
        const double qv = q->GetComponent(out->ComputePointId(ijk), 0);
        const double p[3] = { ii * 25000.0, jj * 25000.0, k * 250.0 };
        double lla[3];
        vtkMiniBayFrame::SceneToGeographic(origin, p, lla);
        const double expect = std::isnan(qv) || qv <= 0.0
          ? 0.0
          : std::min(1.0, qv * 1.225 * std::exp(-lla[2] / 8500.0) / 3.0e-4);
        worst = std::max(worst, std::abs(d->GetPointData()->GetScalars()->GetComponent(at, 0) - expect));
        matched += expect > 0.0 ? 1 : 0;
      }
    }
  }
  std::cout << "condensate density: " << matched << " cloudy lattice points, largest error " << worst
            << ", " << clouds->GetCloudyVoxelCount() << " active voxels\n";
  MINIBAY_CHECK(matched > 100 && worst < 1e-5);
  return TestWrf() ? EXIT_SUCCESS : EXIT_FAILURE;
}
