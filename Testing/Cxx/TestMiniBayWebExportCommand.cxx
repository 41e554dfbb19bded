// SPDX-License-Identifier: BSD-3-Clause
// `minibay export`'s work (Apps/minibay/MiniBayExport): a bad option or
// scene exits 1 with exactly one line naming it ("minibay: error: ...") and
// writes nothing. Needs no data: each is refused before any tile is built.
#include "MiniBayExport.h"
#include "MiniBayTestUtilities.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace
{
/// Whether RunExport exits 1 with one stderr line holding `expected`.
bool FailsWith(const minibay::ExportOptions& o, const std::string& expected)
{
  std::ostringstream captured;
  std::streambuf* old = std::cerr.rdbuf(captured.rdbuf());
  const int code = minibay::RunExport(o, true);
  std::cerr.rdbuf(old);
  const std::string text = captured.str();
  std::cout << "exit " << code << ": " << text;
  const auto lines = std::count(text.begin(), text.end(), '\n');
  return code == 1 && lines == 1 && text.rfind("minibay: error: ", 0) == 0 &&
    text.find(expected) != std::string::npos;
}
}

int TestMiniBayWebExportCommand(int, char*[])
{
  const std::string source = minibay_test::Env("MINIBAY_SOURCE_DIR");
  const fs::path out = minibay_test::Temp("web/command");
  fs::remove_all(out);
  minibay::ExportOptions o;
  o.Scene = source + "/Testing/Web/downtown.json";
  MINIBAY_CHECK(FailsWith(o, "--web: the output folder is required"));
  o.Web = out.string();
  o.Size = "640by360";
  MINIBAY_CHECK(FailsWith(o, "--size: expected WxH"));
  o.Size = "640x360";
  o.Box = { 1, 2, 3 };
  MINIBAY_CHECK(FailsWith(o, "--box: expected west south east north"));
  o.Box.clear();
  o.MaxZoom = 99;
  MINIBAY_CHECK(FailsWith(o, "MaxZoom: 99 is outside [0, 16]"));
  o.MaxZoom = 12;
  o.MaxTiles = 0;
  MINIBAY_CHECK(FailsWith(o, "--max-tiles: 0 is outside"));
  o.MaxTiles = 4096;
  o.Scene = source + "/Testing/Web/noworld.json";
  MINIBAY_CHECK(FailsWith(o, "noworld.json: no world section"));
  o.Scene = source + "/Testing/Web/missing.json";
  MINIBAY_CHECK(FailsWith(o, "missing.json"));
  MINIBAY_CHECK(!fs::exists(out));
  return EXIT_SUCCESS;
}
