// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayWeatherReader.h"

#include "MiniBayInputFile.h"
#include "MiniBayMercator.h"
#include "vtkMiniBayFrame.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <gdal_alg.h>
#include <gdal_priv.h>
#include <gdalwarper.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkMiniBayWeatherReader);

namespace
{
/// Weather files are a few MB to a few GB; anything larger is refused before GDAL opens it.
constexpr std::uint64_t WeatherFileLimit = 4 * minibay::GiB;
/// The largest source grid (cells): 2^28, a 1 GiB float band; CONUS at 2.5 km is 3.7 M.
constexpr double MaxSourceCells = 268435456.0;

struct CloseDataset
{
  void operator()(GDALDataset* d) const { GDALClose(d); }
};
using DatasetPtr = std::unique_ptr<GDALDataset, CloseDataset>;

/// What RequestInformation found: the dataset to open, the band and its description.
struct Field
{
  std::string OpenName; ///< the file, or its netCDF subdataset
  int Band = 1;
  int Levels = 1;
  std::string Name, Unit, LevelName;
  double ValidTime = std::numeric_limits<double>::quiet_NaN();
  /// One term of a level's height: Weight · band `Band` of dataset `Dataset`.
  struct HeightPart
  {
    std::string Dataset;
    int Band;
    double Weight;
  };
  std::vector<int> LevelBands;                  ///< a 3-D field's bands, bottom up
  std::vector<std::vector<HeightPart>> Heights; ///< each level's height, summed
};

std::string GdalError()
{
  const std::string m = CPLGetLastErrorMsg();
  return m.empty() ? std::string("GDAL cannot open it") : m;
}

DatasetPtr Open(const std::string& name)
{
  CPLErrorReset();
  CPLPushErrorHandler(CPLQuietErrorHandler);
  DatasetPtr ds(static_cast<GDALDataset*>(
    GDALOpenEx(name.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr, nullptr)));
  CPLPopErrorHandler();
  return ds;
}

std::string Meta(GDALMajorObject* o, const char* key)
{
  const char* v = o->GetMetadataItem(key);
  return v ? std::string(v) : std::string();
}

bool AllDigits(const std::string& s)
{
  if (s.empty())
  {
    return false;
  }
  for (char c : s)
  {
    if (!std::isdigit(static_cast<unsigned char>(c)))
    {
      return false;
    }
  }
  return true;
}

/// A netCDF subdataset named `variable` (its name ends in ":variable"), or "".
std::string Subdataset(GDALDataset* ds, const std::string& variable)
{
  char** sd = ds->GetMetadata("SUBDATASETS");
  for (int i = 0; sd && sd[i]; ++i)
  {
    const std::string item = sd[i];
    const size_t eq = item.find('=');
    if (eq == std::string::npos || item.compare(0, 10, "SUBDATASET") != 0 ||
      item.compare(eq - 5, 5, "_NAME") != 0)
    {
      continue;
    }
    const std::string name = item.substr(eq + 1);
    const std::string tail = ":" + variable;
    if (name.size() > tail.size() && name.compare(name.size() - tail.size(), tail.size(), tail) == 0)
    {
      return name;
    }
  }
  return std::string();
}

/// Bands (1-based) whose GRIB element, netCDF variable or description is `variable`.
std::vector<int> MatchingBands(GDALDataset* ds, const std::string& variable)
{
  std::vector<int> bands;
  for (int b = 1; b <= ds->GetRasterCount(); ++b)
  {
    GDALRasterBand* band = ds->GetRasterBand(b);
    if (EQUAL(Meta(band, "GRIB_ELEMENT").c_str(), variable.c_str()) ||
      EQUAL(Meta(band, "NETCDF_VARNAME").c_str(), variable.c_str()) ||
      EQUAL(band->GetDescription(), variable.c_str()))
    {
      bands.push_back(b);
    }
  }
  return bands;
}

/// GRIB_VALID_TIME ("1781614800", older GDAL "  1781614800 sec UTC"), else NaN.
double ValidTime(GDALRasterBand* band)
{
  const std::string grib = Meta(band, "GRIB_VALID_TIME");
  char* end = nullptr;
  const double t = std::strtod(grib.c_str(), &end);
  return !grib.empty() && end != grib.c_str() && std::isfinite(t)
    ? t
    : std::numeric_limits<double>::quiet_NaN();
}

/// The band's name, unit and level as the file gives them.
void Describe(GDALRasterBand* band, const std::string& variable, Field& f)
{
  f.Name = Meta(band, "GRIB_ELEMENT");
  if (f.Name.empty())
  {
    f.Name = Meta(band, "NETCDF_VARNAME");
  }
  if (f.Name.empty())
  {
    f.Name = variable.empty() || AllDigits(variable) ? "band" + std::to_string(f.Band) : variable;
  }
  f.Unit = Meta(band, "GRIB_UNIT");
  if (f.Unit.size() > 1 && f.Unit.front() == '[' && f.Unit.back() == ']')
  {
    f.Unit = f.Unit.substr(1, f.Unit.size() - 2);
  }
  if (f.Unit.empty())
  {
    f.Unit = Meta(band, "units");
  }
  f.LevelName = Meta(band, "GRIB_SHORT_NAME");
  if (f.LevelName.empty())
  {
    f.LevelName = Meta(band, "NETCDF_DIM_bottom_top");
  }
  f.ValidTime = ValidTime(band);
}

/// Finds Variable/Level in the open dataset; false with a one-line reason.
bool FindField(GDALDataset* ds, const std::string& file, const std::string& variable, int level,
  Field& f, std::string& error)
{
  f.OpenName = file;
  std::vector<int> bands;
  if (variable.empty())
  {
    bands = { 1 };
  }
  else if (AllDigits(variable))
  {
    bands = { std::atoi(variable.c_str()) };
  }
  else
  {
    bands = MatchingBands(ds, variable);
  }
  if (bands.empty() || bands[0] < 1 || bands[0] > ds->GetRasterCount())
  {
    std::ostringstream e;
    e << "Variable: no band '" << variable << "' in " << file << " (" << ds->GetRasterCount()
      << " bands; a band number, GRIB element, band description or netCDF variable)";
    error = e.str();
    return false;
  }
  if (level >= static_cast<int>(bands.size()))
  {
    error = "Level: " + std::to_string(level) + " is past the " + std::to_string(bands.size()) +
      " bands of '" + variable + "' in " + file;
    return false;
  }
  f.Band = bands[static_cast<size_t>(level)];
  f.Levels = static_cast<int>(bands.size());
  Describe(ds->GetRasterBand(f.Band), variable, f);
  return true;
}

/// A band's level as the file names it: GRIB_SHORT_NAME, else the netCDF level index.
std::string LevelOf(GDALRasterBand* band)
{
  const std::string grib = Meta(band, "GRIB_SHORT_NAME");
  return grib.empty() ? Meta(band, "NETCDF_DIM_bottom_top") : grib;
}

/// Pairs every band of `variable` with the band of `height` on the same level.
bool PairLevels(GDALDataset* ds, const std::string& file, const std::string& variable,
  const std::string& height, double scale, Field& f, std::string& error)
{
  f.LevelBands = MatchingBands(ds, variable);
  const std::vector<int> heights = MatchingBands(ds, height);
  if (AllDigits(variable) || f.LevelBands.empty())
  {
    error = "Variable: a 3-D field needs a variable's name with bands in " + file + ", not '" +
      variable + "'";
    return false;
  }
  if (heights.empty())
  {
    error = "HeightVariable: no band '" + height + "' in " + file;
    return false;
  }
  f.Heights.clear();
  for (int b : f.LevelBands)
  {
    const std::string level = LevelOf(ds->GetRasterBand(b));
    int match = 0;
    for (int hb : heights)
    {
      match = match == 0 && LevelOf(ds->GetRasterBand(hb)) == level ? hb : match;
    }
    if (match == 0 || level.empty())
    {
      error = "HeightVariable: no '" + height + "' on level '" + level + "' of " + variable +
        " in " + file;
      return false;
    }
    f.Heights.push_back({ { f.OpenName, match, scale } });
  }
  f.Levels = static_cast<int>(f.LevelBands.size());
  return true;
}

/// The bands of `ds` at the `time`-th distinct NETCDF_DIM_Time value, in band order (bottom up).
std::vector<int> BandsAtTime(GDALDataset* ds, int time, std::string* timeValue)
{
  std::vector<std::string> times;
  std::vector<int> bands;
  for (int b = 1; b <= ds->GetRasterCount(); ++b)
  {
    const std::string t = Meta(ds->GetRasterBand(b), "NETCDF_DIM_Time");
    if (std::find(times.begin(), times.end(), t) == times.end())
    {
      times.push_back(t);
    }
    if (static_cast<int>(times.size()) - 1 == time && times.back() == t)
    {
      bands.push_back(b);
    }
  }
  if (timeValue && time < static_cast<int>(times.size()))
  {
    *timeValue = times[static_cast<size_t>(time)];
  }
  return bands;
}

/**
 * A netCDF 3-D field (WRF): Variable's bands at time `time`, each level's
 * height the sum of the variables in `height` ("PH+PHB"), averaged from the
 * staggered levels around it when they have one level more.
 */
bool PairNetcdfLevels(GDALDataset* root, GDALDataset* ds, const std::string& file,
  const std::string& height, int time, double scale, Field& f, std::string& error)
{
  f.LevelBands = BandsAtTime(ds, time, nullptr);
  const size_t levels = f.LevelBands.size();
  if (levels < 2)
  {
    error = "Level: no time " + std::to_string(time) + " with levels of " + f.Name + " in " + file;
    return false;
  }
  f.Heights.assign(levels, {});
  std::stringstream names(height);
  std::string name;
  while (std::getline(names, name, '+'))
  {
    const std::string sub = Subdataset(root, name);
    DatasetPtr h = sub.empty() ? nullptr : Open(sub);
    const std::vector<int> bands = h ? BandsAtTime(h.get(), time, nullptr) : std::vector<int>();
    if (bands.size() != levels && bands.size() != levels + 1)
    {
      error = "HeightVariable: '" + name + "' has no " + std::to_string(levels) + " or " +
        std::to_string(levels + 1) + " levels at time " + std::to_string(time) + " in " + file;
      return false;
    }
    const bool staggered = bands.size() == levels + 1;
    for (size_t l = 0; l < levels; ++l)
    {
      f.Heights[l].push_back({ sub, bands[l], staggered ? 0.5 * scale : scale });
      if (staggered)
      {
        f.Heights[l].push_back({ sub, bands[l + 1], 0.5 * scale });
      }
    }
  }
  f.Levels = static_cast<int>(levels);
  return true;
}

/**
 * A WRF band's valid time: the run's SIMULATION_START_DATE plus the band's
 * time coordinate, WRF's XTIME (minutes since the start); NaN for other files.
 */
double WrfTime(GDALDataset* ds, int band)
{
  const std::string start = Meta(ds, "NC_GLOBAL#SIMULATION_START_DATE");
  const std::string minutes = Meta(ds->GetRasterBand(band), "NETCDF_DIM_Time");
  int y, mo, d, h, mi, sec;
  char* end = nullptr;
  const double m = std::strtod(minutes.c_str(), &end);
  if (std::sscanf(start.c_str(), "%d-%d-%d_%d:%d:%d", &y, &mo, &d, &h, &mi, &sec) != 6 ||
    end == minutes.c_str() || !std::isfinite(m))
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  std::tm tm{};
  tm.tm_year = y - 1900;
  tm.tm_mon = mo - 1;
  tm.tm_mday = d;
  tm.tm_hour = h;
  tm.tm_min = mi;
  tm.tm_sec = sec;
  return static_cast<double>(timegm(&tm)) + 60.0 * m;
}

/**
 * The scene frame as a PROJ Mercator: Mapbox's sphere, scale cos(lat0),
 * centered on the origin, so projected (x, y) are scene meters.
 */
std::string SceneProjection(const double origin[3])
{
  namespace mm = minibay::mercator;
  const double k0 = std::cos(origin[1] * mm::Pi / 180.0);
  const double y0 = mm::EarthRadius * k0 * std::log(std::tan(mm::Pi / 4.0 + origin[1] * mm::Pi / 360.0));
  char proj[256];
  std::snprintf(proj, sizeof(proj),
    "+proj=merc +R=%.17g +lon_0=%.17g +k_0=%.17g +x_0=0 +y_0=%.17g +units=m +no_defs",
    mm::EarthRadius, origin[0], k0, -y0);
  return proj;
}

/// The scene-lattice extent (points at index * spacing) inside the box; false with a reason.
bool BoxExtent(const double origin[3], const double box[4], double h, double maxPixels,
  int extent[6], std::string& error)
{
  std::ostringstream e;
  e << "LonLatBox: (" << box[0] << ", " << box[1] << ", " << box[2] << ", " << box[3] << ")";
  if (!(box[0] < box[2]) || !(box[1] < box[3]) || box[0] < -180.0 || box[2] > 180.0 ||
    !minibay::mercator::ValidLatitude(box[1]) || !minibay::mercator::ValidLatitude(box[3]))
  {
    error = e.str() + " is not a [west, south, east, north] box of longitudes and latitudes";
    return false;
  }
  double sw[3], ne[3];
  const double llSW[3] = { box[0], box[1], origin[2] }, llNE[3] = { box[2], box[3], origin[2] };
  vtkMiniBayFrame::GeographicToScene(origin, llSW, sw);
  vtkMiniBayFrame::GeographicToScene(origin, llNE, ne);
  const double i0 = std::ceil(sw[0] / h), i1 = std::floor(ne[0] / h);
  const double j0 = std::ceil(sw[1] / h), j1 = std::floor(ne[1] / h);
  const double pixels = (i1 - i0 + 1) * (j1 - j0 + 1);
  if (!(i1 >= i0 && j1 >= j0))
  {
    error = e.str() + " holds no point of a " + std::to_string(h) + " m grid (lower Spacing)";
    return false;
  }
  if (pixels > maxPixels || std::abs(i0) > 1e9 || std::abs(i1) > 1e9 || std::abs(j0) > 1e9 ||
    std::abs(j1) > 1e9)
  {
    std::ostringstream p;
    p << "Spacing: " << h << " m makes " << pixels << " pixels over the box, over MaxPixels "
      << maxPixels << " (raise Spacing)";
    error = p.str();
    return false;
  }
  const int ext[6] = { int(i0), int(i1), int(j0), int(j1), 0, 0 };
  std::copy(ext, ext + 6, extent);
  return true;
}

GDALResampleAlg Algorithm(int mode)
{
  switch (mode)
  {
    case vtkMiniBayWeatherReader::Nearest:
      return GRA_NearestNeighbour;
    case vtkMiniBayWeatherReader::Cubic:
      return GRA_Cubic;
    case vtkMiniBayWeatherReader::CubicSpline:
      return GRA_CubicSpline;
    case vtkMiniBayWeatherReader::Average:
      return GRA_Average;
    default:
      return GRA_Bilinear;
  }
}

/// Whether the dataset is georeferenced: a coordinate system, or netCDF geolocation arrays.
bool Georeferenced(GDALDataset* ds, bool& geoloc)
{
  geoloc = false;
  if (ds->GetSpatialRef() && !ds->GetSpatialRef()->IsEmpty())
  {
    return true;
  }
  char** g = ds->GetMetadata("GEOLOCATION");
  geoloc = g && CSLFetchNameValue(g, "X_DATASET") && CSLFetchNameValue(g, "SRS");
  return geoloc;
}

/**
 * Warps band `band` of `src` onto the scene lattice `extent` (rows from the
 * north, as GDAL writes them) into `out`, NaN where there is no data.
 */
bool Warp(GDALDataset* src, int band, const double origin[3], const int extent[6], double h,
  int resampling, std::vector<float>& out, std::string& error)
{
  const int nx = extent[1] - extent[0] + 1, ny = extent[3] - extent[2] + 1;
  bool geoloc = false;
  Georeferenced(src, geoloc);
  GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
  DatasetPtr dst(mem ? mem->Create("", nx, ny, 1, GDT_Float32, nullptr) : nullptr);
  if (!dst)
  {
    error = "cannot make the warp's target grid";
    return false;
  }
  OGRSpatialReference scene;
  scene.importFromProj4(SceneProjection(origin).c_str());
  dst->SetSpatialRef(&scene);
  // Pixel (c, r) centered on scene (extent[0] + c, extent[3] - r) * h.
  double gt[6] = { (extent[0] - 0.5) * h, h, 0.0, (extent[3] + 0.5) * h, 0.0, -h };
  dst->SetGeoTransform(gt);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  dst->GetRasterBand(1)->SetNoDataValue(nan);
  dst->GetRasterBand(1)->Fill(nan);

  char** topts = geoloc ? CSLSetNameValue(nullptr, "SRC_METHOD", "GEOLOC_ARRAY") : nullptr;
  void* transform = GDALCreateGenImgProjTransformer2(src, dst.get(), topts);
  CSLDestroy(topts);
  if (!transform)
  {
    error = "cannot transform its grid to the scene frame: " + GdalError();
    return false;
  }
  GDALWarpOptions* wo = GDALCreateWarpOptions();
  wo->hSrcDS = src;
  wo->hDstDS = dst.get();
  wo->nBandCount = 1;
  wo->panSrcBands = static_cast<int*>(CPLMalloc(sizeof(int)));
  wo->panSrcBands[0] = band;
  wo->panDstBands = static_cast<int*>(CPLMalloc(sizeof(int)));
  wo->panDstBands[0] = 1;
  wo->eResampleAlg = Algorithm(resampling);
  wo->pfnTransformer = GDALGenImgProjTransform;
  wo->pTransformerArg = transform;
  int hasNoData = 0;
  const double noData = src->GetRasterBand(band)->GetNoDataValue(&hasNoData);
  if (hasNoData)
  {
    wo->padfSrcNoDataReal = static_cast<double*>(CPLMalloc(sizeof(double)));
    wo->padfSrcNoDataReal[0] = noData;
  }
  wo->padfDstNoDataReal = static_cast<double*>(CPLMalloc(sizeof(double)));
  wo->padfDstNoDataReal[0] = nan;
  wo->papszWarpOptions = CSLSetNameValue(wo->papszWarpOptions, "INIT_DEST", "NO_DATA");
  GDALWarpOperation op;
  CPLErrorReset();
  CPLPushErrorHandler(CPLQuietErrorHandler);
  const bool ok = op.Initialize(wo) == CE_None && op.ChunkAndWarpImage(0, 0, nx, ny) == CE_None;
  CPLPopErrorHandler();
  GDALDestroyGenImgProjTransformer(transform);
  GDALDestroyWarpOptions(wo);
  if (!ok)
  {
    error = "cannot warp it onto the scene frame: " + GdalError();
    return false;
  }
  out.assign(static_cast<size_t>(nx) * ny, nan);
  if (dst->GetRasterBand(1)->RasterIO(
        GF_Read, 0, 0, nx, ny, out.data(), nx, ny, GDT_Float32, 0, 0) != CE_None)
  {
    error = "cannot read the warped grid: " + GdalError();
    return false;
  }
  return true;
}

/// Scene z of altitude `alt` at scene y (the frame scales altitudes by latitude).
double SceneZ(const double origin[3], double y, double alt)
{
  double p[3] = { 0.0, y, 0.0 }, lla[3], xyz[3];
  vtkMiniBayFrame::SceneToGeographic(origin, p, lla);
  lla[2] = alt;
  vtkMiniBayFrame::GeographicToScene(origin, lla, xyz);
  return xyz[2];
}

/// Linear in height between the levels (height, value) sorted by height; NaN outside them.
double InterpolateColumn(const std::vector<std::pair<double, double>>& c, double alt)
{
  if (c.empty() || alt < c.front().first || alt > c.back().first)
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  auto hi = std::lower_bound(c.begin(), c.end(), std::make_pair(alt, -HUGE_VAL));
  if (hi == c.begin())
  {
    return hi->second;
  }
  const auto lo = hi - 1;
  const double span = hi->first - lo->first;
  return span > 0.0 ? lo->second + (hi->second - lo->second) * (alt - lo->first) / span : hi->second;
}

std::string IsoTime(double t)
{
  if (!std::isfinite(t))
  {
    return std::string();
  }
  const std::time_t s = static_cast<std::time_t>(std::floor(t));
  std::tm tm{};
  gmtime_r(&s, &tm);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}
}

struct vtkMiniBayWeatherReader::Internals
{
  Field Info;
};

//------------------------------------------------------------------------------
vtkMiniBayWeatherReader::vtkMiniBayWeatherReader()
  : Internal(new Internals)
{
  vtkMiniBayFrame::GetDefaultOrigin(this->Origin);
  this->SetNumberOfInputPorts(0);
  GDALAllRegister();
}

//------------------------------------------------------------------------------
vtkMiniBayWeatherReader::~vtkMiniBayWeatherReader()
{
  this->SetFileName(nullptr);
  this->SetVariable(nullptr);
  this->SetHeightVariable(nullptr);
}

//------------------------------------------------------------------------------
double vtkMiniBayWeatherReader::GetValidTime() const
{
  return this->Internal->Info.ValidTime;
}

std::string vtkMiniBayWeatherReader::GetValidTimeString() const
{
  return IsoTime(this->Internal->Info.ValidTime);
}

std::string vtkMiniBayWeatherReader::GetVariableName() const
{
  return this->Internal->Info.Name;
}

std::string vtkMiniBayWeatherReader::GetUnit() const
{
  return this->Internal->Info.Unit;
}

int vtkMiniBayWeatherReader::GetNumberOfLevels() const
{
  return this->Internal->Info.Levels;
}

std::string vtkMiniBayWeatherReader::GetLevelName() const
{
  return this->Internal->Info.LevelName;
}

//------------------------------------------------------------------------------
int vtkMiniBayWeatherReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  this->Internal->Info = Field();
  std::string error;
  if (!vtkMiniBayFrame::CheckValidOrigin(this->Origin, &error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  const std::string file = this->FileName ? this->FileName : "";
  if (file.empty())
  {
    vtkErrorMacro("FileName: no weather file given.");
    return 0;
  }
  if (!minibay::CheckInputFile(file, WeatherFileLimit, error))
  {
    vtkErrorMacro(<< file << ": " << error << ".");
    return 0;
  }
  DatasetPtr ds = Open(file);
  if (!ds)
  {
    vtkErrorMacro(<< file << ": not a raster GDAL reads (" << GdalError() << ").");
    return 0;
  }
  const std::string variable = this->Variable ? this->Variable : "";
  Field f;
  const std::string sub = AllDigits(variable) ? "" : Subdataset(ds.get(), variable);
  DatasetPtr root = std::move(ds);
  ds = sub.empty() ? Open(file) : Open(sub);
  if (!ds)
  {
    vtkErrorMacro(<< file << ": cannot open variable " << variable << " (" << GdalError() << ").");
    return 0;
  }
  const std::string height = this->HeightVariable ? this->HeightVariable : "";
  // A 3-D netCDF field's Level is its time index: every level of that time is read.
  if (!FindField(ds.get(), file, variable, sub.empty() || height.empty() ? this->Level : 0, f, error))
  {
    vtkErrorMacro(<< error << ".");
    return 0;
  }
  f.OpenName = sub.empty() ? file : sub;
  if (!height.empty() &&
    !(sub.empty() ? PairLevels(ds.get(), file, variable, height, this->HeightScale, f, error)
                  : PairNetcdfLevels(root.get(), ds.get(), file, height, this->Level, this->HeightScale, f, error)))
  {
    vtkErrorMacro(<< error << ".");
    return 0;
  }
  if (!sub.empty())
  {
    f.ValidTime = WrfTime(ds.get(), f.LevelBands.empty() ? f.Band : f.LevelBands[0]);
  }
  const double cells = double(ds->GetRasterXSize()) * double(ds->GetRasterYSize());
  if (cells > MaxSourceCells)
  {
    vtkErrorMacro(<< file << ": its grid of " << ds->GetRasterXSize() << " x "
                  << ds->GetRasterYSize() << " cells is over the " << static_cast<long long>(MaxSourceCells)
                  << " cells a weather grid may have.");
    return 0;
  }
  bool geoloc = false;
  if (!Georeferenced(ds.get(), geoloc))
  {
    vtkErrorMacro(<< file << ": no coordinate system (the grid cannot be placed on the Earth).");
    return 0;
  }
  this->Internal->Info = f;

  int extent[6];
  if (!BoxExtent(this->Origin, this->LonLatBox, this->Spacing, this->MaxPixels, extent, error) ||
    (!f.Heights.empty() && !this->VerticalExtent(extent, error)))
  {
    vtkErrorMacro(<< error << ".");
    return 0;
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const double spacing[3] = { this->Spacing, this->Spacing,
    f.Heights.empty() ? this->Spacing : this->VerticalSpacing };
  const double origin[3] = { 0.0, 0.0, 0.0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkMiniBayWeatherReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  const Field& f = this->Internal->Info;
  const std::string file = this->FileName ? this->FileName : "";
  int extent[6];
  std::string error;
  if (!BoxExtent(this->Origin, this->LonLatBox, this->Spacing, this->MaxPixels, extent, error))
  {
    vtkErrorMacro(<< error << ".");
    return 0;
  }
  const bool levels = !f.Heights.empty();
  if (levels && !this->VerticalExtent(extent, error))
  {
    vtkErrorMacro(<< error << ".");
    return 0;
  }
  std::vector<float> grid;
  if (levels ? !this->ReadLevels(extent, grid, error) : !this->ReadLayer(extent, grid, error))
  {
    vtkErrorMacro(<< file << ": " << error << ".");
    return 0;
  }
  vtkNew<vtkFloatArray> values;
  values->SetName(f.Name.c_str());
  values->SetNumberOfValues(static_cast<vtkIdType>(grid.size()));
  vtkIdType valid = 0;
  for (size_t n = 0; n < grid.size(); ++n)
  {
    values->SetValue(static_cast<vtkIdType>(n), grid[n]);
    valid += std::isnan(grid[n]) ? 0 : 1;
  }
  if (valid == 0)
  {
    const double* b = this->LonLatBox;
    vtkErrorMacro("LonLatBox: (" << b[0] << ", " << b[1] << ", " << b[2] << ", " << b[3]
                                 << ") lies outside the grid of " << file << " (no data there).");
    return 0;
  }
  output->SetExtent(extent);
  output->SetSpacing(this->Spacing, this->Spacing, levels ? this->VerticalSpacing : this->Spacing);
  output->SetOrigin(0.0, 0.0, 0.0);
  output->GetPointData()->SetScalars(values);
  output->GetFieldData()->Initialize();
  vtkMiniBayFrame::StampFieldData(output, this->Origin);
  vtkNew<vtkDoubleArray> time;
  time->SetName("MiniBayWeatherValidTime");
  time->InsertNextValue(f.ValidTime);
  output->GetFieldData()->AddArray(time);
  for (const auto& kv : { std::make_pair("MiniBayWeatherVariable", f.Name),
         std::make_pair("MiniBayWeatherUnit", f.Unit) })
  {
    vtkNew<vtkStringArray> s;
    s->SetName(kv.first);
    s->InsertNextValue(kv.second);
    output->GetFieldData()->AddArray(s);
  }
  return 1;
}

//------------------------------------------------------------------------------
bool vtkMiniBayWeatherReader::VerticalExtent(int extent[6], std::string& error) const
{
  const double* a = this->AltitudeRange;
  if (!std::isfinite(a[0]) || !std::isfinite(a[1]) || !(a[0] < a[1]))
  {
    error = "AltitudeRange: [" + std::to_string(a[0]) + ", " + std::to_string(a[1]) +
      "] m is not a finite, ordered range";
    return false;
  }
  const double lo = SceneZ(this->Origin, 0.0, a[0]), hi = SceneZ(this->Origin, 0.0, a[1]);
  extent[4] = static_cast<int>(std::ceil(lo / this->VerticalSpacing));
  extent[5] = static_cast<int>(std::floor(hi / this->VerticalSpacing));
  const double columns = (double(extent[1]) - extent[0] + 1) * (double(extent[3]) - extent[2] + 1);
  const double levels = std::max<double>(double(extent[5]) - extent[4] + 1,
    2.0 * static_cast<double>(this->Internal->Info.LevelBands.size()));
  if (extent[5] < extent[4] || columns * levels > this->MaxPixels)
  {
    std::ostringstream e;
    e << "VerticalSpacing: " << this->VerticalSpacing << " m over AltitudeRange [" << a[0]
      << ", " << a[1] << "] makes " << columns * levels << " values, none or over MaxPixels "
      << this->MaxPixels << " (raise Spacing or VerticalSpacing)";
    error = e.str();
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkMiniBayWeatherReader::ReadLayer(
  const int extent[6], std::vector<float>& out, std::string& error) const
{
  const Field& f = this->Internal->Info;
  DatasetPtr ds = Open(f.OpenName);
  std::vector<float> rows;
  if (!ds)
  {
    error = GdalError();
    return false;
  }
  if (!Warp(ds.get(), f.Band, this->Origin, extent, this->Spacing, this->Resampling, rows, error))
  {
    return false;
  }
  const size_t nx = size_t(extent[1] - extent[0] + 1), ny = size_t(extent[3] - extent[2] + 1);
  out.resize(nx * ny);
  for (size_t j = 0; j < ny; ++j)
  {
    // GDAL's rows run from the north; VTK's j from the south.
    std::copy_n(rows.data() + (ny - 1 - j) * nx, nx, out.data() + j * nx);
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkMiniBayWeatherReader::ReadLevels(
  const int extent[6], std::vector<float>& out, std::string& error) const
{
  const Field& f = this->Internal->Info;
  DatasetPtr ds = Open(f.OpenName);
  if (!ds)
  {
    error = GdalError();
    return false;
  }
  const size_t levels = f.LevelBands.size();
  std::vector<std::vector<float>> values(levels), heights(levels);
  std::map<std::string, DatasetPtr> open;
  std::vector<float> part;
  for (size_t l = 0; l < levels; ++l)
  {
    if (!Warp(ds.get(), f.LevelBands[l], this->Origin, extent, this->Spacing, this->Resampling,
          values[l], error))
    {
      return false;
    }
    for (const Field::HeightPart& h : f.Heights[l])
    {
      DatasetPtr& hd = open[h.Dataset];
      hd = hd ? std::move(hd) : Open(h.Dataset);
      if (!hd || !Warp(hd.get(), h.Band, this->Origin, extent, this->Spacing, this->Resampling, part, error))
      {
        error = hd ? error : GdalError();
        return false;
      }
      heights[l].resize(part.size(), 0.0f);
      for (size_t n = 0; n < part.size(); ++n)
      {
        heights[l][n] += static_cast<float>(h.Weight * part[n]);
      }
    }
  }
  const size_t nx = size_t(extent[1] - extent[0] + 1), ny = size_t(extent[3] - extent[2] + 1);
  const size_t nz = size_t(extent[5] - extent[4] + 1);
  out.assign(nx * ny * nz, std::numeric_limits<float>::quiet_NaN());
  std::vector<std::pair<double, double>> column;
  for (size_t j = 0; j < ny; ++j)
  {
    // Scene z = z0 + dz · altitude on this row (the frame scales altitudes by latitude).
    const double y = (extent[2] + double(j)) * this->Spacing;
    const double z0 = SceneZ(this->Origin, y, 0.0), dz = SceneZ(this->Origin, y, 1.0) - z0;
    for (size_t i = 0; i < nx; ++i)
    {
      const size_t p = (ny - 1 - j) * nx + i; // GDAL's rows from the north
      column.clear();
      for (size_t l = 0; l < levels; ++l)
      {
        if (!std::isnan(values[l][p]) && !std::isnan(heights[l][p]))
        {
          column.emplace_back(heights[l][p], values[l][p]);
        }
      }
      std::sort(column.begin(), column.end());
      for (size_t k = 0; k < nz && column.size() >= 2; ++k)
      {
        const double alt = ((extent[4] + double(k)) * this->VerticalSpacing - z0) / dz;
        out[(k * ny + j) * nx + i] = static_cast<float>(InterpolateColumn(column, alt));
      }
    }
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkMiniBayWeatherReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Variable: " << (this->Variable ? this->Variable : "(band 1)") << "\n";
  os << indent << "Level: " << this->Level << "\n";
  os << indent << "HeightVariable: " << (this->HeightVariable ? this->HeightVariable : "(2-D)")
     << "\n";
  os << indent << "HeightScale: " << this->HeightScale << "\n";
  os << indent << "VerticalSpacing: " << this->VerticalSpacing << " m\n";
  os << indent << "AltitudeRange: [" << this->AltitudeRange[0] << ", " << this->AltitudeRange[1]
     << "] m\n";
  os << indent << "Origin: (" << this->Origin[0] << ", " << this->Origin[1] << ", "
     << this->Origin[2] << ")\n";
  os << indent << "LonLatBox: (" << this->LonLatBox[0] << ", " << this->LonLatBox[1] << ", "
     << this->LonLatBox[2] << ", " << this->LonLatBox[3] << ")\n";
  os << indent << "Spacing: " << this->Spacing << " m\n";
  os << indent << "Resampling: " << this->Resampling << "\n";
  os << indent << "MaxPixels: " << this->MaxPixels << "\n";
  os << indent << "ValidTime: " << this->GetValidTimeString() << "\n";
}
