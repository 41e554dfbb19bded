// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayCarGlyphs.h"

#include "MiniBayModelParts.h"
#include "MiniBayModelsSection.h"

#include <vtkCubeSource.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkMiniBayModelPlacement.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkRenderer.h>

namespace minibay
{
namespace
{
/// A model part in scene axes as a car part: its geometry without scalars, and its base color.
CarPart ToCarPart(vtkPolyData* part)
{
  part->GetPointData()->SetScalars(nullptr);
  double rgba[4] = { 0.8, 0.8, 0.8, 1.0 };
  if (vtkDataArray* bc = part->GetFieldData()->GetArray("BaseColor"))
  {
    bc->GetTuple(0, rgba);
  }
  return { part, { { rgba[0], rgba[1], rgba[2] } } };
}
}

std::vector<CarPart> CarModelParts(vtkDataObject* model, double scale)
{
  std::vector<CarPart> parts;
  for (const auto& part :
    ModelPartsInSceneAxes(model, vtkMiniBayModelPlacement::GLTF_Y_UP, scale))
  {
    parts.push_back(ToCarPart(part));
  }
  return parts;
}

CarPart CarBoxPart(double length, double scale)
{
  vtkNew<vtkCubeSource> box;
  box->SetXLength(3.2 * scale);
  box->SetYLength(length * scale);
  box->SetZLength(3.6 * scale);
  box->SetCenter(0, 0, 1.8 * scale);
  box->Update();
  return { box->GetOutput(), { { 0.85, 0.86, 0.88 } } };
}

vtkSmartPointer<vtkGlyph3DMapper> NewCarGlyphMapper(vtkPolyData* shape)
{
  auto mapper = vtkSmartPointer<vtkGlyph3DMapper>::New();
  mapper->SetSourceData(shape);
  mapper->OrientOn();
  mapper->SetOrientationModeToQuaternion();
  mapper->SetOrientationArray("Orientation");
  mapper->ScalingOff();
  return mapper;
}

vtkSmartPointer<vtkActor> AddCarActor(vtkGlyph3DMapper* mapper, vtkRenderer* renderer)
{
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  ModelsSection::ApplyStockLighting(actor);
  renderer->AddActor(actor);
  return actor;
}
}
