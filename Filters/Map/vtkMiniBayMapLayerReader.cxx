// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayMapLayerReader.h"

#include "MiniBayInputFile.h"
#include "MiniBayMessage.h"
#include "MiniBayTiles.h"
#include "vtkMiniBayFrame.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <cpl_conv.h>
#include <cpl_error.h>
#include <cpl_json.h>
#include <cpl_vsi.h>
#include <gdal_priv.h>
#include <ogr_geometry.h>
#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

#include <vtksys/SystemTools.hxx>

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <new>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkMiniBayMapLayerReader);

namespace
{
/// Requirements on the input (the class documentation gives the reasons).
constexpr std::uint64_t VectorFileLimit = 2 * minibay::GiB;
constexpr std::uint64_t TileFileLimit = 16 * minibay::MiB;
constexpr std::uint64_t TileDataLimit = 64 * minibay::MiB;
constexpr std::int64_t MaximumTiles = 4096;

/// The drivers of a vector file: formats whose data is the one file (no sidecar or referenced files).
const char* const VectorDrivers[] = { "GeoJSON", "GeoJSONSeq", nullptr };

/// GDAL's errors go to our messages, not to stderr, while a read runs.
struct QuietGDAL
{
  QuietGDAL()
  {
    GDALAllRegister();
    CPLPushErrorHandler(CPLQuietErrorHandler);
    CPLErrorReset();
    // Reading never writes: no /vsigzip/ index file next to the input.
    const char* old = CPLGetThreadLocalConfigOption("CPL_VSIL_GZIP_WRITE_PROPERTIES", nullptr);
    this->HadOption = old != nullptr;
    this->OldOption = old ? old : "";
    CPLSetThreadLocalConfigOption("CPL_VSIL_GZIP_WRITE_PROPERTIES", "NO");
  }
  ~QuietGDAL()
  {
    CPLSetThreadLocalConfigOption(
      "CPL_VSIL_GZIP_WRITE_PROPERTIES", this->HadOption ? this->OldOption.c_str() : nullptr);
    CPLPopErrorHandler();
  }
  QuietGDAL(const QuietGDAL&) = delete;
  QuietGDAL& operator=(const QuietGDAL&) = delete;

  /// GDAL's last message as one printable line of at most 200 characters.
  static std::string Last()
  {
    const char* m = CPLGetLastErrorMsg();
    return minibay::PrintableLine(
      (m && *m) ? std::string(m) : std::string("unknown GDAL error"), 200, ' ');
  }

private:
  bool HadOption = false;
  std::string OldOption;
};

/// The bytes of one file as a GDAL /vsimem/ file, unlinked on destruction.
class MemoryFile
{
public:
  MemoryFile(const std::string& name, std::string bytes)
    : Name("/vsimem/minibay_" + std::to_string(reinterpret_cast<std::uintptr_t>(this)) + "_" + name)
    , Bytes(std::move(bytes))
  {
    VSIFCloseL(VSIFileFromMemBuffer(this->Name.c_str(), reinterpret_cast<GByte*>(&this->Bytes[0]),
      static_cast<vsi_l_offset>(this->Bytes.size()), FALSE));
  }
  ~MemoryFile() { VSIUnlink(this->Name.c_str()); }
  MemoryFile(const MemoryFile&) = delete;
  MemoryFile& operator=(const MemoryFile&) = delete;
  const std::string Name;

private:
  std::string Bytes;
};

/**
 * A vector tile's bytes (at most TileFileLimit on disk), inflated when
 * gzip-compressed (at most TileDataLimit): false with a reason otherwise.
 */
bool ReadTile(const std::string& path, std::string& bytes, std::string& error)
{
  if (!minibay::ReadInputFile(path, TileFileLimit, bytes, error))
  {
    return false;
  }
  if (bytes.size() < 2 || static_cast<unsigned char>(bytes[0]) != 0x1f ||
    static_cast<unsigned char>(bytes[1]) != 0x8b)
  {
    return true;
  }
  // Not a std::string: its pages are touched only as far as the data goes.
  std::unique_ptr<char[]> out(new char[TileDataLimit]);
  size_t size = 0;
  if (!CPLZLibInflate(bytes.data(), bytes.size(), out.get(), TileDataLimit, &size))
  {
    error = "not a gzip stream that inflates to at most " + minibay::FormatBytes(TileDataLimit);
    return false;
  }
  bytes.assign(out.get(), size);
  return true;
}

/**
 * Whether a .gz file inflates to at most limit bytes (one pass through
 * /vsigzip/, nothing kept): GDAL's GeoJSON driver would otherwise read a
 * small file that inflates to terabytes until the end.
 */
bool CheckInflatedSize(const std::string& vsiPath, std::uint64_t limit, std::string& error)
{
  VSILFILE* f = VSIFOpenL(vsiPath.c_str(), "rb");
  if (!f)
  {
    error = "cannot open as gzip (GDAL: " + QuietGDAL::Last() + ")";
    return false;
  }
  std::vector<char> buffer(1 << 20);
  std::uint64_t total = 0;
  size_t n = 0;
  while ((n = VSIFReadL(buffer.data(), 1, buffer.size(), f)) > 0 && total <= limit)
  {
    total += n;
  }
  VSIFCloseL(f);
  if (total > limit)
  {
    error = "inflates to more than " + minibay::FormatBytes(limit) + ", the limit of a map layer";
    return false;
  }
  return true;
}

struct DatasetCloser
{
  void operator()(GDALDataset* d) const { GDALClose(d); }
};
using DatasetPtr = std::unique_ptr<GDALDataset, DatasetCloser>;

enum PieceKind
{
  VERTEX = 0,
  LINE = 1,
  POLYGON = 2
};

/// One cell of a feature before it is committed (lon/lat).
struct Piece
{
  PieceKind Kind;
  int Part;
  int Ring;
  std::vector<double> LonLat; // pairs
};

/// Flattens a geometry into pieces; false (with a reason) for a bad one.
class Flattener
{
public:
  std::vector<Piece> Pieces;
  std::string Why;

  bool Add(const OGRGeometry* g)
  {
    if (!g || g->IsEmpty())
    {
      return true;
    }
    switch (wkbFlatten(g->getGeometryType()))
    {
      case wkbPoint:
      {
        const OGRPoint* p = g->toPoint();
        Piece piece{ VERTEX, this->Part++, 0, { p->getX(), p->getY() } };
        return this->Push(std::move(piece));
      }
      case wkbLineString:
      case wkbLinearRing:
      {
        const OGRSimpleCurve* c = g->toSimpleCurve();
        Piece piece{ LINE, this->Part++, 0, {} };
        for (int i = 0; i < c->getNumPoints(); ++i)
        {
          this->AddPoint(piece, c->getX(i), c->getY(i));
        }
        if (piece.LonLat.size() < 4)
        {
          this->Why = "line of fewer than 2 points";
          return false;
        }
        return this->Push(std::move(piece));
      }
      case wkbPolygon:
        return this->AddPolygon(g->toPolygon());
      case wkbMultiPoint:
      case wkbMultiLineString:
      case wkbMultiPolygon:
      case wkbGeometryCollection:
      {
        const OGRGeometryCollection* c = g->toGeometryCollection();
        for (int i = 0; i < c->getNumGeometries(); ++i)
        {
          if (!this->Add(c->getGeometryRef(i)))
          {
            return false;
          }
        }
        return true;
      }
      default:
      {
        // Curves and surfaces: their linear approximation.
        std::unique_ptr<OGRGeometry> linear(g->getLinearGeometry());
        if (!linear || wkbFlatten(linear->getGeometryType()) == wkbFlatten(g->getGeometryType()))
        {
          this->Why = std::string("unsupported geometry type ") + g->getGeometryName();
          return false;
        }
        return this->Add(linear.get());
      }
    }
  }

private:
  int Part = 0;

  static void AddPoint(Piece& piece, double x, double y)
  {
    const size_t n = piece.LonLat.size();
    if (n >= 2 && piece.LonLat[n - 2] == x && piece.LonLat[n - 1] == y)
    {
      return; // repeated point
    }
    piece.LonLat.push_back(x);
    piece.LonLat.push_back(y);
  }

  bool Push(Piece&& piece)
  {
    for (double v : piece.LonLat)
    {
      if (!std::isfinite(v))
      {
        this->Why = "non-finite coordinate";
        return false;
      }
    }
    this->Pieces.push_back(std::move(piece));
    return true;
  }

  bool AddPolygon(const OGRPolygon* poly)
  {
    const int part = this->Part++;
    const int rings = poly->getExteriorRing() ? 1 + poly->getNumInteriorRings() : 0;
    for (int r = 0; r < rings; ++r)
    {
      const OGRLinearRing* ring = r == 0 ? poly->getExteriorRing() : poly->getInteriorRing(r - 1);
      const int n = ring->getNumPoints();
      for (int i = 0; i < n; ++i)
      {
        if (!std::isfinite(ring->getX(i)) || !std::isfinite(ring->getY(i)))
        {
          this->Why = "non-finite coordinate";
          return false;
        }
      }
      if (n > 0 && (ring->getX(0) != ring->getX(n - 1) || ring->getY(0) != ring->getY(n - 1)))
      {
        this->Why = "ring not closed";
        return false;
      }
      Piece piece{ POLYGON, part, r, {} };
      for (int i = 0; i + 1 < n; ++i) // the closing point is implicit in VTK
      {
        this->AddPoint(piece, ring->getX(i), ring->getY(i));
      }
      const size_t m = piece.LonLat.size();
      if (m >= 4 && piece.LonLat[0] == piece.LonLat[m - 2] && piece.LonLat[1] == piece.LonLat[m - 1])
      {
        piece.LonLat.resize(m - 2);
      }
      if (piece.LonLat.size() < 6)
      {
        this->Why = "ring of fewer than 3 points";
        return false;
      }
      this->Pieces.push_back(std::move(piece));
    }
    // Self-intersections, holes outside the shell (GEOS).
    if (!poly->IsValid())
    {
      this->Why = "self-intersecting or otherwise invalid polygon";
      return false;
    }
    return true;
  }
};

/// Points, cells and the attribute table of the output, filled feature by feature.
class Collector
{
public:
  explicit Collector(const double origin[3]) { std::copy(origin, origin + 3, this->Origin); }

  struct Cells
  {
    std::vector<vtkIdType> Offsets{ 0 };
    std::vector<vtkIdType> Connectivity;
    std::vector<vtkIdType> Feature, Part, Ring;
  };

  struct Column
  {
    std::string Name;
    bool Numeric;
    std::vector<double> Numbers;
    std::vector<std::string> Text;
  };

  double Origin[3];
  std::vector<double> Points;
  Cells Kinds[3];
  std::vector<Column> Columns;
  std::map<std::string, size_t> ColumnIndex;
  vtkIdType Features = 0;
  vtkIdType Skipped = 0;
  std::map<std::string, vtkIdType> SkipReasons;
  std::string LayerName; ///< the OGR layer read (the last one, for tiles)
  bool WithSources = false;  ///< fill Sources (AddSourceIds)
  vtkIdType SourceBase = -1; ///< the tile's SourceId base; -1: the FID itself
  std::vector<vtkIdType> Sources;

  /// Counts a feature left out as bad, with its reason.
  void Skip(const std::string& why)
  {
    ++this->Skipped;
    ++this->SkipReasons[why];
  }

  /// Validates and adds one feature (lon/lat geometry); counts a bad one.
  void AddFeature(OGRFeature* feature, const OGRGeometry* geometry)
  {
    Flattener flat;
    bool ok = geometry != nullptr;
    flat.Why = "no geometry";
    ok = ok && flat.Add(geometry);
    ok = ok && !flat.Pieces.empty();
    std::vector<double> xyz;
    if (ok)
    {
      // To the scene frame; a latitude beyond Web Mercator's is bad input.
      for (const Piece& p : flat.Pieces)
      {
        for (size_t i = 0; ok && i < p.LonLat.size(); i += 2)
        {
          const double lla[3] = { p.LonLat[i], p.LonLat[i + 1], 0.0 };
          double s[3];
          if (!vtkMiniBayFrame::GeographicToScene(this->Origin, lla, s))
          {
            flat.Why = "latitude outside Web Mercator";
            ok = false;
            break;
          }
          xyz.insert(xyz.end(), { s[0], s[1], 0.0 });
        }
      }
    }
    if (!ok)
    {
      this->Skip(flat.Why.empty() ? std::string("empty geometry") : flat.Why);
      return;
    }
    const vtkIdType id = this->Features++;
    if (this->WithSources)
    {
      this->Sources.push_back(this->SourceOf(feature));
    }
    vtkIdType next = static_cast<vtkIdType>(this->Points.size() / 3);
    this->Points.insert(this->Points.end(), xyz.begin(), xyz.end());
    for (const Piece& p : flat.Pieces)
    {
      Cells& c = this->Kinds[p.Kind];
      const vtkIdType n = static_cast<vtkIdType>(p.LonLat.size() / 2);
      if (p.Kind == VERTEX)
      {
        c.Connectivity.push_back(next++);
        c.Offsets.push_back(static_cast<vtkIdType>(c.Connectivity.size()));
      }
      else
      {
        for (vtkIdType i = 0; i < n; ++i)
        {
          c.Connectivity.push_back(next++);
        }
        c.Offsets.push_back(static_cast<vtkIdType>(c.Connectivity.size()));
      }
      c.Feature.push_back(id);
      c.Part.push_back(p.Part);
      c.Ring.push_back(p.Ring);
    }
    this->AddAttributes(feature);
  }

  void Fill(vtkPolyData* out) const
  {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(static_cast<vtkIdType>(this->Points.size() / 3));
    std::copy(this->Points.begin(), this->Points.end(),
      static_cast<vtkDoubleArray*>(points->GetData())->GetPointer(0));
    out->SetPoints(points);
    auto cells = [](const Cells& c) {
      vtkNew<vtkCellArray> a;
      vtkNew<vtkIdTypeArray> offsets, conn;
      offsets->SetNumberOfValues(static_cast<vtkIdType>(c.Offsets.size()));
      std::copy(c.Offsets.begin(), c.Offsets.end(), offsets->GetPointer(0));
      conn->SetNumberOfValues(static_cast<vtkIdType>(c.Connectivity.size()));
      std::copy(c.Connectivity.begin(), c.Connectivity.end(), conn->GetPointer(0));
      a->SetData(offsets, conn);
      return vtkSmartPointer<vtkCellArray>(a.GetPointer());
    };
    out->SetVerts(cells(this->Kinds[VERTEX]));
    out->SetLines(cells(this->Kinds[LINE]));
    out->SetPolys(cells(this->Kinds[POLYGON]));

    // Cell data in VTK's cell order: vertices, lines, polygons.
    vtkIdType total = 0;
    for (const Cells& c : this->Kinds)
    {
      total += static_cast<vtkIdType>(c.Feature.size());
    }
    auto idArray = [&](const char* name, std::vector<vtkIdType> Cells::*member) {
      vtkNew<vtkIdTypeArray> a;
      a->SetName(name);
      a->SetNumberOfValues(total);
      vtkIdType k = 0;
      for (const Cells& c : this->Kinds)
      {
        for (vtkIdType v : c.*member)
        {
          a->SetValue(k++, v);
        }
      }
      out->GetCellData()->AddArray(a);
    };
    idArray("FeatureId", &Cells::Feature);
    idArray("PartId", &Cells::Part);
    idArray("RingId", &Cells::Ring);
    if (this->WithSources)
    {
      vtkNew<vtkIdTypeArray> a;
      a->SetName("SourceId");
      a->SetNumberOfValues(total);
      vtkIdType k = 0;
      for (const Cells& c : this->Kinds)
      {
        for (vtkIdType f : c.Feature)
        {
          a->SetValue(k++, this->Sources[static_cast<size_t>(f)]);
        }
      }
      out->GetCellData()->AddArray(a);
    }
    for (const Column& col : this->Columns)
    {
      if (out->GetCellData()->HasArray(col.Name.c_str()))
      {
        continue; // an attribute named like ours: ours win
      }
      vtkIdType k = 0;
      if (col.Numeric)
      {
        vtkNew<vtkDoubleArray> a;
        a->SetName(col.Name.c_str());
        a->SetNumberOfValues(total);
        for (const Cells& c : this->Kinds)
        {
          for (vtkIdType f : c.Feature)
          {
            a->SetValue(k++, col.Numbers[f]);
          }
        }
        out->GetCellData()->AddArray(a);
      }
      else
      {
        vtkNew<vtkStringArray> a;
        a->SetName(col.Name.c_str());
        a->SetNumberOfValues(total);
        for (const Cells& c : this->Kinds)
        {
          for (vtkIdType f : c.Feature)
          {
            a->SetValue(k++, col.Text[f]);
          }
        }
        out->GetCellData()->AddArray(a);
      }
    }
  }

private:
  /// The feature's SourceId (see the class description).
  vtkIdType SourceOf(OGRFeature* feature) const
  {
    const GIntBig fid = feature ? feature->GetFID() : OGRNullFID;
    if (this->SourceBase < 0 || fid == OGRNullFID)
    {
      return fid == OGRNullFID ? -1 : static_cast<vtkIdType>(fid);
    }
    return (fid >= 0 && fid < (GIntBig(1) << 24)) ? this->SourceBase + static_cast<vtkIdType>(fid) : -1;
  }

  void AddAttributes(OGRFeature* feature)
  {
    const vtkIdType row = this->Features - 1;
    for (Column& col : this->Columns)
    {
      if (col.Numeric)
      {
        col.Numbers.push_back(std::numeric_limits<double>::quiet_NaN());
      }
      else
      {
        col.Text.emplace_back();
      }
    }
    if (!feature)
    {
      return;
    }
    for (int i = 0; i < feature->GetFieldCount(); ++i)
    {
      const OGRFieldDefn* defn = feature->GetFieldDefnRef(i);
      const OGRFieldType type = defn->GetType();
      const bool numeric = type == OFTInteger || type == OFTInteger64 || type == OFTReal;
      auto found = this->ColumnIndex.find(defn->GetNameRef());
      if (found == this->ColumnIndex.end())
      {
        Column col{ defn->GetNameRef(), numeric, {}, {} };
        if (numeric)
        {
          col.Numbers.assign(static_cast<size_t>(row + 1), std::numeric_limits<double>::quiet_NaN());
        }
        else
        {
          col.Text.assign(static_cast<size_t>(row + 1), std::string());
        }
        found = this->ColumnIndex.emplace(col.Name, this->Columns.size()).first;
        this->Columns.push_back(std::move(col));
      }
      Column& col = this->Columns[found->second];
      if (!feature->IsFieldSetAndNotNull(i))
      {
        continue;
      }
      if (col.Numeric)
      {
        col.Numbers[row] = numeric ? feature->GetFieldAsDouble(i) : std::strtod(feature->GetFieldAsString(i), nullptr);
      }
      else
      {
        col.Text[row] = feature->GetFieldAsString(i);
      }
    }
  }
};

/// The parts of g of dimension `dim` (a clip's touching points and lines dropped); null when none.
std::unique_ptr<OGRGeometry> KeepDimension(std::unique_ptr<OGRGeometry> g, int dim)
{
  if (!g || g->IsEmpty())
  {
    return nullptr;
  }
  if (wkbFlatten(g->getGeometryType()) != wkbGeometryCollection)
  {
    return g->getDimension() == dim ? std::move(g) : nullptr;
  }
  std::unique_ptr<OGRGeometryCollection> kept(new OGRGeometryCollection);
  for (const OGRGeometry* part : *g->toGeometryCollection())
  {
    if (part && !part->IsEmpty() && part->getDimension() == dim)
    {
      kept->addGeometry(part);
    }
  }
  return kept->IsEmpty() ? nullptr : std::unique_ptr<OGRGeometry>(kept.release());
}

/// g cut to box (lon/lat): null when nothing of its dimension is left, or
/// (failed set) when GEOS cannot cut it (an invalid polygon).
std::unique_ptr<OGRGeometry> ClipGeometry(const OGRGeometry* g, const double box[4], bool& failed)
{
  failed = false;
  OGRLinearRing ring;
  ring.addPoint(box[0], box[1]);
  ring.addPoint(box[2], box[1]);
  ring.addPoint(box[2], box[3]);
  ring.addPoint(box[0], box[3]);
  ring.closeRings();
  OGRPolygon rect;
  rect.addRing(&ring);
  OGREnvelope e;
  g->getEnvelope(&e);
  if (e.MinX >= box[0] && e.MaxX <= box[2] && e.MinY >= box[1] && e.MaxY <= box[3])
  {
    return std::unique_ptr<OGRGeometry>(g->clone());
  }
  std::unique_ptr<OGRGeometry> cut(g->Intersection(&rect));
  failed = !cut;
  return KeepDimension(std::move(cut), g->getDimension());
}

/// Reads one OGR layer (already filtered) into the collector, in lon/lat;
/// each feature cut to clipBox when there is one.
void ReadLayer(OGRLayer* layer, Collector& out, const double* clipBox = nullptr)
{
  out.LayerName = layer->GetName();
  OGRSpatialReference wgs84;
  wgs84.SetWellKnownGeogCS("WGS84");
  wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  std::unique_ptr<OGRCoordinateTransformation> toLonLat;
  const OGRSpatialReference* srs = layer->GetSpatialRef();
  if (srs && !(srs->IsGeographic() && srs->IsSameGeogCS(&wgs84)))
  {
    toLonLat.reset(OGRCreateCoordinateTransformation(srs, &wgs84));
  }
  layer->ResetReading();
  while (OGRFeature* raw = layer->GetNextFeature())
  {
    std::unique_ptr<OGRFeature> feature(raw);
    OGRGeometry* g = feature->GetGeometryRef();
    if (g && toLonLat && g->transform(toLonLat.get()) != OGRERR_NONE)
    {
      g = nullptr; // counted as bad below
    }
    if (g && clipBox)
    {
      bool failed = false;
      std::unique_ptr<OGRGeometry> clipped = ClipGeometry(g, clipBox, failed);
      if (failed)
      {
        out.Skip("geometry that cannot be cut to LonLatBox");
        continue;
      }
      if (!clipped)
      {
        continue; // outside the box but for its edge
      }
      feature->SetGeometryDirectly(clipped.release());
      g = feature->GetGeometryRef();
    }
    out.AddFeature(feature.get(), g);
  }
}

/// Applies the box (given in lon/lat) in the layer's own CRS.
void SetBox(OGRLayer* layer, const double box[4])
{
  double w = box[0], s = box[1], e = box[2], n = box[3];
  const OGRSpatialReference* srs = layer->GetSpatialRef();
  OGRSpatialReference wgs84;
  wgs84.SetWellKnownGeogCS("WGS84");
  wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  if (srs && !(srs->IsGeographic() && srs->IsSameGeogCS(&wgs84)))
  {
    std::unique_ptr<OGRCoordinateTransformation> ct(OGRCreateCoordinateTransformation(&wgs84, srs));
    double xs[2] = { w, e }, ys[2] = { s, n };
    if (ct && ct->Transform(2, xs, ys))
    {
      w = xs[0];
      e = xs[1];
      s = ys[0];
      n = ys[1];
    }
  }
  layer->SetSpatialFilterRect(w, s, e, n);
}

bool HasBox(const double box[4])
{
  return box[0] != 0.0 || box[1] != 0.0 || box[2] != 0.0 || box[3] != 0.0;
}

/// What RequestData reads: the reader's settings, for the two readers below.
struct LayerRequest
{
  std::string File, LayerName, AttributeFilter;
  std::string LayerText; ///< " layer 'name'", or empty
  const double* Box;
  int Zoom;
  bool SkipBadTiles;
  bool ClipToBox;
  std::vector<std::string>* BadTiles; ///< the tiles left out (SkipBadTiles)
};

/// The tile folder's TileJSON (metadata.json), checked and copied into
/// memory when there is one: a LayerName it does not list is an error.
bool ReadTileMetadata(const LayerRequest& r, std::unique_ptr<MemoryFile>& copy, std::string& error)
{
  const std::string metadata = r.File + "/metadata.json";
  if (!vtksys::SystemTools::FileExists(metadata))
  {
    return true;
  }
  std::string text;
  if (!minibay::ReadInputFile(metadata, minibay::TextFileLimit, text, error))
  {
    error = metadata + ": " + error;
    return false;
  }
  copy.reset(new MemoryFile("metadata.json", std::move(text)));
  CPLJSONDocument tileJson;
  if (!tileJson.Load(copy->Name))
  {
    return true;
  }
  CPLJSONArray layers = tileJson.GetRoot().GetArray("vector_layers");
  std::string names;
  bool known = !layers.IsValid();
  for (int i = 0; layers.IsValid() && i < layers.Size(); ++i)
  {
    const std::string id = layers[i].GetString("id");
    known = known || id == r.LayerName;
    names += std::string(i ? ", " : "") + id;
  }
  if (!known)
  {
    error = r.File + ": no layer '" + r.LayerName + "' (layers: " + names + ")";
  }
  return known;
}

/// One tile (checked, read into memory) through GDAL's MVT driver into out;
/// a tile without the layer adds nothing.
bool ReadOneTile(const LayerRequest& r, int x, int y, const std::string& metadataOption,
  Collector& out, std::string& error, bool& badTile)
{
  badTile = true;
  const std::string tile = r.File + "/" + std::to_string(r.Zoom) + "/" + std::to_string(x) + "/" +
    std::to_string(y) + ".pbf";
  std::string bytes;
  if (!ReadTile(tile, bytes, error))
  {
    error = tile + ": " + error;
    return false;
  }
  if (bytes.empty())
  {
    badTile = false;
    return true; // an empty tile is a valid one without layers (GDAL cannot open it)
  }
  const MemoryFile copy(std::to_string(x) + "_" + std::to_string(y) + ".pbf", std::move(bytes));
  const std::string xs = "X=" + std::to_string(x), ys = "Y=" + std::to_string(y),
                    zs = "Z=" + std::to_string(r.Zoom);
  const char* const options[] = { xs.c_str(), ys.c_str(), zs.c_str(), "CLIP=YES",
    metadataOption.c_str(), nullptr };
  const char* const drivers[] = { "MVT", nullptr };
  DatasetPtr ds(static_cast<GDALDataset*>(GDALOpenEx(copy.Name.c_str(),
    GDAL_OF_VECTOR | GDAL_OF_READONLY | GDAL_OF_VERBOSE_ERROR, drivers, options, nullptr)));
  if (!ds)
  {
    error = tile + ": cannot open as a vector tile (GDAL: " + QuietGDAL::Last() + ")";
    return false;
  }
  badTile = false;
  OGRLayer* layer = ds->GetLayerByName(r.LayerName.c_str());
  if (!layer)
  {
    return true; // this tile has none of the layer
  }
  SetBox(layer, r.Box);
  if (!r.AttributeFilter.empty() && layer->SetAttributeFilter(r.AttributeFilter.c_str()) != OGRERR_NONE)
  {
    error = tile + ":" + r.LayerText + ": bad AttributeFilter '" + r.AttributeFilter +
      "': " + QuietGDAL::Last();
    return false;
  }
  out.SourceBase = r.Zoom <= 19 ? (vtkIdType(x) * (vtkIdType(1) << r.Zoom) + y) << 24 : -1;
  ReadLayer(layer, out, r.ClipToBox ? r.Box : nullptr);
  return true;
}

/// A tile folder Zoom/x/y.pbf: only the tiles the box needs (a missing one
/// is open water), at most MaximumTiles of them.
bool ReadTileFolder(const LayerRequest& r, Collector& out, int& tilesRead, std::string& error)
{
  if (r.LayerName.empty())
  {
    error = r.File + ": a vector-tile folder needs LayerName";
    return false;
  }
  if (!HasBox(r.Box))
  {
    error = r.File + ":" + r.LayerText + ": a vector-tile folder needs LonLatBox";
    return false;
  }
  const std::string zoomDir = r.File + "/" + std::to_string(r.Zoom);
  if (!vtksys::SystemTools::FileIsDirectory(zoomDir))
  {
    error = r.File + ": no tiles for zoom " + std::to_string(r.Zoom) + " (" + zoomDir + " is not a folder)";
    return false;
  }
  std::unique_ptr<MemoryFile> metadata;
  if (!ReadTileMetadata(r, metadata, error))
  {
    return false;
  }
  const minibay::TileRange range = minibay::TilesForBox(r.Box, r.Zoom);
  const std::int64_t tiles = range.XMax < range.XMin || range.YMax < range.YMin
    ? 0
    : (std::int64_t(range.XMax) - range.XMin + 1) * (std::int64_t(range.YMax) - range.YMin + 1);
  if (tiles > MaximumTiles)
  {
    error = r.File + ":" + r.LayerText + ": LonLatBox covers " + std::to_string(tiles) +
      " tiles at zoom " + std::to_string(r.Zoom) + ", more than " + std::to_string(MaximumTiles) +
      " (a smaller box or zoom)";
    return false;
  }
  const std::string metadataOption = "METADATA_FILE=" + (metadata ? metadata->Name : std::string());
  for (int x = range.XMin; x <= range.XMax; ++x)
  {
    for (int y = range.YMin; y <= range.YMax; ++y)
    {
      if (!vtksys::SystemTools::FileExists(zoomDir + "/" + std::to_string(x) + "/" + std::to_string(y) + ".pbf"))
      {
        continue; // open water
      }
      bool badTile = false;
      if (!ReadOneTile(r, x, y, metadataOption, out, error, badTile))
      {
        if (!(badTile && r.SkipBadTiles))
        {
          return false;
        }
        r.BadTiles->push_back(error);
        error.clear();
        continue;
      }
      ++tilesRead;
    }
  }
  return true;
}

/// A vector file (GeoJSON, a .gz of it): checked, then one layer through OGR.
bool ReadVectorFile(const LayerRequest& r, Collector& out, std::string& error)
{
  std::string path = r.File;
  if (!minibay::CheckInputFile(r.File, VectorFileLimit, error))
  {
    error = r.File + ": " + error;
    return false;
  }
  if (vtksys::SystemTools::GetFilenameLastExtension(r.File) == ".gz")
  {
    path = "/vsigzip/" + r.File;
    if (!CheckInflatedSize(path, VectorFileLimit, error))
    {
      error = r.File + ": " + error;
      return false;
    }
  }
  DatasetPtr ds(static_cast<GDALDataset*>(GDALOpenEx(
    path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY | GDAL_OF_VERBOSE_ERROR, VectorDrivers, nullptr, nullptr)));
  if (!ds)
  {
    error = r.File + ": cannot open as a map layer (GDAL: " + QuietGDAL::Last() + ")";
    return false;
  }
  OGRLayer* layer = r.LayerName.empty() ? (ds->GetLayerCount() > 0 ? ds->GetLayer(0) : nullptr)
                                        : ds->GetLayerByName(r.LayerName.c_str());
  if (!layer && r.LayerName.empty())
  {
    error = r.File + ": has no vector layer";
    return false;
  }
  if (!layer)
  {
    std::string names;
    for (int i = 0; i < ds->GetLayerCount(); ++i)
    {
      names += std::string(i ? ", " : "") + ds->GetLayer(i)->GetName();
    }
    error = r.File + ": no layer '" + r.LayerName + "' (layers: " + names + ")";
    return false;
  }
  if (HasBox(r.Box))
  {
    SetBox(layer, r.Box);
  }
  if (!r.AttributeFilter.empty() && layer->SetAttributeFilter(r.AttributeFilter.c_str()) != OGRERR_NONE)
  {
    error = r.File + ": layer '" + layer->GetName() + "': bad AttributeFilter '" + r.AttributeFilter +
      "': " + QuietGDAL::Last();
    return false;
  }
  ReadLayer(layer, out, r.ClipToBox && HasBox(r.Box) ? r.Box : nullptr);
  if (CPLGetLastErrorType() >= CE_Failure && out.Features == 0 && out.Skipped == 0)
  {
    error = r.File + ": layer '" + layer->GetName() + "': " + QuietGDAL::Last();
    return false;
  }
  return true;
}
}

//------------------------------------------------------------------------------
vtkMiniBayMapLayerReader::vtkMiniBayMapLayerReader()
{
  this->SetNumberOfInputPorts(0);
  vtkMiniBayFrame::GetDefaultOrigin(this->Origin);
}

vtkMiniBayMapLayerReader::~vtkMiniBayMapLayerReader() = default;

//------------------------------------------------------------------------------
int vtkMiniBayMapLayerReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->NumberOfFeatures = 0;
  this->NumberOfSkippedFeatures = 0;
  this->NumberOfTiles = 0;
  this->NumberOfBadTiles = 0;
  this->BadTiles.clear();
  const std::string& file = this->FileName;
  const std::string layerText = this->LayerName.empty() ? std::string() : " layer '" + this->LayerName + "'";
  if (file.empty())
  {
    vtkErrorMacro("FileName is not set");
    return 0;
  }
  if (!vtksys::SystemTools::FileExists(file))
  {
    vtkErrorMacro(<< file << ": file not found");
    return 0;
  }
  const double* box = this->LonLatBox;
  if (HasBox(box) &&
    (!(box[0] < box[2]) || !(box[1] < box[3]) || !std::isfinite(box[0] + box[1] + box[2] + box[3])))
  {
    vtkErrorMacro(<< file << ": LonLatBox (" << box[0] << ", " << box[1] << ", " << box[2] << ", "
                  << box[3] << ") must be west < east and south < north");
    return 0;
  }

  QuietGDAL quiet;
  Collector collector(this->Origin);
  collector.WithSources = this->AddSourceIds;
  const LayerRequest request{ file, this->LayerName, this->AttributeFilter, layerText, box, this->Zoom,
    this->SkipBadTiles, this->ClipToBox, &this->BadTiles };
  std::string error;
  try
  {
    const bool read = vtksys::SystemTools::FileIsDirectory(file)
      ? ReadTileFolder(request, collector, this->NumberOfTiles, error)
      : ReadVectorFile(request, collector, error);
    if (!read)
    {
      vtkErrorMacro(<< error);
      return 0;
    }
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro(<< file << ":" << layerText << ": out of memory reading the layer");
    return 0;
  }
  catch (const std::exception&)
  {
    vtkErrorMacro(<< file << ":" << layerText << ": cannot read the layer (a library error)");
    return 0;
  }

  collector.Fill(output);
  vtkMiniBayFrame::StampFieldData(output, this->Origin);
  vtkNew<vtkStringArray> layerName;
  layerName->SetName(vtkMiniBayMapLayerReader::LayerNameFieldName());
  layerName->InsertNextValue(collector.LayerName.empty() ? this->LayerName : collector.LayerName);
  output->GetFieldData()->AddArray(layerName);
  this->NumberOfFeatures = collector.Features;
  this->NumberOfSkippedFeatures = collector.Skipped;
  this->NumberOfBadTiles = static_cast<int>(this->BadTiles.size());
  for (const std::string& bad : this->BadTiles)
  {
    vtkWarningMacro(<< bad << " (tile left out)");
  }
  if (collector.Skipped > 0)
  {
    std::ostringstream reasons;
    bool first = true;
    for (const auto& r : collector.SkipReasons)
    {
      reasons << (first ? "" : ", ") << r.second << " " << r.first;
      first = false;
    }
    vtkWarningMacro(<< file << (layerText.empty() ? "" : ":" + layerText) << ": skipped " << collector.Skipped
                    << " invalid feature(s) (" << reasons.str() << ")");
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkMiniBayMapLayerReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "LayerName: " << this->LayerName << "\n";
  os << indent << "AttributeFilter: " << this->AttributeFilter << "\n";
  os << indent << "LonLatBox: " << this->LonLatBox[0] << " " << this->LonLatBox[1] << " "
     << this->LonLatBox[2] << " " << this->LonLatBox[3] << "\n";
  os << indent << "Zoom: " << this->Zoom << "\n";
  os << indent << "Origin: " << this->Origin[0] << " " << this->Origin[1] << " " << this->Origin[2]
     << "\n";
  os << indent << "NumberOfFeatures: " << this->NumberOfFeatures << "\n";
  os << indent << "NumberOfSkippedFeatures: " << this->NumberOfSkippedFeatures << "\n";
  os << indent << "NumberOfTiles: " << this->NumberOfTiles << "\n";
  os << indent << "SkipBadTiles: " << this->SkipBadTiles << "\n";
  os << indent << "AddSourceIds: " << this->AddSourceIds << "\n";
  os << indent << "ClipToBox: " << this->ClipToBox << "\n";
  os << indent << "NumberOfBadTiles: " << this->NumberOfBadTiles << "\n";
}

void vtkMiniBayMapLayerReader::GetBadTiles(vtkStringArray* lines) const
{
  if (!lines)
  {
    return;
  }
  lines->Reset();
  for (const std::string& bad : this->BadTiles)
  {
    lines->InsertNextValue(bad);
  }
}
