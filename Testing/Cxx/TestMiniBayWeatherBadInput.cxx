// SPDX-License-Identifier: BSD-3-Clause
// Bad input to the weather reader and the layer: each request fails with
// one error naming the file or the parameter, and nothing crashes.
#include "MiniBayTestUtilities.h"
#include "vtkMiniBayWeatherCloudSource.h"
#include "vtkMiniBayWeatherReader.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkImageData.h>
#include <vtkNew.h>

#include <fstream>

namespace
{
void Collect(vtkObject*, unsigned long, void* client, void* call)
{
  auto* text = static_cast<std::string*>(client);
  if (text->empty() && call)
  {
    *text = static_cast<const char*>(call);
  }
}

/// Updates `a`; true when it fails with an error containing `expect`.
bool FailsWith(vtkAlgorithm* a, const std::string& expect)
{
  std::string message;
  vtkNew<vtkCallbackCommand> cb;
  cb->SetCallback(Collect);
  cb->SetClientData(&message);
  const unsigned long t1 = a->AddObserver(vtkCommand::ErrorEvent, cb);
  const unsigned long t2 = a->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, cb);
  const int ok = a->GetExecutive()->Update();
  a->RemoveObserver(t1);
  a->GetExecutive()->RemoveObserver(t2);
  const bool named = message.find(expect) != std::string::npos;
  std::cout << (ok ? "UPDATED: " : "failed: ") << message << "\n";
  return !ok && named;
}

vtkNew<vtkMiniBayWeatherReader> Reader(const std::string& file, const char* variable)
{
  vtkNew<vtkMiniBayWeatherReader> r;
  r->SetFileName(file.c_str());
  r->SetVariable(variable);
  return r;
}
}

int TestMiniBayWeatherBadInput(int, char*[])
{
  const std::string missing = minibay_test::Temp("no-such-weather.grib2");
  MINIBAY_CHECK(FailsWith(Reader(missing, "TCDC"), missing));
  vtkNew<vtkMiniBayWeatherReader> none;
  MINIBAY_CHECK(FailsWith(none, "FileName"));

  // A raster GDAL reads but cannot place on the Earth: an ASCII grid without .prj.
  const std::string plain = minibay_test::Temp("weather-no-crs.asc");
  {
    std::ofstream f(plain);
    f << "ncols 4\nnrows 3\nxllcorner 0\nyllcorner 0\ncellsize 1\n"
      << "1 2 3 4\n5 6 7 8\n9 10 11 12\n";
  }
  MINIBAY_CHECK(FailsWith(Reader(plain, ""), "no coordinate system"));
  // Not a raster at all.
  const std::string text = minibay_test::Temp("weather-not-a-grid.grib2");
  {
    std::ofstream f(text);
    f << "this is not GRIB\n";
  }
  MINIBAY_CHECK(FailsWith(Reader(text, "TCDC"), text));

  // A grid that claims 10^6 x 10^6 cells (a VRT costs nothing to declare it):
  // refused before anything is read or allocated.
  const std::string huge = minibay_test::Temp("weather-huge.vrt");
  {
    std::ofstream f(huge);
    f << "<VRTDataset rasterXSize=\"1000000\" rasterYSize=\"1000000\">\n"
      << "  <SRS>EPSG:4326</SRS>\n"
      << "  <GeoTransform>-180, 0.00036, 0, 90, 0, -0.00018</GeoTransform>\n"
      << "  <VRTRasterBand dataType=\"Float32\" band=\"1\"/>\n</VRTDataset>\n";
  }
  MINIBAY_CHECK(FailsWith(Reader(huge, ""), "cells a weather grid may have"));

  const std::string file = minibay_test::Env("MINIBAY_WEATHER_DIR") + "/nbm-multilevel-tcdc.grib2";
  if (!minibay_test::FileExists(file))
  {
    std::cerr << "no " << file << " (set MINIBAY_WEATHER_DIR); skipping the rest\n";
    return minibay_test::Skip;
  }
  MINIBAY_CHECK(FailsWith(Reader(file, "CLWMR"), "Variable"));
  MINIBAY_CHECK(FailsWith(Reader(file, "9"), "Variable"));
  auto level = Reader(file, "TCDC");
  level->SetLevel(1);
  MINIBAY_CHECK(FailsWith(level, "Level"));
  // Over Europe: outside the CONUS grid.
  auto europe = Reader(file, "TCDC");
  europe->SetLonLatBox(10.0, 45.0, 11.0, 46.0);
  MINIBAY_CHECK(FailsWith(europe, "LonLatBox"));
  auto flipped = Reader(file, "TCDC");
  flipped->SetLonLatBox(-121.5, 37.0, -123.0, 38.5);
  MINIBAY_CHECK(FailsWith(flipped, "LonLatBox"));
  auto fine = Reader(file, "TCDC");
  fine->SetSpacing(10.0);
  fine->SetMaxPixels(1.0e6);
  MINIBAY_CHECK(FailsWith(fine, "Spacing"));

  // The layer: its top below its base, a budget too small, an input without cover.
  auto cover = Reader(file, "TCDC");
  cover->SetLonLatBox(-122.6, 37.6, -122.3, 37.9);
  vtkNew<vtkMiniBayWeatherCloudSource> layer;
  layer->SetInputConnection(cover->GetOutputPort());
  layer->SetBaseAltitude(500.0);
  layer->SetTopAltitude(400.0);
  MINIBAY_CHECK(FailsWith(layer, "TopAltitude"));
  layer->SetTopAltitude(900.0);
  layer->SetVoxelSize(10.0);
  layer->SetVerticalVoxelSize(1.0);
  layer->SetMemoryBudget(1.0);
  MINIBAY_CHECK(FailsWith(layer, "MemoryBudget"));
  layer->SetCoverArrayName("nothing");
  layer->SetMemoryBudget(4096.0);
  layer->SetVoxelSize(100.0);
  MINIBAY_CHECK(FailsWith(layer, "CoverArrayName"));

  // 3-D fields: the height variable must exist, on every level.
  const std::string gfs = minibay_test::Env("MINIBAY_WEATHER_DIR") + "/gfs.t12z.pgrbf120.2p5deg.grib2";
  if (minibay_test::FileExists(gfs))
  {
    auto noHeight = Reader(gfs, "CLWMR");
    noHeight->SetHeightVariable("NOPE");
    MINIBAY_CHECK(FailsWith(noHeight, "HeightVariable: no band 'NOPE'"));
    auto byNumber = Reader(gfs, "3");
    byNumber->SetHeightVariable("HGT");
    MINIBAY_CHECK(FailsWith(byNumber, "Variable: a 3-D field"));
    // TCDC by layer (low, middle, high cloud) has no HGT on its levels.
    auto layers = Reader(gfs, "TCDC");
    layers->SetHeightVariable("HGT");
    MINIBAY_CHECK(FailsWith(layers, "HeightVariable: no 'HGT' on level"));
    auto altitudes = Reader(gfs, "CLWMR");
    altitudes->SetHeightVariable("HGT");
    altitudes->SetAltitudeRange(5000.0, 1000.0);
    MINIBAY_CHECK(FailsWith(altitudes, "AltitudeRange"));
  }
  return EXIT_SUCCESS;
}
