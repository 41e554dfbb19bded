// SPDX-License-Identifier: BSD-3-Clause
// Fuzz target: the map-layer reader (vtkMiniBayMapLayerReader: GDAL/OGR's
// GeoJSON driver behind it, MiniBay's ring and attribute checks) and the
// building extrusion (vtkMiniBayBuildings) of what it reads, on a flat terrain.
#include "MiniBayFuzzUtilities.h"

#include "MiniBayFuzzBuildings.h"

#include <vtkMiniBayMapLayerReader.h>
#include <vtkNew.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const bool quiet = (minibay::fuzz::QuietVTK(), true);
  (void)quiet;
  const std::string file = minibay::fuzz::WriteInput(data, size, ".geojson");
  vtkNew<vtkMiniBayMapLayerReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  minibay::fuzz::ExtrudeBuildings(reader);
  return 0;
}
