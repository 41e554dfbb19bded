// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayCloudMapper.h"

#include "MiniBayBlueNoise.h"
#include "vtkMiniBayAtmosphere.h"
#include "vtkMiniBaySun.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkVolume.h"
#include "vtk_glew.h"

// Embedded GLSL (Shaders/)
#include "MiniBayCloudFS.h"
#include "MiniBayCloudUpsampleFS.h"
#include "MiniBayCloudVS.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <vector>

vtkStandardNewMacro(vtkMiniBayCloudMapper);

struct vtkMiniBayCloudMapper::Internals
{
  vtkTextureObject* Density = nullptr;
  vtkTextureObject* Depth = nullptr;
  vtkTextureObject* Noise = nullptr;
  vtkTextureObject* Occupancy = nullptr;
  int OccupancyDims[3] = { 0, 0, 0 };
  vtkOpenGLQuadHelper* Quad = nullptr;
  vtkTimeStamp QuadBuildTime;      // when Quad was built from the shader sources
  vtkTimeStamp ShaderChangeTime;   // when the fragment shader source last changed
  bool ShaderFailed = false;       // the current source did not compile
  vtkMTimeType UploadedDataTime = 0;
  vtkImageData* UploadedImage = nullptr;
  std::string UploadedArray;
  int DepthSize[2] = { 0, 0 };
  // Frame budget: the offscreen cloud layer, its framebuffer and compositing pass.
  vtkTextureObject* Layer = nullptr;
  vtkOpenGLFramebufferObject* Framebuffer = nullptr;
  vtkOpenGLQuadHelper* Upsample = nullptr;
  int LayerSize[2] = { 0, 0 };
  int Accumulated = 0;             // frames averaged in Layer
  std::vector<unsigned char> LastKey; // what the accumulated rays depended on

  void Release(vtkWindow* win)
  {
    if (this->Framebuffer)
    {
      if (win)
      {
        this->Framebuffer->ReleaseGraphicsResources(win);
      }
      this->Framebuffer->Delete();
      this->Framebuffer = nullptr;
    }
    if (this->Upsample)
    {
      if (win)
      {
        this->Upsample->ReleaseGraphicsResources(win);
      }
      delete this->Upsample;
      this->Upsample = nullptr;
    }
    this->LayerSize[0] = this->LayerSize[1] = 0;
    this->Accumulated = 0;
    this->LastKey.clear();
    for (vtkTextureObject** t :
      { &this->Density, &this->Depth, &this->Noise, &this->Occupancy, &this->Layer })
    {
      if (*t)
      {
        if (win)
        {
          (*t)->ReleaseGraphicsResources(win);
        }
        (*t)->Delete();
        *t = nullptr;
      }
    }
    if (this->Quad)
    {
      if (win)
      {
        this->Quad->ReleaseGraphicsResources(win);
      }
      delete this->Quad;
      this->Quad = nullptr;
    }
    this->UploadedDataTime = 0;
    this->UploadedImage = nullptr;
    this->DepthSize[0] = this->DepthSize[1] = 0;
  }
};

namespace
{
// Side, in trilinear cells, of the empty-space skipping blocks.
constexpr int BlockSize = 8;

// Draw premultiplied color over what is drawn (the cloud writes no depth),
// restoring the GL state afterwards.
template <class Draw>
void DrawPremultipliedOver(vtkOpenGLState* ostate, const Draw& draw)
{
  vtkOpenGLState::ScopedglEnableDisable blend(ostate, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depthTest(ostate, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable cull(ostate, GL_CULL_FACE);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFunc(ostate);
  vtkOpenGLState::ScopedglDepthMask depthMask(ostate);
  ostate->vtkglEnable(GL_BLEND);
  ostate->vtkglDisable(GL_DEPTH_TEST);
  ostate->vtkglDisable(GL_CULL_FACE);
  ostate->vtkglDepthMask(GL_FALSE);
  ostate->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  draw();
}

// Row-major 4x4 helpers.
void Translation(double tx, double ty, double tz, double m[16])
{
  vtkMatrix4x4::Identity(m);
  m[3] = tx;
  m[7] = ty;
  m[11] = tz;
}

void ToColumnMajorFloat(const double m[16], float out[16])
{
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      out[c * 4 + r] = static_cast<float>(m[r * 4 + c]);
    }
  }
}

void SetMatrix(vtkShaderProgram* prog, const char* name, const double m[16])
{
  float f[16];
  ToColumnMajorFloat(m, f);
  prog->SetUniformMatrix4x4(name, f);
}

void SetVec3(vtkShaderProgram* prog, const char* name, const double v[3])
{
  const float f[3] = { static_cast<float>(v[0]), static_cast<float>(v[1]),
    static_cast<float>(v[2]) };
  prog->SetUniform3f(name, f);
}
}

//------------------------------------------------------------------------------
vtkMiniBayCloudMapper::vtkMiniBayCloudMapper()
  : Internal(new Internals)
{
}

//------------------------------------------------------------------------------
vtkMiniBayCloudMapper::~vtkMiniBayCloudMapper()
{
  // GL objects must be gone by now (ReleaseGraphicsResources); free the
  // wrappers without a context.
  this->Internal->Release(nullptr);
}

//------------------------------------------------------------------------------
void vtkMiniBayCloudMapper::SetFragmentShaderCode(const char* code)
{
  const std::string value = code ? code : "";
  if (value != this->FragmentShaderCode)
  {
    this->FragmentShaderCode = value;
    this->Internal->ShaderChangeTime.Modified();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkMiniBayCloudMapper::ReleaseGraphicsResources(vtkWindow* win)
{
  this->Internal->Release(win);
}

//------------------------------------------------------------------------------
vtkImageData* vtkMiniBayCloudMapper::ValidateInput()
{
  if (this->GetNumberOfInputConnections(0) < 1)
  {
    vtkErrorMacro("No input: connect a vtkImageData with a density array.");
    return nullptr;
  }
  if (vtkAlgorithm* producer = this->GetInputAlgorithm())
  {
    producer->Update();
  }
  vtkImageData* image = vtkImageData::SafeDownCast(this->GetInput());
  if (!image)
  {
    vtkErrorMacro("Input is not a vtkImageData.");
    return nullptr;
  }
  int dims[3];
  image->GetDimensions(dims);
  if (image->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("Input grid is empty (no points).");
    return nullptr;
  }
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    vtkErrorMacro("Input grid has zero extent along an axis (dimensions " << dims[0] << " x "
                                                                           << dims[1] << " x "
                                                                           << dims[2] << ").");
    return nullptr;
  }
  vtkAbstractArray* abstract = image->GetPointData()->GetAbstractArray(this->DensityArrayName.c_str());
  if (!abstract)
  {
    vtkErrorMacro("Input has no point array named '" << this->DensityArrayName << "'.");
    return nullptr;
  }
  vtkDataArray* array = vtkDataArray::SafeDownCast(abstract);
  if (!array || array->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro("Point array '" << this->DensityArrayName
                                  << "' is not a one-component numeric (scalar) array.");
    return nullptr;
  }
  if (!(this->StepFraction > 0.0) || !std::isfinite(this->StepFraction))
  {
    vtkErrorMacro("StepFraction must be > 0 (got " << this->StepFraction << ").");
    return nullptr;
  }
  if (this->MaximumNumberOfSteps < 1 || this->MaximumNumberOfSteps > 65536)
  {
    vtkErrorMacro(
      "MaximumNumberOfSteps must be in [1, 65536] (got " << this->MaximumNumberOfSteps << ").");
    return nullptr;
  }
  return image;
}

//------------------------------------------------------------------------------
bool vtkMiniBayCloudMapper::ComputeMarchParameters(
  vtkRenderer* ren, vtkVolume* vol, MarchParameters& p)
{
  vtkImageData* image = this->ValidateInput();
  if (!image || !ren || !vol)
  {
    return false;
  }

  // The whole grid and the drawn piece (both default to the input's extent).
  int dims[3];
  image->GetDimensions(dims);
  const int* ext = image->GetExtent();
  auto valid = [](const int* e) { return e[0] <= e[1] && e[2] <= e[3] && e[4] <= e[5]; };
  auto inside = [](const int* inner, const int* outer) {
    return inner[0] >= outer[0] && inner[1] <= outer[1] && inner[2] >= outer[2] &&
      inner[3] <= outer[3] && inner[4] >= outer[4] && inner[5] <= outer[5];
  };
  int whole[6], piece[6];
  std::copy(ext, ext + 6, whole);
  std::copy(ext, ext + 6, piece);
  if (valid(this->WholeExtent))
  {
    if (!inside(ext, this->WholeExtent))
    {
      vtkErrorMacro("WholeExtent (" << this->WholeExtent[0] << ".." << this->WholeExtent[1] << ", "
                                    << this->WholeExtent[2] << ".." << this->WholeExtent[3] << ", "
                                    << this->WholeExtent[4] << ".." << this->WholeExtent[5]
                                    << ") does not contain the input's extent.");
      return false;
    }
    std::copy(this->WholeExtent, this->WholeExtent + 6, whole);
  }
  if (valid(this->PieceExtent))
  {
    if (!inside(this->PieceExtent, ext))
    {
      vtkErrorMacro("PieceExtent (" << this->PieceExtent[0] << ".." << this->PieceExtent[1] << ", "
                                    << this->PieceExtent[2] << ".." << this->PieceExtent[3] << ", "
                                    << this->PieceExtent[4] << ".." << this->PieceExtent[5]
                                    << ") is not inside the input's extent.");
      return false;
    }
    std::copy(this->PieceExtent, this->PieceExtent + 6, piece);
  }

  // Corners of the whole grid and of the piece in world coordinates.
  double modelToWorld[16];
  vtkMatrix4x4::DeepCopy(modelToWorld, vol->GetMatrix());
  double indexToPhysical[16];
  vtkMatrix4x4::DeepCopy(indexToPhysical, image->GetIndexToPhysicalMatrix());
  double indexToWorld[16];
  vtkMatrix4x4::Multiply4x4(modelToWorld, indexToPhysical, indexToWorld);
  auto cornersOf = [&indexToWorld](const int* e) {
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
  };
  const auto wholeCorners = cornersOf(whole);
  const auto corners = cornersOf(piece);
  double center[3] = { 0, 0, 0 };
  for (const auto& c : wholeCorners)
  {
    for (int k = 0; k < 3; ++k)
    {
      center[k] += c[k] / 8.0;
    }
  }
  double radius = 0.0;
  p.ZLo = VTK_DOUBLE_MAX;
  p.ZHi = -VTK_DOUBLE_MAX;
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
    vtkErrorMacro("Input grid has zero size in world coordinates (check spacing and volume scale).");
    return false;
  }
  std::copy(center, center + 3, p.Center);
  p.Radius = radius;

  // NDC -> local: translate(-center) * inverse(world -> NDC).
  int vpSize[2], vpOrigin[2];
  ren->GetTiledSizeAndOrigin(&vpSize[0], &vpSize[1], &vpOrigin[0], &vpOrigin[1]);
  p.Viewport[0] = vpOrigin[0];
  p.Viewport[1] = vpOrigin[1];
  p.Viewport[2] = std::max(vpSize[0], 1);
  p.Viewport[3] = std::max(vpSize[1], 1);
  vtkCamera* cam = ren->GetActiveCamera();
  double worldToNdc[16];
  vtkMatrix4x4::DeepCopy(worldToNdc,
    cam->GetCompositeProjectionTransformMatrix(ren->GetTiledAspectRatio(), -1.0, 1.0));
  double ndcToWorld[16];
  vtkMatrix4x4::Invert(worldToNdc, ndcToWorld);
  double shift[16];
  Translation(-center[0], -center[1], -center[2], shift);
  vtkMatrix4x4::Multiply4x4(shift, ndcToWorld, p.InvViewProj);

  // local -> texture: scale to texel centers * physical-to-index * inverse(model) * translate(+center).
  double worldToModel[16];
  vtkMatrix4x4::Invert(modelToWorld, worldToModel);
  double physicalToIndex[16];
  vtkMatrix4x4::DeepCopy(physicalToIndex, image->GetPhysicalToIndexMatrix());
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
  }
  double unshift[16];
  Translation(center[0], center[1], center[2], unshift);
  double tmp[16], tmp2[16];
  vtkMatrix4x4::Multiply4x4(worldToModel, unshift, tmp);
  vtkMatrix4x4::Multiply4x4(physicalToIndex, tmp, tmp2);
  vtkMatrix4x4::Multiply4x4(indexToTex, tmp2, p.LocalToTex);

  const double length = this->ReferenceLength > 0.0 ? this->ReferenceLength : radius;
  p.UseBox = this->BoundsShape == Box ? 1 : 0;
  p.StepSize = this->StepFraction * length;
  p.MaxSteps = this->MaximumNumberOfSteps;
  p.AlphaThreshold = this->OpacityThreshold;
  p.Extinction = this->Extinction / length;
  p.LightingMode = this->LightingMode;
  p.LightOffset = this->LightOffset * length;
  p.ShadowDensityRange = this->ShadowDensityRange;
  p.LightSteps = this->LightSteps;
  p.LightMarchLength = this->LightMarchLength * length;
  p.ForwardG = this->ForwardG;
  p.BackwardG = this->BackwardG;
  p.ForwardWeight = this->ForwardWeight;
  p.ScatterOctaves = this->ScatterOctaves;
  for (int k = 0; k < 3; ++k)
  {
    p.CloudColor[k] = this->CloudColor[k];
    p.AmbientRadiance[k] = this->SkyColor[k] * this->Ambient;
  }

  // The sun: the renderer's first switched-on directional light.
  p.SunRadiance[0] = p.SunRadiance[1] = p.SunRadiance[2] = 1.0;
  if (vtkLight* light = vtkMiniBaySun::FindSunLight(ren, p.SunDir))
  {
    const double* color = light->GetDiffuseColor();
    for (int k = 0; k < 3; ++k)
    {
      p.SunRadiance[k] = color[k] * light->GetIntensity();
    }
  }

  // The screen rectangle covering the grid's box (whole viewport if a corner
  // is behind the eye, e.g. with the camera inside the cloud).
  double lo[2] = { 1.0, 1.0 }, hi[2] = { -1.0, -1.0 };
  bool full = false;
  for (const auto& c : corners)
  {
    const double w[4] = { c[0], c[1], c[2], 1.0 };
    double clip[4];
    vtkMatrix4x4::MultiplyPoint(worldToNdc, w, clip);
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
  return true;
}

//------------------------------------------------------------------------------
bool vtkMiniBayCloudMapper::UploadDensity(vtkRenderer* ren, vtkImageData* image)
{
  auto* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  vtkDataArray* array = image->GetPointData()->GetArray(this->DensityArrayName.c_str());
  const vtkMTimeType dataTime = std::max(image->GetMTime(), array->GetMTime());
  Internals& in = *this->Internal;
  if (in.Density && in.Density->GetHandle() && in.UploadedImage == image &&
    in.UploadedArray == this->DensityArrayName && in.UploadedDataTime >= dataTime)
  {
    return true;
  }
  int dims[3];
  image->GetDimensions(dims);
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &maxSize);
  if (dims[0] > maxSize || dims[1] > maxSize || dims[2] > maxSize)
  {
    vtkErrorMacro("Input grid " << dims[0] << " x " << dims[1] << " x " << dims[2]
                                << " exceeds the GPU's 3D texture size " << maxSize << ".");
    return false;
  }
  const vtkIdType n = array->GetNumberOfTuples();
  std::vector<float> values(static_cast<size_t>(n));
  if (auto* f = vtkFloatArray::FastDownCast(array))
  {
    std::copy(f->GetPointer(0), f->GetPointer(0) + n, values.begin());
  }
  else
  {
    for (vtkIdType i = 0; i < n; ++i)
    {
      values[i] = static_cast<float>(array->GetComponent(i, 0));
    }
  }
  if (!in.Density)
  {
    in.Density = vtkTextureObject::New();
  }
  in.Density->SetContext(renWin);
  in.Density->ReleaseGraphicsResources(renWin);
  in.Density->SetWrapS(vtkTextureObject::ClampToBorder);
  in.Density->SetWrapT(vtkTextureObject::ClampToBorder);
  in.Density->SetWrapR(vtkTextureObject::ClampToBorder);
  in.Density->SetBorderColor(0.0f, 0.0f, 0.0f, 0.0f);
  in.Density->SetMinificationFilter(vtkTextureObject::Linear);
  in.Density->SetMagnificationFilter(vtkTextureObject::Linear);
  if (!in.Density->Create3DFromRaw(dims[0], dims[1], dims[2], 1, VTK_FLOAT, values.data()))
  {
    vtkErrorMacro("Could not create the 3D density texture.");
    return false;
  }

  // Occupancy of BlockSize^3 blocks. With x' = u dim + 0.5 (u: texture
  // coordinate), block b covers x' in [bB, (b+1)B) and its trilinear samples
  // read voxels bB - 1 .. (b+1)B - 1: voxel i is read by block (i+1)/B and, when
  // (i+1) is a multiple of B, by the block before.
  int nb[3];
  for (int k = 0; k < 3; ++k)
  {
    nb[k] = (dims[k] + 1) / BlockSize + 1;
  }
  std::vector<unsigned char> occupancy(static_cast<size_t>(nb[0]) * nb[1] * nb[2], 0);
  auto blocks = [](int i, int b[2]) {
    b[0] = (i + 1) / BlockSize;
    b[1] = ((i + 1) % BlockSize == 0 && b[0] > 0) ? b[0] - 1 : b[0];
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
  if (!in.Occupancy)
  {
    in.Occupancy = vtkTextureObject::New();
  }
  in.Occupancy->SetContext(renWin);
  in.Occupancy->ReleaseGraphicsResources(renWin);
  in.Occupancy->SetWrapS(vtkTextureObject::ClampToEdge);
  in.Occupancy->SetWrapT(vtkTextureObject::ClampToEdge);
  in.Occupancy->SetWrapR(vtkTextureObject::ClampToEdge);
  in.Occupancy->SetMinificationFilter(vtkTextureObject::Nearest);
  in.Occupancy->SetMagnificationFilter(vtkTextureObject::Nearest);
  if (!in.Occupancy->Create3DFromRaw(
        nb[0], nb[1], nb[2], 1, VTK_UNSIGNED_CHAR, occupancy.data()))
  {
    vtkErrorMacro("Could not create the occupancy texture.");
    return false;
  }
  std::copy(nb, nb + 3, in.OccupancyDims);

  in.UploadedImage = image;
  in.UploadedArray = this->DensityArrayName;
  in.UploadedDataTime = dataTime;
  return true;
}

//------------------------------------------------------------------------------
void vtkMiniBayCloudMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  auto* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren ? ren->GetRenderWindow() : nullptr);
  if (!renWin || !vol)
  {
    vtkErrorMacro("Render needs an OpenGL render window and a volume.");
    return;
  }
  MarchParameters p{}; // zeroed padding: the accumulation key compares its bytes
  if (!this->ComputeMarchParameters(ren, vol, p))
  {
    return;
  }
  vtkImageData* image = vtkImageData::SafeDownCast(this->GetInput());
  Internals& in = *this->Internal;
  vtkOpenGLState* ostate = renWin->GetState();

  // Shader program (a failed compile is reported once per source change).
  if (!in.Quad || in.QuadBuildTime < in.ShaderChangeTime)
  {
    if (in.Quad)
    {
      in.Quad->ReleaseGraphicsResources(renWin);
      delete in.Quad;
      in.Quad = nullptr;
    }
    if (in.ShaderFailed && in.QuadBuildTime > in.ShaderChangeTime)
    {
      return;
    }
    in.QuadBuildTime.Modified();
    const char* fs =
      this->FragmentShaderCode.empty() ? MiniBayCloudFS : this->FragmentShaderCode.c_str();
    vtkShaderProgram* prog = renWin->GetShaderCache()->ReadyShaderProgram(MiniBayCloudVS, fs, "");
    if (!prog || !prog->GetCompiled())
    {
      in.ShaderFailed = true;
      vtkErrorMacro("The cloud fragment shader failed to compile or link; clouds are not drawn.");
      // Leave no GL error behind from the failed compile (bounded: a lost
      // context may report errors forever).
      for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i)
      {
      }
      return;
    }
    in.ShaderFailed = false;
    in.Quad = new vtkOpenGLQuadHelper(renWin, MiniBayCloudVS, fs, "");
  }
  if (!in.Quad || !in.Quad->Program)
  {
    return;
  }

  if (!this->UploadDensity(ren, image))
  {
    return;
  }

  // Blue-noise mask, once per context.
  if (!in.Noise || !in.Noise->GetHandle())
  {
    if (!in.Noise)
    {
      in.Noise = vtkTextureObject::New();
    }
    in.Noise->SetContext(renWin);
    in.Noise->SetWrapS(vtkTextureObject::Repeat);
    in.Noise->SetWrapT(vtkTextureObject::Repeat);
    in.Noise->SetMinificationFilter(vtkTextureObject::Nearest);
    in.Noise->SetMagnificationFilter(vtkTextureObject::Nearest);
    const std::vector<float>& mask = minibay::CloudBlueNoise();
    in.Noise->Create2DFromRaw(
      minibay::BlueNoiseSize, minibay::BlueNoiseSize, 1, VTK_FLOAT, const_cast<float*>(mask.data()));
  }

  // The opaque geometry's depth, copied from the current frame buffer.
  if (!in.Depth)
  {
    in.Depth = vtkTextureObject::New();
  }
  in.Depth->SetContext(renWin);
  if (!in.Depth->GetHandle() || in.DepthSize[0] != p.Viewport[2] ||
    in.DepthSize[1] != p.Viewport[3])
  {
    in.Depth->ReleaseGraphicsResources(renWin);
    in.Depth->SetWrapS(vtkTextureObject::ClampToEdge);
    in.Depth->SetWrapT(vtkTextureObject::ClampToEdge);
    in.Depth->SetMinificationFilter(vtkTextureObject::Nearest);
    in.Depth->SetMagnificationFilter(vtkTextureObject::Nearest);
    in.Depth->AllocateDepth(p.Viewport[2], p.Viewport[3], vtkTextureObject::Float32);
    in.DepthSize[0] = p.Viewport[2];
    in.DepthSize[1] = p.Viewport[3];
  }
  in.Depth->CopyFromFrameBuffer(
    p.Viewport[0], p.Viewport[1], 0, 0, p.Viewport[2], p.Viewport[3]);

  vtkShaderProgram* prog = in.Quad->Program;
  renWin->GetShaderCache()->ReadyShaderProgram(prog);

  in.Density->Activate();
  in.Depth->Activate();
  in.Noise->Activate();
  prog->SetUniformi("densityTex", in.Density->GetTextureUnit());
  in.Occupancy->Activate();
  prog->SetUniformi("occupancyTex", in.Occupancy->GetTextureUnit());
  const float occupancyDims[3] = { static_cast<float>(in.OccupancyDims[0]),
    static_cast<float>(in.OccupancyDims[1]), static_cast<float>(in.OccupancyDims[2]) };
  prog->SetUniform3f("occupancyDims", occupancyDims);
  int gridDims[3];
  image->GetDimensions(gridDims);
  const float gridDimsF[3] = { static_cast<float>(gridDims[0]), static_cast<float>(gridDims[1]),
    static_cast<float>(gridDims[2]) };
  prog->SetUniform3f("gridDims", gridDimsF);
  prog->SetUniformi("blockSize", BlockSize);
  prog->SetUniformi("depthTex", in.Depth->GetTextureUnit());
  prog->SetUniformi("noiseTex", in.Noise->GetTextureUnit());
  prog->SetUniformi("noiseSize", minibay::BlueNoiseSize);

  const float rect[4] = { static_cast<float>(p.QuadRect[0]), static_cast<float>(p.QuadRect[1]),
    static_cast<float>(p.QuadRect[2]), static_cast<float>(p.QuadRect[3]) };
  prog->SetUniform4f("quadRect", rect);
  SetMatrix(prog, "invViewProj", p.InvViewProj);
  SetMatrix(prog, "localToTex", p.LocalToTex);
  const float vpo[2] = { static_cast<float>(p.Viewport[0]), static_cast<float>(p.Viewport[1]) };
  const float vps[2] = { static_cast<float>(p.Viewport[2]), static_cast<float>(p.Viewport[3]) };
  prog->SetUniform2f("viewportOrigin", vpo);
  prog->SetUniform2f("viewportSize", vps);
  prog->SetUniformf("radius", static_cast<float>(p.Radius));
  prog->SetUniformi("useBox", p.UseBox);
  SetVec3(prog, "texLo", p.TexLo);
  SetVec3(prog, "texHi", p.TexHi);
  SetVec3(prog, "pieceLo", p.PieceLo);
  prog->SetUniformi("clampToAlpha", this->ClampColorToOpacity ? 1 : 0);
  SetVec3(prog, "pieceHi", p.PieceHi);
  double supportLo[3], supportHi[3];
  for (int k = 0; k < 3; ++k)
  {
    // Texels floor(u dim - 0.5) and the next are both outside [0, dim - 1]
    // for u < -0.5 / dim and u >= 1 + 0.5 / dim.
    supportLo[k] = -0.5 / gridDims[k];
    supportHi[k] = 1.0 + 0.5 / gridDims[k];
  }
  SetVec3(prog, "texSupportLo", supportLo);
  SetVec3(prog, "texSupportHi", supportHi);
  prog->SetUniformf("stepSize", static_cast<float>(p.StepSize));
  prog->SetUniformi("maxSteps", p.MaxSteps);
  prog->SetUniformf("alphaThreshold", static_cast<float>(p.AlphaThreshold));
  prog->SetUniformf("extinction", static_cast<float>(p.Extinction));
  prog->SetUniformi("useDither", this->Dithering ? 1 : 0);
  const double golden = 0.6180339887498949;
  const double offset = std::fmod(static_cast<double>(this->DitherFrame) * golden, 1.0);
  prog->SetUniformf("ditherOffset", static_cast<float>(offset < 0.0 ? offset + 1.0 : offset));
  prog->SetUniformi("lightingMode", p.LightingMode);
  SetVec3(prog, "sunDir", p.SunDir);
  SetVec3(prog, "sunRadiance", p.SunRadiance);
  SetVec3(prog, "ambientRadiance", p.AmbientRadiance);
  SetVec3(prog, "cloudColor", p.CloudColor);
  prog->SetUniformf("lightOffset", static_cast<float>(p.LightOffset));
  prog->SetUniformf("shadowDensityRange", static_cast<float>(p.ShadowDensityRange));
  prog->SetUniformi("lightSteps", p.LightSteps);
  prog->SetUniformf("lightMarchLength", static_cast<float>(p.LightMarchLength));
  prog->SetUniformf("forwardG", static_cast<float>(p.ForwardG));
  prog->SetUniformf("backwardG", static_cast<float>(p.BackwardG));
  prog->SetUniformf("forwardWeight", static_cast<float>(p.ForwardWeight));
  prog->SetUniformi("scatterOctaves", p.ScatterOctaves);
  prog->SetUniformf("zLo", static_cast<float>(p.ZLo));
  prog->SetUniformf("zHi", static_cast<float>(p.ZHi));
  vtkMiniBayAtmosphere::SetCloudUniforms(prog, ren, p.Center);

  const bool layered =
    (this->ReductionFactor > 1 || this->Accumulate) && this->FragmentShaderCode.empty();
  const float fragOrigin[2] = { layered ? 0.0f : vpo[0], layered ? 0.0f : vpo[1] };
  prog->SetUniform2f("fragOrigin", fragOrigin);
  prog->SetUniformf("pixelScale", layered ? static_cast<float>(this->ReductionFactor) : 1.0f);
  if (layered)
  {
    this->RenderLayered(ren, vol, &p);
  }
  else
  {
    // Premultiplied color over what is drawn; the cloud writes no depth.
    DrawPremultipliedOver(ostate, [&in]() { in.Quad->Render(); });
    in.Accumulated = 1;
    in.LastKey.clear();
  }

  in.Noise->Deactivate();
  in.Depth->Deactivate();
  in.Occupancy->Deactivate();
  in.Density->Deactivate();
  if (this->AutoAdvanceDither)
  {
    ++this->DitherFrame;
  }
}

//------------------------------------------------------------------------------
void vtkMiniBayCloudMapper::ResetAccumulation()
{
  this->Internal->LastKey.clear();
}

int vtkMiniBayCloudMapper::GetAccumulatedFrames() const
{
  return this->Internal->Accumulated;
}

void vtkMiniBayCloudMapper::RenderLayered(vtkRenderer* ren, vtkVolume* vol, const void* params)
{
  const MarchParameters& p = *static_cast<const MarchParameters*>(params);
  auto* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  Internals& in = *this->Internal;
  vtkOpenGLState* ostate = renWin->GetState();
  const int f = this->ReductionFactor;
  const int w = p.Viewport[2], h = p.Viewport[3];
  const int lw = (w + f - 1) / f, lh = (h + f - 1) / f;

  // The layer: premultiplied RGBA in float (accumulation needs the precision).
  if (!in.Layer)
  {
    in.Layer = vtkTextureObject::New();
  }
  in.Layer->SetContext(renWin);
  bool fresh = false;
  if (!in.Layer->GetHandle() || in.LayerSize[0] != lw || in.LayerSize[1] != lh)
  {
    in.Layer->ReleaseGraphicsResources(renWin);
    in.Layer->SetWrapS(vtkTextureObject::ClampToEdge);
    in.Layer->SetWrapT(vtkTextureObject::ClampToEdge);
    in.Layer->SetMinificationFilter(vtkTextureObject::Nearest);
    in.Layer->SetMagnificationFilter(vtkTextureObject::Nearest);
    in.Layer->SetInternalFormat(GL_RGBA32F);
    in.Layer->SetFormat(GL_RGBA);
    in.Layer->SetDataType(GL_FLOAT);
    in.Layer->Allocate2D(lw, lh, 4, VTK_FLOAT);
    in.LayerSize[0] = lw;
    in.LayerSize[1] = lh;
    fresh = true;
  }

  // What this frame's rays depend on; the same key as the last frame lets it
  // join the average. The dither frame is left out on purpose.
  std::vector<unsigned char> key;
  if (this->Accumulate)
  {
    const vtkMTimeType times[4] = { this->GetMTime(), vol->GetMTime(),
      this->GetInput() ? this->GetInput()->GetMTime() : 0,
      static_cast<vtkMTimeType>(f) };
    key.resize(sizeof(MarchParameters) + sizeof(times));
    std::memcpy(key.data(), &p, sizeof(MarchParameters));
    std::memcpy(key.data() + sizeof(MarchParameters), times, sizeof(times));
  }
  const bool join = this->Accumulate && !fresh && in.Accumulated > 0 && key == in.LastKey;
  in.Accumulated = join ? std::min(in.Accumulated + 1, this->MaximumAccumulatedFrames) : 1;
  in.LastKey = key;

  if (!in.Framebuffer)
  {
    in.Framebuffer = vtkOpenGLFramebufferObject::New();
  }
  in.Framebuffer->SetContext(renWin);
  {
    vtkOpenGLState::ScopedglViewport viewport(ostate);
    vtkOpenGLState::ScopedglScissor scissor(ostate);
    vtkOpenGLState::ScopedglEnableDisable blend(ostate, GL_BLEND);
    vtkOpenGLState::ScopedglEnableDisable depthTest(ostate, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglEnableDisable cull(ostate, GL_CULL_FACE);
    vtkOpenGLState::ScopedglEnableDisable scissorTest(ostate, GL_SCISSOR_TEST);
    vtkOpenGLState::ScopedglBlendFuncSeparate blendFunc(ostate);
    vtkOpenGLState::ScopedglDepthMask depthMask(ostate);
    vtkOpenGLState::ScopedglClearColor clearColor(ostate);
    ostate->PushFramebufferBindings();
    in.Framebuffer->Bind(GL_FRAMEBUFFER);
    in.Framebuffer->AddColorAttachment(0, in.Layer);
    in.Framebuffer->ActivateDrawBuffer(0);
    ostate->vtkglViewport(0, 0, lw, lh);
    ostate->vtkglDisable(GL_SCISSOR_TEST);
    ostate->vtkglDisable(GL_DEPTH_TEST);
    ostate->vtkglDisable(GL_CULL_FACE);
    ostate->vtkglDepthMask(GL_FALSE);
    if (in.Accumulated == 1)
    {
      ostate->vtkglClearColor(0.0, 0.0, 0.0, 0.0);
      ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
    }
    // layer = layer (1 - 1/n) + frame / n: the running mean of n frames.
    ostate->vtkglEnable(GL_BLEND);
    const float weight = 1.0f / static_cast<float>(in.Accumulated);
    glBlendColor(0.0f, 0.0f, 0.0f, weight);
    ostate->vtkglBlendFuncSeparate(
      GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA, GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA);
    in.Quad->Render();
    glBlendColor(0.0f, 0.0f, 0.0f, 0.0f);
    in.Framebuffer->RemoveColorAttachment(0);
    ostate->PopFramebufferBindings();
  }

  // Composite the layer over the frame, upsampled with the opaque depth.
  if (!in.Upsample)
  {
    in.Upsample = new vtkOpenGLQuadHelper(renWin, nullptr, MiniBayCloudUpsampleFS, "");
  }
  if (!in.Upsample->Program || !in.Upsample->Program->GetCompiled())
  {
    vtkErrorMacro("The cloud upsampling shader failed to compile; clouds are not drawn.");
    return;
  }
  vtkShaderProgram* up = in.Upsample->Program;
  renWin->GetShaderCache()->ReadyShaderProgram(up);
  in.Layer->Activate();
  up->SetUniformi("cloudTex", in.Layer->GetTextureUnit());
  up->SetUniformi("depthTex", in.Depth->GetTextureUnit());
  const int vps[2] = { w, h };
  up->SetUniform2i("viewportSize", vps);
  const int low[2] = { lw, lh };
  up->SetUniform2i("lowSize", low);
  up->SetUniformf("pixelScale", static_cast<float>(f));
  double range[2];
  ren->GetActiveCamera()->GetClippingRange(range);
  const float clip[2] = { static_cast<float>(range[0]), static_cast<float>(range[1]) };
  up->SetUniform2f("clipRange", clip);
  up->SetUniformi("parallelProjection", ren->GetActiveCamera()->GetParallelProjection() ? 1 : 0);
  up->SetUniformf("depthTolerance", 0.05f);
  {
    DrawPremultipliedOver(ostate, [&in]() { in.Upsample->Render(); });
  }
  in.Layer->Deactivate();
}

void vtkMiniBayCloudMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DensityArrayName: " << this->DensityArrayName << "\n";
  os << indent << "BoundsShape: " << (this->BoundsShape == Box ? "Box" : "Sphere") << "\n";
  os << indent << "ReferenceLength: " << this->ReferenceLength << "\n";
  os << indent << "WholeExtent: " << this->WholeExtent[0] << " " << this->WholeExtent[1] << " "
     << this->WholeExtent[2] << " " << this->WholeExtent[3] << " " << this->WholeExtent[4] << " "
     << this->WholeExtent[5] << "\n";
  os << indent << "PieceExtent: " << this->PieceExtent[0] << " " << this->PieceExtent[1] << " "
     << this->PieceExtent[2] << " " << this->PieceExtent[3] << " " << this->PieceExtent[4] << " "
     << this->PieceExtent[5] << "\n";
  os << indent << "ClampColorToOpacity: " << this->ClampColorToOpacity << "\n";
  os << indent << "StepFraction: " << this->StepFraction << "\n";
  os << indent << "MaximumNumberOfSteps: " << this->MaximumNumberOfSteps << "\n";
  os << indent << "OpacityThreshold: " << this->OpacityThreshold << "\n";
  os << indent << "Extinction: " << this->Extinction << "\n";
  os << indent << "CloudColor: " << this->CloudColor[0] << " " << this->CloudColor[1] << " "
     << this->CloudColor[2] << "\n";
  os << indent << "SkyColor: " << this->SkyColor[0] << " " << this->SkyColor[1] << " "
     << this->SkyColor[2] << "\n";
  os << indent << "Ambient: " << this->Ambient << "\n";
  os << indent << "LightingMode: "
     << (this->LightingMode == PhysicallyBased ? "PhysicallyBased" : "DensityDrop") << "\n";
  os << indent << "LightOffset: " << this->LightOffset << "\n";
  os << indent << "ShadowDensityRange: " << this->ShadowDensityRange << "\n";
  os << indent << "LightSteps: " << this->LightSteps << "\n";
  os << indent << "LightMarchLength: " << this->LightMarchLength << "\n";
  os << indent << "ForwardG: " << this->ForwardG << "\n";
  os << indent << "BackwardG: " << this->BackwardG << "\n";
  os << indent << "ForwardWeight: " << this->ForwardWeight << "\n";
  os << indent << "ScatterOctaves: " << this->ScatterOctaves << "\n";
  os << indent << "Dithering: " << this->Dithering << "\n";
  os << indent << "DitherFrame: " << this->DitherFrame << "\n";
  os << indent << "AutoAdvanceDither: " << this->AutoAdvanceDither << "\n";
  os << indent << "ReductionFactor: " << this->ReductionFactor << "\n";
  os << indent << "Accumulate: " << this->Accumulate << "\n";
  os << indent << "MaximumAccumulatedFrames: " << this->MaximumAccumulatedFrames << "\n";
  os << indent << "FragmentShaderCode: " << (this->FragmentShaderCode.empty() ? "(built-in)" : "(user)")
     << "\n";
}
