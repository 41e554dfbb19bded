// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayTerrainTileSource.h"

#include "MiniBayElevationModel.h"
#include "MiniBayMercator.h"
#include "vtkMiniBayFrame.h"
#include "vtkMiniBayTerrainSource.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkUnsignedCharArray.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMiniBayTerrainTileSource);

namespace mm = minibay::mercator;

struct vtkMiniBayTerrainTileSource::Internals
{
  std::vector<std::string> FileNames;
  std::shared_ptr<const minibay::ElevationModel> Given;
  std::shared_ptr<const minibay::ElevationModel> FromFiles;
  std::string FromFilesKey;
  std::shared_ptr<const minibay::ElevationModel> Last;
};

namespace
{
/**
 * A tile's key: the same numbering as MiniBayTileKey.h (MiniBay::World,
 * which depends on this module): x east and y south from the north-west
 * corner, 2^z tiles a side.
 */
struct TileKey
{
  int Z, X, Y;
  bool IsValid() const
  {
    return this->Z >= 0 && this->Z <= 24 && this->X >= 0 && this->Y >= 0 &&
      this->X < (1 << this->Z) && this->Y < (1 << this->Z);
  }
};

/// Skirt depth when SkirtDepth is 0: this many geometric errors, at least MinSkirt meters.
constexpr double SkirtErrors = 3.0;
constexpr double MinSkirt = 5.0;

/**
 * The models built from file lists, shared by every tile source given the
 * same files (unchanged on disk) and feather width: a model holds the
 * rasters in memory, once.
 */
std::shared_ptr<const minibay::ElevationModel> SharedModel(
  const std::vector<std::string>& files, double feather, std::string& key)
{
  std::ostringstream k;
  k.precision(17);
  k << feather;
  for (const auto& f : files)
  {
    // A file changed on disk (time, size) makes a new model.
    vtksys::SystemTools::Stat_t st;
    const bool found = vtksys::SystemTools::Stat(f, &st) == 0;
    k << '\n' << f << '\t' << (found ? static_cast<long long>(st.st_mtime) : -1) << '\t'
      << (found ? static_cast<long long>(st.st_size) : -1);
  }
  key = k.str();
  static std::mutex mutex;
  static std::map<std::string, std::weak_ptr<const minibay::ElevationModel>> models;
  std::lock_guard<std::mutex> lock(mutex);
  auto found = models.find(key);
  if (found != models.end())
  {
    if (auto live = found->second.lock())
    {
      return live;
    }
  }
  auto model = std::make_shared<minibay::ElevationModel>();
  model->SetFeatherWidth(feather);
  for (const auto& f : files)
  {
    model->AddFile(f); // throws naming the file
  }
  models[key] = model;
  return model;
}

/**
 * The tile's posts and one ring beyond: (n + 3)^2 samples, (i, j) = (-1..n+1)
 * with i east and j south, at Mercator x = (X n + i) / (n 2^z): the same
 * expression (an exact numerator) in every tile, so neighbours' shared posts
 * are bitwise identical.
 */
struct PostGrid
{
  int N = 0;
  std::vector<double> Lon, Lat, H; ///< degrees, meters (clamped to sea level)
  std::vector<unsigned char> Water;
  std::vector<double> XYZ; ///< scene frame

  size_t Index(int i, int j) const { return static_cast<size_t>(j + 1) * (this->N + 3) + (i + 1); }
};

/// Model height at a Mercator (x, y), clamped to sea level; water where no source has data.
void SampleAt(const minibay::ElevationModel& model, double seaLevel, double mx, double my,
  double& lon, double& lat, double& h, bool& water)
{
  lon = mm::LngFromX(mx);
  lat = std::max(-mm::MaxLatitude, std::min(mm::MaxLatitude, mm::LatFromY(std::max(0.0, std::min(1.0, my)))));
  if (!model.Height(lon, lat, h) || !std::isfinite(h))
  {
    h = seaLevel;
  }
  water = h <= seaLevel;
  h = std::max(h, seaLevel);
}

bool SamplePosts(const minibay::ElevationModel& model, const TileKey& key, int n,
  double seaLevel, const double origin[3], PostGrid& grid)
{
  grid.N = n;
  const size_t count = static_cast<size_t>(n + 3) * (n + 3);
  grid.Lon.resize(count);
  grid.Lat.resize(count);
  grid.H.resize(count);
  grid.Water.resize(count);
  grid.XYZ.resize(3 * count);
  const double denominator = static_cast<double>(n) * static_cast<double>(std::uint64_t(1) << key.Z);
  const double x0 = static_cast<double>(key.X) * n, y0 = static_cast<double>(key.Y) * n;
  std::atomic<bool> bad(false);
  vtkSMPTools::For(-1, n + 2, [&](int jb, int je) {
    for (int j = jb; j < je; ++j)
    {
      for (int i = -1; i <= n + 1; ++i)
      {
        const size_t k = grid.Index(i, j);
        bool water = false;
        SampleAt(model, seaLevel, (x0 + i) / denominator, (y0 + j) / denominator, grid.Lon[k],
          grid.Lat[k], grid.H[k], water);
        grid.Water[k] = water ? 1 : 0;
        const double lla[3] = { grid.Lon[k], grid.Lat[k], grid.H[k] };
        if (!vtkMiniBayFrame::GeographicToScene(origin, lla, &grid.XYZ[3 * k]))
        {
          bad = true;
        }
      }
    }
  });
  return !bad;
}

/**
 * The largest |model - mesh| (meters) at the cells' centres (on the NW-SE
 * diagonal: the mean of its two ends) and the edges' midpoints.
 */
double MeasureError(const minibay::ElevationModel& model, const TileKey& key,
  double seaLevel, const PostGrid& grid)
{
  const int n = grid.N;
  const double denominator = static_cast<double>(n) * static_cast<double>(std::uint64_t(1) << key.Z);
  const double x0 = static_cast<double>(key.X) * n, y0 = static_cast<double>(key.Y) * n;
  vtkSMPThreadLocal<double> worst(0.0);
  vtkSMPTools::For(0, n + 1, [&](int jb, int je) {
    double& w = worst.Local();
    auto check = [&](double di, double dj, size_t a, size_t b) {
      double lon, lat, h;
      bool water;
      SampleAt(model, seaLevel, (x0 + di) / denominator, (y0 + dj) / denominator, lon, lat, h, water);
      w = std::max(w, std::abs(h - 0.5 * (grid.H[a] + grid.H[b])));
    };
    for (int j = jb; j < je; ++j)
    {
      for (int i = 0; i <= n; ++i)
      {
        if (i < n && j < n)
        {
          check(i + 0.5, j + 0.5, grid.Index(i, j), grid.Index(i + 1, j + 1));
        }
        if (i < n)
        {
          check(i + 0.5, j, grid.Index(i, j), grid.Index(i + 1, j));
        }
        if (j < n)
        {
          check(i, j + 0.5, grid.Index(i, j), grid.Index(i, j + 1));
        }
      }
    }
  });
  double result = 0.0;
  for (double w : worst)
  {
    result = std::max(result, w);
  }
  return result;
}

/// A post's normal from central differences of the scene positions (east x north).
void PostNormal(const PostGrid& g, int i, int j, float normal[3])
{
  const double* e = &g.XYZ[3 * g.Index(i + 1, j)];
  const double* w = &g.XYZ[3 * g.Index(i - 1, j)];
  const double* no = &g.XYZ[3 * g.Index(i, j - 1)];
  const double* so = &g.XYZ[3 * g.Index(i, j + 1)];
  const double a[3] = { e[0] - w[0], e[1] - w[1], e[2] - w[2] };
  const double b[3] = { no[0] - so[0], no[1] - so[1], no[2] - so[2] };
  double c[3] = { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
  const double len = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
  for (int k = 0; k < 3; ++k)
  {
    normal[k] = static_cast<float>(len > 0.0 ? c[k] / len : (k == 2 ? 1.0 : 0.0));
  }
}

/// The edge posts once around the tile, clockwise from above: north row
/// west to east, east column, south row east to west, west column.
std::vector<std::pair<int, int>> Perimeter(int n)
{
  std::vector<std::pair<int, int>> loop;
  for (int i = 0; i < n; ++i)
  {
    loop.emplace_back(i, 0);
  }
  for (int j = 0; j < n; ++j)
  {
    loop.emplace_back(n, j);
  }
  for (int i = n; i > 0; --i)
  {
    loop.emplace_back(i, n);
  }
  for (int j = n; j > 0; --j)
  {
    loop.emplace_back(0, j);
  }
  return loop;
}

struct TileArrays
{
  vtkNew<vtkPoints> Points;
  vtkNew<vtkFloatArray> Elevation;
  vtkNew<vtkUnsignedCharArray> Water;
  vtkNew<vtkFloatArray> Normals;

  void Allocate(vtkIdType count)
  {
    this->Points->SetDataTypeToDouble();
    this->Points->SetNumberOfPoints(count);
    this->Elevation->SetName("Elevation");
    this->Elevation->SetNumberOfTuples(count);
    this->Water->SetName("Water");
    this->Water->SetNumberOfTuples(count);
    this->Normals->SetName("Normals");
    this->Normals->SetNumberOfComponents(3);
    this->Normals->SetNumberOfTuples(count);
  }
  void Set(vtkIdType id, const double xyz[3], const PostGrid& g, size_t k, const float normal[3])
  {
    this->Points->SetPoint(id, xyz);
    this->Elevation->SetValue(id, static_cast<float>(g.H[k]));
    this->Water->SetValue(id, g.Water[k]);
    this->Normals->SetTypedTuple(id, normal);
  }
};

/// The surface's posts, then the skirt posts (depth meters below the edge posts).
bool FillPoints(const PostGrid& g, const double origin[3], double depth, TileArrays& arrays,
  const std::vector<std::pair<int, int>>& loop)
{
  const int n = g.N;
  const vtkIdType surface = static_cast<vtkIdType>(n + 1) * (n + 1);
  arrays.Allocate(surface + static_cast<vtkIdType>(loop.size()));
  vtkSMPTools::For(0, n + 1, [&](int jb, int je) {
    for (int j = jb; j < je; ++j)
    {
      for (int i = 0; i <= n; ++i)
      {
        float normal[3];
        PostNormal(g, i, j, normal);
        const size_t k = g.Index(i, j);
        arrays.Set(static_cast<vtkIdType>(j) * (n + 1) + i, &g.XYZ[3 * k], g, k, normal);
      }
    }
  });
  for (size_t s = 0; s < loop.size(); ++s)
  {
    const int i = loop[s].first, j = loop[s].second;
    const size_t k = g.Index(i, j);
    const double lla[3] = { g.Lon[k], g.Lat[k], g.H[k] - depth };
    double xyz[3];
    if (!vtkMiniBayFrame::GeographicToScene(origin, lla, xyz))
    {
      return false;
    }
    float normal[3];
    PostNormal(g, i, j, normal);
    arrays.Set(surface + static_cast<vtkIdType>(s), xyz, g, k, normal);
  }
  return true;
}

/// Two triangles per cell (NW-SE diagonal, counter-clockwise from above), then the skirts' quads.
vtkSmartPointer<vtkCellArray> Triangles(int n, const std::vector<std::pair<int, int>>& loop)
{
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->AllocateExact(2 * n * n + 2 * static_cast<vtkIdType>(loop.size()), 3 * (2 * n * n + 2 * static_cast<vtkIdType>(loop.size())));
  auto id = [n](int i, int j) { return static_cast<vtkIdType>(j) * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const vtkIdType nw = id(i, j), ne = id(i + 1, j), sw = id(i, j + 1), se = id(i + 1, j + 1);
      const vtkIdType t0[3] = { nw, sw, se }, t1[3] = { nw, se, ne };
      polys->InsertNextCell(3, t0);
      polys->InsertNextCell(3, t1);
    }
  }
  const vtkIdType surface = static_cast<vtkIdType>(n + 1) * (n + 1);
  const size_t m = loop.size();
  for (size_t s = 0; s < m; ++s)
  {
    const size_t t = (s + 1) % m;
    const vtkIdType p = id(loop[s].first, loop[s].second), q = id(loop[t].first, loop[t].second);
    const vtkIdType ps = surface + static_cast<vtkIdType>(s), qs = surface + static_cast<vtkIdType>(t);
    const vtkIdType t0[3] = { p, q, ps }, t1[3] = { q, qs, ps };
    polys->InsertNextCell(3, t0);
    polys->InsertNextCell(3, t1);
  }
  return polys;
}

/// TerrainColors exactly as vtkMiniBayTerrainSource colors its posts.
vtkSmartPointer<vtkUnsignedCharArray> TerrainColors(vtkFloatArray* elevation, vtkUnsignedCharArray* water)
{
  auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colors->SetName("TerrainColors");
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(elevation->GetNumberOfTuples());
  for (vtkIdType i = 0; i < elevation->GetNumberOfTuples(); ++i)
  {
    double rgb[3];
    if (water->GetValue(i) > 0)
    {
      vtkMiniBayTerrainSource::GetWaterColor(rgb);
    }
    else
    {
      vtkMiniBayTerrainSource::GetLandTint(elevation->GetValue(i), rgb);
    }
    const unsigned char c[3] = { static_cast<unsigned char>(rgb[0] * 255.0 + 0.5),
      static_cast<unsigned char>(rgb[1] * 255.0 + 0.5),
      static_cast<unsigned char>(rgb[2] * 255.0 + 0.5) };
    colors->SetTypedTuple(i, c);
  }
  return colors;
}

void AddFieldValues(vtkFieldData* fd, const char* name, std::initializer_list<double> values)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(static_cast<int>(values.size()));
  a->SetNumberOfTuples(1);
  int c = 0;
  for (double v : values)
  {
    a->SetComponent(0, c++, v);
  }
  fd->AddArray(a);
}
}

//------------------------------------------------------------------------------
vtkMiniBayTerrainTileSource::vtkMiniBayTerrainTileSource()
  : Internal(new Internals)
{
  vtkMiniBayFrame::GetDefaultOrigin(this->Origin);
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkMiniBayTerrainTileSource::~vtkMiniBayTerrainTileSource() = default;

//------------------------------------------------------------------------------
void vtkMiniBayTerrainTileSource::SetTile(int z, int x, int y)
{
  this->SetTileZ(z);
  this->SetTileX(x);
  this->SetTileY(y);
}

//------------------------------------------------------------------------------
void vtkMiniBayTerrainTileSource::AddFileName(const char* fileName)
{
  if (fileName && *fileName)
  {
    this->Internal->FileNames.emplace_back(fileName);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkMiniBayTerrainTileSource::RemoveAllFileNames()
{
  if (!this->Internal->FileNames.empty())
  {
    this->Internal->FileNames.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkMiniBayTerrainTileSource::GetNumberOfFileNames() const
{
  return static_cast<int>(this->Internal->FileNames.size());
}

//------------------------------------------------------------------------------
const char* vtkMiniBayTerrainTileSource::GetFileName(int i) const
{
  return (i >= 0 && i < this->GetNumberOfFileNames()) ? this->Internal->FileNames[i].c_str()
                                                      : nullptr;
}

//------------------------------------------------------------------------------
void vtkMiniBayTerrainTileSource::SetElevationModel(
  std::shared_ptr<const minibay::ElevationModel> model)
{
  if (this->Internal->Given != model)
  {
    this->Internal->Given = std::move(model);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
std::shared_ptr<const minibay::ElevationModel> vtkMiniBayTerrainTileSource::GetElevationModel() const
{
  return this->Internal->Given ? this->Internal->Given : this->Internal->Last;
}

//------------------------------------------------------------------------------
int vtkMiniBayTerrainTileSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  this->GeometricError = 0.0;
  try
  {
    return this->BuildTile(outputVector);
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro("GridSize: out of memory while building terrain tile " << this->TileZ << "/"
                                                                         << this->TileX << "/"
                                                                         << this->TileY << ".");
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
  }
  return 0;
}

//------------------------------------------------------------------------------
bool vtkMiniBayTerrainTileSource::CheckRequest(
  std::shared_ptr<const minibay::ElevationModel>& model)
{
  const TileKey key{ this->TileZ, this->TileX, this->TileY };
  if (!key.IsValid())
  {
    vtkErrorMacro(<< (this->TileX >= (1 << this->TileZ) ? "TileX: " : "TileY: ") << "tile "
                  << this->TileZ << "/" << this->TileX << "/" << this->TileY
                  << " is outside the tile pyramid (x and y must be below 2^z = "
                  << (1 << this->TileZ) << ").");
    return false;
  }
  std::string message;
  if (!vtkMiniBayFrame::CheckValidOrigin(this->Origin, &message))
  {
    vtkErrorMacro(<< message);
    return false;
  }
  model = this->Internal->Given;
  if (!model)
  {
    if (this->Internal->FileNames.empty())
    {
      vtkErrorMacro("FileNames: no elevation file and no elevation model given.");
      return false;
    }
    std::string key2;
    this->Internal->FromFiles.reset();
    this->Internal->FromFiles = SharedModel(this->Internal->FileNames, this->FeatherWidth, key2);
    this->Internal->FromFilesKey = key2;
    model = this->Internal->FromFiles;
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkMiniBayTerrainTileSource::BuildTile(vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  std::shared_ptr<const minibay::ElevationModel> model;
  if (!this->CheckRequest(model))
  {
    return 0;
  }
  this->Internal->Last = model;
  const TileKey key{ this->TileZ, this->TileX, this->TileY };
  const int n = this->GridSize;
  PostGrid grid;
  if (!SamplePosts(*model, key, n, this->SeaLevel, this->Origin, grid))
  {
    vtkErrorMacro("TileY: tile " << key.Z << "/" << key.X << "/" << key.Y
                                 << " maps outside the scene frame (latitude range).");
    return 0;
  }
  this->GeometricError = MeasureError(*model, key, this->SeaLevel, grid);
  const double depth = this->SkirtDepth > 0.0
    ? this->SkirtDepth
    : std::max(MinSkirt, SkirtErrors * this->GeometricError);
  const auto loop = Perimeter(n);
  TileArrays arrays;
  if (!FillPoints(grid, this->Origin, depth, arrays, loop))
  {
    vtkErrorMacro("SkirtDepth: the skirt of tile " << key.Z << "/" << key.X << "/" << key.Y
                                                   << " maps outside the scene frame.");
    return 0;
  }
  output->Initialize();
  output->SetPoints(arrays.Points);
  output->SetPolys(Triangles(n, loop));
  vtkPointData* pd = output->GetPointData();
  pd->AddArray(arrays.Elevation);
  pd->AddArray(arrays.Water);
  pd->SetNormals(arrays.Normals);
  pd->SetActiveScalars("Elevation");
  if (this->GenerateTerrainColors)
  {
    pd->AddArray(TerrainColors(arrays.Elevation, arrays.Water));
  }
  double range[2];
  arrays.Elevation->GetRange(range);
  vtkFieldData* fd = output->GetFieldData();
  AddFieldValues(fd, "GeometricError", { this->GeometricError });
  AddFieldValues(fd, "ElevationRange", { range[0], range[1] });
  AddFieldValues(fd, "SeaLevel", { this->SeaLevel });
  vtkNew<vtkIntArray> tileKey;
  tileKey->SetName("TileKey");
  tileKey->SetNumberOfComponents(3);
  tileKey->SetNumberOfTuples(1);
  const int zxy[3] = { key.Z, key.X, key.Y };
  tileKey->SetTypedTuple(0, zxy);
  fd->AddArray(tileKey);
  vtkMiniBayFrame::StampFieldData(output, this->Origin);
  minibay::ElevationModel::StampFieldData(output, model);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMiniBayTerrainTileSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Tile: " << this->TileZ << "/" << this->TileX << "/" << this->TileY << "\n";
  os << indent << "Origin: (" << this->Origin[0] << ", " << this->Origin[1] << ", "
     << this->Origin[2] << ")\n";
  os << indent << "GridSize: " << this->GridSize << "\n";
  os << indent << "SkirtDepth: " << this->SkirtDepth << "\n";
  os << indent << "SeaLevel: " << this->SeaLevel << "\n";
  os << indent << "GenerateTerrainColors: " << this->GenerateTerrainColors << "\n";
  os << indent << "FeatherWidth: " << this->FeatherWidth << "\n";
  for (const auto& f : this->Internal->FileNames)
  {
    os << indent << "FileName: " << f << "\n";
  }
  os << indent << "ElevationModel: " << (this->Internal->Given ? "given" : "from the files") << "\n";
  os << indent << "GeometricError: " << this->GeometricError << "\n";
}
