// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayTrainCars.h"

#include "MiniBayModelParts.h"

#include <vtkAppendPolyData.h>
#include <vtkCellData.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkMath.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkMiniBayTrainCars);

//------------------------------------------------------------------------------
vtkMiniBayTrainCars::vtkMiniBayTrainCars()
{
  this->SetNumberOfInputPorts(2);
}

//------------------------------------------------------------------------------
int vtkMiniBayTrainCars::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
  }
  return 1;
}

namespace
{
/// A model part already in scene axes, with only its geometry, normals and colors.
vtkSmartPointer<vtkPolyData> ColoredPart(vtkPolyData* out)
{
  // The part's colors: its own point Colors (vtkMiniBayGLTFModelReader's),
  // else its BaseColor on every point.
  vtkSmartPointer<vtkDataArray> colors = out->GetPointData()->GetArray("Colors");
  if (!colors || colors->GetNumberOfComponents() < 3)
  {
    double rgba[4] = { 0.8, 0.8, 0.8, 1.0 };
    if (vtkDataArray* bc = out->GetFieldData()->GetArray("BaseColor"))
    {
      bc->GetTuple(0, rgba);
    }
    vtkNew<vtkUnsignedCharArray> base;
    base->SetName("Colors");
    base->SetNumberOfComponents(3);
    base->SetNumberOfTuples(out->GetNumberOfPoints());
    unsigned char c[3];
    for (int k = 0; k < 3; ++k)
    {
      c[k] = static_cast<unsigned char>(vtkMath::ClampValue(rgba[k], 0.0, 1.0) * 255.0 + 0.5);
    }
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      base->SetTypedTuple(i, c);
    }
    colors = base;
  }
  // Only geometry, normals and colors travel to the copies.
  vtkSmartPointer<vtkDataArray> normals = out->GetPointData()->GetNormals();
  out->GetPointData()->Initialize();
  if (normals)
  {
    out->GetPointData()->SetNormals(normals);
  }
  out->GetPointData()->AddArray(colors);
  out->GetCellData()->Initialize();
  out->GetFieldData()->Initialize();
  return out;
}

/// The model's polydata parts in scene axes and meters, as one polydata (nullptr if it has none).
vtkSmartPointer<vtkPolyData> ModelInSceneAxes(vtkDataObject* model, int modelAxes, double scale)
{
  vtkNew<vtkAppendPolyData> parts;
  for (const auto& part : minibay::ModelPartsInSceneAxes(model, modelAxes, scale))
  {
    parts->AddInputData(ColoredPart(part));
  }
  if (parts->GetNumberOfInputConnections(0) == 0)
  {
    return nullptr;
  }
  parts->Update();
  auto car = vtkSmartPointer<vtkPolyData>::New();
  car->ShallowCopy(parts->GetOutput());
  return car;
}

/**
 * The car model at car point i: turned by its orientation quaternion, moved
 * to the point, with the point's TrainId and CarIndex (when present) on every cell.
 */
vtkSmartPointer<vtkPolyData> CarCopy(vtkPolyData* car, vtkPolyData* cars, vtkIdType i,
  vtkDataArray* orientation, vtkDataArray* trainId, vtkDataArray* carIndex)
{
  double q[4], r[3][3], p[3];
  orientation->GetTuple(i, q);
  vtkMath::QuaternionToMatrix3x3(q, r);
  cars->GetPoint(i, p);
  vtkNew<vtkMatrix4x4> place;
  for (int a = 0; a < 3; ++a)
  {
    for (int b = 0; b < 3; ++b)
    {
      place->SetElement(a, b, r[a][b]);
    }
    place->SetElement(a, 3, p[a]);
  }
  vtkNew<vtkTransform> transform;
  transform->SetMatrix(place);
  vtkNew<vtkTransformPolyDataFilter> tf;
  tf->SetInputData(car);
  tf->SetTransform(transform);
  tf->Update();
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(tf->GetOutput());
  const vtkIdType n = copy->GetNumberOfCells();
  for (auto [array, name] : { std::make_pair(trainId, "TrainId"), std::make_pair(carIndex, "CarIndex") })
  {
    if (!array)
    {
      continue;
    }
    vtkNew<vtkIntArray> ids;
    ids->SetName(name);
    ids->SetNumberOfTuples(n);
    ids->FillValue(static_cast<int>(array->GetTuple1(i)));
    copy->GetCellData()->AddArray(ids);
  }
  return copy;
}
}

//------------------------------------------------------------------------------
int vtkMiniBayTrainCars::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* cars = vtkPolyData::GetData(inputVector[0], 0);
  vtkDataObject* model = vtkDataObject::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!cars || !model)
  {
    vtkErrorMacro("Both the cars (input 0) and the car model (input 1) are required.");
    return 0;
  }
  if (!minibay::TrainCarsParameters::Scale.Accepts(this->Scale))
  {
    vtkErrorMacro("Scale must be > 0 (got " << this->Scale << ").");
    return 0;
  }
  vtkDataArray* orientation = cars->GetPointData()->GetArray("Orientation");
  if (cars->GetNumberOfPoints() > 0 && (!orientation || orientation->GetNumberOfComponents() != 4))
  {
    vtkErrorMacro("The cars need an 'Orientation' point array of quaternions (4 components), "
                  "as vtkMiniBayTrainSource makes.");
    return 0;
  }

  // The model's parts in scene axes and meters.
  vtkSmartPointer<vtkPolyData> car = ModelInSceneAxes(model, this->ModelAxes, this->Scale);
  if (!car)
  {
    vtkErrorMacro("The car model has no polydata part.");
    return 0;
  }
  if (car->GetNumberOfPolys() + car->GetNumberOfStrips() == 0)
  {
    vtkErrorMacro("The car model has no polygons.");
    return 0;
  }

  // One copy per car point.
  vtkDataArray* trainId = cars->GetPointData()->GetArray("TrainId");
  vtkDataArray* carIndex = cars->GetPointData()->GetArray("CarIndex");
  vtkNew<vtkAppendPolyData> all;
  for (vtkIdType i = 0; i < cars->GetNumberOfPoints(); ++i)
  {
    all->AddInputData(CarCopy(car, cars, i, orientation, trainId, carIndex));
  }
  if (all->GetNumberOfInputConnections(0) > 0)
  {
    all->Update();
    output->ShallowCopy(all->GetOutput());
  }
  else
  {
    output->Initialize();
  }
  output->GetFieldData()->PassData(cars->GetFieldData()); // the scene frame
  return 1;
}

//------------------------------------------------------------------------------
void vtkMiniBayTrainCars::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ModelAxes: " << (this->ModelAxes == 0 ? "GLTF_Y_UP" : "Z_UP") << "\n";
  os << indent << "Scale: " << this->Scale << "\n";
}
