// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayDrape.h"

#include "MiniBayTerrainProbe.h"
#include "vtkMiniBayFrame.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <map>
#include <cmath>
#include <set>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkMiniBayDrape);

namespace
{
struct ClassStyle
{
  const char* Name;
  double Width;
  double Color[3];
  int Rank; // draws above lower ranks where ribbons cross
};
constexpr ClassStyle Styles[] = {
  { "motorway", 18.0, { 0.98, 0.74, 0.42 }, 9 },
  { "trunk", 15.0, { 0.99, 0.82, 0.55 }, 8 },
  { "primary", 12.0, { 1.0, 0.93, 0.70 }, 7 },
  { "secondary", 10.0, { 1.0, 0.97, 0.82 }, 6 },
  { "tertiary", 9.0, { 0.99, 0.99, 0.97 }, 5 },
  { "minor", 6.0, { 0.97, 0.97, 0.96 }, 4 },
  { "service", 4.0, { 0.93, 0.93, 0.92 }, 3 },
  { "track", 2.0, { 0.80, 0.72, 0.60 }, 2 },
  { "path", 2.0, { 0.84, 0.78, 0.70 }, 2 },
  { "pier", 6.0, { 0.80, 0.78, 0.74 }, 1 },
  { "rail", 3.0, { 0.40, 0.38, 0.40 }, 10 },
  { "light_rail", 2.5, { 0.45, 0.40, 0.48 }, 10 },
  { "tram", 2.5, { 0.45, 0.40, 0.48 }, 10 },
};
constexpr ClassStyle Other = { "", 3.0, { 0.90, 0.89, 0.87 }, 0 };

const ClassStyle& StyleOf(const std::string& cls)
{
  for (const ClassStyle& s : Styles)
  {
    if (cls == s.Name)
    {
      return s;
    }
  }
  return Other;
}
}

double vtkMiniBayDrape::ClassWidth(const std::string& cls)
{
  return StyleOf(cls).Width;
}

void vtkMiniBayDrape::ClassColor(const std::string& cls, double rgb[3])
{
  const ClassStyle& s = StyleOf(cls);
  std::copy(s.Color, s.Color + 3, rgb);
}

//------------------------------------------------------------------------------
vtkMiniBayDrape::vtkMiniBayDrape()
{
  this->SetNumberOfInputPorts(2);
}

vtkMiniBayDrape::~vtkMiniBayDrape() = default;

int vtkMiniBayDrape::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkMiniBayDrape::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* terrain = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->NumberOfRibbons = this->NumberOfTunnels = this->NumberOfLinesOffTerrain = 0;
  if (!input || !terrain)
  {
    vtkErrorMacro("needs lines on input 0 and the terrain on input 1");
    return 0;
  }
  {
    vtkDataObject* both[2] = { input, terrain };
    std::string message;
    if (!vtkMiniBayFrame::CheckCompatible(both, 2, &message))
    {
      vtkErrorMacro("lines and terrain: " << message);
      return 0;
    }
  }
  std::shared_ptr<const minibay::TerrainProbe> probe = minibay::TerrainProbe::For(terrain);
  if (!probe)
  {
    vtkErrorMacro("the terrain input has no cells");
    return 0;
  }
  std::set<std::string> skip;
  {
    std::istringstream list(this->SkipClasses);
    std::string item;
    while (std::getline(list, item, ','))
    {
      skip.insert(item);
    }
  }
  auto* classes = vtkStringArray::SafeDownCast(input->GetCellData()->GetAbstractArray("class"));
  auto* brunnels = vtkStringArray::SafeDownCast(input->GetCellData()->GetAbstractArray("brunnel"));

  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkUnsignedCharArray> colors, bridges;
  colors->SetName("Colors");
  colors->SetNumberOfComponents(3);
  bridges->SetName("Bridge");
  vtkNew<vtkFloatArray> widths, normals;
  widths->SetName("Width");
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);

  vtkNew<vtkGenericCell> cell;
  vtkNew<vtkIdList> ids;
  vtkCellArray* lines = input->GetLines();
  const vtkIdType firstLine = input->GetNumberOfVerts();

  // A bridge is often several lines end to end (the Golden Gate's spans):
  // chain them by shared end points, and take the deck heights from the
  // terrain at the chain's free ends.
  std::map<std::pair<long long, long long>, int> node;      // end point -> node
  std::vector<int> parent;                                   // union-find over nodes
  std::vector<int> degree;
  std::vector<std::array<double, 2>> nodeXY;
  std::vector<std::array<int, 2>> lineNodes(static_cast<size_t>(lines->GetNumberOfCells()), { -1, -1 });
  auto find = [&parent](int a) {
    while (parent[a] != a)
    {
      a = parent[a] = parent[parent[a]];
    }
    return a;
  };
  for (vtkIdType l = 0; brunnels && l < lines->GetNumberOfCells(); ++l)
  {
    if (brunnels->GetValue(firstLine + l) != "bridge")
    {
      continue;
    }
    lines->GetCellAtId(l, ids);
    if (ids->GetNumberOfIds() < 2)
    {
      continue;
    }
    for (int end = 0; end < 2; ++end)
    {
      double p[3];
      input->GetPoint(ids->GetId(end == 0 ? 0 : ids->GetNumberOfIds() - 1), p);
      const auto key = std::make_pair(std::llround(p[0] * 10.0), std::llround(p[1] * 10.0));
      auto it = node.find(key);
      if (it == node.end())
      {
        it = node.emplace(key, static_cast<int>(parent.size())).first;
        parent.push_back(static_cast<int>(parent.size()));
        degree.push_back(0);
        nodeXY.push_back({ p[0], p[1] });
      }
      ++degree[it->second];
      lineNodes[static_cast<size_t>(l)][end] = it->second;
    }
    const int a = find(lineNodes[static_cast<size_t>(l)][0]), b = find(lineNodes[static_cast<size_t>(l)][1]);
    parent[a] = b;
  }
  // Free ends (degree 1) of each chain with their terrain heights.
  std::map<int, std::vector<std::array<double, 3>>> freeEnds;
  for (size_t k = 0; k < parent.size(); ++k)
  {
    double z;
    if (degree[k] == 1 && probe->Height(nodeXY[k][0], nodeXY[k][1], z, cell))
    {
      freeEnds[find(static_cast<int>(k))].push_back({ nodeXY[k][0], nodeXY[k][1], z });
    }
  }
  auto deckHeight = [&](int chain, double x, double y, double fallback) {
    const auto it = freeEnds.find(chain);
    if (it == freeEnds.end() || it->second.size() < 2)
    {
      return fallback;
    }
    double wsum = 0.0, zsum = 0.0;
    for (const auto& e : it->second)
    {
      const double d = std::max(std::hypot(e[0] - x, e[1] - y), 1e-3);
      wsum += 1.0 / d;
      zsum += e[2] / d;
    }
    return zsum / wsum;
  };
  std::vector<std::array<double, 2>> path;
  std::vector<double> along;
  const float up[3] = { 0.0f, 0.0f, 1.0f };
  for (vtkIdType l = 0; l < lines->GetNumberOfCells(); ++l)
  {
    const vtkIdType c = firstLine + l;
    const std::string cls = classes ? classes->GetValue(c) : std::string();
    const std::string brunnel = brunnels ? brunnels->GetValue(c) : std::string();
    if (skip.count(cls))
    {
      continue;
    }
    if (brunnel == "tunnel")
    {
      ++this->NumberOfTunnels;
      continue;
    }
    const ClassStyle& style = StyleOf(cls);
    const double half = 0.5 * style.Width * this->WidthScale;
    const double lift = this->Lift + 0.02 * style.Rank;
    const bool bridge = brunnel == "bridge";
    // Resample the line.
    lines->GetCellAtId(l, ids);
    path.clear();
    along.clear();
    double total = 0.0;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      double p[3];
      input->GetPoint(ids->GetId(k), p);
      if (!path.empty())
      {
        const auto q = path.back();
        const double len = std::hypot(p[0] - q[0], p[1] - q[1]);
        if (len < 1e-6)
        {
          continue;
        }
        const int steps = std::max(1, static_cast<int>(std::ceil(len / this->SampleSpacing)));
        for (int s = 1; s < steps; ++s)
        {
          const double t = static_cast<double>(s) / steps;
          path.push_back({ q[0] + t * (p[0] - q[0]), q[1] + t * (p[1] - q[1]) });
          along.push_back(total + t * len);
        }
        total += len;
      }
      path.push_back({ p[0], p[1] });
      along.push_back(total);
    }
    if (path.size() < 2)
    {
      continue;
    }
    // Deck of a bridge: straight between the terrain at its ends.
    double z0 = 0.0, z1 = 0.0;
    if (bridge && !(probe->Height(path.front()[0], path.front()[1], z0, cell) &&
                    probe->Height(path.back()[0], path.back()[1], z1, cell)))
    {
      ++this->NumberOfLinesOffTerrain;
      continue;
    }
    const vtkIdType first = points->GetNumberOfPoints();
    bool off = false;
    for (size_t i = 0; i < path.size() && !off; ++i)
    {
      const auto& a = path[i > 0 ? i - 1 : i];
      const auto& b = path[i + 1 < path.size() ? i + 1 : i];
      double tx = b[0] - a[0], ty = b[1] - a[1];
      const double tl = std::hypot(tx, ty);
      tx /= tl;
      ty /= tl;
      const int chain = bridge && lineNodes[static_cast<size_t>(l)][0] >= 0 ? find(lineNodes[static_cast<size_t>(l)][0]) : -1;
      const double deck =
        bridge ? deckHeight(chain, path[i][0], path[i][1], z0 + (z1 - z0) * along[i] / total) : 0.0;
      for (int side = 0; side < 2; ++side)
      {
        const double s = side == 0 ? half : -half;
        const double x = path[i][0] - ty * s, y = path[i][1] + tx * s;
        double z;
        if (!probe->Height(x, y, z, cell) && !probe->Height(path[i][0], path[i][1], z, cell))
        {
          off = true;
          break;
        }
        z = bridge ? std::max(deck, z) + lift : z + lift;
        points->InsertNextPoint(x, y, z);
        normals->InsertNextTypedTuple(up);
      }
    }
    if (off)
    {
      // Drop what this line added.
      points->Resize(first);
      points->SetNumberOfPoints(first);
      normals->SetNumberOfTuples(first);
      ++this->NumberOfLinesOffTerrain;
      continue;
    }
    const unsigned char rgb[3] = { static_cast<unsigned char>(style.Color[0] * 255 + 0.5),
      static_cast<unsigned char>(style.Color[1] * 255 + 0.5),
      static_cast<unsigned char>(style.Color[2] * 255 + 0.5) };
    for (size_t i = 0; i + 1 < path.size(); ++i)
    {
      const vtkIdType a = first + 2 * static_cast<vtkIdType>(i);
      // left a, right a+1, next left a+2, next right a+3: counter-clockwise from above.
      const vtkIdType t0[3] = { a + 1, a + 3, a + 2 }, t1[3] = { a + 1, a + 2, a };
      for (const vtkIdType* t : { t0, t1 })
      {
        polys->InsertNextCell(3, t);
        colors->InsertNextTypedTuple(rgb);
        widths->InsertNextValue(static_cast<float>(2.0 * half));
        bridges->InsertNextValue(bridge ? 1 : 0);
      }
    }
    ++this->NumberOfRibbons;
  }
  output->SetPoints(points);
  output->SetPolys(polys);
  output->GetPointData()->SetNormals(normals);
  output->GetCellData()->AddArray(colors);
  output->GetCellData()->AddArray(widths);
  output->GetCellData()->AddArray(bridges);
  output->GetFieldData()->PassData(input->GetFieldData());
  return 1;
}

//------------------------------------------------------------------------------
void vtkMiniBayDrape::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Lift: " << this->Lift << "\n";
  os << indent << "SampleSpacing: " << this->SampleSpacing << "\n";
  os << indent << "WidthScale: " << this->WidthScale << "\n";
  os << indent << "SkipClasses: " << this->SkipClasses << "\n";
  os << indent << "NumberOfRibbons: " << this->NumberOfRibbons << "\n";
  os << indent << "NumberOfTunnels: " << this->NumberOfTunnels << "\n";
  os << indent << "NumberOfLinesOffTerrain: " << this->NumberOfLinesOffTerrain << "\n";
}
