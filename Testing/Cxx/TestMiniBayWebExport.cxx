// SPDX-License-Identifier: BSD-3-Clause
// The web export of Testing/Web/downtown.json (San Francisco's world, a
// downtown box down to z14): tileset.json follows 3D Tiles 1.1 (version,
// the root's east-north-up transform at the origin on WGS84, REPLACE, errors
// that shrink with depth, boxes holding their children), every content is a
// GLB, scene.json carries the camera. Its output feeds the node tests of
// Testing/Web (fixture web_export). Skips (125) without the world's data.
#include "MiniBayTestUtilities.h"
#include "vtkMiniBayWebExporter.h"

#include <vtkNew.h>

#include <nlohmann/json.hpp>

#include <GeographicLib/Geocentric.hpp>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace fs = std::filesystem;

namespace
{
nlohmann::json ReadJson(const fs::path& file)
{
  std::ifstream in(file);
  return nlohmann::json::parse(in, nullptr, false);
}

/// Whether a GLB file starts with glTF 2's header and its stated length.
bool IsGlb(const fs::path& file)
{
  std::ifstream in(file, std::ios::binary);
  char header[12];
  in.read(header, 12);
  std::uint32_t version, length;
  std::memcpy(&version, header + 4, 4);
  std::memcpy(&length, header + 8, 4);
  return in && std::memcmp(header, "glTF", 4) == 0 && version == 2 && length == fs::file_size(file);
}

/// Checks a tile and its subtree; counts contents. Returns false with a message on the first failure.
bool CheckTile(const nlohmann::json& tile, const fs::path& dir, double parentError, int& contents)
{
  const double error = tile.at("geometricError").get<double>();
  const auto& box = tile.at("boundingVolume").at("box");
  if (error < 0 || error > parentError || box.size() != 12)
  {
    std::cerr << "tile error " << error << " above its parent's " << parentError << " or bad box\n";
    return false;
  }
  if (tile.contains("content"))
  {
    const fs::path file = dir / tile["content"]["uri"].get<std::string>();
    if (!IsGlb(file))
    {
      std::cerr << file << ": not a GLB\n";
      return false;
    }
    ++contents;
  }
  for (const auto& child : tile.value("children", nlohmann::json::array()))
  {
    // A child's box lies inside its parent's (axis-aligned boxes in one frame).
    const auto& cb = child.at("boundingVolume").at("box");
    for (int c = 0; c < 3; ++c)
    {
      const double h = box[3 + 4 * c].get<double>(), ch = cb[3 + 4 * c].get<double>();
      if (std::abs(cb[c].get<double>() - box[c].get<double>()) + ch > h + 1e-6)
      {
        std::cerr << "a child's box leaves its parent's on axis " << c << "\n";
        return false;
      }
    }
    if (!CheckTile(child, dir, error, contents))
    {
      return false;
    }
  }
  return true;
}

bool HaveData()
{
  using minibay_test::Env;
  using minibay_test::FileExists;
  return FileExists(Env("MINIBAY_SRTM_DIR") + "/N37W123.hgt") &&
    FileExists(Env("MINIBAY_DEM_DIR") + "/sf_north.dem") &&
    FileExists(Env("MINIBAY_OSM_DIR") + "/tiles/14/2621/6331.pbf");
}
}

int TestMiniBayWebExport(int, char*[])
{
  if (!HaveData())
  {
    std::cerr << "world data not found (MINIBAY_SRTM_DIR, MINIBAY_DEM_DIR, MINIBAY_OSM_DIR); skipping\n";
    return minibay_test::Skip;
  }
  const std::string scene = minibay_test::Env("MINIBAY_SOURCE_DIR") + "/Testing/Web/downtown.json";
  const fs::path dir = minibay_test::Temp("web/downtown");
  fs::create_directories(dir.parent_path());

  vtkNew<vtkMiniBayWebExporter> exporter;
  exporter->SetSceneFile(scene.c_str());
  exporter->SetOutputDirectory(dir.string().c_str());
  exporter->SetMaxZoom(14);
  exporter->SetLonLatBox(-122.43, 37.77, -122.37, 37.815);
  exporter->SetImageSize(640, 360);
  const auto start = std::chrono::steady_clock::now();
  MINIBAY_CHECK(exporter->Write());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "exported " << exporter->GetNumberOfTiles() << " tiles, "
            << exporter->GetNumberOfBytes() / 1048576.0 << " MiB in " << seconds << " s\n";
  for (int i = 0; i < exporter->GetNumberOfWarnings(); ++i)
  {
    std::cout << "warning: " << exporter->GetWarning(i) << "\n";
  }

  const nlohmann::json tileset = ReadJson(dir / "tileset.json");
  MINIBAY_CHECK(tileset.is_object());
  MINIBAY_CHECK(tileset["asset"]["version"] == "1.1");
  const auto& root = tileset["root"];
  MINIBAY_CHECK(root["refine"] == "REPLACE");
  MINIBAY_CHECK(!root.contains("content"));
  // The root frame: east, north and up at the origin (-122.4375, 37.75, 0) on WGS84.
  const auto& t = root["transform"];
  MINIBAY_CHECK(t.size() == 16);
  double ecef[3];
  GeographicLib::Geocentric::WGS84().Forward(37.75, -122.4375, 0.0, ecef[0], ecef[1], ecef[2]);
  for (int c = 0; c < 3; ++c)
  {
    MINIBAY_CHECK(std::abs(t[12 + c].get<double>() - ecef[c]) < 0.01); // 1 cm
  }
  const double lon = -122.4375 * M_PI / 180, lat = 37.75 * M_PI / 180;
  const double east[3] = { -std::sin(lon), std::cos(lon), 0 };
  const double up[3] = { std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat) };
  for (int c = 0; c < 3; ++c)
  {
    MINIBAY_CHECK(std::abs(t[c].get<double>() - east[c]) < 1e-9);
    MINIBAY_CHECK(std::abs(t[8 + c].get<double>() - up[c]) < 1e-9);
  }
  int contents = 0;
  MINIBAY_CHECK(CheckTile(root, dir, tileset["geometricError"].get<double>(), contents));
  MINIBAY_CHECK(contents == exporter->GetNumberOfTiles());
  MINIBAY_CHECK(contents >= 8); // z12 to z14 over a 3 x 3 z14-tile box
  const nlohmann::json page = ReadJson(dir / "scene.json");
  MINIBAY_CHECK(page["size"][0] == 640 && page["size"][1] == 360);
  MINIBAY_CHECK(std::abs(page["camera"]["eye"]["alt"].get<double>() - 1500) < 1e-9);
  MINIBAY_CHECK(page["camera"]["eye"]["enu"][2].get<double>() > 1400); // up, within the Earth's fall over 4 km
  return EXIT_SUCCESS;
}
