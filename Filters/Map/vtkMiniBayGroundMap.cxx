// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayGroundMap.h"

#include "MiniBayPolygonMask.h"
#include "vtkMiniBayFrame.h"
#include "vtkMiniBayTerrainSource.h"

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

#include <algorithm>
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

/// base + w (tint - base), per channel.
void Mix(const double base[3], const double tint[3], double w, double rgb[3])
{
  for (int k = 0; k < 3; ++k)
  {
    rgb[k] = base[k] + w * (tint[k] - base[k]);
  }
}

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
  this->SetNumberOfInputPorts(4);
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

void vtkMiniBayGroundMap::BlendClassColor(int mapClass, const double base[3], double rgb[3]) const
{
  if (mapClass >= GRASS && mapClass <= ROCK)
  {
    Mix(base, ClassColors[mapClass], this->LandCoverOpacity, rgb);
  }
  else
  {
    std::copy(base, base + 3, rgb);
  }
}

namespace
{
/// Whether the inputs present share one scene frame (message says why not).
bool SameFrame(
  vtkPolyData* terrain, vtkPolyData* land, vtkPolyData* cover, vtkPolyData* lakes, std::string& message)
{
  vtkDataObject* all[4] = { terrain, land, cover, lakes };
  vtkDataObject* present[4];
  int n = 0;
  for (vtkDataObject* d : all)
  {
    if (d)
    {
      present[n++] = d;
    }
  }
  return vtkMiniBayFrame::CheckCompatible(present, n, &message);
}

/**
 * Paints terrain posts: inside the land polygons' box the land mask decides
 * water (flattened to the sea) and land (lifted above it where the DEM says
 * water), land cover tints land, beyond the box the DEM's water and colors
 * stay. Writes Points, Water, Colors and MapClass of each post.
 */
struct PostPainter
{
  const vtkMiniBayGroundMap* Map;
  bool TerrainColors; ///< LandColorMode is TERRAIN_COLORS
  const minibay::PolygonMask& LandMask;
  const minibay::PolygonMask& CoverMask;
  const minibay::PolygonMask& WaterMask;
  const double* LandBox;
  double Sea, Lift;
  double Rgb[8][3];
  vtkDataArray* OldWater;
  vtkDataArray* OldColors;
  vtkDataArray* Elevation;
  vtkPoints* Points;
  vtkUnsignedCharArray* Water;
  vtkUnsignedCharArray* Colors;
  vtkUnsignedCharArray* MapClass;

  void operator()(vtkIdType begin, vtkIdType end) const
  {
    for (vtkIdType i = begin; i < end; ++i)
    {
      this->Paint(i);
    }
  }

  void Paint(vtkIdType i) const
  {
    using G = vtkMiniBayGroundMap;
    double p[3];
    this->Points->GetPoint(i, p);
    const bool inLandBox = !this->LandMask.Empty() && p[0] >= this->LandBox[0] &&
      p[0] <= this->LandBox[1] && p[1] >= this->LandBox[2] && p[1] <= this->LandBox[3];
    int cls = G::BEYOND_MAP;
    const bool inputWater = this->OldWater ? this->OldWater->GetTuple1(i) > 0 : p[2] <= this->Sea;
    bool isWater = inputWater;
    if (inLandBox)
    {
      isWater = !this->LandMask.Inside(p[0], p[1]);
      cls = isWater ? G::WATER : G::LAND;
      if (isWater && p[2] != this->Sea)
      {
        p[2] = this->Sea;
        this->Points->SetPoint(i, p);
      }
      else if (!isWater && p[2] <= this->Sea)
      {
        p[2] = this->Sea + this->Lift;
        this->Points->SetPoint(i, p);
      }
    }
    if (!isWater && !this->WaterMask.Empty() && this->WaterMask.Inside(p[0], p[1]))
    {
      isWater = true;
      cls = G::WATER;
    }
    int g = -1;
    if (!isWater && !this->CoverMask.Empty() && this->CoverMask.Inside(p[0], p[1], &g))
    {
      cls = g;
    }
    unsigned char c[3];
    const bool keep = cls == G::BEYOND_MAP ||
      (cls == G::LAND && this->TerrainColors && !inputWater);
    if (keep && this->OldColors)
    {
      for (int k = 0; k < 3; ++k)
      {
        c[k] = static_cast<unsigned char>(this->OldColors->GetComponent(i, k));
      }
    }
    else
    {
      double rgb[3];
      this->Color(i, p, cls, isWater, inputWater, rgb);
      for (int k = 0; k < 3; ++k)
      {
        c[k] = static_cast<unsigned char>(rgb[k] * 255.0 + 0.5);
      }
    }
    this->Colors->SetTypedTuple(i, c);
    this->Water->SetValue(i, isWater ? 1 : 0);
    this->MapClass->SetValue(i, static_cast<unsigned char>(cls));
  }

  /// A post's computed color (RGB in [0, 1]) by the land color mode.
  void Color(vtkIdType i, const double p[3], int cls, bool isWater, bool inputWater, double rgb[3]) const
  {
    using G = vtkMiniBayGroundMap;
    const int c = cls == G::BEYOND_MAP ? (isWater ? G::WATER : G::LAND) : cls;
    if (isWater || !this->TerrainColors)
    {
      std::copy(this->Rgb[c], this->Rgb[c] + 3, rgb);
      return;
    }
    double base[3];
    this->TerrainBase(i, p, inputWater, base);
    this->Map->BlendClassColor(c, base, rgb);
  }

  /// The terrain's own land color of a post: its TerrainColors, else the
  /// hypsometric tint at its height (not below SeaLevel + LandLift).
  void TerrainBase(vtkIdType i, const double p[3], bool inputWater, double rgb[3]) const
  {
    if (this->OldColors && !inputWater)
    {
      for (int k = 0; k < 3; ++k)
      {
        rgb[k] = this->OldColors->GetComponent(i, k) / 255.0;
      }
      return;
    }
    const double h = this->Elevation ? this->Elevation->GetTuple1(i) : p[2];
    vtkMiniBayTerrainSource::GetLandTint(std::max(h, this->Sea + this->Lift), rgb);
  }
};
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
  vtkPolyData* lakes =
    inputVector[3]->GetNumberOfInformationObjects() ? vtkPolyData::GetData(inputVector[3], 0) : nullptr;
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!terrain || terrain->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("no terrain on input 0");
    return 0;
  }
  std::string message;
  if (!SameFrame(terrain, land, cover, lakes, message))
  {
    vtkErrorMacro("terrain and map layers: " << message);
    return 0;
  }

  // Masks: land (one group), land cover (one group per class).
  double landBox[4] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  double coverBox[4] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  minibay::PolygonMask landMask, coverMask, waterMask;
  if (lakes)
  {
    double waterBox[4] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
    AddPolygons(lakes, waterMask, [](vtkIdType) { return 0; }, waterBox);
    waterMask.Build(10.0);
  }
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
  vtkNew<vtkUnsignedCharArray> water, colors, mapClass;
  water->SetName("Water");
  water->SetNumberOfValues(n);
  colors->SetName("TerrainColors");
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(n);
  mapClass->SetName("MapClass");
  mapClass->SetNumberOfValues(n);
  vtkPointData* in = terrain->GetPointData();
  PostPainter painter{ this, this->LandColorMode == TERRAIN_COLORS, landMask, coverMask, waterMask, landBox, this->SeaLevel, this->LandLift,
    {}, in->GetArray("Water"), in->GetArray("TerrainColors"), in->GetArray("Elevation"), points,
    water, colors, mapClass };
  for (int c = 0; c < 8; ++c)
  {
    this->GetClassColor(c, painter.Rgb[c]);
  }
  vtkSMPTools::For(0, n, painter);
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
  os << indent << "LandColorMode: "
     << (this->LandColorMode == TERRAIN_COLORS ? "TERRAIN_COLORS" : "LAND_COLOR") << "\n";
  os << indent << "LandCoverOpacity: " << this->LandCoverOpacity << "\n";
  os << indent << "ClassArrayName: " << this->ClassArrayName << "\n";
}
