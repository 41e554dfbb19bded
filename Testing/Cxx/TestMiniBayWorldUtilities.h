// SPDX-License-Identifier: BSD-3-Clause
// A small synthetic world for vtkMiniBayWorld's tests: a GeoTIFF (written
// with GDAL into the tests' temporary folder) of long parallel ridges around
// the default scene origin, and the view helpers the tests share.
#ifndef TestMiniBayWorldUtilities_h
#define TestMiniBayWorldUtilities_h

#include "MiniBayTestUtilities.h"

#include "MiniBayTileSelection.h"
#include "vtkCamera.h"
#include "vtkMiniBayFrame.h"
#include "vtkMiniBayWorld.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <cpl_conv.h>
#include <gdal.h>
#include <ogr_srs_api.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace minibay_world_test
{
/// The synthetic world's box (west, south, east, north): about 8.8 x 8.9 km around the default origin.
constexpr double Box[4] = { -122.50, 37.71, -122.40, 37.79 };
/// Its post spacing, degrees (about 26 m east-west, 33 m north-south).
constexpr double Spacing = 0.0003;
/// The ridges: long parallel ridges 300 m high (40 to 340 m) every 400 m,
/// one through the origin, running 30 degrees north of east.
constexpr double Plain = 40.0;
constexpr double RidgeHeight = 300.0;
constexpr double RidgeSpacing = 400.0;

inline double Ridge(double lon, double lat)
{
  const double lon0 = -122.4375, lat0 = 37.75;
  const double dx = (lon - lon0) * 111320.0 * std::cos(lat0 * M_PI / 180.0);
  const double dy = (lat - lat0) * 110540.0;
  const double a = 30.0 * M_PI / 180.0;
  const double d = -std::sin(a) * dx + std::cos(a) * dy;
  return Plain + 0.5 * RidgeHeight * (1.0 + std::cos(2.0 * M_PI * d / RidgeSpacing));
}

/// Writes a Float32 GeoTIFF over `box` sampled from `height`; with `crs` off it has no coordinate system.
inline bool WriteGeoTIFF(const std::string& path, const double box[4], bool crs = true,
  const std::function<double(double, double)>& height = Ridge)
{
  GDALAllRegister();
  const int nx = static_cast<int>(std::lround((box[2] - box[0]) / Spacing));
  const int ny = static_cast<int>(std::lround((box[3] - box[1]) / Spacing));
  GDALDriverH driver = GDALGetDriverByName("GTiff");
  GDALDatasetH ds = driver ? GDALCreate(driver, path.c_str(), nx, ny, 1, GDT_Float32, nullptr) : nullptr;
  if (!ds)
  {
    std::cerr << "cannot write " << path << "\n";
    return false;
  }
  double transform[6] = { box[0], Spacing, 0.0, box[3], 0.0, -Spacing };
  GDALSetGeoTransform(ds, transform);
  if (crs)
  {
    OGRSpatialReferenceH srs = OSRNewSpatialReference(nullptr);
    OSRSetWellKnownGeogCS(srs, "WGS84");
    char* wkt = nullptr;
    OSRExportToWkt(srs, &wkt);
    GDALSetProjection(ds, wkt);
    CPLFree(wkt);
    OSRDestroySpatialReference(srs);
  }
  std::vector<float> row(nx);
  bool ok = true;
  for (int j = 0; j < ny && ok; ++j)
  {
    const double lat = box[3] - (j + 0.5) * Spacing;
    for (int i = 0; i < nx; ++i)
    {
      row[i] = static_cast<float>(height(box[0] + (i + 0.5) * Spacing, lat));
    }
    ok = GDALRasterIO(GDALGetRasterBand(ds, 1), GF_Write, 0, j, nx, 1, row.data(), nx, 1,
           GDT_Float32, 0, 0) == CE_None;
  }
  GDALClose(ds);
  return ok;
}

/// The ridge world's GeoTIFF in the temporary folder (written once per test).
inline std::string RidgeFile()
{
  const std::string path = minibay_test::Temp("TestMiniBayWorldRidge.tif");
  return WriteGeoTIFF(path, Box) ? path : std::string();
}

/// A world over `file`, initialized; null (with the message) when it fails.
inline vtkSmartPointer<vtkMiniBayWorld> MakeWorld(const std::string& file, bool wait, int threads = 2)
{
  auto world = vtkSmartPointer<vtkMiniBayWorld>::New();
  world->AddTerrainFile(file.c_str());
  world->SetWaitForTiles(wait);
  world->SetNumberOfThreads(threads);
  std::string error;
  if (!world->Initialize(&error))
  {
    std::cerr << "Initialize: " << error << "\n";
    return nullptr;
  }
  return world;
}

/// Scene coordinates of (lon, lat, alt) in the default frame.
inline void Scene(double lon, double lat, double alt, double xyz[3])
{
  double origin[3];
  vtkMiniBayFrame::GetDefaultOrigin(origin);
  const double lla[3] = { lon, lat, alt };
  vtkMiniBayFrame::GeographicToScene(origin, lla, xyz);
}

inline void SetUpWindow(vtkRenderWindow* window, vtkRenderer* renderer, int width = 200, int height = 150)
{
  window->SetSize(width, height);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
}

/// Camera at `eye` looking at `target` (scene meters), z up, 30 degrees.
inline void Look(vtkRenderer* renderer, const double eye[3], const double target[3])
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(eye[0], eye[1], eye[2]);
  camera->SetFocalPoint(target[0], target[1], target[2]);
  camera->SetViewUp(0, 0, 1);
  if (std::abs(eye[0] - target[0]) < 1e-6 && std::abs(eye[1] - target[1]) < 1e-6)
  {
    camera->SetViewUp(0, 1, 0);
  }
  camera->SetViewAngle(30.0);
  camera->SetClippingRange(1.0, 1e6);
}

/// The window's RGB pixels, bottom row first.
inline std::vector<unsigned char> ReadPixels(vtkRenderWindow* window)
{
  const int* size = window->GetSize();
  vtkNew<vtkUnsignedCharArray> data;
  window->GetPixelData(0, 0, size[0] - 1, size[1] - 1, 0, data);
  return std::vector<unsigned char>(
    data->GetPointer(0), data->GetPointer(0) + static_cast<size_t>(size[0]) * size[1] * 3);
}

/// The deepest zoom among `keys`.
inline int MaxZoom(const std::vector<minibay::TileKey>& keys)
{
  int z = -1;
  for (const auto& k : keys)
  {
    z = std::max(z, k.Z);
  }
  return z;
}

/// Whether two lists hold the same tiles, in any order.
inline bool SameTiles(std::vector<minibay::TileKey> a, std::vector<minibay::TileKey> b)
{
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  return a == b;
}

/// Whether no key of `keys` lies inside another.
inline bool Disjoint(const std::vector<minibay::TileKey>& keys)
{
  for (const auto& a : keys)
  {
    for (const auto& b : keys)
    {
      if (a != b && a.IsWithin(b))
      {
        return false;
      }
    }
  }
  return true;
}
}

#endif
