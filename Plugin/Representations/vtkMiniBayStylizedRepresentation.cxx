// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayStylizedRepresentation.h"

#include "vtkMiniBayStylizedCompositeMapper.h"
#include "vtkMiniBayStylizedShading.h"

#include <vtkCompositeDataIterator.h>
#include <vtkCompositeDataSet.h>
#include <vtkMapper.h>
#include <vtkMiniBayAtmosphere.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkObjectFactory.h>
#include <vtkPVRenderView.h>
#include <vtkRenderer.h>

#include <algorithm>

vtkStandardNewMacro(vtkMiniBayStylizedRepresentation);

vtkMiniBayStylizedRepresentation::vtkMiniBayStylizedRepresentation()
  : Shading(vtkSmartPointer<vtkMiniBayStylizedShading>::New())
{
  // Replace the superclass's mappers by stylized ones sharing one shading.
  this->Mapper->Delete();
  this->LODMapper->Delete();
  auto* mapper = vtkMiniBayStylizedCompositeMapper::New();
  auto* lodMapper = vtkMiniBayStylizedCompositeMapper::New();
  mapper->SetShading(this->Shading);
  lodMapper->SetShading(this->Shading);
  this->Mapper = mapper;
  this->LODMapper = lodMapper;
  // The new mappers need the superclass's pipeline connections and defaults.
  this->SetupDefaults();
}

vtkMiniBayStylizedRepresentation::~vtkMiniBayStylizedRepresentation() = default;

bool vtkMiniBayStylizedRepresentation::AddToView(vtkView* view)
{
  if (auto* rv = vtkPVRenderView::SafeDownCast(view))
  {
    this->ViewRenderer = rv->GetRenderer();
    vtkMiniBayAtmosphere::GetOrCreate(this->ViewRenderer);
    this->UpdateHazeRequest();
  }
  return this->Superclass::AddToView(view);
}

bool vtkMiniBayStylizedRepresentation::RemoveFromView(vtkView* view)
{
  if (auto* air = vtkMiniBayAtmosphere::GetFromRenderer(this->ViewRenderer))
  {
    air->RemoveHazeRequest(this);
  }
  this->ViewRenderer = nullptr;
  return this->Superclass::RemoveFromView(view);
}

void vtkMiniBayStylizedRepresentation::UpdateHazeRequest()
{
  if (auto* air = vtkMiniBayAtmosphere::GetFromRenderer(this->ViewRenderer))
  {
    air->RequestHaze(this, this->Haze && this->GetVisibility(), this->HazeDensity,
      this->HazeColor, this->HazeHeightFalloff);
  }
}

void vtkMiniBayStylizedRepresentation::SetHaze(bool on)
{
  this->Haze = on;
  this->UpdateHazeRequest();
}

void vtkMiniBayStylizedRepresentation::SetHazeDensity(double density)
{
  const minibay::Parameter& p = minibay::HazeParameters::HazeDensity;
  this->HazeDensity = std::clamp(density, p.Min, p.Max);
  this->UpdateHazeRequest();
}

void vtkMiniBayStylizedRepresentation::SetHazeColor(double r, double g, double b)
{
  this->HazeColor[0] = std::clamp(r, 0.0, 1.0);
  this->HazeColor[1] = std::clamp(g, 0.0, 1.0);
  this->HazeColor[2] = std::clamp(b, 0.0, 1.0);
  this->UpdateHazeRequest();
}

void vtkMiniBayStylizedRepresentation::SetHazeHeightFalloff(double falloff)
{
  const minibay::Parameter& p = minibay::HazeParameters::HazeHeightFalloff;
  this->HazeHeightFalloff = std::clamp(falloff, p.Min, p.Max);
  this->UpdateHazeRequest();
}

namespace
{
// True when the data (a polydata or a composite of them) carries a
// TerrainColors point array of RGB bytes.
bool HasTerrainColors(vtkDataObject* data)
{
  auto isColored = [](vtkDataObject* d) {
    auto* pd = vtkPolyData::SafeDownCast(d);
    auto* colors = pd ? vtkUnsignedCharArray::SafeDownCast(
                          pd->GetPointData()->GetAbstractArray("TerrainColors"))
                      : nullptr;
    return colors && colors->GetNumberOfComponents() == 3;
  };
  if (auto* composite = vtkCompositeDataSet::SafeDownCast(data))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(composite->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      if (isColored(it->GetCurrentDataObject()))
      {
        return true;
      }
    }
    return false;
  }
  return isColored(data);
}
}

void vtkMiniBayStylizedRepresentation::SetUseTerrainColors(bool on)
{
  if (this->UseTerrainColors != on)
  {
    // Picked up by UpdateColoringParameters before the next render.
    this->UseTerrainColors = on;
    this->Modified();
  }
}

void vtkMiniBayStylizedRepresentation::SetMapScalars(int val)
{
  this->MapScalars = val;
  this->Superclass::SetMapScalars(val);
}

void vtkMiniBayStylizedRepresentation::UpdateColoringParameters()
{
  this->Superclass::UpdateColoringParameters();
  for (vtkMapper* mapper : { this->Mapper, this->LODMapper })
  {
    if (this->UseTerrainColors && HasTerrainColors(mapper->GetInputDataObject(0, 0)))
    {
      mapper->SetScalarVisibility(1);
      mapper->SetScalarModeToUsePointFieldData();
      mapper->SelectColorArray("TerrainColors");
      mapper->SetColorModeToDirectScalars();
    }
    else
    {
      // As the superclass left it, with the color mode Map Scalars asks for.
      mapper->SetColorMode(
        this->MapScalars ? VTK_COLOR_MODE_MAP_SCALARS : VTK_COLOR_MODE_DIRECT_SCALARS);
    }
  }
}

void vtkMiniBayStylizedRepresentation::SetStyle(int style)
{
  // Uniform and shader changes need a render, not a pipeline update, so the
  // representation itself is not modified (that would re-run its geometry).
  this->Shading->SetStyle(style);
}

void vtkMiniBayStylizedRepresentation::SetCoincidentOffset(double factor, double units)
{
  if (factor == this->CoincidentOffset[0] && units == this->CoincidentOffset[1])
  {
    return;
  }
  this->CoincidentOffset[0] = factor;
  this->CoincidentOffset[1] = units;
  for (vtkMapper* m : { this->Mapper, this->LODMapper })
  {
    m->SetRelativeCoincidentTopologyPolygonOffsetParameters(factor, units);
    m->SetRelativeCoincidentTopologyLineOffsetParameters(factor, units);
  }
  this->Modified();
}

int vtkMiniBayStylizedRepresentation::GetStyle() const
{
  return this->Shading->GetStyle();
}

void vtkMiniBayStylizedRepresentation::SetCelThresholds(double t0, double t1, double t2)
{
  this->Shading->SetCelThresholds(t0, t1, t2);
}

void vtkMiniBayStylizedRepresentation::SetCelFactors(double f0, double f1, double f2, double f3)
{
  this->Shading->SetCelFactors(f0, f1, f2, f3);
}

void vtkMiniBayStylizedRepresentation::SetEdgeThreshold(double threshold)
{
  this->Shading->SetEdgeThreshold(threshold);
}

void vtkMiniBayStylizedRepresentation::SetEdgeWidth(int width)
{
  this->Shading->SetEdgeWidth(width);
}

void vtkMiniBayStylizedRepresentation::SetStyleEdgeColor(double r, double g, double b)
{
  this->Shading->SetEdgeColor(r, g, b);
}

void vtkMiniBayStylizedRepresentation::SetOutlineRange(double edge0, double edge1)
{
  this->Shading->SetOutlineRange(edge0, edge1);
}

void vtkMiniBayStylizedRepresentation::SetOutlineColor(double r, double g, double b)
{
  this->Shading->SetOutlineColor(r, g, b);
}

void vtkMiniBayStylizedRepresentation::SetPixelSize(int size)
{
  this->Shading->SetPixelSize(size);
}

void vtkMiniBayStylizedRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "UseTerrainColors: " << this->UseTerrainColors << "\n";
  os << indent << "Shading:\n";
  this->Shading->PrintSelf(os, indent.GetNextIndent());
}
