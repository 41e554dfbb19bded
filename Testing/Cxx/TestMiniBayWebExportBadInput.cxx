// SPDX-License-Identifier: BSD-3-Clause
// The web export refuses bad input with one line naming the parameter or
// file, and leaves the output folder as it was: no world, an absurd
// MaxZoom, a box outside the world, a folder that is not an export, a
// missing parent folder. Needs no data: each is refused before any tile.
#include "MiniBayTestUtilities.h"
#include "vtkMiniBayWebExporter.h"

#include <vtkNew.h>
#include <vtkObject.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

namespace fs = std::filesystem;

namespace
{
/// Whether Write() fails with a message holding `expected`, on one line.
bool Fails(vtkMiniBayWebExporter* exporter, const std::string& expected)
{
  if (exporter->Write())
  {
    std::cerr << "Write() succeeded; expected: " << expected << "\n";
    return false;
  }
  const std::string message = exporter->GetErrorMessage();
  std::cout << "refused: " << message << "\n";
  return message.find(expected) != std::string::npos && message.find('\n') == std::string::npos;
}
}

int TestMiniBayWebExportBadInput(int, char*[])
{
  vtkObject::GlobalWarningDisplayOff(); // the messages are checked, not printed twice
  const std::string source = minibay_test::Env("MINIBAY_SOURCE_DIR");
  const fs::path tmp = minibay_test::Temp("web/bad");
  fs::remove_all(tmp);
  fs::create_directories(tmp);

  vtkNew<vtkMiniBayWebExporter> exporter;
  exporter->SetOutputDirectory((tmp / "out").string().c_str());
  MINIBAY_CHECK(Fails(exporter, "SceneFile: not set"));

  exporter->SetSceneFile((source + "/Testing/Web/noworld.json").c_str());
  MINIBAY_CHECK(Fails(exporter, "noworld.json: no world section"));
  MINIBAY_CHECK(!fs::exists(tmp / "out"));

  exporter->SetSceneFile((source + "/Testing/Web/downtown.json").c_str());
  exporter->SetMaxZoom(40);
  MINIBAY_CHECK(Fails(exporter, "MaxZoom: 40 is outside [0, 16]"));
  exporter->SetMaxZoom(-1);
  MINIBAY_CHECK(Fails(exporter, "MaxZoom: -1 is outside [0, 16]"));
  exporter->SetMaxZoom(12);
  exporter->SetLonLatBox(10, 10, 5, 5);
  MINIBAY_CHECK(Fails(exporter, "LonLatBox: expected west < east"));
  exporter->SetLonLatBox(0, 0, 0, 0);

  // A folder holding something else is not replaced.
  fs::create_directories(tmp / "notes");
  std::ofstream(tmp / "notes" / "keep.txt") << "mine\n";
  exporter->SetOutputDirectory((tmp / "notes").string().c_str());
  MINIBAY_CHECK(Fails(exporter, "not empty and holds no tileset.json"));
  MINIBAY_CHECK(fs::exists(tmp / "notes" / "keep.txt"));
  exporter->SetOutputDirectory((tmp / "missing" / "out").string().c_str());
  MINIBAY_CHECK(Fails(exporter, "its parent folder does not exist"));
  exporter->SetOutputDirectory((tmp / "notes" / "keep.txt").string().c_str());
  MINIBAY_CHECK(Fails(exporter, "exists and is not a folder"));
  // Nothing but what the test made is left (no temporary folder).
  int entries = 0;
  for (const auto& e : fs::directory_iterator(tmp))
  {
    entries += e.path().filename().string()[0] == '.' ? 100 : 1;
  }
  MINIBAY_CHECK(entries == 1);
  return EXIT_SUCCESS;
}
