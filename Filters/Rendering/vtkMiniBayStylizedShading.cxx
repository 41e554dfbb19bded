// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayStylizedShading.h"

#include "MiniBayStylizedDec.h"
#include "MiniBayStylizedImpl.h"
#include "MiniBayStylizedScreenFS.h"
#include "vtkMiniBayAtmosphere.h"

#include <vtkActor.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLQuadHelper.h>
#include <vtkOpenGLRenderUtilities.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtk_glew.h>
#include <vtkRenderer.h>
#include <vtkShaderProgram.h>
#include <vtkTextureObject.h>
#include <vtkWeakPointer.h>
#include <vtkWindow.h>

#include <algorithm>
#include <array>
#include <regex>
#include <sstream>

vtkStandardNewMacro(vtkMiniBayStylizedShading);

namespace
{
constexpr const char* StyleNames[] = { "blinn-phong", "cel", "edge", "outline", "pixel", "stock" };
constexpr int StyleCount = 6;

const char* StyleDefine(int style)
{
  switch (style)
  {
    case vtkMiniBayStylizedShading::CEL:
      return "#define MINIBAY_STYLE_CEL\n";
    case vtkMiniBayStylizedShading::EDGE:
      return "#define MINIBAY_STYLE_EDGE\n";
    case vtkMiniBayStylizedShading::OUTLINE:
      return "#define MINIBAY_STYLE_OUTLINE\n";
    case vtkMiniBayStylizedShading::PIXEL:
      return "#define MINIBAY_STYLE_PIXEL\n";
    default:
      return "#define MINIBAY_STYLE_BLINN_PHONG\n";
  }
}

/**
 * The per-light accumulation for VTK's light complexities: 1 is the
 * headlight (direction (0,0,-1) in view coordinates), 2 directional lights,
 * 3 adds positional lights with attenuation and spot cones. The uniforms are
 * the ones VTK's //VTK::Light::Dec declares for that complexity.
 */
std::string LightCode(int complexity, int count, int features)
{
  std::ostringstream s;
  s << "    vec3 mbL;\n    float mbAtt;\n";
  const int n = complexity == 1 ? 1 : count;
  for (int i = 0; i < n; ++i)
  {
    s << "    mbAtt = 1.0;\n";
    if (complexity == 1)
    {
      s << "    mbL = vec3(0.0, 0.0, 1.0);\n";
    }
    else
    {
      s << "    mbL = -lightDirectionVC" << i << ";\n";
    }
    if (complexity >= 3)
    {
      s << "    if (lightPositional" << i << " == 1)\n"
        << "    {\n"
        << "      vec3 mbToLight = lightPositionVC" << i << " - vertexVC.xyz;\n"
        << "      float mbDist = length(mbToLight);\n"
        << "      mbL = mbToLight / max(mbDist, 1e-20);\n"
        << "      mbAtt = 1.0 / max(1e-20, dot(lightAttenuation" << i
        << ", vec3(1.0, mbDist, mbDist * mbDist)));\n"
        << "      if (lightConeAngle" << i << " <= 90.0)\n"
        << "      {\n"
        << "        float mbCone = dot(-mbL, lightDirectionVC" << i << ");\n"
        << "        mbAtt = mbCone >= cos(radians(lightConeAngle" << i << "))\n"
        << "          ? mbAtt * pow(mbCone, lightExponent" << i << ") : 0.0;\n"
        << "      }\n"
        << "    }\n";
    }
    s << "    {\n"
      << "      vec3 mbLight = mbAtt * lightColor" << i << " * "
      << vtkMiniBayAtmosphere::GetLightFactor(features, i) << ";\n"
      << "      float mbDf = max(0.0, dot(mbN, mbL));\n"
      << "      float mbSf = mbDf > 0.0 ? pow(max(0.0, dot(mbN, normalize(mbL + mbV))), specularPower) : 0.0;\n"
      << "      mbDiffuse += mbDf * mbLight;\n"
      << "      mbSpecular += mbSf * mbLight;\n"
      << "      mbNdotL += mbDf * dot(mbLight, vec3(0.2126, 0.7152, 0.0722));\n"
      << "    }\n";
  }
  return s.str();
}
}

/// The screen pass's GL objects.
struct vtkMiniBayStylizedShading::ScreenPass
{
  vtkSmartPointer<vtkOpenGLFramebufferObject> Framebuffer;
  vtkSmartPointer<vtkTextureObject> Color;
  vtkSmartPointer<vtkTextureObject> Depth;
  std::unique_ptr<vtkOpenGLQuadHelper> Quad;
  int QuadStyle = -1;
  bool Failed = false;
  vtkWeakPointer<vtkWindow> Window; // the context the objects belong to

  /// The object drawn by `draw` into the pass's own w × h image: color
  /// (alpha = coverage) and depth.
  void DrawObject(vtkOpenGLRenderWindow* renWin, int w, int h, const std::function<void()>& draw);
  /// The compositing program for `style` (rebuilt when the style changed).
  vtkShaderProgram* ReadyQuad(vtkOpenGLRenderWindow* renWin, int style);
  /// The object's image composited into the current framebuffer with its depth.
  void Composite(vtkOpenGLState* ostate, const vtkMiniBayStylizedShading& shading,
    vtkShaderProgram* program, int w, int h);
};

//------------------------------------------------------------------------------
void vtkMiniBayStylizedShading::ScreenPass::DrawObject(
  vtkOpenGLRenderWindow* renWin, int w, int h, const std::function<void()>& draw)
{
  if (!this->Color)
  {
    this->Color = vtkSmartPointer<vtkTextureObject>::New();
    this->Color->SetContext(renWin);
    this->Color->SetMinificationFilter(vtkTextureObject::Nearest);
    this->Color->SetMagnificationFilter(vtkTextureObject::Nearest);
    this->Color->SetWrapS(vtkTextureObject::ClampToEdge);
    this->Color->SetWrapT(vtkTextureObject::ClampToEdge);
    this->Color->Allocate2D(w, h, 4, VTK_UNSIGNED_CHAR);
    this->Depth = vtkSmartPointer<vtkTextureObject>::New();
    this->Depth->SetContext(renWin);
    this->Depth->SetMinificationFilter(vtkTextureObject::Nearest);
    this->Depth->SetMagnificationFilter(vtkTextureObject::Nearest);
    this->Depth->AllocateDepth(w, h, vtkTextureObject::Float32);
    this->Framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    this->Framebuffer->SetContext(renWin);
  }
  this->Color->Resize(w, h);
  this->Depth->Resize(w, h);

  vtkOpenGLState* ostate = renWin->GetState();
  ostate->PushFramebufferBindings();
  this->Framebuffer->Bind();
  this->Framebuffer->AddColorAttachment(0, this->Color);
  this->Framebuffer->AddDepthAttachment(this->Depth);
  this->Framebuffer->ActivateDrawBuffers(1);
  {
    vtkOpenGLState::ScopedglViewport viewport(ostate);
    vtkOpenGLState::ScopedglScissor scissor(ostate);
    vtkOpenGLState::ScopedglClearColor clearColor(ostate);
    vtkOpenGLState::ScopedglDepthMask depthMask(ostate);
    vtkOpenGLState::ScopedglEnableDisable blend(ostate, GL_BLEND);
    ostate->vtkglViewport(0, 0, w, h);
    ostate->vtkglScissor(0, 0, w, h);
    ostate->vtkglClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    ostate->vtkglDepthMask(GL_TRUE);
    ostate->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    ostate->vtkglDisable(GL_BLEND);
    draw();
  }
  ostate->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
vtkShaderProgram* vtkMiniBayStylizedShading::ScreenPass::ReadyQuad(
  vtkOpenGLRenderWindow* renWin, int style)
{
  if (this->Quad && this->QuadStyle != style)
  {
    this->Quad->ReleaseGraphicsResources(renWin);
    this->Quad.reset();
  }
  if (!this->Quad)
  {
    std::string fs = MiniBayStylizedScreenFS;
    vtkShaderProgram::Substitute(fs, "//VTK::System::Dec",
      std::string("//VTK::System::Dec\n") + StyleDefine(style));
    this->Quad.reset(new vtkOpenGLQuadHelper(
      renWin, vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(), fs.c_str(), ""));
    this->QuadStyle = style;
  }
  else
  {
    renWin->GetShaderCache()->ReadyShaderProgram(this->Quad->Program);
  }
  return this->Quad->Program;
}

//------------------------------------------------------------------------------
void vtkMiniBayStylizedShading::ScreenPass::Composite(vtkOpenGLState* ostate,
  const vtkMiniBayStylizedShading& shading, vtkShaderProgram* program, int w, int h)
{
  this->Color->Activate();
  this->Depth->Activate();
  program->SetUniformi("mbColorTexture", this->Color->GetTextureUnit());
  program->SetUniformi("mbDepthTexture", this->Depth->GetTextureUnit());
  const int size[2] = { w, h };
  program->SetUniform2i("mbImageSize", size);
  if (shading.Style == PIXEL)
  {
    program->SetUniformi("mbPixelSize", shading.PixelSize);
  }
  else
  {
    program->SetUniformf("mbEdgeThreshold", static_cast<float>(shading.EdgeThreshold));
    program->SetUniformi("mbEdgeWidth", shading.EdgeWidth);
    const float c[3] = { static_cast<float>(shading.EdgeColor[0]),
      static_cast<float>(shading.EdgeColor[1]), static_cast<float>(shading.EdgeColor[2]) };
    program->SetUniform3f("mbEdgeColor", c);
  }
  {
    vtkOpenGLState::ScopedglEnableDisable depthTest(ostate, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglDepthMask depthMask(ostate);
    vtkOpenGLState::ScopedglDepthFunc depthFunc(ostate);
    ostate->vtkglEnable(GL_DEPTH_TEST);
    ostate->vtkglDepthMask(GL_TRUE);
    ostate->vtkglDepthFunc(GL_LEQUAL);
    this->Quad->Render();
  }
  this->Depth->Deactivate();
  this->Color->Deactivate();
}

//------------------------------------------------------------------------------
vtkMiniBayStylizedShading::vtkMiniBayStylizedShading()
  : Pass(new ScreenPass)
{
  this->ShaderTime.Modified();
}

//------------------------------------------------------------------------------
vtkMiniBayStylizedShading::~vtkMiniBayStylizedShading()
{
  // GL objects need their context; mappers release them first
  // (ReleaseGraphicsResources). If the window is still alive, free them in it.
  if (this->Pass->Window)
  {
    this->ReleaseGraphicsResources(this->Pass->Window);
  }
}

//------------------------------------------------------------------------------
void vtkMiniBayStylizedShading::SetStyle(int style)
{
  if (style < 0 || style >= StyleCount)
  {
    vtkErrorMacro("SetStyle: unknown style " << style << " (expected 0 to " << StyleCount - 1
                                             << "); keeping " << GetStyleName(this->Style));
    return;
  }
  if (style != this->Style)
  {
    this->Style = style;
    this->ShaderTime.Modified();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
const char* vtkMiniBayStylizedShading::GetStyleName(int style)
{
  return style >= 0 && style < StyleCount ? StyleNames[style] : "unknown";
}

//------------------------------------------------------------------------------
int vtkMiniBayStylizedShading::GetStyleFromName(const std::string& name)
{
  for (int i = 0; i < StyleCount; ++i)
  {
    if (name == StyleNames[i])
    {
      return i;
    }
  }
  return -1;
}

//------------------------------------------------------------------------------
void vtkMiniBayStylizedShading::SetCelThresholds(double t0, double t1, double t2)
{
  const double t[3] = { std::clamp(t0, 0.0, 1.0), std::clamp(t1, 0.0, 1.0),
    std::clamp(t2, 0.0, 1.0) };
  if (!(t[0] > t[1] && t[1] > t[2]))
  {
    vtkErrorMacro("SetCelThresholds: thresholds must decrease strictly (t0 > t1 > t2), got ("
      << t0 << ", " << t1 << ", " << t2 << "); keeping the previous ones");
    return;
  }
  if (!std::equal(t, t + 3, this->CelThresholds))
  {
    std::copy(t, t + 3, this->CelThresholds);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkMiniBayStylizedShading::SetCelFactors(double f0, double f1, double f2, double f3)
{
  const double f[4] = { std::clamp(f0, 0.0, 2.0), std::clamp(f1, 0.0, 2.0),
    std::clamp(f2, 0.0, 2.0), std::clamp(f3, 0.0, 2.0) };
  if (!std::equal(f, f + 4, this->CelFactors))
  {
    std::copy(f, f + 4, this->CelFactors);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkMiniBayStylizedShading::SetOutlineRange(double edge0, double edge1)
{
  edge0 = std::clamp(edge0, 0.0, 1.0);
  edge1 = std::clamp(edge1, 0.0, 1.0);
  if (!(edge0 < edge1))
  {
    vtkErrorMacro("SetOutlineRange: edge0 must be below edge1, got ("
      << edge0 << ", " << edge1 << "); keeping the previous range");
    return;
  }
  if (edge0 != this->OutlineRange[0] || edge1 != this->OutlineRange[1])
  {
    this->OutlineRange[0] = edge0;
    this->OutlineRange[1] = edge1;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkMiniBayStylizedShading::SetCustomFragmentCode(const std::string& code)
{
  if (code != this->CustomFragmentCode)
  {
    this->CustomFragmentCode = code;
    this->ShaderTime.Modified();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
bool vtkMiniBayStylizedShading::Assign(
  vtkSmartPointer<vtkMiniBayStylizedShading>& held, vtkMiniBayStylizedShading* shading)
{
  vtkSmartPointer<vtkMiniBayStylizedShading> s = shading;
  if (!s)
  {
    s = vtkSmartPointer<vtkMiniBayStylizedShading>::New();
  }
  if (s == held)
  {
    return false;
  }
  held = s;
  return true;
}

//------------------------------------------------------------------------------
void vtkMiniBayStylizedShading::DeepCopy(vtkMiniBayStylizedShading* o)
{
  if (!o || o == this)
  {
    return;
  }
  this->SetStyle(o->Style);
  this->SetCelThresholds(o->CelThresholds);
  this->SetCelFactors(o->CelFactors);
  this->SetEdgeThreshold(o->EdgeThreshold);
  this->SetEdgeWidth(o->EdgeWidth);
  this->SetEdgeColor(o->EdgeColor);
  this->SetOutlineRange(o->OutlineRange[0], o->OutlineRange[1]);
  this->SetOutlineColor(o->OutlineColor);
  this->SetPixelSize(o->PixelSize);
  this->SetCustomFragmentCode(o->CustomFragmentCode);
}

//------------------------------------------------------------------------------
vtkMTimeType vtkMiniBayStylizedShading::GetShaderMTime() const
{
  return this->ShaderTime.GetMTime();
}

//------------------------------------------------------------------------------
void vtkMiniBayStylizedShading::ReplaceShaderValues(ProgramState& state,
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, int lightComplexity,
  int lightCount)
{
  state.Features = vtkMiniBayAtmosphere::PrepareFeatures(ren);
  state.LightComplexity = lightComplexity;
  if (lightComplexity < 1 || shaders.count(vtkShader::Fragment) == 0)
  {
    return;
  }
  if (this->Style == STOCK && !state.Features)
  {
    return; // VTK's own shader, untouched
  }
  vtkShader* fs = shaders[vtkShader::Fragment];
  std::string source = fs->GetSource();
  const int features = state.Features;
  // Each replacement keeps its tag so VTK's own replacement still runs.
  std::string dec = "//VTK::Light::Dec\n" + vtkMiniBayAtmosphere::GetSurfaceDeclarations(features);
  if (this->Style != STOCK)
  {
    dec += std::string(StyleDefine(this->Style)) + MiniBayStylizedDec;
  }
  vtkShaderProgram::Substitute(source, "//VTK::Light::Dec", dec);
  vtkShaderProgram::Substitute(source, "//VTK::UniformFlow::Impl",
    "//VTK::UniformFlow::Impl\n" + vtkMiniBayAtmosphere::GetSurfaceShadowCode(features));
  std::string impl;
  if (this->Style == STOCK)
  {
    impl = vtkMiniBayAtmosphere::GetSurfaceHazeCode(features);
  }
  else
  {
    impl = MiniBayStylizedImpl;
    vtkShaderProgram::Substitute(
      impl, "//MINIBAY::Lights::Impl", LightCode(lightComplexity, lightCount, features));
    vtkShaderProgram::Substitute(impl, "//MINIBAY::Custom::Impl",
      vtkMiniBayAtmosphere::GetSurfaceHazeCode(features) + this->CustomFragmentCode);
  }
  vtkShaderProgram::Substitute(source, "//VTK::Light::Impl", "//VTK::Light::Impl\n" + impl);
  fs->SetSource(source);
}

//------------------------------------------------------------------------------
void vtkMiniBayStylizedShading::FinishShaderValues(
  const ProgramState& state, std::map<vtkShader::Type, vtkShader*> shaders)
{
  // The stock style keeps VTK's lighting code: shadow the sun's light there,
  // in every use of its color after main() begins (declarations come before).
  if (this->Style != STOCK || !(state.Features & vtkMiniBayAtmosphere::SHADOWS) ||
    state.LightComplexity < 1 || shaders.count(vtkShader::Fragment) == 0)
  {
    return;
  }
  vtkShader* fs = shaders[vtkShader::Fragment];
  std::string source = fs->GetSource();
  const size_t main = source.find("void main()");
  if (main == std::string::npos)
  {
    return;
  }
  std::string body = source.substr(main);
  static const std::regex color("\\blightColor([0-9]+)\\b");
  std::string out;
  auto begin = std::sregex_iterator(body.begin(), body.end(), color);
  size_t last = 0;
  for (auto it = begin; it != std::sregex_iterator(); ++it)
  {
    const int light = std::stoi((*it)[1].str());
    out += body.substr(last, static_cast<size_t>(it->position()) - last);
    out += "(" + it->str() + " * " +
      vtkMiniBayAtmosphere::GetLightFactor(state.Features, light) + ")";
    last = static_cast<size_t>(it->position() + it->length());
  }
  out += body.substr(last);
  fs->SetSource(source.substr(0, main) + out);
}

//------------------------------------------------------------------------------
void vtkMiniBayStylizedShading::SetShaderParameters(
  const ProgramState& state, vtkShaderProgram* program, vtkRenderer* ren)
{
  if (!program)
  {
    return;
  }
  vtkMiniBayAtmosphere::SetSurfaceUniforms(program, ren, state.Features);
  const auto f3 = [](const double v[3]) {
    return std::array<float, 3>{ static_cast<float>(v[0]), static_cast<float>(v[1]),
      static_cast<float>(v[2]) };
  };
  // Uniforms the compiler removed (unused by this style) are skipped quietly.
  if (program->IsUniformUsed("mbCelThresholds"))
  {
    program->SetUniform3f("mbCelThresholds", f3(this->CelThresholds).data());
  }
  if (program->IsUniformUsed("mbCelFactors"))
  {
    const float f[4] = { static_cast<float>(this->CelFactors[0]),
      static_cast<float>(this->CelFactors[1]), static_cast<float>(this->CelFactors[2]),
      static_cast<float>(this->CelFactors[3]) };
    program->SetUniform4f("mbCelFactors", f);
  }
  if (program->IsUniformUsed("mbOutlineRange"))
  {
    const float r[2] = { static_cast<float>(this->OutlineRange[0]),
      static_cast<float>(this->OutlineRange[1]) };
    program->SetUniform2f("mbOutlineRange", r);
  }
  if (program->IsUniformUsed("mbOutlineColor"))
  {
    program->SetUniform3f("mbOutlineColor", f3(this->OutlineColor).data());
  }
}

//------------------------------------------------------------------------------
bool vtkMiniBayStylizedShading::NeedToRebuild(
  ProgramState& state, vtkMTimeType built, vtkRenderer* ren) const
{
  const int features = vtkMiniBayAtmosphere::PrepareFeatures(ren);
  if (features != state.SeenFeatures)
  {
    state.SeenFeatures = features;
    state.FeaturesChanged.Modified();
  }
  return built < this->GetShaderMTime() || built < state.FallbackChanged.GetMTime() ||
    built < state.FeaturesChanged.GetMTime();
}

//------------------------------------------------------------------------------
void vtkMiniBayStylizedShading::PrepareProgram(ProgramState& state, vtkRenderer* ren,
  const std::function<bool()>& needRebuild,
  const std::function<void(std::map<vtkShader::Type, vtkShader*>&)>& build)
{
  if (state.Fallback && this->GetShaderMTime() > state.FailedShaderMTime)
  {
    state.Fallback = false;
    state.FallbackChanged.Modified();
  }
  auto* renWin = ren ? vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow()) : nullptr;
  if (state.Fallback || !renWin || !needRebuild())
  {
    return;
  }
  std::map<vtkShader::Type, vtkShader*> shaders;
  for (vtkShader::Type type : { vtkShader::Vertex, vtkShader::Fragment, vtkShader::Geometry })
  {
    vtkShader* shader = vtkShader::New();
    shader->SetType(type);
    shaders[type] = shader;
  }
  build(shaders);
  ++state.BuildCount;
  vtkShaderProgram* program = renWin->GetShaderCache()->ReadyShaderProgram(shaders);
  for (auto& entry : shaders)
  {
    entry.second->Delete();
  }
  if (!program)
  {
    vtkErrorMacro("the '" << GetStyleName(this->Style)
                          << "' shader failed to compile (GLSL log above); drawing with stock "
                             "shading until the style or its custom code changes");
    state.Fallback = true;
    state.FailedShaderMTime = this->GetShaderMTime();
    state.FallbackChanged.Modified();
  }
}

//------------------------------------------------------------------------------
bool vtkMiniBayStylizedShading::NeedsScreenPass(vtkRenderer* ren, vtkActor* actor) const
{
  return this->IsScreenSpace() && !this->Pass->Failed && ren && actor && !ren->GetSelector() &&
    !actor->IsRenderingTranslucentPolygonalGeometry() &&
    vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow()) != nullptr;
}

//------------------------------------------------------------------------------
void vtkMiniBayStylizedShading::RenderScreenPass(
  vtkRenderer* ren, vtkActor* actor, const std::function<void()>& draw)
{
  if (!this->NeedsScreenPass(ren, actor))
  {
    draw();
    return;
  }
  auto* renWin = static_cast<vtkOpenGLRenderWindow*>(ren->GetRenderWindow());
  ScreenPass& pass = *this->Pass;
  pass.Window = renWin;

  int w, h, x, y;
  ren->GetTiledSizeAndOrigin(&w, &h, &x, &y);
  if (w < 1 || h < 1)
  {
    return;
  }
  pass.DrawObject(renWin, w, h, draw);

  // The compositing pass.
  vtkShaderProgram* program = pass.ReadyQuad(renWin, this->Style);
  if (!program || !program->GetCompiled())
  {
    vtkErrorMacro("the " << GetStyleName(this->Style)
                         << " screen pass failed to build; drawing the object without it");
    pass.Failed = true;
    draw();
    return;
  }
  pass.Composite(renWin->GetState(), *this, program, w, h);
}

//------------------------------------------------------------------------------
void vtkMiniBayStylizedShading::ReleaseGraphicsResources(vtkWindow* window)
{
  ScreenPass& pass = *this->Pass;
  if (pass.Quad)
  {
    pass.Quad->ReleaseGraphicsResources(window);
    pass.Quad.reset();
  }
  if (pass.Framebuffer)
  {
    pass.Framebuffer->ReleaseGraphicsResources(window);
    pass.Framebuffer = nullptr;
  }
  if (pass.Color)
  {
    pass.Color->ReleaseGraphicsResources(window);
    pass.Color = nullptr;
  }
  if (pass.Depth)
  {
    pass.Depth->ReleaseGraphicsResources(window);
    pass.Depth = nullptr;
  }
  pass.QuadStyle = -1;
  pass.Failed = false;
  pass.Window = nullptr;
}

//------------------------------------------------------------------------------
void vtkMiniBayStylizedShading::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Style: " << GetStyleName(this->Style) << "\n";
  os << indent << "CelThresholds: " << this->CelThresholds[0] << ", " << this->CelThresholds[1]
     << ", " << this->CelThresholds[2] << "\n";
  os << indent << "CelFactors: " << this->CelFactors[0] << ", " << this->CelFactors[1] << ", "
     << this->CelFactors[2] << ", " << this->CelFactors[3] << "\n";
  os << indent << "EdgeThreshold: " << this->EdgeThreshold << "\n";
  os << indent << "EdgeWidth: " << this->EdgeWidth << "\n";
  os << indent << "EdgeColor: " << this->EdgeColor[0] << ", " << this->EdgeColor[1] << ", "
     << this->EdgeColor[2] << "\n";
  os << indent << "OutlineRange: " << this->OutlineRange[0] << ", " << this->OutlineRange[1]
     << "\n";
  os << indent << "OutlineColor: " << this->OutlineColor[0] << ", " << this->OutlineColor[1]
     << ", " << this->OutlineColor[2] << "\n";
  os << indent << "PixelSize: " << this->PixelSize << "\n";
  os << indent << "CustomFragmentCode: " << (this->CustomFragmentCode.empty() ? "(none)" : "set")
     << "\n";
}
