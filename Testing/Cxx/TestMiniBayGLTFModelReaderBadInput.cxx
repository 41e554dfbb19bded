// SPDX-License-Identifier: BSD-3-Clause
// Missing, truncated and corrupt glTF files, and one that needs an extension
// VTK cannot load: each a failed request with one error naming the file.
#include "MiniBayGLTFTestFiles.h"
#include "MiniBayModelsTestUtilities.h"
#include "MiniBayTestUtilities.h"

#include "vtkExecutive.h"
#include "vtkMiniBayGLBWriter.h"
#include "vtkMiniBayGLTFModelReader.h"
#include "vtkNew.h"
#include "vtkTestErrorObserver.h"

#include <fstream>
#include <iterator>
#include <vector>

int TestMiniBayGLTFModelReaderBadInput(int, char*[])
{
  using namespace minibay_test;
  MINIBAY_CHECK(ReadFails(Temp("no-such-model.glb"), "not found"));

  // A good .glb, then cut in half.
  const double grey[4] = { 0.5, 0.5, 0.5, 1 };
  const std::string good = Temp("TestBadInputGood.glb");
  vtkNew<vtkMiniBayGLBWriter> writer;
  writer->SetInputData(Box(1, 1, 1, grey));
  writer->SetFileName(good.c_str());
  MINIBAY_CHECK(writer->Write() == 1);
  std::ifstream in(good, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string truncated = Temp("TestBadInputTruncated.glb");
  WriteFile(truncated, bytes.substr(0, bytes.size() / 2));
  MINIBAY_CHECK(ReadFails(truncated, "truncated"));

  // Corrupt JSON in a .gltf, and a .glb whose JSON chunk is garbage.
  const std::string corrupt = Temp("TestBadInputCorrupt.gltf");
  WriteFile(corrupt, "{ \"asset\": { \"version\": \"2.0\" }, \"meshes\": [ {");
  MINIBAY_CHECK(ReadFails(corrupt, "corrupt"));
  std::string garbled = bytes;
  for (size_t i = 20; i < 60 && i < garbled.size(); ++i)
  {
    garbled[i] = '#';
  }
  const std::string corruptGlb = Temp("TestBadInputCorrupt.glb");
  WriteFile(corruptGlb, garbled);
  MINIBAY_CHECK(ReadFails(corruptGlb, "corrupt"));

  // Not glTF 2.0.
  const std::string old = Temp("TestBadInputVersion.gltf");
  WriteFile(old, "{ \"asset\": { \"version\": \"1.0\" } }");
  MINIBAY_CHECK(ReadFails(old, "asset.version '1.0'"));

  // A required extension VTK's loader lacks is named.
  const std::string draco = Temp("TestBadInputDraco.gltf");
  WriteFile(draco, "{ \"asset\": { \"version\": \"2.0\" }, \"extensionsUsed\": "
               "[\"KHR_draco_mesh_compression\"], \"extensionsRequired\": "
               "[\"KHR_draco_mesh_compression\"], \"meshes\": [] }");
  MINIBAY_CHECK(ReadFails(draco, "KHR_draco_mesh_compression"));

  // An external buffer that is not there.
  const std::string external = Temp("TestBadInputExternal.gltf");
  WriteFile(external, "{ \"asset\": { \"version\": \"2.0\" }, \"buffers\": [ { \"uri\": "
                  "\"missing.bin\", \"byteLength\": 36 } ] }");
  MINIBAY_CHECK(ReadFails(external, "missing.bin"));
  return EXIT_SUCCESS;
}
