// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayCarGlyphs.h"

#include "MiniBayModelParts.h"
#include "MiniBayModelsSection.h"

#include <vtkBoundingBox.h>
#include <vtkCubeSource.h>
#include <vtkMassProperties.h>
#include <vtkTriangleFilter.h>
#include <vtkUnsignedCharArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkMiniBayModelPlacement.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <string>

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

CarPart CarProxyPart(const std::vector<CarPart>& parts)
{
  vtkBoundingBox bounds;
  std::array<double, 3> color = { { 0.0, 0.0, 0.0 } };
  double area = 0.0;
  for (const auto& part : parts)
  {
    bounds.AddBounds(part.Shape->GetBounds());
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputData(part.Shape);
    vtkNew<vtkMassProperties> mass;
    mass->SetInputConnection(triangles->GetOutputPort());
    mass->Update();
    const double a = mass->GetSurfaceArea();
    area += a;
    for (int c = 0; c < 3; ++c)
    {
      color[c] += a * part.Color[c];
    }
  }
  for (int c = 0; c < 3; ++c)
  {
    color[c] = area > 0.0 ? color[c] / area : 0.8;
  }
  double b[6];
  bounds.GetBounds(b);
  vtkNew<vtkCubeSource> box;
  box->SetBounds(b);
  box->Update();
  return { box->GetOutput(), color };
}

void AddCarTints(vtkPolyData* cars, const std::vector<std::array<double, 3>>& colors, double tint)
{
  vtkDataArray* route = cars->GetPointData()->GetArray("RouteColor");
  const vtkIdType n = cars->GetNumberOfPoints();
  for (size_t p = 0; p < colors.size(); ++p)
  {
    vtkNew<vtkUnsignedCharArray> out;
    out->SetName(("Tint" + std::to_string(p)).c_str());
    out->SetNumberOfComponents(3);
    out->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      double rc[3] = { 0.0, 0.0, 0.0 };
      if (route)
      {
        route->GetTuple(i, rc);
      }
      for (int c = 0; c < 3; ++c)
      {
        const double v = (1.0 - tint) * colors[p][c] + tint * rc[c] / 255.0;
        out->SetValue(3 * i + c, static_cast<unsigned char>(std::clamp(v, 0.0, 1.0) * 255.0 + 0.5));
      }
    }
    cars->GetPointData()->AddArray(out);
  }
}

vtkSmartPointer<vtkGlyph3DMapper> NewScaledCarGlyphMapper(vtkPolyData* shape)
{
  vtkSmartPointer<vtkGlyph3DMapper> mapper = NewCarGlyphMapper(shape);
  mapper->ScalingOn();
  mapper->SetScaleModeToScaleByMagnitude();
  mapper->SetScaleArray("Scale");
  mapper->SetScaleFactor(1.0);
  return mapper;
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
