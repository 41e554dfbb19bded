// SPDX-License-Identifier: BSD-3-Clause
// Fuzz target: the USGS DEM parser (minibay::ReadUSGSDEM) and the terrain
// mosaic (vtkMiniBayTerrainSource: grid checks, mosaic, void filling, mesh).
#include "MiniBayFuzzUtilities.h"
#include "MiniBayUSGSDEM.h"

#include <vtkMiniBayTerrainSource.h>
#include <vtkNew.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const bool quiet = (minibay::fuzz::QuietVTK(), true);
  (void)quiet;
  const std::string file = minibay::fuzz::WriteInput(data, size, ".dem");
  minibay::USGSDEM dem;
  std::string error;
  if (!minibay::ReadUSGSDEM(file, dem, error))
  {
    return 0;
  }
  vtkNew<vtkMiniBayTerrainSource> terrain;
  terrain->AddFileName(file.c_str());
  terrain->SetTargetTriangleCount(0);
  terrain->Update();
  return 0;
}
