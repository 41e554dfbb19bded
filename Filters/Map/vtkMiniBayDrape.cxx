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

namespace
{
/// The comma-separated names of a list.
std::set<std::string> ParseList(const std::string& text)
{
  std::set<std::string> items;
  std::istringstream list(text);
  std::string item;
  while (std::getline(list, item, ','))
  {
    items.insert(item);
  }
  return items;
}

/**
 * A bridge is often several lines end to end (the Golden Gate's spans):
 * they are chained by shared end points (union-find over the end points,
 * rounded to 0.1 m), and the deck heights come from the terrain at the
 * chain's free ends.
 */
class BridgeChains
{
public:
  BridgeChains(vtkPolyData* input, vtkStringArray* brunnels, const minibay::TerrainProbe& probe,
    vtkGenericCell* cell);

  /// The chain of line l (an index among the lines), or -1 when it is not a bridge's.
  int ChainOf(vtkIdType l)
  {
    const int node = this->LineNodes[static_cast<size_t>(l)][0];
    return node >= 0 ? this->Find(node) : -1;
  }
  /// The deck height at (x, y): inverse-distance weighted between the chain's
  /// free ends, or fallback when the chain has fewer than two on the terrain.
  double DeckHeight(int chain, double x, double y, double fallback) const;

private:
  int Find(int a)
  {
    while (this->Parent[a] != a)
    {
      a = this->Parent[a] = this->Parent[this->Parent[a]];
    }
    return a;
  }
  void AddLine(vtkPolyData* input, vtkIdType l, vtkIdList* ids);

  std::map<std::pair<long long, long long>, int> Node; ///< end point -> node
  std::vector<int> Parent;                              ///< union-find over nodes
  std::vector<int> Degree;
  std::vector<std::array<double, 2>> NodeXY;
  std::vector<std::array<int, 2>> LineNodes;
  std::map<int, std::vector<std::array<double, 3>>> FreeEnds; ///< chain -> free ends with heights
};

BridgeChains::BridgeChains(vtkPolyData* input, vtkStringArray* brunnels,
  const minibay::TerrainProbe& probe, vtkGenericCell* cell)
{
  vtkCellArray* lines = input->GetLines();
  const vtkIdType firstLine = input->GetNumberOfVerts();
  this->LineNodes.assign(static_cast<size_t>(lines->GetNumberOfCells()), { -1, -1 });
  vtkNew<vtkIdList> ids;
  for (vtkIdType l = 0; brunnels && l < lines->GetNumberOfCells(); ++l)
  {
    if (brunnels->GetValue(firstLine + l) != "bridge")
    {
      continue;
    }
    lines->GetCellAtId(l, ids);
    if (ids->GetNumberOfIds() >= 2)
    {
      this->AddLine(input, l, ids);
    }
  }
  // Free ends (degree 1) of each chain with their terrain heights.
  for (size_t k = 0; k < this->Parent.size(); ++k)
  {
    double z;
    if (this->Degree[k] == 1 && probe.Height(this->NodeXY[k][0], this->NodeXY[k][1], z, cell))
    {
      this->FreeEnds[this->Find(static_cast<int>(k))].push_back(
        { this->NodeXY[k][0], this->NodeXY[k][1], z });
    }
  }
}

void BridgeChains::AddLine(vtkPolyData* input, vtkIdType l, vtkIdList* ids)
{
  std::array<int, 2>& ends = this->LineNodes[static_cast<size_t>(l)];
  for (int end = 0; end < 2; ++end)
  {
    double p[3];
    input->GetPoint(ids->GetId(end == 0 ? 0 : ids->GetNumberOfIds() - 1), p);
    const auto key = std::make_pair(std::llround(p[0] * 10.0), std::llround(p[1] * 10.0));
    auto it = this->Node.find(key);
    if (it == this->Node.end())
    {
      it = this->Node.emplace(key, static_cast<int>(this->Parent.size())).first;
      this->Parent.push_back(static_cast<int>(this->Parent.size()));
      this->Degree.push_back(0);
      this->NodeXY.push_back({ p[0], p[1] });
    }
    ++this->Degree[it->second];
    ends[end] = it->second;
  }
  const int a = this->Find(ends[0]), b = this->Find(ends[1]);
  this->Parent[a] = b;
}

double BridgeChains::DeckHeight(int chain, double x, double y, double fallback) const
{
  const auto it = this->FreeEnds.find(chain);
  if (it == this->FreeEnds.end() || it->second.size() < 2)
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
}

/// The line's points resampled at most `spacing` apart (repeated points
/// dropped), with the distance along the line at each; returns the length.
double Resample(vtkPolyData* input, vtkIdList* ids, double spacing,
  std::vector<std::array<double, 2>>& path, std::vector<double>& along)
{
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
      const int steps = std::max(1, static_cast<int>(std::ceil(len / spacing)));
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
  return total;
}

/// The output being built: ribbon points with up normals, triangles with
/// their Colors, Width and Bridge.
struct Ribbons
{
  vtkNew<vtkPoints> Points;
  vtkNew<vtkCellArray> Polys;
  vtkNew<vtkUnsignedCharArray> Colors, Bridges;
  vtkNew<vtkFloatArray> Widths, Normals;

  Ribbons()
  {
    this->Points->SetDataTypeToFloat();
    this->Colors->SetName("Colors");
    this->Colors->SetNumberOfComponents(3);
    this->Bridges->SetName("Bridge");
    this->Widths->SetName("Width");
    this->Normals->SetName("Normals");
    this->Normals->SetNumberOfComponents(3);
  }

  /// Drops the points from `first` on (a line that left the terrain).
  void Truncate(vtkIdType first)
  {
    this->Points->Resize(first);
    this->Points->SetNumberOfPoints(first);
    this->Normals->SetNumberOfTuples(first);
  }

  /// Two triangles per step of the ribbon whose left/right points start at `first`.
  void AddTriangles(vtkIdType first, size_t samples, const ClassStyle& style, double width, bool bridge)
  {
    const unsigned char rgb[3] = { static_cast<unsigned char>(style.Color[0] * 255 + 0.5),
      static_cast<unsigned char>(style.Color[1] * 255 + 0.5),
      static_cast<unsigned char>(style.Color[2] * 255 + 0.5) };
    for (size_t i = 0; i + 1 < samples; ++i)
    {
      const vtkIdType a = first + 2 * static_cast<vtkIdType>(i);
      // left a, right a+1, next left a+2, next right a+3: counter-clockwise from above.
      const vtkIdType t0[3] = { a + 1, a + 3, a + 2 }, t1[3] = { a + 1, a + 2, a };
      for (const vtkIdType* t : { t0, t1 })
      {
        this->Polys->InsertNextCell(3, t);
        this->Colors->InsertNextTypedTuple(rgb);
        this->Widths->InsertNextValue(static_cast<float>(width));
        this->Bridges->InsertNextValue(bridge ? 1 : 0);
      }
    }
  }

  void Fill(vtkPolyData* output, vtkPolyData* input)
  {
    output->SetPoints(this->Points);
    output->SetPolys(this->Polys);
    output->GetPointData()->SetNormals(this->Normals);
    output->GetCellData()->AddArray(this->Colors);
    output->GetCellData()->AddArray(this->Widths);
    output->GetCellData()->AddArray(this->Bridges);
    output->GetFieldData()->PassData(input->GetFieldData());
  }
};

/// One line's ribbon: the left and right points of each sample, on the
/// terrain (a bridge's at its deck, from the chain's free ends or straight
/// between the terrain at its ends) plus lift. False, with nothing added,
/// when a sample is off the terrain.
bool AddRibbonPoints(Ribbons& out, const std::vector<std::array<double, 2>>& path,
  const std::vector<double>& along, double total, double half, double lift,
  const BridgeChains* chains, int chain, const minibay::TerrainProbe& probe, vtkGenericCell* cell)
{
  const bool bridge = chains != nullptr;
  double z0 = 0.0, z1 = 0.0;
  if (bridge && !(probe.Height(path.front()[0], path.front()[1], z0, cell) &&
                  probe.Height(path.back()[0], path.back()[1], z1, cell)))
  {
    return false;
  }
  const float up[3] = { 0.0f, 0.0f, 1.0f };
  const vtkIdType first = out.Points->GetNumberOfPoints();
  for (size_t i = 0; i < path.size(); ++i)
  {
    const auto& a = path[i > 0 ? i - 1 : i];
    const auto& b = path[i + 1 < path.size() ? i + 1 : i];
    double tx = b[0] - a[0], ty = b[1] - a[1];
    const double tl = std::hypot(tx, ty);
    tx /= tl;
    ty /= tl;
    const double deck =
      bridge ? chains->DeckHeight(chain, path[i][0], path[i][1], z0 + (z1 - z0) * along[i] / total) : 0.0;
    for (int side = 0; side < 2; ++side)
    {
      const double s = side == 0 ? half : -half;
      const double x = path[i][0] - ty * s, y = path[i][1] + tx * s;
      double z;
      if (!probe.Height(x, y, z, cell) && !probe.Height(path[i][0], path[i][1], z, cell))
      {
        out.Truncate(first); // drop what this line added
        return false;
      }
      z = bridge ? std::max(deck, z) + lift : z + lift;
      out.Points->InsertNextPoint(x, y, z);
      out.Normals->InsertNextTypedTuple(up);
    }
  }
  return true;
}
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
  const std::set<std::string> skip = ParseList(this->SkipClasses);
  auto* classes = vtkStringArray::SafeDownCast(input->GetCellData()->GetAbstractArray("class"));
  auto* brunnels = vtkStringArray::SafeDownCast(input->GetCellData()->GetAbstractArray("brunnel"));
  vtkNew<vtkGenericCell> cell;
  BridgeChains chains(input, brunnels, *probe, cell);
  Ribbons ribbons;
  vtkNew<vtkIdList> ids;
  vtkCellArray* lines = input->GetLines();
  const vtkIdType firstLine = input->GetNumberOfVerts();
  std::vector<std::array<double, 2>> path;
  std::vector<double> along;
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
    lines->GetCellAtId(l, ids);
    const double total = Resample(input, ids, this->SampleSpacing, path, along);
    if (path.size() < 2)
    {
      continue;
    }
    const ClassStyle& style = StyleOf(cls);
    const double half = 0.5 * style.Width * this->WidthScale;
    const bool bridge = brunnel == "bridge";
    const vtkIdType first = ribbons.Points->GetNumberOfPoints();
    const double lift = this->Lift + 0.02 * style.Rank;
    if (!AddRibbonPoints(ribbons, path, along, total, half, lift, bridge ? &chains : nullptr,
          bridge ? chains.ChainOf(l) : -1, *probe, cell))
    {
      ++this->NumberOfLinesOffTerrain;
      continue;
    }
    ribbons.AddTriangles(first, path.size(), style, 2.0 * half, bridge);
    ++this->NumberOfRibbons;
  }
  ribbons.Fill(output, input);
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
