// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayGroundMap.h"

#include "MiniBayPolygonMask.h"
#include "vtkMiniBayFrame.h"

#include "vtkAbstractArray.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <array>
#include <cstring>
#include <functional>

vtkStandardNewMacro(vtkMiniBayGroundMap);

namespace
{
constexpr double ClassColors[][3] = {
  { 0.0, 0.0, 0.0 },    // water: WaterColor
  { 0.0, 0.0, 0.0 },    // land: LandColor
  { 0.55, 0.72, 0.44 }, // grass (parks)
  { 0.36, 0.55, 0.33 }, // wood
  { 0.93, 0.88, 0.72 }, // sand
  { 0.58, 0.70, 0.60 }, // wetland
  { 0.80, 0.82, 0.60 }, // farmland
  { 0.70, 0.68, 0.64 }, // rock
};
const char* const ClassNames[] = { "", "", "grass", "wood", "sand", "wetland", "farmland", "rock" };

int ClassOf(const std::string& name)
{
  for (int c = vtkMiniBayGroundMap::GRASS; c <= vtkMiniBayGroundMap::ROCK; ++c)
  {
    if (name == ClassNames[c])
    {
      return c;
    }
  }
  return -1;
}

/// The rings of a reader output's polygons (outer and holes alike: even-odd).
void AddPolygons(vtkPolyData* pd, minibay::PolygonMask& mask, const std::function<int(vtkIdType)>& group,
  double bounds[4])
{
  vtkCellArray* polys = pd->GetPolys();
  const vtkIdType first = pd->GetNumberOfVerts() + pd->GetNumberOfLines();
  vtkNew<vtkIdList> ids;
  std::vector<double> xy;
  for (vtkIdType i = 0; i < polys->GetNumberOfCells(); ++i)
  {
    const int g = group(first + i);
    if (g < 0)
    {
      continue;
    }
    polys->GetCellAtId(i, ids);
    xy.clear();
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      double p[3];
      pd->GetPoint(ids->GetId(k), p);
      xy.push_back(p[0]);
      xy.push_back(p[1]);
      bounds[0] = std::min(bounds[0], p[0]);
      bounds[1] = std::max(bounds[1], p[0]);
      bounds[2] = std::min(bounds[2], p[1]);
      bounds[3] = std::max(bounds[3], p[1]);
    }
    mask.AddRing(xy, g);
  }
}
}

//------------------------------------------------------------------------------
vtkMiniBayGroundMap::vtkMiniBayGroundMap()
{
  this->SetNumberOfInputPorts(3);
}

vtkMiniBayGroundMap::~vtkMiniBayGroundMap() = default;

int vtkMiniBayGroundMap::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port > 0)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

void vtkMiniBayGroundMap::GetClassColor(int mapClass, double rgb[3]) const
{
  const double* c = mapClass == WATER ? this->WaterColor
    : (mapClass >= GRASS && mapClass <= ROCK) ? ClassColors[mapClass]
                                              : this->LandColor;
  std::copy(c, c + 3, rgb);
}

//------------------------------------------------------------------------------
int vtkMiniBayGroundMap::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* terrain = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* land =
    inputVector[1]->GetNumberOfInformationObjects() ? vtkPolyData::GetData(inputVector[1], 0) : nullptr;
  vtkPolyData* cover =
    inputVector[2]->GetNumberOfInformationObjects() ? vtkPolyData::GetData(inputVector[2], 0) : nullptr;
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!terrain || terrain->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("no terrain on input 0");
    return 0;
  }
  {
    vtkDataObject* all[3] = { terrain, land, cover };
    vtkDataObject* present[3];
    int n = 0;
    for (vtkDataObject* d : all)
    {
      if (d)
      {
        present[n++] = d;
      }
    }
    std::string message;
    if (!vtkMiniBayFrame::CheckCompatible(present, n, &message))
    {
      vtkErrorMacro("terrain and map layers: " << message);
      return 0;
    }
  }

  // Masks: land (one group), land cover (one group per class).
  double landBox[4] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  double coverBox[4] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  minibay::PolygonMask landMask, coverMask;
  if (land)
  {
    AddPolygons(land, landMask, [](vtkIdType) { return 0; }, landBox);
    landMask.Build(10.0);
  }
  if (cover)
  {
    vtkAbstractArray* classes = cover->GetCellData()->GetAbstractArray(this->ClassArrayName.c_str());
    auto* text = vtkStringArray::SafeDownCast(classes);
    if (!text)
    {
      vtkErrorMacro("land cover input has no text cell array '" << this->ClassArrayName << "'");
      return 0;
    }
    AddPolygons(cover, coverMask, [text](vtkIdType c) { return ClassOf(text->GetValue(c)); }, coverBox);
    coverMask.Build(10.0);
  }

  output->ShallowCopy(terrain);
  const vtkIdType n = terrain->GetNumberOfPoints();
  vtkNew<vtkPoints> points;
  points->DeepCopy(terrain->GetPoints());
  vtkDataArray* oldWater = terrain->GetPointData()->GetArray("Water");
  vtkDataArray* oldColors = terrain->GetPointData()->GetArray("TerrainColors");
  vtkNew<vtkUnsignedCharArray> water, colors, mapClass;
  water->SetName("Water");
  water->SetNumberOfValues(n);
  colors->SetName("TerrainColors");
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(n);
  mapClass->SetName("MapClass");
  mapClass->SetNumberOfValues(n);
  double rgb[8][3];
  for (int c = 0; c < 8; ++c)
  {
    this->GetClassColor(c, rgb[c]);
  }
  const double sea = this->SeaLevel, lift = this->LandLift;
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      double p[3];
      points->GetPoint(i, p);
      const bool inLandBox = !landMask.Empty() && p[0] >= landBox[0] && p[0] <= landBox[1] &&
        p[1] >= landBox[2] && p[1] <= landBox[3];
      int cls = BEYOND_MAP;
      bool isWater = oldWater ? oldWater->GetTuple1(i) > 0 : p[2] <= sea;
      if (inLandBox)
      {
        isWater = !landMask.Inside(p[0], p[1]);
        cls = isWater ? WATER : LAND;
        if (isWater && p[2] != sea)
        {
          p[2] = sea;
          points->SetPoint(i, p);
        }
        else if (!isWater && p[2] <= sea)
        {
          p[2] = sea + lift;
          points->SetPoint(i, p);
        }
      }
      int g = -1;
      if (!isWater && !coverMask.Empty() && coverMask.Inside(p[0], p[1], &g))
      {
        cls = g;
      }
      unsigned char c[3];
      if (cls == BEYOND_MAP && oldColors)
      {
        for (int k = 0; k < 3; ++k)
        {
          c[k] = static_cast<unsigned char>(oldColors->GetComponent(i, k));
        }
      }
      else
      {
        const double* col = rgb[cls == BEYOND_MAP ? (isWater ? WATER : LAND) : cls];
        for (int k = 0; k < 3; ++k)
        {
          c[k] = static_cast<unsigned char>(col[k] * 255.0 + 0.5);
        }
      }
      colors->SetTypedTuple(i, c);
      water->SetValue(i, isWater ? 1 : 0);
      mapClass->SetValue(i, static_cast<unsigned char>(cls));
    }
  });
  output->SetPoints(points);
  output->GetPointData()->AddArray(water);
  output->GetPointData()->AddArray(colors);
  output->GetPointData()->AddArray(mapClass);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMiniBayGroundMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SeaLevel: " << this->SeaLevel << "\n";
  os << indent << "LandLift: " << this->LandLift << "\n";
  os << indent << "LandColor: " << this->LandColor[0] << " " << this->LandColor[1] << " "
     << this->LandColor[2] << "\n";
  os << indent << "WaterColor: " << this->WaterColor[0] << " " << this->WaterColor[1] << " "
     << this->WaterColor[2] << "\n";
  os << indent << "ClassArrayName: " << this->ClassArrayName << "\n";
}
