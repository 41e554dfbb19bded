// SPDX-License-Identifier: BSD-3-Clause
// Fuzz target: the OpenVDB reader (vtkMiniBayVDBReader: its checks of the
// file's structure, then OpenVDB's stream reader and the dense copy).
#include "MiniBayFuzzUtilities.h"

#include <vtkMiniBayVDBReader.h>
#include <vtkNew.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const bool quiet = (minibay::fuzz::QuietVTK(), true);
  (void)quiet;
  const std::string file = minibay::fuzz::WriteInput(data, size, ".vdb");
  vtkNew<vtkMiniBayVDBReader> reader;
  reader->SetFileName(file.c_str());
  reader->SetGridName("");
  reader->SetMemoryBudget(64); // MiB of dense image: a fuzzer's rss limit is 2 GiB
  reader->Update();
  return 0;
}
