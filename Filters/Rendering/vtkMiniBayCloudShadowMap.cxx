// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayCloudShadowMap.h"

#include "vtkMiniBayCloudMapper.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkVolume.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkMiniBayCloudShadowMap);

namespace
{
/// Below this sun elevation (sin of 1°) there is no map.
constexpr double MinimumSunZ = 0.0174524;

/// Edge, in voxels, of the blocks whose emptiness lets the march skip them.
constexpr int BlockSize = 8;

/// True, with the translation, when every matrix of `now` is the same-index
/// matrix of `before` moved by one common translation (and nothing else).
bool CommonTranslation(const std::vector<std::array<double, 16>>& before,
  const std::vector<std::array<double, 16>>& now, double shift[3])
{
  if (before.empty() || before.size() != now.size())
  {
    return false;
  }
  for (int k = 0; k < 3; ++k)
  {
    shift[k] = now[0][4 * k + 3] - before[0][4 * k + 3];
  }
  for (size_t i = 0; i < now.size(); ++i)
  {
    for (int e = 0; e < 16; ++e)
    {
      const bool translation = (e % 4) == 3 && e < 12;
      const double expected = before[i][e] + (translation ? shift[e / 4] : 0.0);
      if (std::abs(now[i][e] - expected) > 1e-9 * (1.0 + std::abs(expected)))
      {
        return false;
      }
    }
  }
  return true;
}

/// One cloud grid as the march reads it.
struct Cloud
{
  const float* Density = nullptr; // x fastest, zero outside: the grid's own floats or Owned
  std::vector<float> Owned;         // a float copy of other array types
  vtkSmartPointer<vtkDataArray> Array; // keeps the grid's floats alive
  int Dims[3] = { 0, 0, 0 };
  double WorldToIndex[16];    // world point -> continuous index (0 .. dims-1)
  double Bounds[6];           // world box
  double Extinction = 0.0;    // per world unit at density 1
  double Voxel = 1.0;         // smallest voxel edge, world units
  // Blocks of BlockSize³ cells: 1 where a trilinear read inside may be > 0.
  std::vector<unsigned char> Occupied;
  int BlockDims[3] = { 0, 0, 0 };

  float At(int x, int y, int z) const
  {
    return this->Density[(static_cast<size_t>(z) * this->Dims[1] + static_cast<size_t>(y)) *
        this->Dims[0] +
      static_cast<size_t>(x)];
  }

  double Sample(const double i[3]) const
  {
    const double fx = std::floor(i[0]), fy = std::floor(i[1]), fz = std::floor(i[2]);
    const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy), z0 = static_cast<int>(fz);
    const double tx = i[0] - fx, ty = i[1] - fy, tz = i[2] - fz;
    if (x0 >= 0 && y0 >= 0 && z0 >= 0 && x0 + 1 < this->Dims[0] && y0 + 1 < this->Dims[1] &&
      z0 + 1 < this->Dims[2])
    {
      // Inside: the eight neighbours without bounds checks.
      const size_t sx = 1, sy = static_cast<size_t>(this->Dims[0]),
                   sz = sy * static_cast<size_t>(this->Dims[1]);
      const float* p = this->Density + static_cast<size_t>(z0) * sz +
        static_cast<size_t>(y0) * sy + static_cast<size_t>(x0);
      const double c00 = p[0] + tx * (p[sx] - p[0]);
      const double c10 = p[sy] + tx * (p[sy + sx] - p[sy]);
      const double c01 = p[sz] + tx * (p[sz + sx] - p[sz]);
      const double c11 = p[sz + sy] + tx * (p[sz + sy + sx] - p[sz + sy]);
      const double c0 = c00 + ty * (c10 - c00), c1 = c01 + ty * (c11 - c01);
      return c0 + tz * (c1 - c0);
    }
    double sum = 0.0;
    for (int c = 0; c < 8; ++c)
    {
      const int x = x0 + (c & 1), y = y0 + ((c >> 1) & 1), z = z0 + ((c >> 2) & 1);
      if (x < 0 || y < 0 || z < 0 || x >= this->Dims[0] || y >= this->Dims[1] || z >= this->Dims[2])
      {
        continue;
      }
      const double w = ((c & 1) ? tx : 1.0 - tx) * (((c >> 1) & 1) ? ty : 1.0 - ty) *
        (((c >> 2) & 1) ? tz : 1.0 - tz);
      sum += w * this->At(x, y, z);
    }
    return sum;
  }

  /// Mark the blocks whose cells (each cell reads its 8 corners) hold any density.
  void BuildOccupancy()
  {
    for (int k = 0; k < 3; ++k)
    {
      this->BlockDims[k] = std::max(1, (this->Dims[k] + BlockSize - 1) / BlockSize);
    }
    const vtkIdType blocks =
      static_cast<vtkIdType>(this->BlockDims[0]) * this->BlockDims[1] * this->BlockDims[2];
    this->Occupied.assign(static_cast<size_t>(blocks), 0);
    // Block b's cells span voxels [b·B, b·B + B] on each axis (a cell reads v and v + 1).
    vtkSMPTools::For(0, blocks, [this](vtkIdType first, vtkIdType last) {
      for (vtkIdType id = first; id < last; ++id)
      {
        const int bx = static_cast<int>(id % this->BlockDims[0]);
        const int by = static_cast<int>((id / this->BlockDims[0]) % this->BlockDims[1]);
        const int bz = static_cast<int>(id / (static_cast<vtkIdType>(this->BlockDims[0]) *
                                               this->BlockDims[1]));
        bool any = false;
        for (int z = bz * BlockSize; !any && z <= std::min(bz * BlockSize + BlockSize, this->Dims[2] - 1); ++z)
        {
          for (int y = by * BlockSize; !any && y <= std::min(by * BlockSize + BlockSize, this->Dims[1] - 1); ++y)
          {
            for (int x = bx * BlockSize; x <= std::min(bx * BlockSize + BlockSize, this->Dims[0] - 1); ++x)
            {
              if (this->At(x, y, z) != 0.0f)
              {
                any = true;
                break;
              }
            }
          }
        }
        this->Occupied[static_cast<size_t>(id)] = any ? 1 : 0;
      }
    });
  }

  /// Optical depth from p toward the sun d (unit), steps of stepFraction voxels.
  double OpticalDepth(const double p[3], const double d[3], double stepFraction) const
  {
    // The ray's parameter range inside the world box (slabs).
    double t0 = 0.0, t1 = VTK_DOUBLE_MAX;
    for (int k = 0; k < 3; ++k)
    {
      if (std::abs(d[k]) < 1e-12)
      {
        if (p[k] < this->Bounds[2 * k] || p[k] > this->Bounds[2 * k + 1])
        {
          return 0.0;
        }
        continue;
      }
      double a = (this->Bounds[2 * k] - p[k]) / d[k];
      double b = (this->Bounds[2 * k + 1] - p[k]) / d[k];
      if (a > b)
      {
        std::swap(a, b);
      }
      t0 = std::max(t0, a);
      t1 = std::min(t1, b);
    }
    if (!(t1 > t0))
    {
      return 0.0;
    }
    const double ds = stepFraction * this->Voxel;
    const int n = std::max(1, static_cast<int>(std::ceil((t1 - t0) / ds)));
    const double step = (t1 - t0) / n;
    // The index is affine in the step number s: start and increment.
    const double first = t0 + 0.5 * step;
    const double w0[4] = { p[0] + first * d[0], p[1] + first * d[1], p[2] + first * d[2], 1.0 };
    double i0[4];
    vtkMatrix4x4::MultiplyPoint(this->WorldToIndex, w0, i0);
    double di[3];
    for (int k = 0; k < 3; ++k)
    {
      di[k] = step *
        (this->WorldToIndex[4 * k] * d[0] + this->WorldToIndex[4 * k + 1] * d[1] +
          this->WorldToIndex[4 * k + 2] * d[2]);
    }
    double tau = 0.0;
    int s = 0;
    while (s < n)
    {
      const double i[3] = { i0[0] + s * di[0], i0[1] + s * di[1], i0[2] + s * di[2] };
      int b[3];
      bool inside = true;
      for (int k = 0; k < 3; ++k)
      {
        b[k] = static_cast<int>(std::floor(i[k])) / BlockSize;
        inside = inside && i[k] >= 0.0 && b[k] < this->BlockDims[k];
      }
      if (inside &&
        !this->Occupied[(static_cast<size_t>(b[2]) * this->BlockDims[1] + b[1]) *
            this->BlockDims[0] +
          b[0]])
      {
        // Every sample in an empty block is zero: go to the first one past it.
        double exit = VTK_DOUBLE_MAX;
        for (int k = 0; k < 3; ++k)
        {
          if (di[k] > 1e-12)
          {
            exit = std::min(exit, ((b[k] + 1) * BlockSize - i0[k]) / di[k]);
          }
          else if (di[k] < -1e-12)
          {
            exit = std::min(exit, (b[k] * BlockSize - i0[k]) / di[k]);
          }
        }
        s = std::max(s + 1, static_cast<int>(std::ceil(exit)));
        continue;
      }
      tau += this->Sample(i);
      ++s;
    }
    return tau * step * this->Extinction;
  }
};
}

namespace
{
/// What the map depends on, gathered from the volumes (cheap).
struct ShadowInputs
{
  std::vector<vtkMTimeType> Stamps;      // volumes, mappers, grids, resolution
  std::vector<vtkMTimeType> ShapeStamps; // the same without the volumes' own times
  std::vector<std::array<double, 16>> Matrices;
  std::vector<std::pair<vtkVolume*, vtkMiniBayCloudMapper::MarchParameters>> Clouds;
  double Sun[3] = { 0, 0, 1 };
  bool HaveSun = false;
};

/// The visible cloud volumes that can be marched, their stamps and the sun.
ShadowInputs GatherInputs(
  const std::vector<vtkWeakPointer<vtkVolume>>& volumes, vtkRenderer* ren, int resolution)
{
  ShadowInputs in;
  for (const auto& weak : volumes)
  {
    vtkVolume* vol = weak;
    auto* mapper = vol ? vtkMiniBayCloudMapper::SafeDownCast(vol->GetMapper()) : nullptr;
    if (!mapper || !vol->GetVisibility())
    {
      continue;
    }
    vtkMiniBayCloudMapper::MarchParameters p;
    if (!mapper->ComputeMarchParameters(ren, vol, p))
    {
      continue;
    }
    auto* image = vtkImageData::SafeDownCast(mapper->GetInputDataObject(0, 0));
    if (!image)
    {
      continue;
    }
    in.Stamps.push_back(vol->GetMTime());
    in.Stamps.push_back(mapper->GetMTime());
    in.Stamps.push_back(image->GetMTime());
    in.ShapeStamps.push_back(mapper->GetMTime());
    in.ShapeStamps.push_back(image->GetMTime());
    std::array<double, 16> m;
    std::copy(&vol->GetMatrix()->Element[0][0], &vol->GetMatrix()->Element[0][0] + 16, m.begin());
    in.Matrices.push_back(m);
    std::copy(p.SunDir, p.SunDir + 3, in.Sun);
    in.HaveSun = true;
    in.Clouds.emplace_back(vol, p);
  }
  in.Stamps.push_back(static_cast<vtkMTimeType>(resolution));
  in.ShapeStamps.push_back(static_cast<vtkMTimeType>(resolution));
  return in;
}

/// The grid's densities as floats: its own array, or a copy of another type.
void ReadDensity(Cloud& c, vtkDataArray* array)
{
  const vtkIdType n = array->GetNumberOfTuples();
  c.Array = array;
  if (auto* floats = vtkFloatArray::SafeDownCast(array))
  {
    c.Density = floats->GetPointer(0);
    return;
  }
  c.Owned.resize(static_cast<size_t>(n));
  vtkSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType i = b; i < e; ++i)
    {
      c.Owned[static_cast<size_t>(i)] = static_cast<float>(array->GetComponent(i, 0));
    }
  });
  c.Density = c.Owned.data();
}

/// World -> index and the smallest voxel edge; false for a grid without extent.
bool PlaceGrid(Cloud& c, const vtkMiniBayCloudMapper::MarchParameters& p)
{
  // index = dims * LocalToTex * (world - center) - 0.5
  double shift[16];
  vtkMatrix4x4::Identity(shift);
  for (int k = 0; k < 3; ++k)
  {
    shift[k * 4 + 3] = -p.Center[k];
  }
  double scale[16];
  vtkMatrix4x4::Identity(scale);
  for (int k = 0; k < 3; ++k)
  {
    scale[k * 4 + k] = c.Dims[k];
    scale[k * 4 + 3] = -0.5;
  }
  double tmp[16];
  vtkMatrix4x4::Multiply4x4(p.LocalToTex, shift, tmp);
  vtkMatrix4x4::Multiply4x4(scale, tmp, c.WorldToIndex);
  double indexToWorld[16];
  vtkMatrix4x4::Invert(c.WorldToIndex, indexToWorld);
  c.Voxel = VTK_DOUBLE_MAX;
  for (int k = 0; k < 3; ++k)
  {
    const double len = std::sqrt(indexToWorld[k] * indexToWorld[k] +
      indexToWorld[4 + k] * indexToWorld[4 + k] + indexToWorld[8 + k] * indexToWorld[8 + k]);
    if (c.Dims[k] > 1 && len > 0.0)
    {
      c.Voxel = std::min(c.Voxel, len);
    }
  }
  return c.Voxel < VTK_DOUBLE_MAX;
}

/// One grid: its density, world -> index, world box, extinction, voxel size.
/// False when its mapper has no single-component density or the grid no extent.
bool LoadCloud(vtkVolume* vol, const vtkMiniBayCloudMapper::MarchParameters& p, Cloud& c)
{
  auto* mapper = vtkMiniBayCloudMapper::SafeDownCast(vol->GetMapper());
  auto* image = vtkImageData::SafeDownCast(mapper->GetInputDataObject(0, 0));
  vtkDataArray* array = image->GetPointData()->GetArray(mapper->GetDensityArrayName());
  if (!array || array->GetNumberOfComponents() != 1)
  {
    return false;
  }
  image->GetDimensions(c.Dims);
  ReadDensity(c, array);
  c.BuildOccupancy();
  if (!PlaceGrid(c, p))
  {
    return false;
  }
  vol->GetBounds(c.Bounds);
  c.Extinction = p.Extinction;
  return true;
}
}

struct vtkMiniBayCloudShadowMap::Internals
{
  std::vector<vtkWeakPointer<vtkVolume>> Volumes;
  std::vector<vtkMTimeType> Stamps; // what the map was built from
  std::vector<vtkMTimeType> ShapeStamps;      // the same without the volumes' own times
  std::vector<std::array<double, 16>> Matrices; // the volumes' matrices when built (or moved)
  double StampSun[3] = { 0, 0, 0 };
  int StampResolution = 0;

  std::vector<Cloud> Clouds;
  std::vector<float> Map; // transmittance, row-major (y rows of x)
  int Width = 0, Height = 0;
  double Z0 = 0.0;
  double Footprint[4] = { 0, 1, 0, 1 }; // x0, x1, y0, y1
  double Sun[3] = { 0, 0, 1 };
  bool Valid = false;

  vtkSmartPointer<vtkTextureObject> Texture;
  int UploadedBuild = -1;

  double Transmittance(const double p[3], double stepFraction) const
  {
    double tau = 0.0;
    for (const Cloud& c : this->Clouds)
    {
      tau += c.OpticalDepth(p, this->Sun, stepFraction);
    }
    return std::exp(-tau);
  }

  /// Whether the sun is the one the map was built for (true without a sun).
  bool SameSun(const ShadowInputs& now) const
  {
    return !now.HaveSun ||
      (now.Sun[0] == this->StampSun[0] && now.Sun[1] == this->StampSun[1] &&
        now.Sun[2] == this->StampSun[2]);
  }

  /// Every cloud moved by the same translation (a drifting grid): the map
  /// moves with it, no rebuild. A point p reads the old map at p - shift.
  void MoveBy(const double shift[3])
  {
    this->Footprint[0] += shift[0];
    this->Footprint[1] += shift[0];
    this->Footprint[2] += shift[1];
    this->Footprint[3] += shift[1];
    this->Z0 += shift[2];
    for (Cloud& c : this->Clouds)
    {
      for (int r = 0; r < 3; ++r)
      {
        double* row = c.WorldToIndex + 4 * r;
        row[3] -= row[0] * shift[0] + row[1] * shift[1] + row[2] * shift[2];
        c.Bounds[2 * r] += shift[r];
        c.Bounds[2 * r + 1] += shift[r];
      }
    }
  }

  /// The footprint: every box corner projected along the sun onto z = zLow,
  /// with one voxel of margin so that the border texels see clear sky.
  void ComputeFootprint(double zLow)
  {
    this->Z0 = zLow;
    const double* sun = this->Sun;
    double lo[2] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX }, hi[2] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
    double finest = VTK_DOUBLE_MAX;
    for (const Cloud& c : this->Clouds)
    {
      finest = std::min(finest, c.Voxel);
      for (int corner = 0; corner < 8; ++corner)
      {
        const double x = c.Bounds[(corner & 1) ? 1 : 0];
        const double y = c.Bounds[(corner & 2) ? 3 : 2];
        const double z = c.Bounds[(corner & 4) ? 5 : 4];
        const double px = x - sun[0] / sun[2] * (z - zLow);
        const double py = y - sun[1] / sun[2] * (z - zLow);
        lo[0] = std::min(lo[0], px);
        hi[0] = std::max(hi[0], px);
        lo[1] = std::min(lo[1], py);
        hi[1] = std::max(hi[1], py);
      }
    }
    for (int k = 0; k < 2; ++k)
    {
      lo[k] -= finest;
      hi[k] += finest;
    }
    this->Footprint[0] = lo[0];
    this->Footprint[1] = hi[0];
    this->Footprint[2] = lo[1];
    this->Footprint[3] = hi[1];
  }

  /// The map's size (`resolution` texels along the footprint's longer side)
  /// and its texels, each marched from the plane toward the sun.
  void MarchMap(int resolution)
  {
    const double lo[2] = { this->Footprint[0], this->Footprint[2] };
    const double sx = this->Footprint[1] - lo[0], sy = this->Footprint[3] - lo[1];
    if (sx >= sy)
    {
      this->Width = resolution;
      this->Height = std::max(2, static_cast<int>(std::ceil(resolution * sy / sx)));
    }
    else
    {
      this->Height = resolution;
      this->Width = std::max(2, static_cast<int>(std::ceil(resolution * sx / sy)));
    }
    this->Map.assign(static_cast<size_t>(this->Width) * this->Height, 1.0f);
    const int width = this->Width, height = this->Height;
    const double zLow = this->Z0;
    vtkSMPTools::For(0, height, [&](int r0, int r1) {
      for (int r = r0; r < r1; ++r)
      {
        const double y = lo[1] + (r + 0.5) * sy / height;
        for (int col = 0; col < width; ++col)
        {
          const double p[3] = { lo[0] + (col + 0.5) * sx / width, y, zLow };
          this->Map[static_cast<size_t>(r) * width + col] =
            static_cast<float>(this->Transmittance(p, 0.5));
        }
      }
    });
  }
};

//------------------------------------------------------------------------------
vtkMiniBayCloudShadowMap::vtkMiniBayCloudShadowMap()
  : Internal(new Internals)
{
}

//------------------------------------------------------------------------------
vtkMiniBayCloudShadowMap::~vtkMiniBayCloudShadowMap() = default;

//------------------------------------------------------------------------------
void vtkMiniBayCloudShadowMap::AddVolume(vtkVolume* volume)
{
  if (volume && std::find(this->Internal->Volumes.begin(), this->Internal->Volumes.end(),
                  volume) == this->Internal->Volumes.end())
  {
    this->Internal->Volumes.emplace_back(volume);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkMiniBayCloudShadowMap::RemoveVolume(vtkVolume* volume)
{
  auto& v = this->Internal->Volumes;
  const auto end = std::remove_if(v.begin(), v.end(),
    [volume](const vtkWeakPointer<vtkVolume>& w) { return w == volume || !w; });
  if (end != v.end())
  {
    v.erase(end, v.end());
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkMiniBayCloudShadowMap::RemoveAllVolumes()
{
  if (!this->Internal->Volumes.empty())
  {
    this->Internal->Volumes.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkMiniBayCloudShadowMap::GetNumberOfVolumes() const
{
  return static_cast<int>(this->Internal->Volumes.size());
}

//------------------------------------------------------------------------------
bool vtkMiniBayCloudShadowMap::Update(vtkRenderer* ren)
{
  Internals& in = *this->Internal;
  // What the map depends on, gathered first (cheap), compared with the last build.
  ShadowInputs now = GatherInputs(in.Volumes, ren, this->Resolution);
  const bool sameSun = in.SameSun(now);
  if (now.Stamps == in.Stamps && sameSun && this->BuildCount > 0)
  {
    return in.Valid;
  }
  double shift[3];
  if (this->BuildCount > 0 && in.Valid && sameSun && now.ShapeStamps == in.ShapeStamps &&
    CommonTranslation(in.Matrices, now.Matrices, shift))
  {
    in.MoveBy(shift);
    in.Stamps = now.Stamps;
    in.Matrices = now.Matrices;
    ++this->MoveCount;
    return true;
  }
  in.Stamps = now.Stamps;
  in.ShapeStamps = now.ShapeStamps;
  in.Matrices = now.Matrices;
  std::copy(now.Sun, now.Sun + 3, in.StampSun);

  const auto start = std::chrono::steady_clock::now();
  in.Clouds.clear();
  in.Valid = false;
  in.Width = in.Height = 0;
  in.Map.clear();
  std::copy(now.Sun, now.Sun + 3, in.Sun);
  if (now.Clouds.empty() || !(now.Sun[2] > MinimumSunZ))
  {
    ++this->BuildCount;
    this->LastBuildSeconds = 0.0;
    return false;
  }
  double zLow = VTK_DOUBLE_MAX;
  for (const auto& [vol, p] : now.Clouds)
  {
    Cloud c;
    if (LoadCloud(vol, p, c))
    {
      zLow = std::min(zLow, c.Bounds[4]);
      in.Clouds.push_back(std::move(c));
    }
  }
  if (in.Clouds.empty())
  {
    ++this->BuildCount;
    return false;
  }
  in.ComputeFootprint(zLow);
  in.MarchMap(this->Resolution);
  in.Valid = true;
  ++this->BuildCount;
  this->LastBuildSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return true;
}

//------------------------------------------------------------------------------
double vtkMiniBayCloudShadowMap::GetTransmittance(double x, double y, double z) const
{
  const Internals& in = *this->Internal;
  if (!in.Valid)
  {
    return 1.0;
  }
  const double px = x - in.Sun[0] / in.Sun[2] * (z - in.Z0);
  const double py = y - in.Sun[1] / in.Sun[2] * (z - in.Z0);
  const double u = (px - in.Footprint[0]) / (in.Footprint[1] - in.Footprint[0]);
  const double v = (py - in.Footprint[2]) / (in.Footprint[3] - in.Footprint[2]);
  if (!(u >= 0.0 && u <= 1.0 && v >= 0.0 && v <= 1.0))
  {
    return 1.0;
  }
  // GL_LINEAR with clamp-to-edge: texel centers at (i + 0.5) / size.
  const double fx = std::min(std::max(u * in.Width - 0.5, 0.0), in.Width - 1.0);
  const double fy = std::min(std::max(v * in.Height - 0.5, 0.0), in.Height - 1.0);
  const int x0 = std::min(static_cast<int>(fx), in.Width - 2);
  const int y0 = std::min(static_cast<int>(fy), in.Height - 2);
  const double tx = fx - x0, ty = fy - y0;
  const auto at = [&in](int c, int r) {
    return static_cast<double>(in.Map[static_cast<size_t>(r) * in.Width + c]);
  };
  return (1 - ty) * ((1 - tx) * at(x0, y0) + tx * at(x0 + 1, y0)) +
    ty * ((1 - tx) * at(x0, y0 + 1) + tx * at(x0 + 1, y0 + 1));
}

//------------------------------------------------------------------------------
double vtkMiniBayCloudShadowMap::ComputeTransmittance(
  double x, double y, double z, double stepFraction) const
{
  const double p[3] = { x, y, z };
  return this->Internal->Transmittance(p, std::max(stepFraction, 1e-3));
}

//------------------------------------------------------------------------------
int vtkMiniBayCloudShadowMap::GetWidth() const
{
  return this->Internal->Width;
}

//------------------------------------------------------------------------------
int vtkMiniBayCloudShadowMap::GetHeight() const
{
  return this->Internal->Height;
}

//------------------------------------------------------------------------------
double vtkMiniBayCloudShadowMap::GetPlaneHeight() const
{
  return this->Internal->Z0;
}

//------------------------------------------------------------------------------
void vtkMiniBayCloudShadowMap::GetFootprint(double f[4]) const
{
  std::copy(this->Internal->Footprint, this->Internal->Footprint + 4, f);
}

//------------------------------------------------------------------------------
void vtkMiniBayCloudShadowMap::GetSunDirection(double d[3]) const
{
  std::copy(this->Internal->Sun, this->Internal->Sun + 3, d);
}

//------------------------------------------------------------------------------
bool vtkMiniBayCloudShadowMap::HasMap() const
{
  return this->Internal->Valid;
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkMiniBayCloudShadowMap::GetTexture(vtkOpenGLRenderWindow* window)
{
  Internals& in = *this->Internal;
  if (!in.Valid || !window)
  {
    return nullptr;
  }
  if (in.Texture && in.Texture->GetContext() != window)
  {
    in.Texture->ReleaseGraphicsResources(in.Texture->GetContext());
    in.Texture = nullptr;
  }
  if (!in.Texture)
  {
    in.Texture = vtkSmartPointer<vtkTextureObject>::New();
    in.Texture->SetContext(window);
    in.UploadedBuild = -1;
  }
  if (in.UploadedBuild != this->BuildCount)
  {
    in.Texture->SetWrapS(vtkTextureObject::ClampToEdge);
    in.Texture->SetWrapT(vtkTextureObject::ClampToEdge);
    in.Texture->SetMinificationFilter(vtkTextureObject::Linear);
    in.Texture->SetMagnificationFilter(vtkTextureObject::Linear);
    if (!in.Texture->Create2DFromRaw(static_cast<unsigned int>(in.Width),
          static_cast<unsigned int>(in.Height), 1, VTK_FLOAT, in.Map.data()))
    {
      vtkErrorMacro("Cannot create the cloud shadow texture (" << in.Width << " x " << in.Height
                                                               << ").");
      return nullptr;
    }
    in.UploadedBuild = this->BuildCount;
  }
  return in.Texture;
}

//------------------------------------------------------------------------------
void vtkMiniBayCloudShadowMap::GetViewToTexture(
  vtkRenderer* ren, float rowU[4], float rowV[4]) const
{
  const Internals& in = *this->Internal;
  // World -> (u, v): project along the sun onto z0, then scale into the footprint.
  const double kx = in.Sun[0] / in.Sun[2], ky = in.Sun[1] / in.Sun[2];
  const double sx = in.Footprint[1] - in.Footprint[0], sy = in.Footprint[3] - in.Footprint[2];
  const double u[4] = { 1.0 / sx, 0.0, -kx / sx, (kx * in.Z0 - in.Footprint[0]) / sx };
  const double v[4] = { 0.0, 1.0 / sy, -ky / sy, (ky * in.Z0 - in.Footprint[2]) / sy };
  // View -> world.
  double viewToWorld[16];
  vtkMatrix4x4::Invert(*ren->GetActiveCamera()->GetModelViewTransformMatrix()->Element, viewToWorld);
  for (int c = 0; c < 4; ++c)
  {
    double su = 0.0, sv = 0.0;
    for (int r = 0; r < 4; ++r)
    {
      su += u[r] * viewToWorld[r * 4 + c];
      sv += v[r] * viewToWorld[r * 4 + c];
    }
    rowU[c] = static_cast<float>(su);
    rowV[c] = static_cast<float>(sv);
  }
}

//------------------------------------------------------------------------------
void vtkMiniBayCloudShadowMap::ReleaseGraphicsResources(vtkWindow* window)
{
  Internals& in = *this->Internal;
  if (in.Texture && (!window || in.Texture->GetContext() == window))
  {
    in.Texture->ReleaseGraphicsResources(window);
    in.Texture = nullptr;
  }
}

//------------------------------------------------------------------------------
void vtkMiniBayCloudShadowMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Resolution: " << this->Resolution << "\n";
  os << indent << "Volumes: " << this->GetNumberOfVolumes() << "\n";
  os << indent << "Map: " << this->Internal->Width << " x " << this->Internal->Height << "\n";
  os << indent << "BuildCount: " << this->BuildCount << "\n";
  os << indent << "LastBuildSeconds: " << this->LastBuildSeconds << "\n";
}
