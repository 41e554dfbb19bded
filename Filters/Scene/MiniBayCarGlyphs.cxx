// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayCarGlyphs.h"

#include "MiniBayModelsSection.h"

#include <vtkCompositeDataIterator.h>
#include <vtkCompositeDataSet.h>
#include <vtkCubeSource.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkMiniBayModelPlacement.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkRenderer.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>

namespace minibay
{
namespace
{
CarPart PartInSceneAxes(vtkPolyData* part, vtkTransform* toScene)
{
  vtkNew<vtkTransformPolyDataFilter> tf;
  tf->SetInputData(part);
  tf->SetTransform(toScene);
  tf->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(tf->GetOutput());
  out->GetPointData()->SetScalars(nullptr);
  double rgba[4] = { 0.8, 0.8, 0.8, 1.0 };
  if (vtkDataArray* bc = part->GetFieldData()->GetArray("BaseColor"))
  {
    bc->GetTuple(0, rgba);
  }
  return { out, { { rgba[0], rgba[1], rgba[2] } } };
}
}

std::vector<CarPart> CarModelParts(vtkDataObject* model, double scale)
{
  vtkNew<vtkTransform> toScene;
  vtkMiniBayModelPlacement::SceneAxesTransform(vtkMiniBayModelPlacement::GLTF_Y_UP, scale, toScene);
  std::vector<CarPart> parts;
  if (auto* composite = vtkCompositeDataSet::SafeDownCast(model))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(composite->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      if (auto* part = vtkPolyData::SafeDownCast(it->GetCurrentDataObject()))
      {
        parts.push_back(PartInSceneAxes(part, toScene));
      }
    }
  }
  else if (auto* part = vtkPolyData::SafeDownCast(model))
  {
    parts.push_back(PartInSceneAxes(part, toScene));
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
