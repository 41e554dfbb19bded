// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayMapLabels.h"

#include "MiniBayTerrainProbe.h"
#include "vtkCell.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMiniBayFrame.h"
#include "vtkMiniBayMapLayerReader.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

vtkStandardNewMacro(vtkMiniBayMapLabels);

namespace
{
// The points of interest worth a label on a city map: landmarks, not every shop.
const char* const LandmarkClasses[] = { "attraction", "museum", "stadium", "theatre", "monument",
  "castle", "tower" };
constexpr int NumberOfLandmarkClasses = sizeof(LandmarkClasses) / sizeof(LandmarkClasses[0]);

struct Label
{
  double X, Y, Z;
  std::string Text;
  int Priority;
};

bool IsLandmark(const std::string& cls)
{
  return std::find(LandmarkClasses, LandmarkClasses + NumberOfLandmarkClasses, cls) !=
    LandmarkClasses + NumberOfLandmarkClasses;
}

/// The layer's name (vtkMiniBayMapLayerReader's field array), or "".
std::string LayerNameOf(vtkPolyData* layer)
{
  auto* name = vtkStringArray::SafeDownCast(
    layer->GetFieldData()->GetAbstractArray(vtkMiniBayMapLayerReader::LayerNameFieldName()));
  return name && name->GetNumberOfValues() > 0 ? name->GetValue(0) : std::string();
}
}

//------------------------------------------------------------------------------
vtkMiniBayMapLabels::vtkMiniBayMapLabels()
{
  this->SetNumberOfInputPorts(2);
}

//------------------------------------------------------------------------------
int vtkMiniBayMapLabels::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkMiniBayMapLabels::GetNumberOfLandmarkClasses()
{
  return NumberOfLandmarkClasses;
}

const char* vtkMiniBayMapLabels::GetLandmarkClass(int i)
{
  return i >= 0 && i < NumberOfLandmarkClasses ? LandmarkClasses[i] : nullptr;
}

//------------------------------------------------------------------------------
int vtkMiniBayMapLabels::ComputePriority(
  const std::string& layer, const std::string& cls, double rank)
{
  if (layer == "place")
  {
    return cls == "city" ? 100
      : (cls == "town" || cls == "island") ? 80
      : cls == "neighbourhood"             ? 70
                                           : 30;
  }
  // A rank from the file: NaN as 10, and within +-1e6 so that it converts to an int.
  const int r = static_cast<int>(std::isnan(rank) ? 10.0 : std::clamp(rank, -1e6, 1e6));
  return (layer == "mountain_peak" ? 60 : 40) - r;
}

namespace
{
/// The labels of one layer (named vertices, by the layer's rules), `lift` above the terrain.
void AddLayerLabels(vtkPolyData* pd, const std::string& textArray, double lift,
  const minibay::TerrainProbe* probe, std::vector<Label>& labels)
{
  vtkCellData* cd = pd->GetCellData();
  auto* text = vtkStringArray::SafeDownCast(cd->GetAbstractArray(textArray.c_str()));
  if (!text)
  {
    return;
  }
  const std::string layer = LayerNameOf(pd);
  auto* cls = vtkStringArray::SafeDownCast(cd->GetAbstractArray("class"));
  vtkDataArray* rank = cd->GetArray("rank");
  for (vtkIdType c = 0; c < pd->GetNumberOfVerts(); ++c)
  {
    const std::string k = cls ? cls->GetValue(c) : std::string();
    if (text->GetValue(c).empty() || (layer == "poi" && !IsLandmark(k)))
    {
      continue;
    }
    double p[3];
    pd->GetPoint(pd->GetCell(c)->GetPointId(0), p);
    double z = 0.0;
    if (probe)
    {
      probe->Height(p[0], p[1], z);
    }
    const double r = rank ? rank->GetTuple1(c) : std::nan("");
    labels.push_back(
      { p[0], p[1], z + lift, text->GetValue(c), vtkMiniBayMapLabels::ComputePriority(layer, k, r) });
  }
}
}

//------------------------------------------------------------------------------
int vtkMiniBayMapLabels::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* terrain = vtkPolyData::GetData(inputVector[1], 0);
  std::vector<vtkDataObject*> all;
  for (int i = 0; i < inputVector[0]->GetNumberOfInformationObjects(); ++i)
  {
    if (vtkPolyData* layer = vtkPolyData::GetData(inputVector[0], i))
    {
      all.push_back(layer);
    }
  }
  const size_t layers = all.size();
  if (terrain)
  {
    all.push_back(terrain);
  }
  std::string message;
  if (!vtkMiniBayFrame::CheckCompatible(all.data(), static_cast<int>(all.size()), &message))
  {
    vtkErrorMacro("layers and terrain: " << message);
    return 0;
  }
  const std::shared_ptr<const minibay::TerrainProbe> probe = minibay::TerrainProbe::For(terrain);
  std::vector<Label> labels;
  for (size_t i = 0; i < layers; ++i)
  {
    AddLayerLabels(vtkPolyData::SafeDownCast(all[i]), this->TextArrayName, this->Lift, probe.get(),
      labels);
  }
  std::stable_sort(labels.begin(), labels.end(),
    [](const Label& a, const Label& b) { return a.Priority > b.Priority; });
  if (static_cast<int>(labels.size()) > this->MaximumNumberOfLabels)
  {
    labels.resize(static_cast<size_t>(this->MaximumNumberOfLabels));
  }

  vtkNew<vtkPoints> xyz;
  vtkNew<vtkStringArray> names;
  names->SetName("Name");
  vtkNew<vtkIntArray> priorities, sizes;
  priorities->SetName("Priority");
  sizes->SetName("Size");
  for (const Label& l : labels)
  {
    xyz->InsertNextPoint(l.X, l.Y, l.Z);
    names->InsertNextValue(l.Text);
    priorities->InsertNextValue(l.Priority);
    sizes->InsertNextValue(this->FontSize);
  }
  output->SetPoints(xyz);
  output->GetPointData()->AddArray(names);
  output->GetPointData()->AddArray(priorities);
  output->GetPointData()->AddArray(sizes);
  double origin[3];
  for (vtkDataObject* d : all)
  {
    if (vtkMiniBayFrame::ReadFieldData(d, origin))
    {
      vtkMiniBayFrame::StampFieldData(output, origin);
      break;
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkMiniBayMapLabels::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TextArrayName: " << this->TextArrayName << "\n";
  os << indent << "MaximumNumberOfLabels: " << this->MaximumNumberOfLabels << "\n";
  os << indent << "Lift: " << this->Lift << "\n";
  os << indent << "FontSize: " << this->FontSize << "\n";
}
