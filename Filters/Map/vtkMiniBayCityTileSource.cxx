// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayCityTileSource.h"

#include "MiniBayMercator.h"
#include "MiniBayTerrainProbe.h"
#include "MiniBayTiles.h"
#include "vtkMiniBayBuildings.h"
#include "vtkMiniBayDrape.h"
#include "vtkMiniBayFrame.h"
#include "vtkMiniBayGroundMap.h"
#include "vtkMiniBayMapLayerReader.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <map>
#include <cmath>
#include <set>
#include <sstream>
#include <unordered_map>
#include <vector>

vtkStandardNewMacro(vtkMiniBayCityTileSource);

namespace
{
/// How much the read box is shrunk (degrees) so that no neighbour data tile is opened.
constexpr double Hair = 1e-9;
/// A wall is on a cut line when its corners are this close to it (m).
constexpr double CutTolerance = 1e-3;
/// Spacing (m) of the ground samples along a cut.
constexpr double CutSampleSpacing = 1.0;
/// The reader's limit of data tiles per read (vtkMiniBayMapLayerReader).
constexpr int MaximumDataTiles = 4096;
/// vtkMiniBayBuildings's height limit: a rule above it keeps nothing.
constexpr double TallestBuilding = 1000.0;

/// The message of a VTK error or warning event, without its "In file, line" preamble.
std::string EventText(void* callData)
{
  std::string text = callData ? static_cast<const char*>(callData) : "";
  const size_t cut = text.find("): ");
  if (cut != std::string::npos)
  {
    text = text.substr(cut + 3);
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
  {
    text.pop_back();
  }
  return text;
}

/// Collects the errors and warnings of the sub-filters (and their
/// executives) instead of printing them.
struct Messages
{
  std::vector<std::string> Errors, Warnings;
  vtkNew<vtkCallbackCommand> Command;

  Messages()
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback([](vtkObject*, unsigned long event, void* client, void* data) {
      auto* self = static_cast<Messages*>(client);
      (event == vtkCommand::ErrorEvent ? self->Errors : self->Warnings).push_back(EventText(data));
    });
  }
  void Watch(vtkAlgorithm* a)
  {
    for (vtkObject* o : { static_cast<vtkObject*>(a), static_cast<vtkObject*>(a->GetExecutive()) })
    {
      o->AddObserver(vtkCommand::ErrorEvent, this->Command);
      o->AddObserver(vtkCommand::WarningEvent, this->Command);
    }
  }
};

/// The comma-separated list as an OGR SQL `class IN (...)` clause (empty for an empty list).
std::string ClassFilter(const std::string& list)
{
  std::stringstream in(list);
  std::string item, clause;
  while (std::getline(in, item, ','))
  {
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    if (item.empty())
    {
      continue;
    }
    std::string quoted;
    for (char c : item)
    {
      quoted += (c == '\'') ? std::string("''") : std::string(1, c);
    }
    clause += (clause.empty() ? "" : ",") + ("'" + quoted + "'");
  }
  return clause.empty() ? clause : "class IN (" + clause + ")";
}

/// The cut lines of a tile in scene coordinates: x of its data-tile
/// columns' edges, y of its rows' edges (both sides of the tile included).
struct CutLines
{
  std::vector<double> X, Y;

  bool On(double v, const std::vector<double>& lines) const
  {
    auto it = std::lower_bound(lines.begin(), lines.end(), v - CutTolerance);
    return it != lines.end() && *it <= v + CutTolerance;
  }
};

CutLines MakeCutLines(const double origin[3], int z, int x, int y, int level)
{
  CutLines lines;
  const int shift = std::max(0, level - z);
  const double n = std::ldexp(1.0, level);
  double box[4];
  minibay::TileBounds(x, y, z, box);
  const double midLon = 0.5 * (box[0] + box[2]), midLat = 0.5 * (box[1] + box[3]);
  for (long long i = 0; i <= (1LL << shift); ++i)
  {
    const double col = static_cast<double>((static_cast<long long>(x) << shift) + i);
    const double row = static_cast<double>((static_cast<long long>(y) << shift) + i);
    const double lon = col / n * 360.0 - 180.0;
    const double lat = std::atan(std::sinh(minibay::mercator::Pi * (1.0 - 2.0 * row / n))) * 180.0 /
      minibay::mercator::Pi;
    const double p[3] = { lon, midLat, 0.0 }, q[3] = { midLon, lat, 0.0 };
    double s[3];
    vtkMiniBayFrame::GeographicToScene(origin, p, s);
    lines.X.push_back(s[0]);
    vtkMiniBayFrame::GeographicToScene(origin, q, s);
    lines.Y.push_back(s[1]);
  }
  std::sort(lines.X.begin(), lines.X.end());
  std::sort(lines.Y.begin(), lines.Y.end());
  return lines;
}

/// Whether a face's points all lie on one cut line.
bool OnCutLine(vtkPolyData* pd, const vtkIdType* pts, vtkIdType npts, const CutLines& lines)
{
  if (npts < 3)
  {
    return false;
  }
  double p0[3];
  pd->GetPoint(pts[0], p0);
  bool onX = lines.On(p0[0], lines.X), onY = lines.On(p0[1], lines.Y);
  for (vtkIdType k = 1; k < npts && (onX || onY); ++k)
  {
    double p[3];
    pd->GetPoint(pts[k], p);
    onX = onX && std::abs(p[0] - p0[0]) <= 2 * CutTolerance;
    onY = onY && std::abs(p[1] - p0[1]) <= 2 * CutTolerance;
  }
  return onX || onY;
}

/// BuildingId: the footprint's FeatureId in the reader's output, to its SourceId.
void ToSourceIds(vtkPolyData* out, vtkPolyData* footprints)
{
  vtkCellData* outCD = out->GetCellData();
  auto* ids = vtkIdTypeArray::SafeDownCast(outCD->GetArray("BuildingId"));
  vtkDataArray* feature = footprints->GetCellData()->GetArray("FeatureId");
  vtkDataArray* source = footprints->GetCellData()->GetArray("SourceId");
  if (ids && feature && source)
  {
    std::unordered_map<vtkIdType, vtkIdType> toSource;
    for (vtkIdType c = 0; c < feature->GetNumberOfTuples(); ++c)
    {
      toSource.emplace(static_cast<vtkIdType>(feature->GetTuple1(c)),
        static_cast<vtkIdType>(source->GetTuple1(c)));
    }
    for (vtkIdType c = 0; c < ids->GetNumberOfValues(); ++c)
    {
      auto it = toSource.find(ids->GetValue(c));
      ids->SetValue(c, it == toSource.end() ? -1 : it->second);
    }
  }
}

/// The faces of one footprint (its BuildingId before SourceIds, and its base).
using PieceKey = std::pair<vtkIdType, float>;

/// A piece cut by a tile edge: the cut segments' ends (x, y pairs).
struct CutPiece
{
  std::vector<double> Segments; // x0, y0, x1, y1 per segment
  double Raise = 0.0;
};

/// Marks the faces on cut lines and collects each cut piece's cut segments.
std::vector<bool> FindCutWalls(vtkPolyData* in, const CutLines& lines, std::map<PieceKey, CutPiece>& cuts)
{
  vtkDataArray* ids = in->GetCellData()->GetArray("BuildingId");
  vtkDataArray* base = in->GetCellData()->GetArray("Base");
  std::vector<bool> cut(static_cast<size_t>(in->GetNumberOfPolys()), false);
  const vtkIdType first = in->GetNumberOfVerts() + in->GetNumberOfLines();
  const vtkIdType* pts = nullptr;
  vtkIdType npts = 0, i = 0;
  vtkCellArray* polys = in->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts); ++i)
  {
    if (!OnCutLine(in, pts, npts, lines))
    {
      continue;
    }
    cut[static_cast<size_t>(i)] = true;
    if (ids && base && npts == 4)
    {
      const PieceKey key(static_cast<vtkIdType>(ids->GetTuple1(first + i)),
        static_cast<float>(base->GetTuple1(first + i)));
      double a[3], b[3];
      in->GetPoint(pts[0], a);
      in->GetPoint(pts[1], b);
      if (std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) < CutTolerance)
      {
        in->GetPoint(pts[2], b); // a quad's first edge may be vertical
      }
      cuts[key].Segments.insert(cuts[key].Segments.end(), { a[0], a[1], b[0], b[1] });
    }
  }
  return cut;
}

/// How far each cut piece's roof rises: to the lowest ground along its cut
/// segments plus its height, the same on both sides of the edge.
void RoofRaises(vtkPolyData* terrain, std::map<PieceKey, CutPiece>& cuts)
{
  const std::shared_ptr<const minibay::TerrainProbe> probe = minibay::TerrainProbe::For(terrain);
  for (auto& c : cuts)
  {
    double low = VTK_DOUBLE_MAX;
    const std::vector<double>& s = c.second.Segments;
    for (size_t k = 0; probe && k + 3 < s.size(); k += 4)
    {
      const double len = std::hypot(s[k + 2] - s[k], s[k + 3] - s[k + 1]);
      const int steps = std::max(1, std::min(10000, static_cast<int>(std::ceil(len / CutSampleSpacing))));
      for (int i = 0; i <= steps; ++i)
      {
        const double t = static_cast<double>(i) / steps;
        double z;
        if (probe->Height(s[k] + t * (s[k + 2] - s[k]), s[k + 1] + t * (s[k + 3] - s[k + 1]), z))
        {
          low = std::min(low, z);
        }
      }
    }
    c.second.Raise = low < VTK_DOUBLE_MAX ? std::max(0.0, low - c.first.second) : 0.0;
  }
}

/// Raises the roof points (z at base + height) of the cut pieces.
void RaiseRoofs(vtkPolyData* pd, const std::map<PieceKey, CutPiece>& cuts)
{
  vtkDataArray* ids = pd->GetCellData()->GetArray("BuildingId");
  vtkDataArray* base = pd->GetCellData()->GetArray("Base");
  vtkDataArray* height = pd->GetCellData()->GetArray("Height");
  if (!ids || !base || !height || cuts.empty())
  {
    return;
  }
  vtkNew<vtkPoints> points;
  points->DeepCopy(pd->GetPoints());
  std::vector<bool> raised(static_cast<size_t>(points->GetNumberOfPoints()), false);
  const vtkIdType first = pd->GetNumberOfVerts() + pd->GetNumberOfLines();
  const vtkIdType* pts = nullptr;
  vtkIdType npts = 0, cell = first;
  vtkCellArray* polys = pd->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts); ++cell)
  {
    const float b = static_cast<float>(base->GetTuple1(cell));
    auto it = cuts.find(PieceKey(static_cast<vtkIdType>(ids->GetTuple1(cell)), b));
    if (it == cuts.end() || it->second.Raise <= 0.0)
    {
      continue;
    }
    const double top = base->GetTuple1(cell) + height->GetTuple1(cell);
    for (vtkIdType k = 0; k < npts; ++k)
    {
      double p[3];
      points->GetPoint(pts[k], p);
      if (!raised[static_cast<size_t>(pts[k])] && p[2] >= top - 0.01)
      {
        p[2] += it->second.Raise;
        points->SetPoint(pts[k], p);
        raised[static_cast<size_t>(pts[k])] = true;
      }
    }
  }
  pd->SetPoints(points);
}

/// The buildings without their faces on cut lines, cut pieces' roofs
/// raised to a level both sides share; BuildingId from FeatureId to SourceId.
vtkIdType RemoveCutWalls(
  vtkPolyData* in, vtkPolyData* footprints, vtkPolyData* terrain, const CutLines& lines, vtkPolyData* out)
{
  std::map<PieceKey, CutPiece> cuts;
  const std::vector<bool> cut = FindCutWalls(in, lines, cuts);
  RoofRaises(terrain, cuts);
  vtkNew<vtkCellArray> polys;
  vtkCellData* inCD = in->GetCellData();
  vtkCellData* outCD = out->GetCellData();
  const vtkIdType first = in->GetNumberOfVerts() + in->GetNumberOfLines();
  outCD->CopyAllocate(inCD, in->GetNumberOfPolys());
  vtkIdType kept = 0, i = 0;
  const vtkIdType* pts = nullptr;
  vtkIdType npts = 0;
  vtkCellArray* inPolys = in->GetPolys();
  for (inPolys->InitTraversal(); inPolys->GetNextCell(npts, pts); ++i)
  {
    if (!cut[static_cast<size_t>(i)])
    {
      polys->InsertNextCell(npts, pts);
      outCD->CopyData(inCD, first + i, kept++);
    }
  }
  out->SetPoints(in->GetPoints());
  out->GetPointData()->ShallowCopy(in->GetPointData());
  out->SetPolys(polys);
  outCD->Squeeze();
  RaiseRoofs(out, cuts);
  ToSourceIds(out, footprints);
  return static_cast<vtkIdType>(std::count(cut.begin(), cut.end(), true));
}
}

/// The sub-filters, kept between runs so that a layer is read again only
/// when its request changes.
struct vtkMiniBayCityTileSource::Internals
{
  vtkNew<vtkMiniBayMapLayerReader> Buildings, Roads, Cover, Water, Land;
  vtkNew<vtkMiniBayBuildings> Extrude;
  vtkNew<vtkMiniBayDrape> Drape;
  vtkNew<vtkMiniBayGroundMap> Ground;
  Messages Notes;
  std::vector<std::string> Warnings; ///< ours: the data tiles left out
  std::vector<std::string> SubNotes; ///< the sub-filters' warnings

  Internals()
  {
    for (vtkMiniBayMapLayerReader* r : { this->Buildings.Get(), this->Roads.Get(), this->Cover.Get(),
           this->Water.Get() })
    {
      r->SkipBadTilesOn();
    }
    this->Buildings->SetLayerName("building");
    this->Buildings->AddSourceIdsOn();
    this->Roads->SetLayerName("transportation");
    this->Cover->SetLayerName("landcover");
    this->Water->SetLayerName("water");
    for (vtkAlgorithm* a : std::initializer_list<vtkAlgorithm*>{ this->Buildings, this->Roads,
           this->Cover, this->Water, this->Land, this->Extrude, this->Drape, this->Ground })
    {
      this->Notes.Watch(a);
    }
  }

  /// Runs a: false with the first error it reported in `error`.
  bool Run(vtkAlgorithm* a, std::string& error)
  {
    this->Notes.Errors.clear();
    a->Update();
    this->SubNotes.insert(this->SubNotes.end(), this->Notes.Warnings.begin(), this->Notes.Warnings.end());
    this->Notes.Warnings.clear();
    if (!this->Notes.Errors.empty())
    {
      error = this->Notes.Errors.front();
      return false;
    }
    return true;
  }
};

//------------------------------------------------------------------------------
vtkMiniBayCityTileSource::vtkMiniBayCityTileSource()
  : Impl(new Internals)
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(3);
  vtkMiniBayFrame::GetDefaultOrigin(this->Origin);
}

vtkMiniBayCityTileSource::~vtkMiniBayCityTileSource() = default;

int vtkMiniBayCityTileSource::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

double vtkMiniBayCityTileSource::AutomaticMinimumBuildingHeight(int z, int y, int dataZoom)
{
  if (z >= dataZoom)
  {
    return 0.0;
  }
  double box[4];
  minibay::TileBounds(0, y, z, box);
  const double lat = 0.5 * (box[1] + box[3]) * minibay::mercator::Pi / 180.0;
  return minibay::mercator::EarthCircumference * std::cos(lat) / std::ldexp(1.0, z) / 64.0;
}

std::string vtkMiniBayCityTileSource::AutomaticRoadClasses(int z, int dataZoom)
{
  const int coarser = dataZoom - z;
  if (coarser <= 0)
  {
    return std::string();
  }
  std::string classes = "motorway,trunk";
  classes += coarser <= 3 ? ",primary" : "";
  classes += coarser <= 2 ? ",secondary" : "";
  classes += coarser <= 1 ? ",tertiary,rail" : "";
  return classes;
}

namespace
{
void ToStrings(const std::vector<std::string>& lines, vtkStringArray* out)
{
  if (out)
  {
    out->Reset();
    for (const std::string& line : lines)
    {
      out->InsertNextValue(line);
    }
  }
}
}

void vtkMiniBayCityTileSource::GetWarnings(vtkStringArray* warnings) const
{
  ToStrings(this->Impl->Warnings, warnings);
}

void vtkMiniBayCityTileSource::GetNotes(vtkStringArray* notes) const
{
  ToStrings(this->Impl->SubNotes, notes);
}

/// What one run reads: the box, the rules of the level, the cut lines.
struct vtkMiniBayCityTileSource::TileRequest
{
  double Origin[3];
  double ReadBox[4];
  bool Clip = false;     ///< deeper than the data: cut features to the tile
  bool ReadMap = false;  ///< at most MaximumDataTiles data tiles
  bool ReadBuildings = false;
  double MinHeight = 0.0;
  std::string BuildingFilter, RoadFilter;
  CutLines Lines;
};

namespace
{
/// The building rule as an OGR SQL clause (empty for 0: every building).
std::string HeightFilter(double minHeight)
{
  if (minHeight <= 0.0)
  {
    return std::string();
  }
  std::ostringstream f;
  f.precision(12);
  f << "render_height >= " << minHeight;
  return f.str();
}

/// The bad tiles of the readers, one line per file.
std::vector<std::string> BadTiles(const std::vector<vtkMiniBayMapLayerReader*>& readers)
{
  std::vector<std::string> lines;
  std::set<std::string> files;
  vtkNew<vtkStringArray> bad;
  for (vtkMiniBayMapLayerReader* r : readers)
  {
    r->GetBadTiles(bad);
    for (vtkIdType i = 0; i < bad->GetNumberOfValues(); ++i)
    {
      const std::string line = bad->GetValue(i);
      const size_t end = line.find(".pbf");
      if (files.insert(line.substr(0, end == std::string::npos ? line.size() : end)).second)
      {
        lines.push_back(line);
      }
    }
  }
  return lines;
}
}

//------------------------------------------------------------------------------
int vtkMiniBayCityTileSource::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* terrain = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* ground = vtkPolyData::GetData(outputVector, GroundPort);
  vtkPolyData* buildings = vtkPolyData::GetData(outputVector, BuildingsPort);
  vtkPolyData* roads = vtkPolyData::GetData(outputVector, RoadsPort);
  this->NumberOfDataTiles = this->NumberOfBadTiles = 0;
  this->NumberOfBuildings = this->NumberOfRoads = this->NumberOfCutWalls = 0;
  this->Impl->Warnings.clear();
  this->Impl->SubNotes.clear();
  TileRequest request;
  std::string error;
  if (!this->PlanRequest(terrain, request, error) || !this->ReadLayers(request, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  vtkNew<vtkPolyData> ground0;
  ground0->ShallowCopy(terrain);
  if (!this->BuildLayers(request, ground0, ground, buildings, roads, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  for (vtkPolyData* out : { ground, buildings, roads })
  {
    vtkMiniBayFrame::StampFieldData(out, request.Origin);
  }
  return 1;
}

bool vtkMiniBayCityTileSource::PlanRequest(vtkPolyData* terrain, TileRequest& r, std::string& error)
{
  const int z = this->TileZ, n = 1 << std::min(z, 30);
  if (!terrain || terrain->GetNumberOfPoints() == 0)
  {
    error = "no terrain on input 0";
    return false;
  }
  if (this->TileX >= n || this->TileY >= n)
  {
    error = "tile " + std::to_string(z) + "/" + std::to_string(this->TileX) + "/" +
      std::to_string(this->TileY) + ": TileX and TileY must be below 2^TileZ = " + std::to_string(n);
    return false;
  }
  if (this->TileFolder.empty())
  {
    error = "TileFolder is not set";
    return false;
  }
  if (!vtksys::SystemTools::FileIsDirectory(this->TileFolder))
  {
    error = this->TileFolder + ": tile folder not found (TileFolder)";
    return false;
  }
  if (!vtkMiniBayFrame::ReadFieldData(terrain, r.Origin))
  {
    std::copy(this->Origin, this->Origin + 3, r.Origin);
  }
  if (!vtkMiniBayFrame::CheckValidOrigin(r.Origin, &error))
  {
    return false;
  }
  double box[4];
  minibay::TileBounds(this->TileX, this->TileY, z, box);
  r.ReadBox[0] = box[0] + Hair;
  r.ReadBox[1] = box[1] + Hair;
  r.ReadBox[2] = box[2] - Hair;
  r.ReadBox[3] = box[3] - Hair;
  r.Clip = z > this->DataZoom;
  r.ReadMap = z > this->DataZoom || (this->DataZoom - z) <= 6; // 4^6 = 4096 data tiles
  r.MinHeight = this->MinimumBuildingHeight > 0.0
    ? this->MinimumBuildingHeight
    : AutomaticMinimumBuildingHeight(z, this->TileY, this->DataZoom);
  r.ReadBuildings = r.ReadMap && r.MinHeight <= TallestBuilding;
  r.BuildingFilter = HeightFilter(r.MinHeight);
  r.RoadFilter =
    ClassFilter(this->RoadClasses.empty() ? AutomaticRoadClasses(z, this->DataZoom) : this->RoadClasses);
  r.Lines = MakeCutLines(r.Origin, z, this->TileX, this->TileY, std::max(z, this->DataZoom));
  this->UsedMinimumBuildingHeight = r.MinHeight;
  return true;
}

bool vtkMiniBayCityTileSource::ReadLayers(const TileRequest& r, std::string& error)
{
  Internals& in = *this->Impl;
  in.Buildings->SetAttributeFilter(r.BuildingFilter.c_str());
  in.Roads->SetAttributeFilter(r.RoadFilter.c_str());
  std::vector<vtkMiniBayMapLayerReader*> ran; // only these report bad tiles (the others' lists are old)
  for (vtkMiniBayMapLayerReader* reader : { in.Buildings.Get(), in.Roads.Get(), in.Cover.Get(), in.Water.Get() })
  {
    reader->SetFileName(this->TileFolder.c_str());
    reader->SetZoom(this->DataZoom);
    reader->SetLonLatBox(r.ReadBox[0], r.ReadBox[1], r.ReadBox[2], r.ReadBox[3]);
    reader->SetOrigin(r.Origin[0], r.Origin[1], r.Origin[2]);
    reader->SetClipToBox(r.Clip);
    const bool wanted = r.ReadMap && (reader != in.Buildings.Get() || r.ReadBuildings);
    if (wanted && !in.Run(reader, error))
    {
      return false;
    }
    if (wanted)
    {
      ran.push_back(reader);
    }
  }
  if (!this->LandFile.empty())
  {
    in.Land->SetFileName(this->LandFile.c_str());
    in.Land->SetOrigin(r.Origin[0], r.Origin[1], r.Origin[2]);
    if (!in.Run(in.Land, error))
    {
      error = "LandFile: " + error;
      return false;
    }
  }
  for (const std::string& bad : BadTiles(ran))
  {
    std::ostringstream line;
    line << bad << " (left out; the rest of tile " << this->TileZ << "/" << this->TileX << "/"
         << this->TileY << " is built)";
    vtkWarningMacro(<< line.str());
    in.Warnings.push_back(line.str());
    ++this->NumberOfBadTiles;
  }
  auto& w = in.SubNotes;
  w.erase(std::remove_if(w.begin(), w.end(),
            [](const std::string& s) { return s.find("(tile left out)") != std::string::npos; }),
    w.end());
  this->NumberOfDataTiles = r.ReadMap ? in.Cover->GetNumberOfTiles() : 0;
  return true;
}

bool vtkMiniBayCityTileSource::BuildLayers(const TileRequest& r, vtkPolyData* terrain, vtkPolyData* ground,
  vtkPolyData* buildings, vtkPolyData* roads, std::string& error)
{
  Internals& in = *this->Impl;
  in.Ground->SetInputData(0, terrain);
  in.Ground->SetLandColorMode(this->GroundColorMode);
  in.Ground->SetInputConnection(1, this->LandFile.empty() ? nullptr : in.Land->GetOutputPort());
  // An empty layer (no data tile, or none of it) has no attribute arrays: left out.
  const bool cover = r.ReadMap && in.Cover->GetOutput()->GetNumberOfPolys() > 0;
  const bool water = r.ReadMap && in.Water->GetOutput()->GetNumberOfPolys() > 0;
  in.Ground->SetInputConnection(2, cover ? in.Cover->GetOutputPort() : nullptr);
  in.Ground->SetInputConnection(3, water ? in.Water->GetOutputPort() : nullptr);
  if (!in.Run(in.Ground, error))
  {
    return false;
  }
  ground->ShallowCopy(in.Ground->GetOutput());
  if (r.ReadMap && this->GroundColorMode == vtkMiniBayGroundMap::TERRAIN_COLORS &&
    this->CoverageFadeWidth > 0.0)
  {
    this->FadeCoverAtCoverageEdge(r, terrain, ground);
  }
  if (r.ReadBuildings && in.Buildings->GetOutput()->GetNumberOfPolys() > 0)
  {
    in.Extrude->SetInputConnection(in.Buildings->GetOutputPort());
    in.Extrude->SetTerrainData(terrain);
    if (!in.Run(in.Extrude, error))
    {
      return false;
    }
    this->NumberOfCutWalls = RemoveCutWalls(in.Extrude->GetOutput(), in.Buildings->GetOutput(), terrain, r.Lines, buildings);
    this->NumberOfBuildings = in.Extrude->GetNumberOfBuildings();
  }
  if (r.ReadMap && in.Roads->GetOutput()->GetNumberOfLines() > 0)
  {
    // Coarser levels sample the ribbons more sparsely: a quarter of the level's error.
    const double levelError = AutomaticMinimumBuildingHeight(this->TileZ, this->TileY, this->DataZoom);
    in.Drape->SetSampleSpacing(std::max(minibay::DrapeParameters::SampleSpacing.Default, levelError / 4));
    in.Drape->SetInputConnection(0, in.Roads->GetOutputPort());
    in.Drape->SetInputData(1, terrain);
    if (!in.Run(in.Drape, error))
    {
      return false;
    }
    roads->ShallowCopy(in.Drape->GetOutput());
    this->NumberOfRoads = in.Drape->GetNumberOfRibbons();
  }
  return true;
}

namespace
{
/// Which data tiles of a folder exist (a missing one is beyond the data or open water), cached.
class DataTiles
{
public:
  DataTiles(const std::string& folder, int zoom)
    : Folder(folder + "/" + std::to_string(zoom) + "/")
  {
  }

  bool Has(long long x, long long y)
  {
    auto it = this->Known.find({ x, y });
    if (it == this->Known.end())
    {
      const std::string file = this->Folder + std::to_string(x) + "/" + std::to_string(y) + ".pbf";
      it = this->Known.emplace(std::make_pair(x, y), vtksys::SystemTools::FileExists(file, true)).first;
    }
    return it->second;
  }

  /**
   * Distance (in data tiles) from (u, v), data tile coordinates of its own
   * tile (floor(u), floor(v)), to the nearest missing one of the 8 around
   * it; 1 or more when none is missing.
   */
  double EdgeDistance(double u, double v)
  {
    const long long x = static_cast<long long>(std::floor(u)), y = static_cast<long long>(std::floor(v));
    const double fu = u - x, fv = v - y;
    double best = 1.0;
    for (int dy = -1; dy <= 1; ++dy)
    {
      for (int dx = -1; dx <= 1; ++dx)
      {
        if ((dx != 0 || dy != 0) && !this->Has(x + dx, y + dy))
        {
          const double ex = dx < 0 ? fu : dx > 0 ? 1.0 - fu : 0.0;
          const double ey = dy < 0 ? fv : dy > 0 ? 1.0 - fv : 0.0;
          best = std::min(best, std::hypot(ex, ey));
        }
      }
    }
    return best;
  }

private:
  std::string Folder;
  std::map<std::pair<long long, long long>, bool> Known;
};
}

void vtkMiniBayCityTileSource::FadeCoverAtCoverageEdge(
  const TileRequest& r, vtkPolyData* terrain, vtkPolyData* ground)
{
  vtkDataArray* base = terrain->GetPointData()->GetArray("TerrainColors");
  vtkDataArray* wet = terrain->GetPointData()->GetArray("Water");
  vtkDataArray* cls = ground->GetPointData()->GetArray("MapClass");
  vtkDataArray* painted = ground->GetPointData()->GetArray("TerrainColors");
  if (!base || !cls || !painted)
  {
    return;
  }
  vtkNew<vtkUnsignedCharArray> colors; // the ground map's output stays as it is (it is kept between runs)
  colors->DeepCopy(painted);
  DataTiles tiles(this->TileFolder, this->DataZoom);
  const double n = std::ldexp(1.0, this->DataZoom);
  for (vtkIdType i = 0; i < ground->GetNumberOfPoints(); ++i)
  {
    const int c = static_cast<int>(cls->GetTuple1(i));
    if (c < vtkMiniBayGroundMap::GRASS || c > vtkMiniBayGroundMap::ROCK || (wet && wet->GetTuple1(i) > 0))
    {
      continue;
    }
    double p[3], lla[3];
    ground->GetPoint(i, p);
    vtkMiniBayFrame::SceneToGeographic(r.Origin, p, lla);
    const double u = minibay::mercator::XFromLng(lla[0]) * n, v = minibay::mercator::YFromLat(lla[1]) * n;
    const double tileWidth =
      minibay::mercator::EarthCircumference * std::cos(lla[1] * minibay::mercator::Pi / 180.0) / n;
    const double w = std::min(1.0, tiles.EdgeDistance(u, v) * tileWidth / this->CoverageFadeWidth);
    for (int k = 0; w < 1.0 && k < 3; ++k)
    {
      const double b = base->GetComponent(i, k);
      colors->SetComponent(i, k, std::floor(b + w * (painted->GetComponent(i, k) - b) + 0.5));
    }
  }
  ground->GetPointData()->AddArray(colors);
}

//------------------------------------------------------------------------------
void vtkMiniBayCityTileSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Tile: " << this->TileZ << "/" << this->TileX << "/" << this->TileY << "\n";
  os << indent << "TileFolder: " << this->TileFolder << "\n";
  os << indent << "DataZoom: " << this->DataZoom << "\n";
  os << indent << "LandFile: " << this->LandFile << "\n";
  os << indent << "Origin: " << this->Origin[0] << " " << this->Origin[1] << " " << this->Origin[2] << "\n";
  os << indent << "MinimumBuildingHeight: " << this->MinimumBuildingHeight << "\n";
  os << indent << "RoadClasses: " << this->RoadClasses << "\n";
  os << indent << "GroundColorMode: " << this->GroundColorMode << "\n";
  os << indent << "CoverageFadeWidth: " << this->CoverageFadeWidth << "\n";
  os << indent << "UsedMinimumBuildingHeight: " << this->UsedMinimumBuildingHeight << "\n";
  os << indent << "NumberOfDataTiles: " << this->NumberOfDataTiles << "\n";
  os << indent << "NumberOfBadTiles: " << this->NumberOfBadTiles << "\n";
  os << indent << "NumberOfBuildings: " << this->NumberOfBuildings << "\n";
  os << indent << "NumberOfRoads: " << this->NumberOfRoads << "\n";
  os << indent << "NumberOfCutWalls: " << this->NumberOfCutWalls << "\n";
}
