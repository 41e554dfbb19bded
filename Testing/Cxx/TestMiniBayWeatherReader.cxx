// SPDX-License-Identifier: BSD-3-Clause
// vtkMiniBayWeatherReader on the NBM total cloud cover over the Bay: the
// field found by its GRIB element, its valid time, the Bay's mean cover
// against the data's README, an overcast point offshore, and the warp
// checked cell by cell against GDAL's own grid through an independent
// OGRCoordinateTransformation.
#include "MiniBayTestUtilities.h"
#include "vtkMiniBayFrame.h"
#include "vtkMiniBayWeatherReader.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <cmath>
#include <memory>

namespace
{
/// The reader's value at the lattice point nearest to (lon, lat).
double ValueAt(vtkImageData* image, const double origin[3], double lon, double lat)
{
  const double lla[3] = { lon, lat, 0.0 };
  double xyz[3];
  vtkMiniBayFrame::GeographicToScene(origin, lla, xyz);
  const double* s = image->GetSpacing();
  int ijk[3] = { int(std::lround(xyz[0] / s[0])), int(std::lround(xyz[1] / s[1])), 0 };
  const vtkIdType id = image->ComputePointId(ijk);
  return id < 0 ? NAN : image->GetPointData()->GetScalars()->GetComponent(id, 0);
}

/// The NBM cell (col, row)'s value and the lon/lat of a point at (fc, fr) of a cell from its corner.
struct NativeCell
{
  double Value, Lon, Lat;
};

bool Native(GDALDataset* ds, OGRCoordinateTransformation* toLonLat, int col, int row, double fc,
  double fr, NativeCell& c)
{
  double gt[6];
  ds->GetGeoTransform(gt);
  float v = 0.0f;
  if (ds->GetRasterBand(3)->RasterIO(GF_Read, col, row, 1, 1, &v, 1, 1, GDT_Float32, 0, 0) != CE_None)
  {
    return false;
  }
  double x = gt[0] + (col + fc) * gt[1], y = gt[3] + (row + fr) * gt[5];
  if (!toLonLat->Transform(1, &x, &y))
  {
    return false;
  }
  c = { v, x, y };
  return true;
}
}

int TestMiniBayWeatherReader(int, char*[])
{
  const std::string file = minibay_test::Env("MINIBAY_WEATHER_DIR") + "/nbm-multilevel-tcdc.grib2";
  if (!minibay_test::FileExists(file))
  {
    std::cerr << "no " << file << " (set MINIBAY_WEATHER_DIR); skipping\n";
    return minibay_test::Skip;
  }
  vtkNew<vtkMiniBayWeatherReader> reader;
  reader->SetFileName(file.c_str());
  reader->SetVariable("TCDC");
  reader->SetLonLatBox(-123.0, 37.0, -121.5, 38.5);
  reader->SetSpacing(500.0);
  reader->Update();
  vtkImageData* cover = reader->GetOutput();
  MINIBAY_CHECK(cover->GetNumberOfPoints() > 0);
  MINIBAY_CHECK(reader->GetVariableName() == "TCDC" && reader->GetUnit() == "%");
  MINIBAY_CHECK(reader->GetNumberOfLevels() == 1);
  std::cout << "valid time " << reader->GetValidTimeString() << "\n";
  MINIBAY_CHECK(reader->GetValidTimeString() == "2026-06-16T13:00:00Z");
  MINIBAY_CHECK(reader->GetValidTime() == 1781614800.0);
  MINIBAY_CHECK(cover->GetFieldData()->GetArray("MiniBayWeatherValidTime")->GetTuple1(0) == 1781614800.0);
  double origin[3];
  MINIBAY_CHECK(vtkMiniBayFrame::ReadFieldData(cover, origin));

  // The README's 62 % is the mean of the native 2.5 km cells over the same
  // lon/lat box; this is the mean of 500 m bilinear samples: the two
  // resamplings agree to 2 percentage points (stated requirement).
  vtkDataArray* tcdc = cover->GetPointData()->GetScalars();
  double sum = 0.0;
  vtkIdType n = 0;
  for (vtkIdType i = 0; i < tcdc->GetNumberOfTuples(); ++i)
  {
    const double v = tcdc->GetComponent(i, 0);
    MINIBAY_CHECK(std::isnan(v) || (v >= 0.0 && v <= 100.0));
    if (!std::isnan(v))
    {
      sum += v;
      ++n;
    }
  }
  MINIBAY_CHECK(n == tcdc->GetNumberOfTuples()); // the box lies inside the CONUS grid
  std::cout << "Bay mean cover " << sum / n << " % over " << n << " samples\n";
  MINIBAY_CHECK_NEAR(sum / n, 62.0, 2.0);
  // Offshore, west of the Golden Gate under the marine layer: overcast.
  const double offshore = ValueAt(cover, origin, -122.9, 37.7);
  std::cout << "cover at (-122.9, 37.7): " << offshore << " %\n";
  MINIBAY_CHECK(offshore >= 95.0);

  // The warp against GDAL's grid, independently: points at 0.2 and 0.8 of a
  // cell from its corner (so 0.3 cells from its edges), projected to lon/lat
  // by OGR, must read the cell's own value with nearest resampling: the
  // reprojection is right to better than 0.3 cells (760 m).
  GDALAllRegister();
  std::unique_ptr<GDALDataset> ds(static_cast<GDALDataset*>(GDALOpen(file.c_str(), GA_ReadOnly)));
  MINIBAY_CHECK(ds);
  OGRSpatialReference lonlat;
  lonlat.SetWellKnownGeogCS("WGS84");
  lonlat.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  std::unique_ptr<OGRCoordinateTransformation> toLonLat(
    OGRCreateCoordinateTransformation(ds->GetSpatialRef(), &lonlat));
  MINIBAY_CHECK(toLonLat);
  vtkNew<vtkMiniBayWeatherReader> nearest;
  nearest->SetFileName(file.c_str());
  nearest->SetVariable("3"); // band 3 is TCDC
  nearest->SetResampling(vtkMiniBayWeatherReader::Nearest);
  nearest->SetLonLatBox(-122.8, 37.5, -122.2, 38.0);
  nearest->SetSpacing(50.0);
  nearest->Update();
  // The cells around (-122.5, 37.75), found through the inverse transformation.
  std::unique_ptr<OGRCoordinateTransformation> toGrid(
    OGRCreateCoordinateTransformation(&lonlat, ds->GetSpatialRef()));
  double gt[6], cx = -122.5, cy = 37.75;
  ds->GetGeoTransform(gt);
  MINIBAY_CHECK(toGrid && toGrid->Transform(1, &cx, &cy));
  const int c0 = int((cx - gt[0]) / gt[1]), r0 = int((cy - gt[3]) / gt[5]);
  int checked = 0, differing = 0;
  for (int row = r0 - 8; row <= r0 + 8; ++row)
  {
    for (int col = c0 - 8; col <= c0 + 8; ++col)
    {
      NativeCell a, b, east, south;
      MINIBAY_CHECK(Native(ds.get(), toLonLat.get(), col, row, 0.2, 0.2, a) &&
        Native(ds.get(), toLonLat.get(), col, row, 0.8, 0.8, b) &&
        Native(ds.get(), toLonLat.get(), col + 1, row, 0.2, 0.5, east) &&
        Native(ds.get(), toLonLat.get(), col, row + 1, 0.5, 0.2, south));
      const double va = ValueAt(nearest->GetOutput(), origin, a.Lon, a.Lat);
      const double vb = ValueAt(nearest->GetOutput(), origin, b.Lon, b.Lat);
      if (va != a.Value || vb != b.Value)
      {
        std::cerr << "cell (" << col << ", " << row << ") = " << a.Value << " read " << va
                  << " / " << vb << "\n";
        return EXIT_FAILURE;
      }
      ++checked;
      differing += east.Value != a.Value || south.Value != a.Value ? 1 : 0;
    }
  }
  std::cout << checked << " native cells checked, " << differing
            << " of them beside a cell of another value\n";
  MINIBAY_CHECK(differing >= 20); // the check can tell cells apart
  return EXIT_SUCCESS;
}
