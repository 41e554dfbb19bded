// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayElevationModel.h"

#include "MiniBayDEMMosaic.h"
#include "MiniBayGeodesy.h"
#include "MiniBayInputFile.h"
#include "MiniBayMercator.h"

#include "vtkDataObject.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"

#include <cpl_error.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>

namespace minibay
{
namespace
{
constexpr double DegreeLength = mercator::Pi * mercator::EarthRadius / 180.0; // meters
constexpr double MinValidHeight = -500.0;
constexpr double MaxValidHeight = 9000.0;
/// Weight of a source right at its valid area's edge: small, not zero, so
/// that the border of the outermost source still has a height.
constexpr double EdgeWeight = 1e-6;

/// How a source maps WGS84 lon/lat to its post grid.
enum class Mapping
{
  Geographic, ///< the raster is WGS84 lon/lat: no PROJ call
  Projected,  ///< any other SRS: an OGR transformation (guarded by a mutex)
  UTM         ///< USGS DEMs: datum shift and UTM through MiniBayGeodesy
};

struct Source
{
  std::string FileName;
  std::vector<std::string> DEMFiles; ///< the DEMs of a UTM mosaic
  Mapping Kind = Mapping::Geographic;
  long long NX = 0, NY = 0;
  std::vector<float> Z;    ///< meters, NaN for voids; row r, column c at r * NX + c
  std::vector<float> Edge; ///< meters from the valid area's edge, per post
  /// Post (column, row) from map coordinates (X, Y): col = I[0] + I[1] X + I[2] Y, row = I[3] + ...
  double I[6] = { 0, 1, 0, 0, 0, 1 };
  std::unique_ptr<OGRCoordinateTransformation> ToRaster;
  std::unique_ptr<std::mutex> Lock = std::make_unique<std::mutex>();
  int Zone = 0;
  geodesy::Datum Datum = geodesy::Datum::WGS84;
  double Spacing = 0.0; ///< meters (the larger of the two axes)
  double Box[4] = { 0, 0, 0, 0 };
};

std::runtime_error Error(const std::string& file, const std::string& what)
{
  return std::runtime_error(file + ": " + what);
}

bool IsDEMFile(const std::string& name)
{
  if (name.size() < 4)
  {
    return false;
  }
  std::string ext = name.substr(name.size() - 4);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".dem";
}

/// Voids (no-data, NaN, beyond [-500, 9000] m) become NaN; false when no post is valid.
bool MarkVoids(std::vector<float>& z, bool hasNoData, double noData)
{
  bool any = false;
  for (float& v : z)
  {
    if (!std::isfinite(v) || (hasNoData && v == static_cast<float>(noData)) || v < MinValidHeight ||
      v > MaxValidHeight)
    {
      v = std::numeric_limits<float>::quiet_NaN();
    }
    else
    {
      any = true;
    }
  }
  return any;
}

/**
 * Chamfer distance (1, sqrt 2) in posts to the valid area's edge, times the
 * post spacing: the feather's distance. The edge is at the voids, and one
 * post beyond the raster's border (Sample extends the border posts that
 * far), so two rasters that share their border posts (SRTM tiles) overlap
 * by a post on either side and blend there instead of meeting in a step
 * where their copies of the shared posts differ.
 */
void EdgeDistance(Source& s, double metersPerPost)
{
  const long long nx = s.NX, ny = s.NY;
  const float far = std::numeric_limits<float>::max() / 4;
  std::vector<float>& d = s.Edge;
  d.assign(s.Z.size(), far);
  for (long long r = 0; r < ny; ++r)
  {
    for (long long c = 0; c < nx; ++c)
    {
      const size_t k = static_cast<size_t>(r * nx + c);
      if (std::isnan(s.Z[k]))
      {
        d[k] = 0.0f;
      }
      else if (r == 0 || c == 0 || r == ny - 1 || c == nx - 1)
      {
        d[k] = 1.0f; // the raster's border: its edge is one post further out (see Sample)
      }
    }
  }
  const float a = 1.0f, b = static_cast<float>(std::sqrt(2.0));
  auto relax = [&](long long r, long long c, long long dr, long long dc, float w) {
    const long long rr = r + dr, cc = c + dc;
    if (rr >= 0 && rr < ny && cc >= 0 && cc < nx)
    {
      float& here = d[static_cast<size_t>(r * nx + c)];
      here = std::min(here, d[static_cast<size_t>(rr * nx + cc)] + w);
    }
  };
  for (long long r = 0; r < ny; ++r)
  {
    for (long long c = 0; c < nx; ++c)
    {
      relax(r, c, -1, -1, b);
      relax(r, c, -1, 0, a);
      relax(r, c, -1, 1, b);
      relax(r, c, 0, -1, a);
    }
  }
  for (long long r = ny - 1; r >= 0; --r)
  {
    for (long long c = nx - 1; c >= 0; --c)
    {
      relax(r, c, 1, 1, b);
      relax(r, c, 1, 0, a);
      relax(r, c, 1, -1, b);
      relax(r, c, 0, 1, a);
    }
  }
  for (float& v : d)
  {
    v = static_cast<float>(v * metersPerPost);
  }
}

void GrowBox(double box[4], double lon, double lat)
{
  box[0] = std::min(box[0], lon);
  box[1] = std::min(box[1], lat);
  box[2] = std::max(box[2], lon);
  box[3] = std::max(box[3], lat);
}

/// The lon/lat box of the post grid: its border, 16 samples a side, mapped by toLonLat(col, row).
template <typename F>
void GridBox(const Source& s, double box[4], F toLonLat)
{
  box[0] = box[1] = std::numeric_limits<double>::max();
  box[2] = box[3] = -std::numeric_limits<double>::max();
  for (int k = 0; k <= 16; ++k)
  {
    const double c = (s.NX - 1) * k / 16.0, r = (s.NY - 1) * k / 16.0;
    const double pts[4][2] = { { c, 0.0 }, { c, double(s.NY - 1) }, { 0.0, r },
      { double(s.NX - 1), r } };
    for (const auto& p : pts)
    {
      double lon, lat;
      if (toLonLat(p[0], p[1], lon, lat))
      {
        GrowBox(box, lon, lat);
      }
    }
  }
}

// ---- USGS DEMs ---------------------------------------------------------------

/// A UTM source from the mosaic of `files` (MiniBayDEMMosaic.h); throws naming the file.
void LoadDEMs(const std::vector<std::string>& files, Source& s)
{
  DEMMosaic mosaic;
  std::string error;
  if (!ReadDEMMosaic(files, mosaic, error))
  {
    throw std::runtime_error(error);
  }
  if (static_cast<unsigned long long>(mosaic.NX * mosaic.NY) > ElevationModel::MaxPostsPerSource ||
    mosaic.NX < 2 || mosaic.NY < 2)
  {
    throw Error(files.back(), "the DEM mosaic's post grid is too large or too small.");
  }
  s.Kind = Mapping::UTM;
  s.FileName = files.front();
  s.DEMFiles = files;
  s.NX = mosaic.NX;
  s.NY = mosaic.NY;
  s.Zone = mosaic.Zone;
  s.Datum = mosaic.Datum;
  // Rows from the south, as the mosaic: col = E / dx - IMin, row = N / dy - JMin.
  const double dx = mosaic.Spacing[0], dy = mosaic.Spacing[1];
  const double inv[6] = { -double(mosaic.IMin), 1.0 / dx, 0.0, -double(mosaic.JMin), 0.0, 1.0 / dy };
  std::copy(inv, inv + 6, s.I);
  s.Z = std::move(mosaic.Elevation);
  for (size_t k = 0; k < s.Z.size(); ++k)
  {
    if (mosaic.State[k] != DEMMosaic::VALID_POST)
    {
      s.Z[k] = std::numeric_limits<float>::quiet_NaN();
    }
  }
  if (!MarkVoids(s.Z, false, 0.0))
  {
    throw Error(files.back(), "no valid elevation post.");
  }
  s.Spacing = std::max(dx, dy);
  EdgeDistance(s, std::sqrt(dx * dy));
  GridBox(s, s.Box, [&](double c, double r, double& lon, double& lat) {
    double dlat, dlon;
    if (!geodesy::UTMToGeographic(s.Datum, s.Zone, true, (c + mosaic.IMin) * dx,
          (r + mosaic.JMin) * dy, dlat, dlon))
    {
      return false;
    }
    geodesy::HorizontalToWGS84(s.Datum, dlat, dlon, lat, lon);
    return true;
  });
}

// ---- GDAL rasters ------------------------------------------------------------

/// GDAL's messages collected, not printed; the last one completes our error.
struct QuietGDAL
{
  QuietGDAL()
  {
    CPLPushErrorHandler(CPLQuietErrorHandler);
    CPLErrorReset();
  }
  ~QuietGDAL() { CPLPopErrorHandler(); }
  static std::string Last()
  {
    const char* m = CPLGetLastErrorMsg();
    return (m && *m) ? std::string(" (") + m + ")" : std::string();
  }
};

/// The raster's band 1 read whole as floats, voids marked.
void ReadBand(GDALDataset& ds, const std::string& name, Source& s)
{
  const long long nx = ds.GetRasterXSize(), ny = ds.GetRasterYSize();
  if (nx < 2 || ny < 2)
  {
    throw Error(name, "the raster has fewer than 2 x 2 posts.");
  }
  if (static_cast<unsigned long long>(nx) * static_cast<unsigned long long>(ny) >
    ElevationModel::MaxPostsPerSource)
  {
    std::ostringstream msg;
    msg << "the raster has " << nx << " x " << ny << " posts, more than the "
        << ElevationModel::MaxPostsPerSource << " a source may hold.";
    throw Error(name, msg.str());
  }
  // The heights and the edge distances: two floats a post.
  const std::uint64_t bytes = static_cast<std::uint64_t>(nx * ny) * 2 * sizeof(float);
  if (bytes > MemoryLimit() / 2)
  {
    throw Error(name, "the raster needs " + FormatBytes(bytes) + ", more than half of the " +
        FormatBytes(MemoryLimit()) + " this process may use.");
  }
  s.NX = nx;
  s.NY = ny;
  s.Z.resize(static_cast<size_t>(nx * ny));
  GDALRasterBand* band = ds.GetRasterBand(1);
  if (band->RasterIO(GF_Read, 0, 0, static_cast<int>(nx), static_cast<int>(ny), s.Z.data(),
        static_cast<int>(nx), static_cast<int>(ny), GDT_Float32, 0, 0) != CE_None)
  {
    throw Error(name, "cannot read band 1" + QuietGDAL::Last() + ".");
  }
  int hasNoData = 0;
  const double noData = band->GetNoDataValue(&hasNoData);
  if (!MarkVoids(s.Z, hasNoData != 0, noData))
  {
    throw Error(name, "no valid elevation post (all no-data, NaN or outside [-500, 9000] m).");
  }
}

/// The raster's SRS against WGS84: the geographic fast path, or a transformation.
void Georeference(GDALDataset& ds, const std::string& name, Source& s, double gt[6])
{
  if (ds.GetGeoTransform(gt) != CE_None)
  {
    throw Error(name, "the raster has no geotransform (no georeferencing).");
  }
  const OGRSpatialReference* own = ds.GetSpatialRef();
  if (!own || own->IsEmpty())
  {
    throw Error(name, "the raster has no coordinate system.");
  }
  double inv[6];
  if (!GDALInvGeoTransform(gt, inv))
  {
    throw Error(name, "the raster's geotransform cannot be inverted.");
  }
  // Post (col, row) = pixel coordinate - 0.5: posts sit at pixel centres.
  const double i[6] = { inv[0] - 0.5, inv[1], inv[2], inv[3] - 0.5, inv[4], inv[5] };
  std::copy(i, i + 6, s.I);
  OGRSpatialReference wgs84;
  wgs84.SetWellKnownGeogCS("WGS84");
  wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  OGRSpatialReference srs(*own);
  srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  if (srs.IsGeographic() && srs.IsSameGeogCS(&wgs84) && std::abs(srs.GetAngularUnits() -
      wgs84.GetAngularUnits()) < 1e-12)
  {
    s.Kind = Mapping::Geographic;
    return;
  }
  s.Kind = Mapping::Projected;
  s.ToRaster.reset(OGRCreateCoordinateTransformation(&wgs84, &srs));
  if (!s.ToRaster)
  {
    throw Error(name, "no transformation from WGS84 to the raster's coordinate system" +
        QuietGDAL::Last() + ".");
  }
}

/// The post spacing in meters at the raster's centre (the larger axis) and
/// the lon/lat box, through the inverse transformation for projected rasters.
void Measure(GDALDataset& ds, const std::string& name, Source& s, const double gt[6])
{
  const double ax = std::hypot(gt[1], gt[4]), ay = std::hypot(gt[2], gt[5]);
  std::unique_ptr<OGRCoordinateTransformation> toLonLat;
  if (s.Kind == Mapping::Projected)
  {
    OGRSpatialReference wgs84;
    wgs84.SetWellKnownGeogCS("WGS84");
    wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    OGRSpatialReference srs(*ds.GetSpatialRef());
    srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    toLonLat.reset(OGRCreateCoordinateTransformation(&srs, &wgs84));
    if (!toLonLat)
    {
      throw Error(name, "no transformation to WGS84" + QuietGDAL::Last() + ".");
    }
  }
  GridBox(s, s.Box, [&](double c, double r, double& lon, double& lat) {
    lon = gt[0] + (c + 0.5) * gt[1] + (r + 0.5) * gt[2];
    lat = gt[3] + (c + 0.5) * gt[4] + (r + 0.5) * gt[5];
    return !toLonLat || toLonLat->Transform(1, &lon, &lat);
  });
  if (!(s.Box[0] <= s.Box[2]) || std::abs(s.Box[1]) > 90.0 || std::abs(s.Box[3]) > 90.0)
  {
    throw Error(name, "the raster's extent does not map to WGS84 longitudes and latitudes.");
  }
  double dx, dy;
  if (s.Kind == Mapping::Geographic)
  {
    const double lat = 0.5 * (s.Box[1] + s.Box[3]);
    dx = ax * DegreeLength * std::cos(lat * mercator::Pi / 180.0);
    dy = ay * DegreeLength;
  }
  else
  {
    OGRSpatialReference srs(*ds.GetSpatialRef());
    const double unit = srs.IsGeographic() ? DegreeLength : srs.GetLinearUnits();
    dx = ax * unit;
    dy = ay * unit;
  }
  s.Spacing = std::max(dx, dy);
  if (!(s.Spacing > 0.0) || !std::isfinite(s.Spacing))
  {
    throw Error(name, "the raster's post spacing is not a positive length.");
  }
  EdgeDistance(s, std::sqrt(dx * dy));
}

void LoadRaster(const std::string& name, Source& s)
{
  static std::once_flag registered;
  std::call_once(registered, []() { GDALAllRegister(); });
  QuietGDAL quiet;
  GDALDatasetUniquePtr ds(GDALDataset::Open(name.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
  if (!ds)
  {
    throw Error(name, "GDAL cannot open it as a raster" + QuietGDAL::Last() + ".");
  }
  if (ds->GetRasterCount() < 1)
  {
    throw Error(name, "the raster has no band.");
  }
  s.FileName = name;
  double gt[6];
  Georeference(*ds, name, s, gt);
  ReadBand(*ds, name, s);
  Measure(*ds, name, s, gt);
}

// ---- Sampling ----------------------------------------------------------------

/// The post grid coordinates of WGS84 (lon, lat) in a source.
bool PostCoordinates(const Source& s, double lon, double lat, double& col, double& row)
{
  double x = lon, y = lat;
  if (s.Kind == Mapping::UTM)
  {
    double dlat, dlon;
    geodesy::HorizontalFromWGS84(s.Datum, lat, lon, dlat, dlon);
    if (!geodesy::GeographicToUTM(s.Datum, s.Zone, true, dlat, dlon, x, y))
    {
      return false;
    }
  }
  else if (s.Kind == Mapping::Projected)
  {
    std::lock_guard<std::mutex> lock(*s.Lock);
    if (!s.ToRaster->Transform(1, &x, &y))
    {
      return false;
    }
  }
  col = s.I[0] + s.I[1] * x + s.I[2] * y;
  row = s.I[3] + s.I[4] * x + s.I[5] * y;
  return std::isfinite(col) && std::isfinite(row);
}

/// Bilinear height over the valid corners of the post cell, and the
/// bilinear distance to the valid area's edge; false off the grid (more than
/// a post beyond its border) or over voids only.
bool Sample(const Source& s, double lon, double lat, double& height, double& edge, bool& beyond)
{
  // Cheap reject on the box first (a margin of a post, in degrees).
  const double m = 2.0 * s.Spacing / DegreeLength / std::max(0.1, std::cos(lat * mercator::Pi / 180.0));
  if (lon < s.Box[0] - m || lon > s.Box[2] + m || lat < s.Box[1] - m || lat > s.Box[3] + m)
  {
    return false;
  }
  double col, row;
  if (!PostCoordinates(s, lon, lat, col, row) || col < -1.0 || row < -1.0 || col > s.NX ||
    row > s.NY)
  {
    return false;
  }
  // Up to one post beyond the border: the border posts' values, the weight
  // falling to zero at the end (see EdgeDistance).
  const double out = std::max({ 0.0, -col, -row, col - (s.NX - 1), row - (s.NY - 1) });
  col = std::min(std::max(col, 0.0), double(s.NX - 1));
  row = std::min(std::max(row, 0.0), double(s.NY - 1));
  const long long c0 = std::min(std::max(0LL, static_cast<long long>(col)), s.NX - 2);
  const long long r0 = std::min(std::max(0LL, static_cast<long long>(row)), s.NY - 2);
  const double fx = std::min(1.0, std::max(0.0, col - c0)), fy = std::min(1.0, std::max(0.0, row - r0));
  const double w[4] = { (1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy };
  const size_t k[4] = { static_cast<size_t>(r0 * s.NX + c0), static_cast<size_t>(r0 * s.NX + c0 + 1),
    static_cast<size_t>((r0 + 1) * s.NX + c0), static_cast<size_t>((r0 + 1) * s.NX + c0 + 1) };
  double sum = 0.0, weight = 0.0;
  edge = 0.0;
  for (int q = 0; q < 4; ++q)
  {
    edge += w[q] * s.Edge[k[q]];
    if (w[q] > 0.0 && !std::isnan(s.Z[k[q]]))
    {
      sum += w[q] * s.Z[k[q]];
      weight += w[q];
    }
  }
  if (weight < 1e-9)
  {
    return false;
  }
  height = sum / weight;
  edge *= 1.0 - out;
  beyond = out > 0.0;
  return true;
}

double Smoothstep(double t)
{
  t = std::min(1.0, std::max(0.0, t));
  return t * t * (3.0 - 2.0 * t);
}

// ---- The field-data registry ---------------------------------------------------

std::mutex RegistryMutex;
std::map<int, std::weak_ptr<const ElevationModel>>& Registry()
{
  static std::map<int, std::weak_ptr<const ElevationModel>> registry;
  return registry;
}
constexpr const char* FieldName = "MiniBayElevationModel";
}

struct ElevationModel::Internals
{
  std::vector<std::unique_ptr<Source>> Sources; ///< finest first
  double FeatherWidth = 1000.0;

  void Sort()
  {
    std::stable_sort(this->Sources.begin(), this->Sources.end(),
      [](const std::unique_ptr<Source>& a, const std::unique_ptr<Source>& b) {
        return a->Spacing < b->Spacing;
      });
  }
  double Weight(double edge, bool beyond) const
  {
    if (this->FeatherWidth <= 0.0)
    {
      return beyond ? EdgeWeight : 1.0; // no feather: a hard switch at the border
    }
    return EdgeWeight + (1.0 - EdgeWeight) * Smoothstep(edge / this->FeatherWidth);
  }
};

ElevationModel::ElevationModel()
  : Impl(new Internals)
{
}

ElevationModel::~ElevationModel() = default;

void ElevationModel::AddFile(const std::string& fileName)
{
  std::string error;
  if (!CheckInputFile(fileName, std::uint64_t(64) * GiB, error))
  {
    throw Error(fileName.empty() ? std::string("FileName") : fileName, error + ".");
  }
  auto source = std::make_unique<Source>();
  if (IsDEMFile(fileName))
  {
    // A DEM joins the mosaic of the DEMs already given when they share its
    // grid (the quads' common edge is then seamless), else stands alone.
    for (auto& existing : this->Impl->Sources)
    {
      if (existing->Kind != Mapping::UTM)
      {
        continue;
      }
      std::vector<std::string> files = existing->DEMFiles;
      files.push_back(fileName);
      try
      {
        LoadDEMs(files, *source);
        existing = std::move(source);
        this->Impl->Sort();
        return;
      }
      catch (const std::runtime_error&)
      {
        source = std::make_unique<Source>(); // not one grid: try it alone below
      }
    }
    LoadDEMs({ fileName }, *source);
  }
  else
  {
    LoadRaster(fileName, *source);
  }
  this->Impl->Sources.push_back(std::move(source));
  this->Impl->Sort();
}

int ElevationModel::GetNumberOfSources() const
{
  return static_cast<int>(this->Impl->Sources.size());
}

const std::string& ElevationModel::GetSourceFileName(int i) const
{
  static const std::string none;
  return (i >= 0 && i < this->GetNumberOfSources()) ? this->Impl->Sources[i]->FileName : none;
}

double ElevationModel::GetSourceSpacing(int i) const
{
  return (i >= 0 && i < this->GetNumberOfSources()) ? this->Impl->Sources[i]->Spacing : 0.0;
}

void ElevationModel::GetSourceBox(int i, double box[4]) const
{
  std::fill(box, box + 4, 0.0);
  if (i >= 0 && i < this->GetNumberOfSources())
  {
    std::copy(this->Impl->Sources[i]->Box, this->Impl->Sources[i]->Box + 4, box);
  }
}

void ElevationModel::SetFeatherWidth(double meters)
{
  this->Impl->FeatherWidth = std::isnan(meters) ? 0.0 : std::min(1e5, std::max(0.0, meters));
}

double ElevationModel::GetFeatherWidth() const
{
  return this->Impl->FeatherWidth;
}

bool ElevationModel::Height(double lon, double lat, double& height) const
{
  if (!std::isfinite(lon) || !std::isfinite(lat))
  {
    return false;
  }
  // Finest first: h = w1 h1 + (1 - w1) (w2 h2 + (1 - w2) (...)), normalized
  // by the total weight so that sources of one resolution that only touch
  // (SRTM tiles) take each other's place at their shared edge.
  double acc = 0.0, rest = 1.0;
  for (const auto& s : this->Impl->Sources)
  {
    double h, edge;
    bool beyond;
    if (!Sample(*s, lon, lat, h, edge, beyond))
    {
      continue;
    }
    const double w = this->Impl->Weight(edge, beyond);
    acc += rest * w * h;
    rest *= 1.0 - w;
    if (rest <= 0.0)
    {
      break;
    }
  }
  if (rest >= 1.0)
  {
    return false;
  }
  height = acc / (1.0 - rest);
  return true;
}

double ElevationModel::Resolution(double lon, double lat) const
{
  for (const auto& s : this->Impl->Sources)
  {
    double h, edge;
    bool beyond;
    if (Sample(*s, lon, lat, h, edge, beyond) && !beyond)
    {
      return s->Spacing;
    }
  }
  return 0.0;
}

void ElevationModel::GetBox(double box[4]) const
{
  std::fill(box, box + 4, 0.0);
  bool first = true;
  for (const auto& s : this->Impl->Sources)
  {
    if (first)
    {
      std::copy(s->Box, s->Box + 4, box);
      first = false;
    }
    GrowBox(box, s->Box[0], s->Box[1]);
    GrowBox(box, s->Box[2], s->Box[3]);
  }
}

std::size_t ElevationModel::GetMemorySize() const
{
  std::size_t bytes = 0;
  for (const auto& s : this->Impl->Sources)
  {
    bytes += (s->Z.size() + s->Edge.size()) * sizeof(float);
  }
  return bytes;
}

void ElevationModel::StampFieldData(
  vtkDataObject* data, const std::shared_ptr<const ElevationModel>& model)
{
  if (!data)
  {
    return;
  }
  vtkFieldData* fd = data->GetFieldData();
  fd->RemoveArray(FieldName);
  if (!model)
  {
    return;
  }
  int id = -1;
  {
    std::lock_guard<std::mutex> lock(RegistryMutex);
    auto& registry = Registry();
    for (auto it = registry.begin(); it != registry.end();)
    {
      auto live = it->second.lock();
      if (!live)
      {
        it = registry.erase(it);
        continue;
      }
      if (live == model)
      {
        id = it->first;
      }
      ++it;
    }
    if (id < 0)
    {
      static int next = 1;
      id = next++;
      registry[id] = model;
    }
  }
  vtkNew<vtkIntArray> array;
  array->SetName(FieldName);
  array->SetNumberOfTuples(1);
  array->SetValue(0, id);
  fd->AddArray(array);
}

std::shared_ptr<const ElevationModel> ElevationModel::FromFieldData(vtkDataObject* data)
{
  vtkFieldData* fd = data ? data->GetFieldData() : nullptr;
  vtkIntArray* array = fd ? vtkIntArray::SafeDownCast(fd->GetAbstractArray(FieldName)) : nullptr;
  if (!array || array->GetNumberOfValues() != 1)
  {
    return nullptr;
  }
  std::lock_guard<std::mutex> lock(RegistryMutex);
  auto found = Registry().find(array->GetValue(0));
  return found == Registry().end() ? nullptr : found->second.lock();
}
}
