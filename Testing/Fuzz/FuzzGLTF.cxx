// SPDX-License-Identifier: BSD-3-Clause
// Fuzz target: the glTF reader (vtkMiniBayGLTFModelReader: its checks, then
// VTK's vtkGLTFDocumentLoader). Inputs starting with the .glb magic are read
// as .glb, others as .gltf (the reader picks by extension, like a user's file).
#include "MiniBayFuzzUtilities.h"

#include <vtkMiniBayGLTFModelReader.h>
#include <vtkNew.h>

#include <cstring>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const bool quiet = (minibay::fuzz::QuietVTK(), true);
  (void)quiet;
  const bool glb = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  const std::string file = minibay::fuzz::WriteInput(data, size, glb ? ".glb" : ".gltf");
  vtkNew<vtkMiniBayGLTFModelReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  return 0;
}
