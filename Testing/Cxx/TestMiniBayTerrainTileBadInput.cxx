// SPDX-License-Identifier: BSD-3-Clause
// vtkMiniBayTerrainTileSource on bad requests: a key outside the pyramid,
// no model and no files, a missing file, an invalid origin. Each fails the
// request with one error naming the parameter or the file, and an empty
// output; the clamps keep the properties in range.
#include "MiniBayFailedRequest.h"
#include "MiniBayTestUtilities.h"

#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkMiniBayTerrainTileSource.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkTestErrorObserver.h"

#include <functional>
#include <string>
#include <vector>

namespace
{
bool ExpectFailure(const std::function<void(vtkMiniBayTerrainTileSource*)>& setup,
  const std::vector<std::string>& words)
{
  vtkNew<vtkMiniBayTerrainTileSource> source;
  setup(source);
  return minibay_test::ExpectFailedRequest(source, words);
}
}

int TestMiniBayTerrainTileBadInput(int, char*[])
{
  int failures = 0;
  const std::string missing = minibay_test::Temp("no_such_terrain.hgt");
  const std::string srtm = minibay_test::Env("MINIBAY_SRTM_DIR") + "/N37W123.hgt";
  auto files = [&](vtkMiniBayTerrainTileSource* s) {
    if (minibay_test::FileExists(srtm))
    {
      s->AddFileName(srtm.c_str());
    }
    else
    {
      s->AddFileName(missing.c_str());
    }
  };
  failures += !ExpectFailure([&](vtkMiniBayTerrainTileSource* s) {
    files(s);
    s->SetTile(2, 5, 1);
  }, { "TileX", "2/5/1", "outside the tile pyramid" });
  failures += !ExpectFailure([&](vtkMiniBayTerrainTileSource* s) {
    files(s);
    s->SetTile(3, 1, 8);
  }, { "TileY", "3/1/8" });
  failures += !ExpectFailure([](vtkMiniBayTerrainTileSource* s) { s->SetTile(12, 654, 1583); },
    { "FileNames", "no elevation file" });
  failures += !ExpectFailure([&](vtkMiniBayTerrainTileSource* s) {
    s->AddFileName(missing.c_str());
    s->SetTile(12, 654, 1583);
  }, { missing, "no such file" });
  failures += !ExpectFailure([&](vtkMiniBayTerrainTileSource* s) {
    files(s);
    s->SetOrigin(0.0, 89.0, 0.0);
  }, { "Origin" });

  // The clamps.
  vtkNew<vtkMiniBayTerrainTileSource> source;
  source->SetTileZ(30);
  MINIBAY_CHECK(source->GetTileZ() == 24);
  source->SetTileX(-3);
  MINIBAY_CHECK(source->GetTileX() == 0);
  source->SetGridSize(1);
  MINIBAY_CHECK(source->GetGridSize() == 2);
  source->SetGridSize(100000);
  MINIBAY_CHECK(source->GetGridSize() == 512);
  source->SetSkirtDepth(-1.0);
  MINIBAY_CHECK(source->GetSkirtDepth() == 0.0);
  MINIBAY_CHECK(source->GetGridSize() == 512);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
