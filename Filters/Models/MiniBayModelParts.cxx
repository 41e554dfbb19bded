// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayModelParts.h"

#include "vtkMiniBayModelPlacement.h"

#include <vtkCompositeDataIterator.h>
#include <vtkCompositeDataSet.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>

namespace minibay
{
namespace
{
vtkSmartPointer<vtkPolyData> Transformed(vtkPolyData* part, vtkTransform* toScene)
{
  vtkNew<vtkTransformPolyDataFilter> tf;
  tf->SetInputData(part);
  tf->SetTransform(toScene);
  tf->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(tf->GetOutput());
  out->GetFieldData()->ShallowCopy(part->GetFieldData());
  return out;
}
}

std::vector<vtkSmartPointer<vtkPolyData>> ModelPartsInSceneAxes(
  vtkDataObject* model, int modelAxes, double scale)
{
  vtkNew<vtkTransform> toScene;
  vtkMiniBayModelPlacement::SceneAxesTransform(modelAxes, scale, toScene);
  std::vector<vtkSmartPointer<vtkPolyData>> parts;
  if (auto* composite = vtkCompositeDataSet::SafeDownCast(model))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(composite->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      if (auto* part = vtkPolyData::SafeDownCast(it->GetCurrentDataObject()))
      {
        parts.push_back(Transformed(part, toScene));
      }
    }
  }
  else if (auto* part = vtkPolyData::SafeDownCast(model))
  {
    parts.push_back(Transformed(part, toScene));
  }
  return parts;
}
}
