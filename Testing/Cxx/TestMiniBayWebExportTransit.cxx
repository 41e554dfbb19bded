// SPDX-License-Identifier: BSD-3-Clause
// The web export of a world with transit (Testing/Web/transit.json: BART's
// network from its GTFS feed over San Francisco's world, the roots at z12):
// transit.glb holds the lines (one triangle primitive "transit" with the
// route colors as COLOR_0), a child of the root with geometric error 0 whose
// box lies inside the root's. Its folder feeds TestMiniBayWebValidateTransit
// (fixture web_transit). Skips (125) without the world's data or the feed.
#include "MiniBayTestUtilities.h"
#include "vtkMiniBayWebExporter.h"

#include <vtkNew.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace fs = std::filesystem;

namespace
{
/// The JSON chunk of a GLB (null when it is none).
nlohmann::json GlbJson(const fs::path& file)
{
  std::ifstream in(file, std::ios::binary);
  char header[20];
  in.read(header, 20);
  std::uint32_t length = 0;
  std::memcpy(&length, header + 12, 4);
  if (!in || std::memcmp(header, "glTF", 4) != 0 || length > fs::file_size(file))
  {
    return nullptr;
  }
  std::string json(length, '\0');
  in.read(&json[0], length);
  return nlohmann::json::parse(json, nullptr, false);
}
}

int TestMiniBayWebExportTransit(int, char*[])
{
  using minibay_test::Env;
  using minibay_test::FileExists;
  if (!FileExists(Env("MINIBAY_SRTM_DIR") + "/N37W123.hgt") ||
    !FileExists(Env("MINIBAY_DEM_DIR") + "/sf_north.dem") ||
    !FileExists(Env("MINIBAY_GTFS_DIR") + "/bart-2018.zip"))
  {
    std::cerr << "world data or BART's feed not found (MINIBAY_SRTM_DIR, MINIBAY_DEM_DIR, MINIBAY_GTFS_DIR); skipping\n";
    return minibay_test::Skip;
  }
  const fs::path dir = minibay_test::Temp("web/transit");
  fs::create_directories(dir.parent_path());
  vtkNew<vtkMiniBayWebExporter> exporter;
  exporter->SetSceneFile((Env("MINIBAY_SOURCE_DIR") + "/Testing/Web/transit.json").c_str());
  exporter->SetOutputDirectory(dir.string().c_str());
  exporter->SetMaxZoom(12);
  MINIBAY_CHECK(exporter->Write());
  std::cout << exporter->GetNumberOfTiles() << " contents, " << exporter->GetNumberOfBytes() / 1048576.0
            << " MiB\n";

  std::ifstream in(dir / "tileset.json");
  const nlohmann::json tileset = nlohmann::json::parse(in, nullptr, false);
  MINIBAY_CHECK(tileset.is_object());
  const auto& root = tileset["root"];
  const nlohmann::json* transit = nullptr;
  for (const auto& child : root["children"])
  {
    if (child.contains("content") && child["content"]["uri"] == "transit.glb")
    {
      transit = &child;
    }
  }
  MINIBAY_CHECK(transit != nullptr);
  MINIBAY_CHECK((*transit)["geometricError"].get<double>() == 0.0);
  const auto& box = (*transit)["boundingVolume"]["box"], rootBox = root["boundingVolume"]["box"];
  for (int c = 0; c < 3; ++c)
  {
    MINIBAY_CHECK(std::abs(box[c].get<double>() - rootBox[c].get<double>()) + box[3 + 4 * c].get<double>() <=
      rootBox[3 + 4 * c].get<double>() + 1e-6);
  }
  const nlohmann::json glb = GlbJson(dir / "transit.glb");
  MINIBAY_CHECK(glb.is_object());
  MINIBAY_CHECK(glb["materials"][0]["name"] == "transit");
  const auto& prim = glb["meshes"][0]["primitives"][0];
  MINIBAY_CHECK(prim.contains("attributes") && prim["attributes"].contains("COLOR_0"));
  // BART's network reaches beyond the world's box: tens of kilometres of ribbons.
  const int triangles = glb["accessors"][prim["indices"].get<int>()]["count"].get<int>() / 3;
  std::cout << triangles << " transit triangles\n";
  MINIBAY_CHECK(triangles > 1000);
  return EXIT_SUCCESS;
}
