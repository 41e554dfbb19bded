// SPDX-License-Identifier: BSD-3-Clause
// vtkMiniBayWeatherReader's 3-D path on the GFS sample: cloud water (CLWMR)
// on 21 pressure levels placed in height by the geopotential height (HGT)
// of the same levels, resampled onto the scene lattice. A column is checked
// against GDAL's own bands, interpolated independently.
#include "MiniBayTestUtilities.h"
#include "vtkMiniBayFrame.h"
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

  return EXIT_SUCCESS;
}
