// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayTerrainSource.h"

#include "MiniBayDEMMosaic.h"
#include "MiniBayGeodesy.h"
#include "MiniBayUSGSDEM.h"
#include "vtkMiniBayFrame.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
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
// The terrain's colors, one table: water first, then the land's hypsometric
// tint by elevation (meters), interpolated linearly in RGB and held beyond
// its ends.
struct TerrainColor
{
  const char* Name;
  double Elevation;
  double RGB[3];
};
constexpr TerrainColor TerrainColorTable[] = {
  { "water", 0.0, { 0.17, 0.39, 0.58 } },
  { "beach", 0.0, { 0.78, 0.72, 0.55 } },
  { "lowland", 5.0, { 0.58, 0.62, 0.44 } },
  { "grass", 40.0, { 0.42, 0.55, 0.33 } },
  { "woods", 140.0, { 0.33, 0.47, 0.27 } },
  { "upland", 240.0, { 0.50, 0.45, 0.33 } },
  { "summit", 400.0, { 0.68, 0.64, 0.58 } },
};
constexpr int NumberOfLandColors =
  static_cast<int>(sizeof(TerrainColorTable) / sizeof(TerrainColorTable[0])) - 1;

// The land tint at an elevation, evaluated as vtkColorTransferFunction
// evaluates it (RGB space, linear, clamped), so the colors match the
// transfer function's to the last bit.
void LandTint(double x, double rgb[3])
{
  const TerrainColor* land = TerrainColorTable + 1;
  const int n = NumberOfLandColors;
  const double* c = nullptr;
  if (!(x >= land[0].Elevation) || std::abs(x - land[0].Elevation) < 1e-6)
  {
    c = land[0].RGB;
  }
  else if (x > land[n - 1].Elevation)
  {
    c = land[n - 1].RGB;
  }
  if (c)
  {
    std::copy(c, c + 3, rgb);
    return;
  }
  int idx = 0;
  while (idx < n && x > land[idx].Elevation)
  {
    ++idx;
  }
  const double s = (x - land[idx - 1].Elevation) / (land[idx].Elevation - land[idx - 1].Elevation);
  for (int k = 0; k < 3; ++k)
  {
    rgb[k] = (1 - s) * land[idx - 1].RGB[k] + s * land[idx].RGB[k];
  }
}

// Posts in the scene frame (double precision) with their Elevation and
// Water arrays; pointId maps a mosaic post to its point (-1: none).
bool ProjectPosts(const minibay::DEMMosaic& mosaic, const double origin[3], double seaLevel,
  vtkPolyData* mesh, std::vector<vtkIdType>& pointId)
{
  pointId.assign(mosaic.State.size(), -1);
  vtkIdType npts = 0;
  for (size_t k = 0; k < mosaic.State.size(); ++k)
  {
    if (mosaic.State[k] == minibay::DEMMosaic::VALID_POST)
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
  const double o[3] = { origin[0], origin[1], origin[2] };
  std::atomic<bool> bad(false);
  vtkSMPTools::For(0, mosaic.NY, [&](long long jb, long long je) {
    for (long long j = jb; j < je; ++j)
    {
      for (long long i = 0; i < mosaic.NX; ++i)
      {
        const size_t k = mosaic.Index(i, j);
        const vtkIdType id = pointId[k];
        if (id < 0)
        {
          continue;
        }
        double lat, lon, wlat, wlon;
        minibay::geodesy::UTMToGeographic(
          mosaic.Datum, mosaic.Zone, true, mosaic.Easting(i), mosaic.Northing(j), lat, lon);
        minibay::geodesy::HorizontalToWGS84(mosaic.Datum, lat, lon, wlat, wlon);
        const float z = mosaic.Elevation[k];
        const bool isWater = z <= seaLevel;
        const double e = isWater ? seaLevel : z;
        const double lla[3] = { wlon, wlat, e };
        double xyz[3] = { 0, 0, 0 };
        if (!vtkMiniBayFrame::GeographicToScene(o, lla, xyz))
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
    return false;
  }
  mesh->SetPoints(points);
  mesh->GetPointData()->AddArray(elevation);
  mesh->GetPointData()->AddArray(water);
  mesh->GetPointData()->SetActiveScalars("Elevation");
  return true;
}

// Two triangles per grid cell with four valid posts, one where three are.
vtkSmartPointer<vtkCellArray> Triangulate(
  const minibay::DEMMosaic& mosaic, const std::vector<vtkIdType>& pointId)
{
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  for (long long j = 0; j + 1 < mosaic.NY; ++j)
  {
    for (long long i = 0; i + 1 < mosaic.NX; ++i)
    {
      const vtkIdType a = pointId[mosaic.Index(i, j)], b = pointId[mosaic.Index(i + 1, j)];
      const vtkIdType c = pointId[mosaic.Index(i + 1, j + 1)], d = pointId[mosaic.Index(i, j + 1)];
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
  return polys;
}

// vtkDecimatePro (topology not preserved) to about target triangles; the
// mesh itself when target is 0 or not below its triangle count.
vtkSmartPointer<vtkPolyData> Decimate(vtkPolyData* mesh, vtkIdType target)
{
  const vtkIdType ntri = mesh->GetNumberOfPolys();
  if (target <= 0 || target >= ntri)
  {
    return mesh;
  }
  vtkNew<vtkDecimatePro> decimate;
  decimate->SetInputData(mesh);
  decimate->SetTargetReduction(1.0 - static_cast<double>(target) / ntri);
  decimate->PreserveTopologyOff();
  decimate->SplittingOff();
  decimate->BoundaryVertexDeletionOff();
  decimate->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  decimate->Update();
  return decimate->GetOutput();
}

// Point normals, no splitting (the surface stays one piece).
vtkSmartPointer<vtkPolyData> WithNormals(vtkPolyData* surface)
{
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(surface);
  normals->SplittingOff();
  normals->ConsistencyOff();
  normals->ComputePointNormalsOn();
  normals->ComputeCellNormalsOff();
  normals->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  normals->Update();
  return normals->GetOutput();
}

// The TerrainColors array: water color where Water is set, else the land tint.
vtkSmartPointer<vtkUnsignedCharArray> ComputeTerrainColors(vtkPolyData* mesh)
{
  vtkDataArray* elevation = mesh->GetPointData()->GetArray("Elevation");
  vtkDataArray* water = mesh->GetPointData()->GetArray("Water");
  auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colors->SetName("TerrainColors");
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double rgb[3];
    if (water && water->GetTuple1(i) > 0)
    {
      std::copy(TerrainColorTable[0].RGB, TerrainColorTable[0].RGB + 3, rgb);
    }
    else
    {
      LandTint(elevation ? elevation->GetTuple1(i) : 0.0, rgb);
    }
    const unsigned char c[3] = { static_cast<unsigned char>(rgb[0] * 255.0 + 0.5),
      static_cast<unsigned char>(rgb[1] * 255.0 + 0.5),
      static_cast<unsigned char>(rgb[2] * 255.0 + 0.5) };
    colors->SetTypedTuple(i, c);
  }
  return colors;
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
    std::string message;
    if (!vtkMiniBayFrame::CheckValidOrigin(this->Origin, &message))
    {
      vtkErrorMacro(<< message);
      return 0;
    }
  }

  // 1. Parse (or reuse) every file.
  std::vector<const minibay::USGSDEM*> dems;
  if (!this->ReadFiles(dems))
  {
    return 0;
  }

  // 2. One post grid, seams and voids filled.
  minibay::DEMMosaic mosaic;
  std::string error;
  if (!minibay::BuildDEMMosaic(dems, mosaic, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  minibay::FillSeamGaps(mosaic);
  minibay::FillVoids(mosaic);
  this->SharedPosts = mosaic.SharedPosts;
  this->SharedPostMaxDifference = mosaic.SharedPostMaxDifference;
  this->SeamGapPosts = mosaic.SeamGapPosts;
  this->FilledVoidPosts = mosaic.FilledVoidPosts;

  // 3. The mesh: posts in the scene frame, triangles, decimation, normals.
  vtkNew<vtkPolyData> mesh;
  std::vector<vtkIdType> pointId;
  if (!ProjectPosts(mosaic, this->Origin, this->SeaLevel, mesh, pointId))
  {
    vtkErrorMacro("FileNames: a DEM post maps outside Web Mercator's latitude range.");
    return 0;
  }
  mesh->SetPolys(Triangulate(mosaic, pointId));
  vtkSmartPointer<vtkPolyData> surface = Decimate(mesh, this->TargetTriangleCount);
  output->ShallowCopy(WithNormals(surface));
  if (this->GenerateTerrainColors)
  {
    output->GetPointData()->AddArray(ComputeTerrainColors(output));
  }
  vtkMiniBayFrame::StampFieldData(output, this->Origin);
  return 1;
}

//------------------------------------------------------------------------------
bool vtkMiniBayTerrainSource::ReadFiles(std::vector<const minibay::USGSDEM*>& dems)
{
  for (const std::string& name : this->Internal->FileNames)
  {
    vtksys::SystemTools::Stat_t st;
    if (vtksys::SystemTools::Stat(name, &st) != 0)
    {
      vtkErrorMacro("FileNames: DEM file not found: " << name);
      return false;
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
        return false;
      }
      entry.MTime = mtime;
      it = this->Internal->Cache.insert_or_assign(name, std::move(entry)).first;
    }
    dems.push_back(&it->second.DEM);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkMiniBayTerrainSource::GetWaterColor(double rgb[3])
{
  std::copy(TerrainColorTable[0].RGB, TerrainColorTable[0].RGB + 3, rgb);
}

//------------------------------------------------------------------------------
int vtkMiniBayTerrainSource::GetNumberOfLandColors()
{
  return NumberOfLandColors;
}

//------------------------------------------------------------------------------
bool vtkMiniBayTerrainSource::GetLandColor(int i, double& elevation, double rgb[3])
{
  if (i < 0 || i >= NumberOfLandColors)
  {
    return false;
  }
  elevation = TerrainColorTable[i + 1].Elevation;
  std::copy(TerrainColorTable[i + 1].RGB, TerrainColorTable[i + 1].RGB + 3, rgb);
  return true;
}

//------------------------------------------------------------------------------
void vtkMiniBayTerrainSource::GetLandTint(double elevation, double rgb[3])
{
  LandTint(elevation, rgb);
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
  os << indent << "GenerateTerrainColors: " << this->GenerateTerrainColors << "\n";
}
