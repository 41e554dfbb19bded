// SPDX-License-Identifier: BSD-3-Clause
// Fuzz target: one Mapbox Vector Tile through the map-layer reader's tile
// path (vtkMiniBayMapLayerReader on a folder Zoom/x/y.pbf: its size and
// gzip checks, GDAL's MVT driver on the checked copy in memory, MiniBay's
// ring and attribute checks), then the building extrusion on a flat terrain.
// The input is tile 14/2619/6334 (south-west San Francisco) of layer
// `building`, read over a box inside it.
#include "MiniBayFuzzUtilities.h"

#include "MiniBayFuzzBuildings.h"

#include <vtkMiniBayMapLayerReader.h>
#include <vtkNew.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const bool quiet = (minibay::fuzz::QuietVTK(), true);
  (void)quiet;
  const std::string folder =
    minibay::fuzz::WriteInputInFolder(data, size, "-tiles", "14/2619/6334.pbf");
  vtkNew<vtkMiniBayMapLayerReader> reader;
  reader->SetFileName(folder.c_str());
  reader->SetLayerName("building");
  reader->SetZoom(14);
  reader->SetLonLatBox(-122.452, 37.737, -122.433, 37.752);
  reader->SetOrigin(-122.4375, 37.75, 0.0);
  reader->Update();
  minibay::fuzz::ExtrudeBuildings(reader);
  return 0;
}
