// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayCloudMarch.h"

#include "MiniBayBlueNoise.h"
#include "MiniBayCloudMapperParameters.h"

#include "vtkMatrix4x4.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>

namespace minibay
{
namespace
{
void Translation(double tx, double ty, double tz, double m[16])
{
  vtkMatrix4x4::Identity(m);
  m[3] = tx;
  m[7] = ty;
  m[11] = tz;
}

bool Valid(const int* e)
{
  return e[0] <= e[1] && e[2] <= e[3] && e[4] <= e[5];
}

bool Inside(const int* inner, const int* outer)
{
  return inner[0] >= outer[0] && inner[1] <= outer[1] && inner[2] >= outer[2] &&
    inner[3] <= outer[3] && inner[4] >= outer[4] && inner[5] <= outer[5];
}

std::string ExtentText(const int* e)
{
  std::ostringstream s;
  s << "(" << e[0] << ".." << e[1] << ", " << e[2] << ".." << e[3] << ", " << e[4] << ".." << e[5]
    << ")";
  return s.str();
}

// The world position of the 8 corners of an index extent.
std::array<std::array<double, 3>, 8> Corners(const double indexToWorld[16], const int* e)
{
  std::array<std::array<double, 3>, 8> out;
  for (int c = 0; c < 8; ++c)
  {
    const double ijk[4] = { static_cast<double>((c & 1) ? e[1] : e[0]),
      static_cast<double>((c & 2) ? e[3] : e[2]), static_cast<double>((c & 4) ? e[5] : e[4]),
      1.0 };
    double w[4];
    vtkMatrix4x4::MultiplyPoint(indexToWorld, ijk, w);
    for (int k = 0; k < 3; ++k)
    {
      out[c][k] = w[k] / w[3];
    }
  }
  return out;
}

/// The step and the step count: false with a one-line error when out of range.
bool CheckSteps(const CloudMarchSettings& s, std::string& error)
{
  if (!(s.StepFraction > 0.0) || !std::isfinite(s.StepFraction))
  {
    std::ostringstream e;
    e << "StepFraction must be > 0 (got " << s.StepFraction << ").";
    error = e.str();
    return false;
  }
  const Parameter& maxSteps = CloudMapperParameters::MaximumNumberOfSteps;
  if (!maxSteps.Accepts(s.MaximumNumberOfSteps))
  {
    error = "MaximumNumberOfSteps must be in [" + std::to_string(maxSteps.IntMin()) + ", " +
      std::to_string(maxSteps.IntMax()) + "] (got " + std::to_string(s.MaximumNumberOfSteps) +
      ").";
    return false;
  }
  return true;
}

/// The whole grid and the drawn piece (both default to the input's extent `ext`).
bool ResolveExtents(const CloudMarchSettings& s, const int* ext, int whole[6], int piece[6],
  std::string& error)
{
  std::copy(ext, ext + 6, whole);
  std::copy(ext, ext + 6, piece);
  if (Valid(s.WholeExtent))
  {
    if (!Inside(ext, s.WholeExtent))
    {
      error = "WholeExtent " + ExtentText(s.WholeExtent) + " does not contain the input's extent.";
      return false;
    }
    std::copy(s.WholeExtent, s.WholeExtent + 6, whole);
  }
  if (Valid(s.PieceExtent))
  {
    if (!Inside(s.PieceExtent, ext))
    {
      error = "PieceExtent " + ExtentText(s.PieceExtent) + " is not inside the input's extent.";
      return false;
    }
    std::copy(s.PieceExtent, s.PieceExtent + 6, piece);
  }
  return true;
}

/// Step 1, the bounding sphere of the whole grid's world corners: Center,
/// Radius and the corners' height range about the center (ZLo, ZHi).
bool BoundingSphere(const std::array<std::array<double, 3>, 8>& wholeCorners,
  CloudMarchParameters& p, std::string& error)
{
  double center[3] = { 0, 0, 0 };
  for (const auto& c : wholeCorners)
  {
    for (int k = 0; k < 3; ++k)
    {
      center[k] += c[k] / 8.0;
    }
  }
  double radius = 0.0;
  p.ZLo = std::numeric_limits<double>::max();
  p.ZHi = -std::numeric_limits<double>::max();
  for (const auto& c : wholeCorners)
  {
    radius = std::max(radius,
      std::sqrt((c[0] - center[0]) * (c[0] - center[0]) + (c[1] - center[1]) * (c[1] - center[1]) +
        (c[2] - center[2]) * (c[2] - center[2])));
    p.ZLo = std::min(p.ZLo, c[2] - center[2]);
    p.ZHi = std::max(p.ZHi, c[2] - center[2]);
  }
  if (!(radius > 0.0) || !std::isfinite(radius))
  {
    error = "Input grid has zero size in world coordinates (check spacing and volume scale).";
    return false;
  }
  std::copy(center, center + 3, p.Center);
  p.Radius = radius;
  return true;
}

/// Step 2, the camera: NDC -> local is translate(-center) * inverse(world -> NDC).
void CameraRays(const CloudMarchScene& scene, CloudMarchParameters& p)
{
  p.Viewport[0] = scene.Viewport[0];
  p.Viewport[1] = scene.Viewport[1];
  p.Viewport[2] = std::max(scene.Viewport[2], 1);
  p.Viewport[3] = std::max(scene.Viewport[3], 1);
  double ndcToWorld[16];
  vtkMatrix4x4::Invert(scene.WorldToNdc, ndcToWorld);
  double shift[16];
  Translation(-p.Center[0], -p.Center[1], -p.Center[2], shift);
  vtkMatrix4x4::Multiply4x4(shift, ndcToWorld, p.InvViewProj);
}

/// Step 3, the texture: local -> texture is scale to texel centers *
/// physical-to-index * inverse(model) * translate(+center); the whole grid's
/// box, the piece's and the trilinear support in texture coordinates.
void TextureMapping(const CloudMarchScene& scene, const int whole[6], const int piece[6],
  CloudMarchParameters& p)
{
  const int* ext = scene.Extent;
  int dims[3];
  for (int k = 0; k < 3; ++k)
  {
    dims[k] = ext[2 * k + 1] - ext[2 * k] + 1;
  }
  double worldToModel[16];
  vtkMatrix4x4::Invert(scene.ModelToWorld, worldToModel);
  double indexToTex[16];
  vtkMatrix4x4::Identity(indexToTex);
  for (int k = 0; k < 3; ++k)
  {
    // index i (extent-relative i - ext[2k]) maps to texel center (i + 0.5) / dim
    indexToTex[k * 4 + k] = 1.0 / dims[k];
    indexToTex[k * 4 + 3] = (0.5 - ext[2 * k]) / dims[k];
    // The whole grid's box and the piece, in this input's texture coordinates.
    // The piece's faces on the whole grid's boundary reach out to the
    // trilinear support (one voxel further); inner faces are shared planes,
    // so every sample belongs to exactly one piece.
    p.TexLo[k] = (whole[2 * k] - ext[2 * k] + 0.5) / dims[k];
    p.TexHi[k] = (whole[2 * k + 1] - ext[2 * k] + 0.5) / dims[k];
    const double lo = piece[2 * k] - (piece[2 * k] == whole[2 * k] ? 1.0 : 0.0);
    const double hi = piece[2 * k + 1] + (piece[2 * k + 1] == whole[2 * k + 1] ? 1.0 : 0.0);
    p.PieceLo[k] = (lo - ext[2 * k] + 0.5) / dims[k];
    p.PieceHi[k] = (hi - ext[2 * k] + 0.5) / dims[k];
    // Texels floor(u dim - 0.5) and the next are both outside [0, dim - 1]
    // for u < -0.5 / dim and u >= 1 + 0.5 / dim.
    p.GridDims[k] = dims[k];
    p.TexSupportLo[k] = -0.5 / dims[k];
    p.TexSupportHi[k] = 1.0 + 0.5 / dims[k];
  }
  double unshift[16];
  Translation(p.Center[0], p.Center[1], p.Center[2], unshift);
  double tmp[16], tmp2[16];
  vtkMatrix4x4::Multiply4x4(worldToModel, unshift, tmp);
  vtkMatrix4x4::Multiply4x4(scene.PhysicalToIndex, tmp, tmp2);
  vtkMatrix4x4::Multiply4x4(indexToTex, tmp2, p.LocalToTex);
  CloudOccupancyDims(dims, p.OccupancyDims);
  p.BlockSize = CloudBlockSize;
}

/// Step 4, the march and the lighting, lengths from units of L (the
/// reference length, else the radius) to world units.
void MarchAndLighting(const CloudMarchSettings& s, const CloudMarchScene& scene,
  const double indexToWorld[16], CloudMarchParameters& p)
{
  const double length = s.ReferenceLength > 0.0 ? s.ReferenceLength : p.Radius;
  p.UseBox = s.BoundsShape == 1 ? 1 : 0;
  p.StepSize = s.StepFraction * length;
  p.MaxSteps = s.MaximumNumberOfSteps;
  p.AlphaThreshold = s.OpacityThreshold;
  if (s.UseOpacityPerVoxel)
  {
    // The voxel: the shortest lattice step in world units.
    double voxel = std::numeric_limits<double>::max();
    for (int k = 0; k < 3; ++k)
    {
      const double c0 = indexToWorld[k], c1 = indexToWorld[4 + k], c2 = indexToWorld[8 + k];
      voxel = std::min(voxel, std::sqrt(c0 * c0 + c1 * c1 + c2 * c2));
    }
    p.Extinction = CloudExtinctionFromOpacity(s.OpacityPerVoxel, voxel);
  }
  else
  {
    p.Extinction = s.Extinction / length;
  }
  p.LightingMode = s.LightingMode;
  p.LightOffset = s.LightOffset * length;
  p.ShadowDensityRange = s.ShadowDensityRange;
  p.LightSteps = s.LightSteps;
  p.LightMarchLength = s.LightMarchLength * length;
  p.ForwardG = s.ForwardG;
  p.BackwardG = s.BackwardG;
  p.ForwardWeight = s.ForwardWeight;
  p.ScatterOctaves = s.ScatterOctaves;
  p.ClampToAlpha = s.ClampColorToOpacity ? 1 : 0;
  for (int k = 0; k < 3; ++k)
  {
    p.CloudColor[k] = s.CloudColor[k];
    p.AmbientRadiance[k] = s.SkyColor[k] * s.Ambient;
    p.SunDir[k] = scene.SunDir[k];
    p.SunRadiance[k] = scene.SunRadiance[k];
  }
}

/// Step 5, the dither: blue noise shifted by the golden-ratio sequence.
void Dither(const CloudMarchSettings& s, CloudMarchParameters& p)
{
  p.UseDither = s.Dithering ? 1 : 0;
  p.NoiseSize = BlueNoiseSize;
  p.DitherOffset = CloudDitherOffset(s.DitherFrame);
  p.FragOrigin[0] = p.Viewport[0];
  p.FragOrigin[1] = p.Viewport[1];
  p.PixelScale = 1.0;
}

/// Step 6, the screen rectangle covering the piece's box (whole viewport if
/// a corner is behind the eye, e.g. with the camera inside the cloud).
void ScreenRectangle(const CloudMarchScene& scene,
  const std::array<std::array<double, 3>, 8>& corners, CloudMarchParameters& p)
{
  double lo[2] = { 1.0, 1.0 }, hi[2] = { -1.0, -1.0 };
  bool full = false;
  for (const auto& c : corners)
  {
    const double w[4] = { c[0], c[1], c[2], 1.0 };
    double clip[4];
    vtkMatrix4x4::MultiplyPoint(scene.WorldToNdc, w, clip);
    if (!(clip[3] > 1e-9 * std::abs(clip[2])) || clip[2] < -clip[3])
    {
      full = true;
      break;
    }
    for (int k = 0; k < 2; ++k)
    {
      lo[k] = std::min(lo[k], clip[k] / clip[3]);
      hi[k] = std::max(hi[k], clip[k] / clip[3]);
    }
  }
  if (full)
  {
    lo[0] = lo[1] = -1.0;
    hi[0] = hi[1] = 1.0;
  }
  else
  {
    // One pixel of margin, clamped to the viewport.
    for (int k = 0; k < 2; ++k)
    {
      const double pixel = 2.0 / p.Viewport[2 + k];
      lo[k] = std::max(-1.0, lo[k] - pixel);
      hi[k] = std::min(1.0, hi[k] + pixel);
    }
  }
  p.QuadRect[0] = lo[0];
  p.QuadRect[1] = lo[1];
  p.QuadRect[2] = hi[0];
  p.QuadRect[3] = hi[1];
}
}

//------------------------------------------------------------------------------
double CloudExtinctionFromOpacity(double opacity, double voxelSize)
{
  // One voxel at density 1 lets 1 - opacity through: exp(-sigma voxel) = 1 - opacity.
  const double o = std::min(std::max(opacity, 0.0), 0.999999);
  return -std::log(1.0 - o) / voxelSize;
}

//------------------------------------------------------------------------------
double CloudDitherOffset(int frame)
{
  // The golden-ratio (additive recurrence) sequence: successive frames fill
  // [0, 1) evenly whatever their number.
  const double golden = 0.6180339887498949;
  const double offset = std::fmod(static_cast<double>(frame) * golden, 1.0);
  return offset < 0.0 ? offset + 1.0 : offset;
}

//------------------------------------------------------------------------------
bool ComputeCloudMarch(const CloudMarchSettings& s, const CloudMarchScene& scene,
  CloudMarchParameters& p, std::string& error)
{
  int whole[6], piece[6];
  if (!CheckSteps(s, error) || !ResolveExtents(s, scene.Extent, whole, piece, error))
  {
    return false;
  }
  // The corners of the whole grid and of the piece in world coordinates.
  double indexToWorld[16];
  vtkMatrix4x4::Multiply4x4(scene.ModelToWorld, scene.IndexToPhysical, indexToWorld);
  if (!BoundingSphere(Corners(indexToWorld, whole), p, error))
  {
    return false;
  }
  CameraRays(scene, p);
  TextureMapping(scene, whole, piece, p);
  MarchAndLighting(s, scene, indexToWorld, p);
  Dither(s, p);
  ScreenRectangle(scene, Corners(indexToWorld, piece), p);
  return true;
}

//------------------------------------------------------------------------------
void CloudOccupancyDims(const int dims[3], int blocks[3])
{
  for (int k = 0; k < 3; ++k)
  {
    blocks[k] = (dims[k] + 1) / CloudBlockSize + 1;
  }
}

//------------------------------------------------------------------------------
std::vector<unsigned char> CloudOccupancy(const float* values, const int dims[3])
{
  // With x' = u dim + 0.5 (u: texture coordinate), block b covers x' in
  // [bB, (b+1)B) and its trilinear samples read voxels bB - 1 .. (b+1)B - 1:
  // voxel i is read by block (i+1)/B and, when (i+1) is a multiple of B, by
  // the block before.
  int nb[3];
  CloudOccupancyDims(dims, nb);
  std::vector<unsigned char> occupancy(static_cast<size_t>(nb[0]) * nb[1] * nb[2], 0);
  auto blocks = [](int i, int b[2]) {
    b[0] = (i + 1) / CloudBlockSize;
    b[1] = ((i + 1) % CloudBlockSize == 0 && b[0] > 0) ? b[0] - 1 : b[0];
  };
  size_t id = 0;
  for (int z = 0; z < dims[2]; ++z)
  {
    int bz[2];
    blocks(z, bz);
    for (int y = 0; y < dims[1]; ++y)
    {
      int by[2];
      blocks(y, by);
      for (int x = 0; x < dims[0]; ++x, ++id)
      {
        if (!(values[id] > 0.0f))
        {
          continue;
        }
        int bx[2];
        blocks(x, bx);
        for (int c = 0; c < 8; ++c)
        {
          occupancy[(static_cast<size_t>(bz[(c >> 2) & 1]) * nb[1] + by[(c >> 1) & 1]) * nb[0] +
            bx[c & 1]] = 255;
        }
      }
    }
  }
  return occupancy;
}

//------------------------------------------------------------------------------
const std::vector<CloudUniform>& CloudMarchUniforms()
{
  using P = CloudMarchParameters;
  using U = CloudUniform;
  static const std::vector<CloudUniform> table = {
    // The quad (vertex shader) and the pixel -> ray mapping.
    { "quadRect", U::Vec4, false, offsetof(P, QuadRect) },
    { "invViewProj", U::Mat4, false, offsetof(P, InvViewProj) },
    { "localToTex", U::Mat4, false, offsetof(P, LocalToTex) },
    { "viewportOrigin", U::Vec2, true, offsetof(P, Viewport) },
    { "viewportSize", U::Vec2, true, offsetof(P, Viewport) + 2 * sizeof(int) },
    { "fragOrigin", U::Vec2, false, offsetof(P, FragOrigin) },
    { "pixelScale", U::Float, false, offsetof(P, PixelScale) },
    // The bounds.
    { "radius", U::Float, false, offsetof(P, Radius) },
    { "useBox", U::Int, false, offsetof(P, UseBox) },
    { "texLo", U::Vec3, false, offsetof(P, TexLo) },
    { "texHi", U::Vec3, false, offsetof(P, TexHi) },
    { "pieceLo", U::Vec3, false, offsetof(P, PieceLo) },
    { "pieceHi", U::Vec3, false, offsetof(P, PieceHi) },
    { "clampToAlpha", U::Int, false, offsetof(P, ClampToAlpha) },
    { "texSupportLo", U::Vec3, false, offsetof(P, TexSupportLo) },
    { "texSupportHi", U::Vec3, false, offsetof(P, TexSupportHi) },
    // The march.
    { "stepSize", U::Float, false, offsetof(P, StepSize) },
    { "maxSteps", U::Int, false, offsetof(P, MaxSteps) },
    { "alphaThreshold", U::Float, false, offsetof(P, AlphaThreshold) },
    { "extinction", U::Float, false, offsetof(P, Extinction) },
    { "occupancyDims", U::Vec3, true, offsetof(P, OccupancyDims) },
    { "gridDims", U::Vec3, true, offsetof(P, GridDims) },
    { "blockSize", U::Int, false, offsetof(P, BlockSize) },
    { "useDither", U::Int, false, offsetof(P, UseDither) },
    { "ditherOffset", U::Float, false, offsetof(P, DitherOffset) },
    { "noiseSize", U::Int, false, offsetof(P, NoiseSize) },
    // The lighting.
    { "lightingMode", U::Int, false, offsetof(P, LightingMode) },
    { "sunDir", U::Vec3, false, offsetof(P, SunDir) },
    { "sunRadiance", U::Vec3, false, offsetof(P, SunRadiance) },
    { "ambientRadiance", U::Vec3, false, offsetof(P, AmbientRadiance) },
    { "cloudColor", U::Vec3, false, offsetof(P, CloudColor) },
    { "lightOffset", U::Float, false, offsetof(P, LightOffset) },
    { "shadowDensityRange", U::Float, false, offsetof(P, ShadowDensityRange) },
    { "lightSteps", U::Int, false, offsetof(P, LightSteps) },
    { "lightMarchLength", U::Float, false, offsetof(P, LightMarchLength) },
    { "forwardG", U::Float, false, offsetof(P, ForwardG) },
    { "backwardG", U::Float, false, offsetof(P, BackwardG) },
    { "forwardWeight", U::Float, false, offsetof(P, ForwardWeight) },
    { "scatterOctaves", U::Int, false, offsetof(P, ScatterOctaves) },
    { "zLo", U::Float, false, offsetof(P, ZLo) },
    { "zHi", U::Float, false, offsetof(P, ZHi) },
  };
  return table;
}

//------------------------------------------------------------------------------
const std::vector<const char*>& CloudMarchSamplers()
{
  static const std::vector<const char*> names = { "densityTex", "occupancyTex", "depthTex",
    "noiseTex" };
  return names;
}
}
