// SPDX-License-Identifier: BSD-3-Clause
// The web export of a world with clouds (Testing/Web/clouds.json: a field of
// six cumulus over downtown San Francisco, the world's roots at z12):
// clouds.bin holds the baked density as one byte a voxel (its size the
// product of scene.json's dimensions), with dense cores and empty air, in a
// box between the field's lowest base and highest top. Its folder feeds
// TestMiniBayWebClouds (fixture web_clouds). Skips (125) without the data.
#include "MiniBayTestUtilities.h"
#include "vtkMiniBayWebExporter.h"

#include <vtkNew.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>

namespace fs = std::filesystem;

int TestMiniBayWebExportClouds(int, char*[])
{
  using minibay_test::Env;
  using minibay_test::FileExists;
  if (!FileExists(Env("MINIBAY_SRTM_DIR") + "/N37W123.hgt") ||
    !FileExists(Env("MINIBAY_DEM_DIR") + "/sf_north.dem"))
  {
    std::cerr << "world data not found (MINIBAY_SRTM_DIR, MINIBAY_DEM_DIR); skipping\n";
    return minibay_test::Skip;
  }
  const fs::path dir = minibay_test::Temp("web/clouds");
  fs::create_directories(dir.parent_path());
  vtkNew<vtkMiniBayWebExporter> exporter;
  exporter->SetSceneFile((Env("MINIBAY_SOURCE_DIR") + "/Testing/Web/clouds.json").c_str());
  exporter->SetOutputDirectory(dir.string().c_str());
  exporter->SetMaxZoom(12);
  exporter->SetImageSize(640, 360);
  MINIBAY_CHECK(exporter->Write());

  std::ifstream in(dir / "scene.json");
  const nlohmann::json scene = nlohmann::json::parse(in, nullptr, false);
  MINIBAY_CHECK(scene.is_object() && scene.contains("clouds"));
  const auto& c = scene["clouds"];
  const auto dims = c["dimensions"].get<std::vector<long>>();
  std::ifstream bin(dir / c["uri"].get<std::string>(), std::ios::binary);
  const std::vector<unsigned char> bytes(
    (std::istreambuf_iterator<char>(bin)), std::istreambuf_iterator<char>());
  std::cout << dims[0] << " x " << dims[1] << " x " << dims[2] << " voxels, " << bytes.size() << " bytes\n";
  MINIBAY_CHECK(static_cast<long>(bytes.size()) == dims[0] * dims[1] * dims[2]);
  const auto dense = std::count_if(bytes.begin(), bytes.end(), [](unsigned char b) { return b > 200; });
  const auto empty = std::count(bytes.begin(), bytes.end(), 0);
  std::cout << dense << " voxels above 0.78, " << empty << " empty\n";
  MINIBAY_CHECK(dense > 0 && empty > static_cast<long>(bytes.size()) / 4);
  // The field's bases at 700-900 m, radii 200-300 m: the box spans at most 400-1200 m (plus a voxel).
  const double bottom = c["min"][2].get<double>(), top = c["max"][2].get<double>();
  std::cout << "box height " << bottom << " to " << top << " m\n";
  MINIBAY_CHECK(bottom > 300 && top < 1300 && top > bottom);
  return EXIT_SUCCESS;
}
