// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayTerrainSource.h"

#include "MiniBayGeodesy.h"
#include "MiniBayUSGSDEM.h"
#include "vtkMiniBayFrame.h"

#include "vtkCellArray.h"
#include "vtkDecimatePro.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkSMPTools.h"
#include "vtkUnsignedCharArray.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMiniBayTerrainSource);

struct vtkMiniBayTerrainSource::Internals
{
  std::vector<std::string> FileNames;
  struct Cached
  {
    long MTime = 0;
    minibay::USGSDEM DEM;
  };
  std::map<std::string, Cached> Cache;
};

namespace
{
// Limits of the mosaic grid (see RequestData).
constexpr long long MosaicPostsPerPost = 4;
constexpr long long MaxMosaicPosts = 400000000LL;

bool DatumFromCode(int code, minibay::geodesy::Datum& datum)
{
  switch (code)
  {
    case 0:
    case 1:
      datum = minibay::geodesy::Datum::NAD27;
      return true;
    case 3:
      datum = minibay::geodesy::Datum::WGS84;
      return true;
    case 4:
      datum = minibay::geodesy::Datum::NAD83;
      return true;
    default:
      return false; // WGS72 has no shift here
  }
}
}

//------------------------------------------------------------------------------
vtkMiniBayTerrainSource::vtkMiniBayTerrainSource()
  : Internal(new Internals)
{
  vtkMiniBayFrame::GetDefaultOrigin(this->Origin);
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkMiniBayTerrainSource::~vtkMiniBayTerrainSource() = default;

//------------------------------------------------------------------------------
void vtkMiniBayTerrainSource::AddFileName(const char* fileName)
{
  if (fileName && *fileName)
  {
    this->Internal->FileNames.emplace_back(fileName);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkMiniBayTerrainSource::RemoveAllFileNames()
{
  if (!this->Internal->FileNames.empty())
  {
    this->Internal->FileNames.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkMiniBayTerrainSource::SetFileName(const char* fileName)
{
  this->Internal->FileNames.clear();
  if (fileName && *fileName)
  {
    this->Internal->FileNames.emplace_back(fileName);
  }
  this->Modified();
}

//------------------------------------------------------------------------------
int vtkMiniBayTerrainSource::GetNumberOfFileNames() const
{
  return static_cast<int>(this->Internal->FileNames.size());
}

//------------------------------------------------------------------------------
const char* vtkMiniBayTerrainSource::GetFileName(int i) const
{
  if (i < 0 || i >= this->GetNumberOfFileNames())
  {
    return nullptr;
  }
  return this->Internal->FileNames[i].c_str();
}

//------------------------------------------------------------------------------
int vtkMiniBayTerrainSource::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Library exceptions (allocation, GeographicLib) end here as one error line.
  try
  {
    return this->BuildMosaic(request, inputVector, outputVector);
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro(<< (this->Internal->FileNames.empty() ? std::string("FileNames")
                                                        : this->Internal->FileNames[0])
                  << ": out of memory while building the terrain mosaic.");
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< (this->Internal->FileNames.empty() ? std::string("FileNames")
                                                        : this->Internal->FileNames[0])
                  << ": cannot build the terrain: " << e.what());
  }
  this->Internal->Cache.clear();
  return 0;
}

//------------------------------------------------------------------------------
int vtkMiniBayTerrainSource::BuildMosaic(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->SharedPosts = 0;
  this->SharedPostMaxDifference = 0.0;
  this->FilledVoidPosts = 0;
  this->SeamGapPosts = 0;

  if (this->Internal->FileNames.empty())
  {
    vtkErrorMacro("FileNames: no DEM file given.");
    return 0;
  }
  {
    vtkNew<vtkMiniBayFrame> frame;
    frame->SetOrigin(this->Origin);
    if (!frame->IsValid())
    {
      vtkErrorMacro("Origin: invalid scene origin (" << this->Origin[0] << ", " << this->Origin[1]
                                                     << ", " << this->Origin[2] << ").");
      return 0;
    }
  }

  // 1. Parse (or reuse) every file.
  std::vector<const minibay::USGSDEM*> dems;
  for (const std::string& name : this->Internal->FileNames)
  {
    vtksys::SystemTools::Stat_t st;
    if (vtksys::SystemTools::Stat(name, &st) != 0)
    {
      vtkErrorMacro("FileNames: DEM file not found: " << name);
      return 0;
    }
    const long mtime = static_cast<long>(st.st_mtime) ^ static_cast<long>(st.st_size);
    auto it = this->Internal->Cache.find(name);
    if (it == this->Internal->Cache.end() || it->second.MTime != mtime)
    {
      Internals::Cached entry;
      std::string error;
      if (!minibay::ReadUSGSDEM(name, entry.DEM, error))
      {
        this->Internal->Cache.erase(name);
        vtkErrorMacro(<< error);
        return 0;
      }
      entry.MTime = mtime;
      it = this->Internal->Cache.insert_or_assign(name, std::move(entry)).first;
    }
    dems.push_back(&it->second.DEM);
  }

  // 2. All files must share one post grid.
  const minibay::USGSDEM& ref = *dems[0];
  minibay::geodesy::Datum datum = minibay::geodesy::Datum::NAD27;
  DatumFromCode(ref.HorizontalDatum, datum);
  for (const minibay::USGSDEM* d : dems)
  {
    minibay::geodesy::Datum own;
    if (!DatumFromCode(d->HorizontalDatum, own))
    {
      vtkErrorMacro(<< d->FileName << ": Record A horizontal datum " << d->DatumName()
                    << " is not supported (NAD27, WGS84, NAD83 are).");
      return 0;
    }
    if (d->Zone != ref.Zone || own != datum ||
      std::abs(d->Resolution[0] - ref.Resolution[0]) > 1e-6 ||
      std::abs(d->Resolution[1] - ref.Resolution[1]) > 1e-6)
    {
      vtkErrorMacro(<< d->FileName << ": zone " << d->Zone << ", datum " << d->DatumName()
                    << ", spacing " << d->Resolution[0] << " m differ from " << ref.FileName
                    << " (zone " << ref.Zone << ", " << ref.DatumName() << ", "
                    << ref.Resolution[0] << " m): cannot mosaic them.");
      return 0;
    }
  }
  const double dx = ref.Resolution[0], dy = ref.Resolution[1];

  long long imin = std::numeric_limits<long long>::max(), imax = std::numeric_limits<long long>::min();
  long long jmin = imin, jmax = imax;
  for (const minibay::USGSDEM* d : dems)
  {
    for (const auto& p : d->Profiles)
    {
      const double fi = p.X / dx, fj = p.Y / dy;
      if (std::abs(fi - std::round(fi)) > 1e-3 || std::abs(fj - std::round(fj)) > 1e-3)
      {
        vtkErrorMacro(<< d->FileName << ": Record B profile " << p.Column << " first post ("
                      << p.X << ", " << p.Y << ") is not on the " << dx
                      << " m post grid: cannot mosaic.");
        return 0;
      }
      const long long i = std::llround(fi), j = std::llround(fj);
      imin = std::min(imin, i);
      imax = std::max(imax, i);
      jmin = std::min(jmin, j);
      jmax = std::max(jmax, j + static_cast<long long>(p.Elevations.size()) - 1);
    }
  }
  // The mosaic is bounded by the posts actually present: quads are nearly
  // rectangles in UTM, so their bounding grid holds little more than their
  // posts. Profiles scattered far apart (a corrupt file) would otherwise ask
  // for gigabytes of empty grid. The arithmetic is overflow-checked, although
  // the parser's coordinate ranges keep indices below 1e9.
  long long posts = 0;
  for (const minibay::USGSDEM* d : dems)
  {
    for (const auto& p : d->Profiles)
    {
      posts += static_cast<long long>(p.Elevations.size());
    }
  }
  long long nx = 0, ny = 0, cells = 0;
  if (__builtin_sub_overflow(imax, imin, &nx) || __builtin_add_overflow(nx, 1LL, &nx) ||
    __builtin_sub_overflow(jmax, jmin, &ny) || __builtin_add_overflow(ny, 1LL, &ny) ||
    __builtin_mul_overflow(nx, ny, &cells) || nx < 1 || ny < 1 ||
    cells > MosaicPostsPerPost * std::max(posts, 1024LL) || cells > MaxMosaicPosts)
  {
    vtkErrorMacro(<< ref.FileName
                  << (dems.size() > 1 ? " (and the other DEMs)" : "")
                  << ": Record B profile positions span a mosaic of " << nx << " x " << ny
                  << " posts for the " << posts << " posts present (at most "
                  << MosaicPostsPerPost << " times as many, and " << MaxMosaicPosts
                  << "): profiles scattered far apart (corrupt first-post coordinates?).");
    return 0;
  }

  // 3. Mosaic: 0 = absent, 1 = valid, 2 = void.
  std::vector<float> z(static_cast<size_t>(nx * ny), 0.0f);
  std::vector<unsigned char> state(static_cast<size_t>(nx * ny), 0);
  auto at = [nx](long long i, long long j) { return static_cast<size_t>(j * nx + i); };
  for (const minibay::USGSDEM* d : dems)
  {
    for (const auto& p : d->Profiles)
    {
      const long long i = std::llround(p.X / dx) - imin;
      const long long j0 = std::llround(p.Y / dy) - jmin;
      for (size_t k = 0; k < p.Elevations.size(); ++k)
      {
        const size_t idx = at(i, j0 + static_cast<long long>(k));
        const double e = p.Elevations[k];
        if (state[idx] == 1)
        {
          ++this->SharedPosts;
          if (!std::isnan(e))
          {
            this->SharedPostMaxDifference =
              std::max(this->SharedPostMaxDifference, std::abs(e - z[idx]));
          }
          continue;
        }
        if (std::isnan(e))
        {
          if (state[idx] == 0)
          {
            state[idx] = 2;
          }
          continue;
        }
        state[idx] = 1;
        z[idx] = static_cast<float>(e);
      }
    }
  }

  // Where two quads meet, a post can fall between the last post of one
  // file's profile and the first of the other's: a gap of one or two posts
  // inside a column is filled like a void, so the mosaic has no crack.
  for (long long i = 0; i < nx; ++i)
  {
    long long lastValid = -1;
    for (long long j = 0; j < ny; ++j)
    {
      if (state[at(i, j)] == 0)
      {
        continue;
      }
      if (lastValid >= 0 && j - lastValid > 1 && j - lastValid <= 3)
      {
        for (long long g = lastValid + 1; g < j; ++g)
        {
          state[at(i, g)] = 2;
          ++this->SeamGapPosts;
        }
      }
      lastValid = j;
    }
  }

  // 4. Fill voids from valid neighbours, a ring at a time (bounded passes).
  for (int pass = 0; pass < 64; ++pass)
  {
    std::vector<std::pair<size_t, float>> fills;
    for (long long j = 0; j < ny; ++j)
    {
      for (long long i = 0; i < nx; ++i)
      {
        if (state[at(i, j)] != 2)
        {
          continue;
        }
        double sum = 0.0;
        int count = 0;
        for (int dj = -1; dj <= 1; ++dj)
        {
          for (int di = -1; di <= 1; ++di)
          {
            const long long a = i + di, b = j + dj;
            if (a >= 0 && a < nx && b >= 0 && b < ny && state[at(a, b)] == 1)
            {
              sum += z[at(a, b)];
              ++count;
            }
          }
        }
        if (count >= 3)
        {
          fills.emplace_back(at(i, j), static_cast<float>(sum / count));
        }
      }
    }
    if (fills.empty())
    {
      break;
    }
    for (const auto& f : fills)
    {
      state[f.first] = 1;
      z[f.first] = f.second;
      ++this->FilledVoidPosts;
    }
  }

  // 5. Points in the scene frame.
  std::vector<vtkIdType> pointId(static_cast<size_t>(nx * ny), -1);
  vtkIdType npts = 0;
  for (size_t k = 0; k < state.size(); ++k)
  {
    if (state[k] == 1)
    {
      pointId[k] = npts++;
    }
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(npts);
  vtkNew<vtkFloatArray> elevation;
  elevation->SetName("Elevation");
  elevation->SetNumberOfTuples(npts);
  vtkNew<vtkUnsignedCharArray> water;
  water->SetName("Water");
  water->SetNumberOfTuples(npts);
  const double seaLevel = this->SeaLevel;
  const double origin[3] = { this->Origin[0], this->Origin[1], this->Origin[2] };
  const int zone = ref.Zone;
  std::atomic<bool> bad(false);
  vtkSMPTools::For(0, ny, [&](long long jb, long long je) {
    for (long long j = jb; j < je; ++j)
    {
      for (long long i = 0; i < nx; ++i)
      {
        const size_t k = at(i, j);
        const vtkIdType id = pointId[k];
        if (id < 0)
        {
          continue;
        }
        double lat, lon, wlat, wlon;
        minibay::geodesy::UTMToGeographic(
          datum, zone, true, (i + imin) * dx, (j + jmin) * dy, lat, lon);
        minibay::geodesy::HorizontalToWGS84(datum, lat, lon, wlat, wlon);
        const bool isWater = z[k] <= seaLevel;
        const double e = isWater ? seaLevel : z[k];
        const double lla[3] = { wlon, wlat, e };
        double xyz[3] = { 0, 0, 0 };
        if (!vtkMiniBayFrame::GeographicToScene(origin, lla, xyz))
        {
          bad = true;
        }
        points->SetPoint(id, xyz);
        elevation->SetValue(id, static_cast<float>(e));
        water->SetValue(id, isWater ? 1 : 0);
      }
    }
  });
  if (bad)
  {
    vtkErrorMacro("FileNames: a DEM post maps outside Web Mercator's latitude range.");
    return 0;
  }

  // 6. Two triangles per cell with four valid posts, one where three are.
  vtkNew<vtkCellArray> polys;
  for (long long j = 0; j + 1 < ny; ++j)
  {
    for (long long i = 0; i + 1 < nx; ++i)
    {
      const vtkIdType a = pointId[at(i, j)], b = pointId[at(i + 1, j)];
      const vtkIdType c = pointId[at(i + 1, j + 1)], d = pointId[at(i, j + 1)];
      const int valid = (a >= 0) + (b >= 0) + (c >= 0) + (d >= 0);
      if (valid == 4)
      {
        const vtkIdType t0[3] = { a, b, c }, t1[3] = { a, c, d };
        polys->InsertNextCell(3, t0);
        polys->InsertNextCell(3, t1);
      }
      else if (valid == 3)
      {
        vtkIdType t[3];
        int n = 0;
        for (vtkIdType v : { a, b, c, d })
        {
          if (v >= 0)
          {
            t[n++] = v;
          }
        }
        polys->InsertNextCell(3, t);
      }
    }
  }

  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  mesh->GetPointData()->AddArray(elevation);
  mesh->GetPointData()->AddArray(water);
  mesh->GetPointData()->SetActiveScalars("Elevation");

  vtkSmartPointer<vtkPolyData> surface = mesh;
  const vtkIdType ntri = polys->GetNumberOfCells();
  if (this->TargetTriangleCount > 0 && this->TargetTriangleCount < ntri)
  {
    vtkNew<vtkDecimatePro> decimate;
    decimate->SetInputData(mesh);
    decimate->SetTargetReduction(1.0 - static_cast<double>(this->TargetTriangleCount) / ntri);
    decimate->PreserveTopologyOff();
    decimate->SplittingOff();
    decimate->BoundaryVertexDeletionOff();
    decimate->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
    decimate->Update();
    surface = decimate->GetOutput();
  }

  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(surface);
  normals->SplittingOff();
  normals->ConsistencyOff();
  normals->ComputePointNormalsOn();
  normals->ComputeCellNormalsOff();
  normals->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  normals->Update();

  output->ShallowCopy(normals->GetOutput());
  vtkMiniBayFrame::StampFieldData(output, this->Origin);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMiniBayTerrainSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  for (const auto& f : this->Internal->FileNames)
  {
    os << indent << "FileName: " << f << "\n";
  }
  os << indent << "Origin: (" << this->Origin[0] << ", " << this->Origin[1] << ", "
     << this->Origin[2] << ")\n";
  os << indent << "TargetTriangleCount: " << this->TargetTriangleCount << "\n";
  os << indent << "SeaLevel: " << this->SeaLevel << "\n";
}
