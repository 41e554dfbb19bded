// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayBuildings.h"

#include "MiniBayTerrainProbe.h"
#include "vtkMiniBayFrame.h"

#include "vtkAlgorithmOutput.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkContourTriangulator.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtkStringArray.h"
#include "vtkTrivialProducer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

#include <vtksys/SystemTools.hxx>

vtkStandardNewMacro(vtkMiniBayBuildings);

namespace
{
/// Meters: the widest footprint taken as a building (the largest real ones are about 2 km).
constexpr double MaximumFootprintSize = 10000.0;
/// Meters: the tallest height taken (the tallest building, the Burj Khalifa, is 828 m).
constexpr double MaximumHeight = 1000.0;
/// Vertices of a footprint (all its rings) triangulated as they are (the largest real one has 460).
constexpr size_t MaximumFootprintVertices = 2048;
/// Terrain samples along one footprint's rings (the spacing grows beyond).
constexpr double MaximumGroundSamples = 1.0e5;
/// Building ids named in a warning.
constexpr size_t NamedIds = 5;

using XY = std::array<double, 2>;

/**
 * A height column: numbers, or text parsed per value ("12", "12.5 m";
 * OGR types a whole GeoJSON column as text when one value is not a number).
 */
class HeightColumn
{
public:
  HeightColumn(vtkCellData* cd, const std::string& name)
    : Numbers(cd->GetArray(name.c_str()))
    , Text(vtkStringArray::SafeDownCast(cd->GetAbstractArray(name.c_str())))
  {
  }

  enum Status
  {
    MISSING,
    NUMBER,
    UNPARSABLE
  };

  /// The value of a cell: MISSING (no column, NaN, empty text), NUMBER, or UNPARSABLE text.
  Status Get(vtkIdType cell, double& value) const
  {
    if (this->Numbers && cell < this->Numbers->GetNumberOfTuples())
    {
      value = this->Numbers->GetTuple1(cell);
      return std::isnan(value) ? MISSING : NUMBER;
    }
    if (!this->Text || cell >= this->Text->GetNumberOfValues())
    {
      return MISSING;
    }
    return Parse(this->Text->GetValue(cell), value);
  }

  /// A number with an optional unit m (metre, meter, s): "12", " 12.5 m".
  static Status Parse(const std::string& text, double& value)
  {
    const char* p = text.c_str();
    const char* end = p + text.size();
    auto blank = [&]() {
      while (p < end && (*p == ' ' || *p == '\t'))
      {
        ++p;
      }
    };
    blank();
    while (end > p && (end[-1] == ' ' || end[-1] == '\t'))
    {
      --end;
    }
    if (p == end)
    {
      return MISSING;
    }
    p += (*p == '+') ? 1 : 0;
    const auto parsed = std::from_chars(p, end, value);
    if (parsed.ec != std::errc())
    {
      return UNPARSABLE;
    }
    p = parsed.ptr;
    blank();
    const std::string unit = vtksys::SystemTools::LowerCase(std::string(p, end));
    for (const char* u : { "", "m", "meter", "meters", "metre", "metres" })
    {
      if (unit == u)
      {
        return NUMBER;
      }
    }
    return UNPARSABLE;
  }

private:
  vtkDataArray* Numbers;
  vtkStringArray* Text;
};

/// Counts of one kind of problem with the first building ids.
struct Problem
{
  vtkIdType Count = 0;
  std::vector<vtkIdType> Ids;
  void Add(vtkIdType id)
  {
    if (this->Ids.size() < NamedIds)
    {
      this->Ids.push_back(id);
    }
    ++this->Count;
  }
  std::string Which() const
  {
    std::string text = this->Ids.size() == 1 ? "feature " : "features ";
    for (size_t i = 0; i < this->Ids.size(); ++i)
    {
      text += (i ? ", " : "") + std::to_string(this->Ids[i]);
    }
    return text + (this->Count > static_cast<vtkIdType>(this->Ids.size()) ? ", ..." : "");
  }
};

/// Drops each vertex closer than tolerance to the last one kept, and the last ones too close to the first.
void MergeClose(const std::vector<XY>& in, double tolerance, std::vector<XY>& out)
{
  const double t2 = tolerance * tolerance;
  auto far = [t2](const XY& a, const XY& b) {
    return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) >= t2;
  };
  out.clear();
  for (const XY& p : in)
  {
    if (out.empty() || far(p, out.back()))
    {
      out.push_back(p);
    }
  }
  while (out.size() > 1 && !far(out.back(), out.front()))
  {
    out.pop_back();
  }
}

/**
 * Simplifies rings (one footprint: outer first) to at most
 * MaximumFootprintVertices in all by merging vertices closer than a
 * tolerance (1 cm, doubled until they fit); a hole left with fewer than
 * three vertices is dropped (emptied). Returns the tolerance, 0 when the
 * rings already fit.
 */
double Simplify(std::vector<XY>* rings, size_t count)
{
  size_t total = 0;
  for (size_t r = 0; r < count; ++r)
  {
    total += rings[r].size();
  }
  if (total <= MaximumFootprintVertices)
  {
    return 0.0;
  }
  std::vector<std::vector<XY>> out(count);
  double tolerance = 0.01;
  for (int pass = 0; pass < 64; ++pass, tolerance *= 2.0)
  {
    total = 0;
    for (size_t r = 0; r < count; ++r)
    {
      MergeClose(rings[r], tolerance, out[r]);
      total += out[r].size() >= 3 ? out[r].size() : 0;
    }
    if (total <= MaximumFootprintVertices)
    {
      break;
    }
  }
  for (size_t r = 0; r < count; ++r)
  {
    rings[r] = out[r].size() >= 3 ? std::move(out[r]) : std::vector<XY>();
  }
  return tolerance;
}

/// The non-empty rings of a footprint (a simplified footprint may have emptied holes).
void FootprintRings(const std::vector<std::vector<XY>>& rings, size_t first, size_t count,
  std::vector<std::vector<XY>>& out)
{
  out.clear();
  for (size_t r = first; r < first + count; ++r)
  {
    if (!rings[r].empty())
    {
      out.push_back(rings[r]);
    }
  }
}

/// One footprint: consecutive rings of the input (outer first).
struct Footprint
{
  size_t FirstRing;
  size_t NumberOfRings;
  vtkIdType Feature;
  double Height;
  double MinHeight;
  bool Known;
  double Ground = 0.0;
  bool OnTerrain = true;
  bool Bad = false;
};

/// Even-odd point-in-polygon over all rings (holes excluded).
bool Inside(const std::vector<std::vector<XY>>& rings, double x, double y)
{
  bool in = false;
  for (const auto& ring : rings)
  {
    const size_t n = ring.size();
    for (size_t i = 0, j = n - 1; i < n; j = i++)
    {
      const XY& a = ring[i];
      const XY& b = ring[j];
      if ((a[1] > y) != (b[1] > y) && x < (b[0] - a[0]) * (y - a[1]) / (b[1] - a[1]) + a[0])
      {
        in = !in;
      }
    }
  }
  return in;
}

/// Strictly convex and counter-clockwise (no collinear vertex: a fan then has no sliver).
bool Convex(const std::vector<XY>& ring)
{
  const size_t n = ring.size();
  for (size_t i = 0; i < n; ++i)
  {
    const XY& a = ring[i];
    const XY& b = ring[(i + 1) % n];
    const XY& c = ring[(i + 2) % n];
    if ((b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]) <= 0.0)
    {
      return false;
    }
  }
  return true;
}

double SignedArea(const std::vector<XY>& ring)
{
  double a = 0.0;
  for (size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++)
  {
    a += ring[j][0] * ring[i][1] - ring[i][0] * ring[j][1];
  }
  return 0.5 * a;
}
}

//------------------------------------------------------------------------------
vtkMiniBayBuildings::vtkMiniBayBuildings()
{
  this->SetNumberOfInputPorts(2);
}

vtkMiniBayBuildings::~vtkMiniBayBuildings() = default;

void vtkMiniBayBuildings::SetTerrainConnection(vtkAlgorithmOutput* port)
{
  this->SetInputConnection(1, port);
}

void vtkMiniBayBuildings::SetTerrainData(vtkDataObject* terrain)
{
  vtkNew<vtkTrivialProducer> producer;
  producer->SetOutput(terrain);
  this->SetInputConnection(1, terrain ? producer->GetOutputPort() : nullptr);
}

int vtkMiniBayBuildings::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
namespace
{
/// The footprints of the input, their rings, and what was wrong with them.
struct FootprintSet
{
  std::vector<std::vector<XY>> Rings;
  std::vector<bool> Finite; ///< per ring: every coordinate finite
  std::vector<Footprint> Footprints;
  // Problems, reported in one warning (and GetWarnings()).
  Problem BadHeight, BadMinHeight, TextHeight, TextMinHeight, Simplified;
  std::map<std::string, Problem> Skips;
  vtkIdType Skipped = 0;
  double LargestTolerance = 0.0;
};

/// A footprint's heights from its cell: a value that is no height (not a
/// number, not finite, not in (0, MaximumHeight] m) is ignored, as a missing one.
void ReadHeights(const HeightColumn& heights, const HeightColumn& minHeights, vtkIdType cell,
  double defaultHeight, Footprint& f, FootprintSet& set)
{
  double h = 0.0, m = 0.0;
  switch (heights.Get(cell, h))
  {
    case HeightColumn::NUMBER:
      if (std::isfinite(h) && h > 0.0 && h <= MaximumHeight)
      {
        f.Height = h;
        f.Known = std::abs(h - defaultHeight) > 0.005;
      }
      else
      {
        set.BadHeight.Add(f.Feature);
      }
      break;
    case HeightColumn::UNPARSABLE:
      set.TextHeight.Add(f.Feature);
      break;
    case HeightColumn::MISSING:
      break;
  }
  switch (minHeights.Get(cell, m))
  {
    case HeightColumn::NUMBER:
      if (std::isfinite(m) && m >= 0.0 && m <= MaximumHeight)
      {
        f.MinHeight = m;
      }
      else
      {
        set.BadMinHeight.Add(f.Feature);
      }
      break;
    case HeightColumn::UNPARSABLE:
      set.TextMinHeight.Add(f.Feature);
      break;
    case HeightColumn::MISSING:
      break;
  }
}

/// Rings and footprints of the input's polygons: a hole (RingId > 0) joins
/// the footprint of its feature and part.
void ReadFootprints(vtkPolyData* input, const std::string& heightName,
  const std::string& minHeightName, double defaultHeight, FootprintSet& set)
{
  vtkCellData* cd = input->GetCellData();
  const vtkIdType firstPolyCell = input->GetNumberOfVerts() + input->GetNumberOfLines();
  vtkDataArray* featureIds = cd->GetArray("FeatureId");
  vtkDataArray* partIds = cd->GetArray("PartId");
  vtkDataArray* ringIds = cd->GetArray("RingId");
  const HeightColumn heights(cd, heightName);
  const HeightColumn minHeights(cd, minHeightName);
  const bool grouped = featureIds && partIds && ringIds;
  vtkCellArray* polys = input->GetPolys();
  vtkNew<vtkIdList> ids;
  const vtkIdType n = polys->GetNumberOfCells();
  set.Rings.reserve(static_cast<size_t>(n));
  vtkIdType prevFeature = -1, prevPart = -1;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const vtkIdType cell = firstPolyCell + i;
    const vtkIdType feature = grouped ? static_cast<vtkIdType>(featureIds->GetTuple1(cell)) : i;
    const vtkIdType part = grouped ? static_cast<vtkIdType>(partIds->GetTuple1(cell)) : 0;
    const bool hole = grouped && ringIds->GetTuple1(cell) > 0;
    polys->GetCellAtId(i, ids);
    std::vector<XY> ring(static_cast<size_t>(ids->GetNumberOfIds()));
    bool ringFinite = true;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      double p[3];
      input->GetPoint(ids->GetId(k), p);
      ring[static_cast<size_t>(k)] = { p[0], p[1] };
      ringFinite = ringFinite && std::isfinite(p[0]) && std::isfinite(p[1]);
    }
    set.Rings.push_back(std::move(ring));
    set.Finite.push_back(ringFinite);
    if (hole && !set.Footprints.empty() && feature == prevFeature && part == prevPart)
    {
      ++set.Footprints.back().NumberOfRings;
      continue;
    }
    prevFeature = feature;
    prevPart = part;
    Footprint f{ set.Rings.size() - 1, 1, feature, defaultHeight, 0.0, false };
    ReadHeights(heights, minHeights, cell, defaultHeight, f, set);
    set.Footprints.push_back(f);
  }
}

/// The lower and upper corners of a ring's bounding box.
void RingBounds(const std::vector<XY>& ring, double lo[2], double hi[2])
{
  lo[0] = lo[1] = VTK_DOUBLE_MAX;
  hi[0] = hi[1] = -VTK_DOUBLE_MAX;
  for (const XY& q : ring)
  {
    for (int k = 0; k < 2; ++k)
    {
      lo[k] = std::min(lo[k], q[k]);
      hi[k] = std::max(hi[k], q[k]);
    }
  }
}

/// Why a footprint cannot be a building (nullptr: it can); simplifies one
/// of more than MaximumFootprintVertices vertices on the way.
const char* CheckFootprint(Footprint& f, FootprintSet& set)
{
  const char* why = nullptr;
  for (size_t r = f.FirstRing; !why && r < f.FirstRing + f.NumberOfRings; ++r)
  {
    why = set.Finite[r] ? nullptr : "a non-finite coordinate";
  }
  if (!why)
  {
    // Bounded work per footprint: triangulation is quadratic in its vertices.
    const double tolerance = Simplify(&set.Rings[f.FirstRing], f.NumberOfRings);
    if (tolerance > 0.0)
    {
      set.Simplified.Add(f.Feature);
      set.LargestTolerance = std::max(set.LargestTolerance, tolerance);
    }
  }
  const std::vector<XY>& outer = set.Rings[f.FirstRing];
  // No building is wider than MaximumFootprintSize: a larger ring is bad
  // input (it would also cost the ground search one sample per 2 m of it).
  double lo[2], hi[2];
  RingBounds(outer, lo, hi);
  if (!why && outer.size() < 3)
  {
    why = "fewer than 3 points";
  }
  if (!why && !(hi[0] - lo[0] <= MaximumFootprintSize && hi[1] - lo[1] <= MaximumFootprintSize))
  {
    why = "wider than 10 km";
  }
  if (!why && f.MinHeight >= f.Height)
  {
    why = "a min height not below the height";
  }
  return why;
}

/// The lowest terrain height under a footprint's rings: sampled along them
/// (at most MaximumGroundSamples samples in all) and at the terrain's own
/// vertices inside; VTK_DOUBLE_MAX when the footprint is off the terrain.
double LowestGround(const minibay::TerrainProbe& probe, const std::vector<std::vector<XY>>& fr,
  double spacing, vtkGenericCell* cell, vtkIdList* ids)
{
  double lo[2], hi[2];
  RingBounds(fr[0], lo, hi);
  double zmin = VTK_DOUBLE_MAX;
  double perimeter = 0.0;
  for (const auto& ring : fr)
  {
    for (size_t i = 0; i < ring.size(); ++i)
    {
      const XY& p = ring[i];
      const XY& q = ring[(i + 1) % ring.size()];
      perimeter += std::hypot(q[0] - p[0], q[1] - p[1]);
    }
  }
  const double step = std::max(spacing, perimeter / MaximumGroundSamples);
  for (const auto& ring : fr)
  {
    for (size_t i = 0; i < ring.size(); ++i)
    {
      const XY& p = ring[i];
      const XY& q = ring[(i + 1) % ring.size()];
      const double len = std::hypot(q[0] - p[0], q[1] - p[1]);
      // Holes are not size-checked: bound their samples too.
      const int steps = std::max(1, static_cast<int>(std::min(std::ceil(len / step), 1.0e4)));
      for (int s = 0; s < steps; ++s)
      {
        const double t = static_cast<double>(s) / steps;
        double z;
        if (probe.Height(p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]), z, cell))
        {
          zmin = std::min(zmin, z);
        }
      }
    }
  }
  ids->Reset();
  const double cx = 0.5 * (lo[0] + hi[0]), cy = 0.5 * (lo[1] + hi[1]);
  probe.VerticesNear(cx, cy, 0.5 * std::hypot(hi[0] - lo[0], hi[1] - lo[1]) + 1e-6, ids);
  for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
  {
    double v[3];
    probe.Vertex(ids->GetId(k), v);
    if (v[0] >= lo[0] && v[0] <= hi[0] && v[1] >= lo[1] && v[1] <= hi[1] && Inside(fr, v[0], v[1]))
    {
      zmin = std::min(zmin, v[2]);
    }
  }
  return zmin;
}

/// Ground level of every good footprint: the lowest terrain point under it.
void GroundLevels(const minibay::TerrainProbe& probe, double spacing, FootprintSet& set)
{
  vtkSMPThreadLocalObject<vtkGenericCell> cells;
  vtkSMPThreadLocalObject<vtkIdList> near;
  vtkSMPTools::For(0, static_cast<vtkIdType>(set.Footprints.size()), [&](vtkIdType begin, vtkIdType end) {
    vtkGenericCell* cell = cells.Local();
    vtkIdList* ids = near.Local();
    std::vector<std::vector<XY>> fr;
    for (vtkIdType b = begin; b < end; ++b)
    {
      Footprint& f = set.Footprints[static_cast<size_t>(b)];
      if (f.Bad)
      {
        continue;
      }
      FootprintRings(set.Rings, f.FirstRing, f.NumberOfRings, fr);
      const double zmin = LowestGround(probe, fr, spacing, cell, ids);
      f.OnTerrain = zmin < VTK_DOUBLE_MAX;
      f.Ground = f.OnTerrain ? zmin : 0.0;
    }
  });
}

/// The output's points, normals, faces and cell arrays as the prisms are made.
struct Prisms
{
  vtkNew<vtkPoints> Points;
  vtkNew<vtkFloatArray> Normals;
  vtkNew<vtkCellArray> Polys;
  vtkNew<vtkIdTypeArray> BuildingId;
  vtkNew<vtkFloatArray> Height, Base, MinHeight;
  vtkNew<vtkUnsignedCharArray> Known;
  vtkNew<vtkIdList> Roof;
  vtkIdType TriangulationFailures = 0;

  Prisms()
  {
    this->Points->SetDataTypeToFloat();
    this->Normals->SetName("Normals");
    this->Normals->SetNumberOfComponents(3);
    this->BuildingId->SetName("BuildingId");
    this->Height->SetName("Height");
    this->MinHeight->SetName("MinHeight");
    this->Base->SetName("Base");
    this->Known->SetName("HeightKnown");
  }

  /// One building: walls, roof (and a floor under a raised part), its cell data.
  void Add(const Footprint& f, std::vector<std::vector<XY>>& fr)
  {
    for (size_t r = 0; r < fr.size(); ++r)
    {
      const double area = SignedArea(fr[r]);
      if ((r == 0) != (area > 0.0)) // outer counter-clockwise, holes clockwise
      {
        std::reverse(fr[r].begin(), fr[r].end());
      }
    }
    const double zb = f.Ground + f.MinHeight, zt = f.Ground + f.Height;
    const vtkIdType firstCell = this->Polys->GetNumberOfCells();
    this->Walls(fr, zb, zt);
    for (int face = 0; face < (f.MinHeight > 0.0 ? 2 : 1); ++face)
    {
      this->Face(fr, face == 0 ? zt : zb, face == 1);
    }
    for (vtkIdType c = firstCell; c < this->Polys->GetNumberOfCells(); ++c)
    {
      this->BuildingId->InsertNextValue(f.Feature);
      this->Height->InsertNextValue(static_cast<float>(f.Height));
      this->Base->InsertNextValue(static_cast<float>(f.Ground));
      this->MinHeight->InsertNextValue(static_cast<float>(f.MinHeight));
      this->Known->InsertNextValue(f.Known ? 1 : 0);
    }
  }

  /// Walls: one quad per edge, outward normals.
  void Walls(const std::vector<std::vector<XY>>& fr, double zb, double zt)
  {
    for (const auto& ring : fr)
    {
      for (size_t i = 0; i < ring.size(); ++i)
      {
        const XY& p = ring[i];
        const XY& q = ring[(i + 1) % ring.size()];
        const double dx = q[0] - p[0], dy = q[1] - p[1], len = std::hypot(dx, dy);
        if (len < 1e-6)
        {
          continue;
        }
        const float n[3] = { static_cast<float>(dy / len), static_cast<float>(-dx / len), 0.0f };
        const vtkIdType quad[4] = { this->Points->InsertNextPoint(p[0], p[1], zb),
          this->Points->InsertNextPoint(q[0], q[1], zb), this->Points->InsertNextPoint(q[0], q[1], zt),
          this->Points->InsertNextPoint(p[0], p[1], zt) };
        for (int k = 0; k < 4; ++k)
        {
          this->Normals->InsertNextTypedTuple(n);
        }
        this->Polys->InsertNextCell(4, quad);
      }
    }
  }

  /// A roof (or, facing down, a floor) at height z: triangulated once, holes kept.
  void Face(const std::vector<std::vector<XY>>& fr, double z, bool floor)
  {
    const float n[3] = { 0.0f, 0.0f, floor ? -1.0f : 1.0f };
    const vtkIdType before = this->Polys->GetNumberOfCells();
    const int ok = fr.size() == 1 ? this->OneRing(fr[0], z, n) : this->WithHoles(fr, z, n);
    if (!ok)
    {
      ++this->TriangulationFailures;
    }
    if (floor)
    {
      // The floor faces down: reverse its triangles.
      vtkNew<vtkIdList> tri;
      for (vtkIdType c = before; c < this->Polys->GetNumberOfCells(); ++c)
      {
        this->Polys->GetCellAtId(c, tri);
        const vtkIdType rev[3] = { tri->GetId(2), tri->GetId(1), tri->GetId(0) };
        this->Polys->ReplaceCellAtId(c, 3, rev);
      }
    }
  }

  /// A face of one ring: a fan when convex (most footprints are rectangles), else triangulated.
  int OneRing(const std::vector<XY>& ring, double z, const float n[3])
  {
    this->Roof->Reset();
    for (const XY& p : ring)
    {
      this->Roof->InsertNextId(this->Points->InsertNextPoint(p[0], p[1], z));
      this->Normals->InsertNextTypedTuple(n);
    }
    if (!Convex(ring))
    {
      return vtkContourTriangulator::TriangulatePolygon(this->Roof, this->Points, this->Polys);
    }
    for (vtkIdType k = 1; k + 1 < this->Roof->GetNumberOfIds(); ++k)
    {
      const vtkIdType tri[3] = { this->Roof->GetId(0), this->Roof->GetId(k), this->Roof->GetId(k + 1) };
      this->Polys->InsertNextCell(3, tri);
    }
    return 1;
  }

  /// A face with holes: a small polydata of this face only (the triangulator
  /// builds links over all its points), fresh each time; local ids map to ours.
  int WithHoles(const std::vector<std::vector<XY>>& fr, double z, const float n[3])
  {
    vtkNew<vtkPoints> local;
    vtkNew<vtkPolyData> contours;
    contours->SetPoints(local);
    vtkNew<vtkCellArray> contourLines;
    std::vector<vtkIdType> global;
    for (const auto& ring : fr)
    {
      this->Roof->Reset();
      for (const XY& p : ring)
      {
        this->Roof->InsertNextId(local->InsertNextPoint(p[0], p[1], z));
        global.push_back(this->Points->InsertNextPoint(p[0], p[1], z));
        this->Normals->InsertNextTypedTuple(n);
      }
      this->Roof->InsertNextId(this->Roof->GetId(0));
      contourLines->InsertNextCell(this->Roof);
    }
    contours->SetLines(contourLines);
    vtkNew<vtkCellArray> triangles;
    const double up[3] = { 0.0, 0.0, 1.0 };
    const int ok = vtkContourTriangulator::TriangulateContours(
      contours, 0, contourLines->GetNumberOfCells(), triangles, up);
    vtkNew<vtkIdList> tri;
    for (vtkIdType c = 0; c < triangles->GetNumberOfCells(); ++c)
    {
      triangles->GetCellAtId(c, tri);
      if (tri->GetNumberOfIds() != 3)
      {
        continue;
      }
      const vtkIdType t[3] = { global[static_cast<size_t>(tri->GetId(0))],
        global[static_cast<size_t>(tri->GetId(1))], global[static_cast<size_t>(tri->GetId(2))] };
      this->Polys->InsertNextCell(3, t);
    }
    return ok;
  }

  void Into(vtkPolyData* output)
  {
    output->SetPoints(this->Points);
    output->SetPolys(this->Polys);
    output->GetPointData()->SetNormals(this->Normals);
    output->GetCellData()->AddArray(this->BuildingId);
    output->GetCellData()->AddArray(this->Height);
    output->GetCellData()->AddArray(this->Base);
    output->GetCellData()->AddArray(this->MinHeight);
    output->GetCellData()->AddArray(this->Known);
  }
};

/// The run's problems as warning lines (GetWarnings()).
std::vector<std::string> ProblemLines(const FootprintSet& set, double defaultHeight,
  const std::string& heightName, const std::string& minHeightName)
{
  std::vector<std::string> lines;
  if (set.Skipped > 0)
  {
    std::ostringstream w;
    w << "skipped " << set.Skipped << " footprint(s):";
    const char* sep = " ";
    for (const auto& why : set.Skips)
    {
      w << sep << why.second.Count << " with " << why.first << " (" << why.second.Which() << ")";
      sep = ", ";
    }
    lines.push_back(w.str());
  }
  std::ostringstream dflt;
  dflt << "drawn at " << defaultHeight << " m";
  auto report = [&](const Problem& p, const std::string& what) {
    if (p.Count > 0)
    {
      lines.push_back(std::to_string(p.Count) + " " + what + " (" + p.Which() + ")");
    }
  };
  std::ostringstream range;
  range << "not a height in (0, " << MaximumHeight << "] m";
  report(set.BadHeight, heightName + " value(s) " + range.str() + " ignored, " + dflt.str());
  report(set.TextHeight, heightName + " value(s) not a number ignored, " + dflt.str());
  report(set.BadMinHeight, minHeightName + " value(s) " + range.str() + " ignored, taken as 0");
  report(set.TextMinHeight, minHeightName + " value(s) not a number ignored, taken as 0");
  std::ostringstream simple;
  simple << "footprint(s) of more than " << MaximumFootprintVertices
         << " vertices simplified (vertices closer than " << set.LargestTolerance << " m merged)";
  report(set.Simplified, simple.str());
  return lines;
}
}

int vtkMiniBayBuildings::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* terrain =
    inputVector[1]->GetNumberOfInformationObjects() > 0 ? vtkPolyData::GetData(inputVector[1], 0) : nullptr;
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->NumberOfBuildings = 0;
  this->NumberOfSkippedBuildings = 0;
  if (!input)
  {
    vtkErrorMacro("no footprints on input 0");
    return 0;
  }
  {
    vtkDataObject* both[2] = { input, terrain };
    std::string message;
    if (!vtkMiniBayFrame::CheckCompatible(both, terrain ? 2 : 1, &message))
    {
      vtkErrorMacro("footprints and terrain: " << message);
      return 0;
    }
  }
  std::shared_ptr<const minibay::TerrainProbe> probe =
    terrain ? minibay::TerrainProbe::For(terrain) : nullptr;
  if (terrain && !probe)
  {
    vtkErrorMacro("the terrain input has no cells");
    return 0;
  }

  // Rings and footprints, checked once each has all its rings.
  FootprintSet set;
  ReadFootprints(input, this->HeightArrayName, this->MinHeightArrayName, this->DefaultHeight, set);
  for (Footprint& f : set.Footprints)
  {
    if (const char* why = CheckFootprint(f, set))
    {
      f.Bad = true;
      set.Skips[why].Add(f.Feature);
      ++set.Skipped;
    }
  }

  // Ground level of every footprint: the lowest terrain point under it.
  if (probe)
  {
    GroundLevels(*probe, this->SampleSpacing, set);
  }
  else
  {
    for (Footprint& f : set.Footprints)
    {
      f.Ground = this->GroundHeight;
    }
  }

  // The prisms.
  Prisms prisms;
  vtkIdType offTerrain = 0;
  std::vector<std::vector<XY>> fr;
  for (const Footprint& f : set.Footprints)
  {
    if (f.Bad)
    {
      continue;
    }
    if (!f.OnTerrain)
    {
      ++offTerrain;
      continue;
    }
    FootprintRings(set.Rings, f.FirstRing, f.NumberOfRings, fr);
    prisms.Add(f, fr);
    ++this->NumberOfBuildings;
  }
  prisms.Into(output);
  output->GetFieldData()->PassData(input->GetFieldData());
  this->NumberOfSkippedBuildings = set.Skipped;
  this->NumberOfBuildingsOffTerrain = offTerrain;

  // One warning for the run; GetWarnings() has its lines.
  this->Warnings = ProblemLines(set, this->DefaultHeight, this->HeightArrayName, this->MinHeightArrayName);
  if (!this->Warnings.empty())
  {
    std::string all;
    for (const std::string& w : this->Warnings)
    {
      all += (all.empty() ? "" : "; ") + w;
    }
    vtkWarningMacro(<< all);
  }
  if (prisms.TriangulationFailures > 0)
  {
    vtkDebugMacro(<< prisms.TriangulationFailures << " roof(s) triangulated only in part");
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkMiniBayBuildings::GetWarnings(vtkStringArray* warnings) const
{
  warnings->Initialize();
  for (const std::string& w : this->Warnings)
  {
    warnings->InsertNextValue(w);
  }
}

//------------------------------------------------------------------------------
void vtkMiniBayBuildings::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "HeightArrayName: " << this->HeightArrayName << "\n";
  os << indent << "MinHeightArrayName: " << this->MinHeightArrayName << "\n";
  os << indent << "DefaultHeight: " << this->DefaultHeight << "\n";
  os << indent << "GroundHeight: " << this->GroundHeight << "\n";
  os << indent << "SampleSpacing: " << this->SampleSpacing << "\n";
  os << indent << "NumberOfBuildings: " << this->NumberOfBuildings << "\n";
  os << indent << "NumberOfSkippedBuildings: " << this->NumberOfSkippedBuildings << "\n";
  os << indent << "NumberOfBuildingsOffTerrain: " << this->NumberOfBuildingsOffTerrain << "\n";
}
