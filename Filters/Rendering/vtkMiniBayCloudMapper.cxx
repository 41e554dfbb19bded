// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayCloudMapper.h"

#include "MiniBayBlueNoise.h"
#include "MiniBayCloudMarch.h"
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
#include <cstddef>
#include <cstring>
#include <vector>

vtkStandardNewMacro(vtkMiniBayCloudMapper);

struct vtkMiniBayCloudMapper::Internals
{
  vtkTextureObject* Density = nullptr;
  vtkTextureObject* Depth = nullptr;
  vtkTextureObject* Noise = nullptr;
  vtkTextureObject* Occupancy = nullptr;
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
  int Sequence = 0;                // frames drawn since the average started (uncapped)
  int DrawnDitherFrame = 0;        // the dither index of the last frame drawn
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
    this->Sequence = 0;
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

  /// How ReadyQuad left the march's program.
  enum QuadState
  {
    QuadReady,  ///< compiled, ready to draw
    QuadFailed, ///< this source just failed to compile (report it once)
    QuadSkipped ///< no program to draw with (failed before, nothing changed)
  };
  /// The march's program for fragment shader `fs`, rebuilt when the source changed.
  QuadState ReadyQuad(vtkOpenGLRenderWindow* renWin, const char* fs);
  /// The blue-noise mask, once per context.
  void ReadyNoise(vtkOpenGLRenderWindow* renWin);
  /// The opaque geometry's depth, copied from the current frame buffer.
  void CopyDepth(vtkOpenGLRenderWindow* renWin, const int viewport[4]);
  /// The march's program in use, every uniform and sampler set.
  void BindMarch(
    vtkOpenGLRenderWindow* renWin, vtkRenderer* ren, const minibay::CloudMarchParameters& p);
  /// The march's textures released from their units.
  void UnbindMarch();
  /// The offscreen layer of lw × lh texels; true when it was (re)allocated.
  bool ReadyLayer(vtkOpenGLRenderWindow* renWin, int lw, int lh);
  /// The march into the layer, averaged with the frames accumulated before.
  void MarchIntoLayer(vtkOpenGLRenderWindow* renWin, int lw, int lh);
  /// The layer composited over the frame (size[0] × size[1] pixels), upsampled
  /// from low[0] × low[1] texels with the opaque depth.
  void CompositeLayer(vtkRenderer* ren, vtkOpenGLRenderWindow* renWin, const int size[2],
    const int low[2], int factor);
};

namespace
{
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

// Set every uniform of MiniBayCloudMarch's table from the parameters, as floats and ints.
void SetMarchUniforms(vtkShaderProgram* prog, const minibay::CloudMarchParameters& p)
{
  const unsigned char* base = reinterpret_cast<const unsigned char*>(&p);
  for (const minibay::CloudUniform& u : minibay::CloudMarchUniforms())
  {
    const unsigned char* field = base + u.Offset;
    float f[16];
    auto load = [&](int n) {
      for (int i = 0; i < n; ++i)
      {
        if (u.FromInt)
        {
          int v;
          std::memcpy(&v, field + i * sizeof(int), sizeof(int));
          f[i] = static_cast<float>(v);
        }
        else
        {
          double v;
          std::memcpy(&v, field + i * sizeof(double), sizeof(double));
          f[i] = static_cast<float>(v);
        }
      }
    };
    switch (u.Type)
    {
      case minibay::CloudUniform::Int:
      {
        int v;
        std::memcpy(&v, field, sizeof(int));
        prog->SetUniformi(u.Name, v);
        break;
      }
      case minibay::CloudUniform::Float:
        load(1);
        prog->SetUniformf(u.Name, f[0]);
        break;
      case minibay::CloudUniform::Vec2:
        load(2);
        prog->SetUniform2f(u.Name, f);
        break;
      case minibay::CloudUniform::Vec3:
        load(3);
        prog->SetUniform3f(u.Name, f);
        break;
      case minibay::CloudUniform::Vec4:
        load(4);
        prog->SetUniform4f(u.Name, f);
        break;
      case minibay::CloudUniform::Mat4:
      {
        // Row-major doubles to column-major floats.
        load(16);
        float m[16];
        for (int r = 0; r < 4; ++r)
        {
          for (int c = 0; c < 4; ++c)
          {
            m[c * 4 + r] = f[r * 4 + c];
          }
        }
        prog->SetUniformMatrix4x4(u.Name, m);
        break;
      }
      default:
        break;
    }
  }
}

// The bytes a frame's rays depend on: the parameters (the dither offset, which
// moves every frame, left out) and the mapper's, volume's, input's times and
// the reduction factor.
std::vector<unsigned char> AccumulationKey(
  const minibay::CloudMarchParameters& p, const vtkMTimeType times[4])
{
  using P = minibay::CloudMarchParameters;
  std::vector<unsigned char> key(sizeof(P) + 4 * sizeof(vtkMTimeType));
  std::memcpy(key.data(), &p, sizeof(P));
  // The dither offset moves every frame: left out.
  std::memset(key.data() + offsetof(P, DitherOffset), 0, sizeof(p.DitherOffset));
  std::memcpy(key.data() + sizeof(P), times, 4 * sizeof(vtkMTimeType));
  return key;
}
}

//------------------------------------------------------------------------------
vtkMiniBayCloudMapper::Internals::QuadState vtkMiniBayCloudMapper::Internals::ReadyQuad(
  vtkOpenGLRenderWindow* renWin, const char* fs)
{
  if (!this->Quad || this->QuadBuildTime < this->ShaderChangeTime)
  {
    if (this->Quad)
    {
      this->Quad->ReleaseGraphicsResources(renWin);
      delete this->Quad;
      this->Quad = nullptr;
    }
    if (this->ShaderFailed && this->QuadBuildTime > this->ShaderChangeTime)
    {
      return QuadSkipped;
    }
    this->QuadBuildTime.Modified();
    vtkShaderProgram* prog = renWin->GetShaderCache()->ReadyShaderProgram(MiniBayCloudVS, fs, "");
    if (!prog || !prog->GetCompiled())
    {
      this->ShaderFailed = true;
      return QuadFailed;
    }
    this->ShaderFailed = false;
    this->Quad = new vtkOpenGLQuadHelper(renWin, MiniBayCloudVS, fs, "");
  }
  return this->Quad && this->Quad->Program ? QuadReady : QuadSkipped;
}

//------------------------------------------------------------------------------
void vtkMiniBayCloudMapper::Internals::ReadyNoise(vtkOpenGLRenderWindow* renWin)
{
  if (this->Noise && this->Noise->GetHandle())
  {
    return;
  }
  if (!this->Noise)
  {
    this->Noise = vtkTextureObject::New();
  }
  this->Noise->SetContext(renWin);
  this->Noise->SetWrapS(vtkTextureObject::Repeat);
  this->Noise->SetWrapT(vtkTextureObject::Repeat);
  this->Noise->SetMinificationFilter(vtkTextureObject::Nearest);
  this->Noise->SetMagnificationFilter(vtkTextureObject::Nearest);
  const std::vector<float>& mask = minibay::CloudBlueNoise();
  this->Noise->Create2DFromRaw(
    minibay::BlueNoiseSize, minibay::BlueNoiseSize, 1, VTK_FLOAT, const_cast<float*>(mask.data()));
}

//------------------------------------------------------------------------------
void vtkMiniBayCloudMapper::Internals::CopyDepth(
  vtkOpenGLRenderWindow* renWin, const int viewport[4])
{
  if (!this->Depth)
  {
    this->Depth = vtkTextureObject::New();
  }
  this->Depth->SetContext(renWin);
  if (!this->Depth->GetHandle() || this->DepthSize[0] != viewport[2] ||
    this->DepthSize[1] != viewport[3])
  {
    this->Depth->ReleaseGraphicsResources(renWin);
    this->Depth->SetWrapS(vtkTextureObject::ClampToEdge);
    this->Depth->SetWrapT(vtkTextureObject::ClampToEdge);
    this->Depth->SetMinificationFilter(vtkTextureObject::Nearest);
    this->Depth->SetMagnificationFilter(vtkTextureObject::Nearest);
    this->Depth->AllocateDepth(viewport[2], viewport[3], vtkTextureObject::Float32);
    this->DepthSize[0] = viewport[2];
    this->DepthSize[1] = viewport[3];
  }
  this->Depth->CopyFromFrameBuffer(viewport[0], viewport[1], 0, 0, viewport[2], viewport[3]);
}

//------------------------------------------------------------------------------
void vtkMiniBayCloudMapper::Internals::BindMarch(
  vtkOpenGLRenderWindow* renWin, vtkRenderer* ren, const minibay::CloudMarchParameters& p)
{
  vtkShaderProgram* prog = this->Quad->Program;
  renWin->GetShaderCache()->ReadyShaderProgram(prog);
  // Every uniform of the march from the parameters (MiniBayCloudMarch's table).
  SetMarchUniforms(prog, p);
  vtkTextureObject* const textures[4] = { this->Density, this->Occupancy, this->Depth,
    this->Noise };
  const std::vector<const char*>& samplers = minibay::CloudMarchSamplers();
  for (size_t i = 0; i < samplers.size(); ++i)
  {
    textures[i]->Activate();
    prog->SetUniformi(samplers[i], textures[i]->GetTextureUnit());
  }
  vtkMiniBayAtmosphere::SetCloudUniforms(prog, ren, p.Center);
}

//------------------------------------------------------------------------------
void vtkMiniBayCloudMapper::Internals::UnbindMarch()
{
  this->Noise->Deactivate();
  this->Depth->Deactivate();
  this->Occupancy->Deactivate();
  this->Density->Deactivate();
}

//------------------------------------------------------------------------------
bool vtkMiniBayCloudMapper::Internals::ReadyLayer(vtkOpenGLRenderWindow* renWin, int lw, int lh)
{
  // Premultiplied RGBA in float (accumulation needs the precision).
  if (!this->Layer)
  {
    this->Layer = vtkTextureObject::New();
  }
  this->Layer->SetContext(renWin);
  if (this->Layer->GetHandle() && this->LayerSize[0] == lw && this->LayerSize[1] == lh)
  {
    return false;
  }
  this->Layer->ReleaseGraphicsResources(renWin);
  this->Layer->SetWrapS(vtkTextureObject::ClampToEdge);
  this->Layer->SetWrapT(vtkTextureObject::ClampToEdge);
  this->Layer->SetMinificationFilter(vtkTextureObject::Nearest);
  this->Layer->SetMagnificationFilter(vtkTextureObject::Nearest);
  this->Layer->SetInternalFormat(GL_RGBA32F);
  this->Layer->SetFormat(GL_RGBA);
  this->Layer->SetDataType(GL_FLOAT);
  this->Layer->Allocate2D(lw, lh, 4, VTK_FLOAT);
  this->LayerSize[0] = lw;
  this->LayerSize[1] = lh;
  return true;
}

//------------------------------------------------------------------------------
void vtkMiniBayCloudMapper::Internals::MarchIntoLayer(
  vtkOpenGLRenderWindow* renWin, int lw, int lh)
{
  vtkOpenGLState* ostate = renWin->GetState();
  if (!this->Framebuffer)
  {
    this->Framebuffer = vtkOpenGLFramebufferObject::New();
  }
  this->Framebuffer->SetContext(renWin);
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
  this->Framebuffer->Bind(GL_FRAMEBUFFER);
  this->Framebuffer->AddColorAttachment(0, this->Layer);
  this->Framebuffer->ActivateDrawBuffer(0);
  ostate->vtkglViewport(0, 0, lw, lh);
  ostate->vtkglDisable(GL_SCISSOR_TEST);
  ostate->vtkglDisable(GL_DEPTH_TEST);
  ostate->vtkglDisable(GL_CULL_FACE);
  ostate->vtkglDepthMask(GL_FALSE);
  if (this->Accumulated == 1)
  {
    ostate->vtkglClearColor(0.0, 0.0, 0.0, 0.0);
    ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
  }
  // layer = layer (1 - 1/n) + frame / n: the running mean of n frames.
  ostate->vtkglEnable(GL_BLEND);
  const float weight = 1.0f / static_cast<float>(this->Accumulated);
  glBlendColor(0.0f, 0.0f, 0.0f, weight);
  ostate->vtkglBlendFuncSeparate(
    GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA, GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA);
  this->Quad->Render();
  glBlendColor(0.0f, 0.0f, 0.0f, 0.0f);
  this->Framebuffer->RemoveColorAttachment(0);
  ostate->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
void vtkMiniBayCloudMapper::Internals::CompositeLayer(vtkRenderer* ren,
  vtkOpenGLRenderWindow* renWin, const int size[2], const int low[2], int factor)
{
  vtkShaderProgram* up = this->Upsample->Program;
  renWin->GetShaderCache()->ReadyShaderProgram(up);
  this->Layer->Activate();
  up->SetUniformi("cloudTex", this->Layer->GetTextureUnit());
  up->SetUniformi("depthTex", this->Depth->GetTextureUnit());
  up->SetUniform2i("viewportSize", size);
  up->SetUniform2i("lowSize", low);
  up->SetUniformf("pixelScale", static_cast<float>(factor));
  double range[2];
  ren->GetActiveCamera()->GetClippingRange(range);
  const float clip[2] = { static_cast<float>(range[0]), static_cast<float>(range[1]) };
  up->SetUniform2f("clipRange", clip);
  up->SetUniformi("parallelProjection", ren->GetActiveCamera()->GetParallelProjection() ? 1 : 0);
  up->SetUniformf("depthTolerance", 0.05f);
  DrawPremultipliedOver(renWin->GetState(), [this]() { this->Upsample->Render(); });
  this->Layer->Deactivate();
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
void vtkMiniBayCloudMapper::SetSteps(int steps)
{
  const minibay::Parameter& p = minibay::CloudMapperParameters::Steps;
  steps = std::min(std::max(steps, p.IntMin()), p.IntMax());
  this->SetStepFraction(2.0 / steps);
}

int vtkMiniBayCloudMapper::GetSteps() const
{
  return this->StepFraction > 0.0 ? static_cast<int>(std::lround(2.0 / this->StepFraction)) : 0;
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
  return image;
}

//------------------------------------------------------------------------------
minibay::CloudMarchSettings vtkMiniBayCloudMapper::GetMarchSettings() const
{
  minibay::CloudMarchSettings s;
  s.BoundsShape = this->BoundsShape;
  s.ReferenceLength = this->ReferenceLength;
  std::copy(this->WholeExtent, this->WholeExtent + 6, s.WholeExtent);
  std::copy(this->PieceExtent, this->PieceExtent + 6, s.PieceExtent);
  s.ClampColorToOpacity = this->ClampColorToOpacity;
  s.StepFraction = this->StepFraction;
  s.MaximumNumberOfSteps = this->MaximumNumberOfSteps;
  s.OpacityThreshold = this->OpacityThreshold;
  s.Extinction = this->Extinction;
  s.UseOpacityPerVoxel = this->UseOpacityPerVoxel;
  s.OpacityPerVoxel = this->OpacityPerVoxel;
  std::copy(this->CloudColor, this->CloudColor + 3, s.CloudColor);
  std::copy(this->SkyColor, this->SkyColor + 3, s.SkyColor);
  s.Ambient = this->Ambient;
  s.LightingMode = this->LightingMode;
  s.LightOffset = this->LightOffset;
  s.ShadowDensityRange = this->ShadowDensityRange;
  s.LightSteps = this->LightSteps;
  s.LightMarchLength = this->LightMarchLength;
  s.ForwardG = this->ForwardG;
  s.BackwardG = this->BackwardG;
  s.ForwardWeight = this->ForwardWeight;
  s.ScatterOctaves = this->ScatterOctaves;
  s.Dithering = this->Dithering;
  s.DitherFrame = this->DitherFrame;
  return s;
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
  // The scene as the march sees it: grid, volume, camera, viewport, sun.
  minibay::CloudMarchScene scene;
  image->GetExtent(scene.Extent);
  vtkMatrix4x4::DeepCopy(scene.IndexToPhysical, image->GetIndexToPhysicalMatrix());
  vtkMatrix4x4::DeepCopy(scene.PhysicalToIndex, image->GetPhysicalToIndexMatrix());
  vtkMatrix4x4::DeepCopy(scene.ModelToWorld, vol->GetMatrix());
  int vpSize[2], vpOrigin[2];
  ren->GetTiledSizeAndOrigin(&vpSize[0], &vpSize[1], &vpOrigin[0], &vpOrigin[1]);
  scene.Viewport[0] = vpOrigin[0];
  scene.Viewport[1] = vpOrigin[1];
  scene.Viewport[2] = vpSize[0];
  scene.Viewport[3] = vpSize[1];
  vtkMatrix4x4::DeepCopy(scene.WorldToNdc,
    ren->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
      ren->GetTiledAspectRatio(), -1.0, 1.0));
  // The sun: the renderer's first switched-on directional light.
  scene.SunRadiance[0] = scene.SunRadiance[1] = scene.SunRadiance[2] = 1.0;
  if (vtkLight* light = vtkMiniBaySun::FindSunLight(ren, scene.SunDir))
  {
    const double* color = light->GetDiffuseColor();
    for (int k = 0; k < 3; ++k)
    {
      scene.SunRadiance[k] = color[k] * light->GetIntensity();
    }
  }
  std::string error;
  if (!minibay::ComputeCloudMarch(this->GetMarchSettings(), scene, p, error))
  {
    vtkErrorMacro(<< error);
    return false;
  }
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

  // The empty-space skipping blocks (MiniBayCloudMarch).
  int nb[3];
  minibay::CloudOccupancyDims(dims, nb);
  std::vector<unsigned char> occupancy = minibay::CloudOccupancy(values.data(), dims);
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

  // Shader program (a failed compile is reported once per source change).
  const char* fs =
    this->FragmentShaderCode.empty() ? MiniBayCloudFS : this->FragmentShaderCode.c_str();
  const Internals::QuadState quad = in.ReadyQuad(renWin, fs);
  if (quad == Internals::QuadFailed)
  {
    vtkErrorMacro("The cloud fragment shader failed to compile or link; clouds are not drawn.");
    // Leave no GL error behind from the failed compile (bounded: a lost
    // context may report errors forever).
    for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i)
    {
    }
  }
  if (quad != Internals::QuadReady || !this->UploadDensity(ren, image))
  {
    return;
  }
  in.ReadyNoise(renWin);
  in.CopyDepth(renWin, p.Viewport);

  const bool layered =
    (this->ReductionFactor > 1 || this->Accumulate) && this->FragmentShaderCode.empty();
  // The frame's dither index: DitherFrame, plus its place in a still average.
  int step = 0;
  if (layered)
  {
    p.FragOrigin[0] = p.FragOrigin[1] = 0.0;
    p.PixelScale = this->ReductionFactor;
    step = this->StartLayerFrame(ren, vol, &p);
  }
  else
  {
    in.Accumulated = 1;
    in.Sequence = 1;
    in.LastKey.clear();
  }
  in.DrawnDitherFrame = this->DitherFrame + (this->AutoAdvanceDither ? step : 0);
  p.DitherOffset = minibay::CloudDitherOffset(in.DrawnDitherFrame);
  in.BindMarch(renWin, ren, p);
  if (layered)
  {
    this->RenderLayered(ren, &p);
  }
  else
  {
    // Premultiplied color over what is drawn; the cloud writes no depth.
    DrawPremultipliedOver(renWin->GetState(), [&in]() { in.Quad->Render(); });
  }
  in.UnbindMarch();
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

int vtkMiniBayCloudMapper::GetDrawnDitherFrame() const
{
  return this->Internal->DrawnDitherFrame;
}

//------------------------------------------------------------------------------
int vtkMiniBayCloudMapper::StartLayerFrame(vtkRenderer* ren, vtkVolume* vol, const void* params)
{
  const MarchParameters& p = *static_cast<const MarchParameters*>(params);
  auto* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  Internals& in = *this->Internal;
  const int f = this->ReductionFactor;
  const int low[2] = { (p.Viewport[2] + f - 1) / f, (p.Viewport[3] + f - 1) / f };
  const bool fresh = in.ReadyLayer(renWin, low[0], low[1]);

  // What this frame's rays depend on; the same key as the last frame lets it
  // join the average. The dither offset is left out on purpose.
  std::vector<unsigned char> key;
  if (this->Accumulate)
  {
    const vtkMTimeType times[4] = { this->GetMTime(), vol->GetMTime(),
      this->GetInput() ? this->GetInput()->GetMTime() : 0,
      static_cast<vtkMTimeType>(f) };
    key = AccumulationKey(p, times);
  }
  const bool join = this->Accumulate && !fresh && in.Accumulated > 0 && key == in.LastKey;
  in.Accumulated = join ? std::min(in.Accumulated + 1, this->MaximumAccumulatedFrames) : 1;
  // Frames since the average started (the running mean keeps going past the
  // maximum): the next dither step.
  in.Sequence = join ? in.Sequence + 1 : 1;
  in.LastKey = key;
  return in.Sequence - 1;
}

//------------------------------------------------------------------------------
void vtkMiniBayCloudMapper::RenderLayered(vtkRenderer* ren, const void* params)
{
  const MarchParameters& p = *static_cast<const MarchParameters*>(params);
  auto* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  Internals& in = *this->Internal;
  const int f = this->ReductionFactor;
  const int size[2] = { p.Viewport[2], p.Viewport[3] };
  const int low[2] = { (size[0] + f - 1) / f, (size[1] + f - 1) / f };
  in.MarchIntoLayer(renWin, low[0], low[1]);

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
  in.CompositeLayer(ren, renWin, size, low, f);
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
  os << indent << "UseOpacityPerVoxel: " << this->UseOpacityPerVoxel << "\n";
  os << indent << "OpacityPerVoxel: " << this->OpacityPerVoxel << "\n";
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
  os << indent << "DrawnDitherFrame: " << this->Internal->DrawnDitherFrame << "\n";
  os << indent << "ReductionFactor: " << this->ReductionFactor << "\n";
  os << indent << "Accumulate: " << this->Accumulate << "\n";
  os << indent << "MaximumAccumulatedFrames: " << this->MaximumAccumulatedFrames << "\n";
  os << indent << "FragmentShaderCode: " << (this->FragmentShaderCode.empty() ? "(built-in)" : "(user)")
     << "\n";
}
