// SPDX-License-Identifier: BSD-3-Clause
// Fuzz target: the map-layer reader (vtkMiniBayMapLayerReader: GDAL/OGR's
// GeoJSON driver behind it, MiniBay's ring and attribute checks) and the
// building extrusion (vtkMiniBayBuildings) of what it reads, on a flat terrain.
#include "MiniBayFuzzUtilities.h"

#include <vtkMiniBayBuildings.h>
#include <vtkMiniBayMapLayerReader.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPolyData.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const bool quiet = (minibay::fuzz::QuietVTK(), true);
  (void)quiet;
  const std::string file = minibay::fuzz::WriteInput(data, size, ".geojson");
  vtkNew<vtkMiniBayMapLayerReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkPolyData* layer = reader->GetOutput();
  if (!layer || layer->GetNumberOfCells() == 0 || layer->GetNumberOfCells() > 10000)
  {
    return 0;
  }
  vtkNew<vtkPlaneSource> ground;
  ground->SetOrigin(-20000, -20000, 0);
  ground->SetPoint1(20000, -20000, 0);
  ground->SetPoint2(-20000, 20000, 0);
  ground->SetResolution(8, 8);
  vtkNew<vtkMiniBayBuildings> buildings;
  buildings->SetInputConnection(reader->GetOutputPort());
  buildings->SetTerrainConnection(ground->GetOutputPort());
  buildings->Update();
  return 0;
}
