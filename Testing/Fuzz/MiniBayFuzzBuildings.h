// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayFuzzBuildings.h
 * @brief The map targets' second stage: what a layer reader read, extruded
 * as buildings on a flat 40 km terrain (vtkMiniBayBuildings).
 */
#ifndef MiniBayFuzzBuildings_h
#define MiniBayFuzzBuildings_h

#include <vtkMiniBayBuildings.h>
#include <vtkMiniBayMapLayerReader.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPolyData.h>

namespace minibay
{
namespace fuzz
{
/// Extrude the reader's output, if it read something and not too much (10,000 cells).
inline void ExtrudeBuildings(vtkMiniBayMapLayerReader* reader)
{
  vtkPolyData* layer = reader->GetOutput();
  if (!layer || layer->GetNumberOfCells() == 0 || layer->GetNumberOfCells() > 10000)
  {
    return;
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
}
}
}

#endif
