// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayAtmosphere.h"

#include "vtkMiniBayCloudShadowMap.h"
#include "vtkMiniBaySun.h"

#include "vtkCamera.h"
#include "vtkInformation.h"
#include "vtkInformationObjectBaseKey.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkMiniBayAtmosphere);
vtkInformationKeyMacro(vtkMiniBayAtmosphere, ATMOSPHERE, ObjectBase);

//------------------------------------------------------------------------------
vtkMiniBayAtmosphere::vtkMiniBayAtmosphere()
  : ShadowMap(vtkSmartPointer<vtkMiniBayCloudShadowMap>::New())
{
}

//------------------------------------------------------------------------------
vtkMiniBayAtmosphere::~vtkMiniBayAtmosphere() = default;

//------------------------------------------------------------------------------
void vtkMiniBayAtmosphere::SetShadowMap(vtkMiniBayCloudShadowMap* map)
{
  vtkSmartPointer<vtkMiniBayCloudShadowMap> m = map;
  if (!m)
  {
    m = vtkSmartPointer<vtkMiniBayCloudShadowMap>::New();
  }
  if (m != this->ShadowMap)
  {
    this->ShadowMap = m;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
double vtkMiniBayAtmosphere::ComputeHazeFactor(double distance, double zEye, double z) const
{
  if (!this->Haze || !(distance > 0.0))
  {
    return 0.0;
  }
  const double k = this->HazeHeightFalloff;
  double tau = this->HazeDensity * distance;
  if (k > 0.0)
  {
    const double kdz = k * (z - zEye);
    const double mean = std::abs(kdz) > 1e-4 ? (1.0 - std::exp(-kdz)) / kdz : 1.0 - 0.5 * kdz;
    tau *= std::exp(-k * zEye) * mean;
  }
  return 1.0 - std::exp(-tau);
}

//------------------------------------------------------------------------------
void vtkMiniBayAtmosphere::SetOnRenderer(vtkRenderer* ren, vtkMiniBayAtmosphere* atmosphere)
{
  if (!ren)
  {
    return;
  }
  if (atmosphere)
  {
    ren->GetInformation()->Set(ATMOSPHERE(), atmosphere);
  }
  else
  {
    ren->GetInformation()->Remove(ATMOSPHERE());
  }
  ren->Modified();
}

//------------------------------------------------------------------------------
vtkMiniBayAtmosphere* vtkMiniBayAtmosphere::GetFromRenderer(vtkRenderer* ren)
{
  if (!ren || !ren->GetInformation())
  {
    return nullptr;
  }
  return vtkMiniBayAtmosphere::SafeDownCast(ren->GetInformation()->Get(ATMOSPHERE()));
}

//------------------------------------------------------------------------------
vtkMiniBayAtmosphere* vtkMiniBayAtmosphere::GetOrCreate(vtkRenderer* ren)
{
  if (!ren)
  {
    return nullptr;
  }
  vtkMiniBayAtmosphere* found = GetFromRenderer(ren);
  if (!found)
  {
    vtkNew<vtkMiniBayAtmosphere> created;
    SetOnRenderer(ren, created);
    found = created;
  }
  return found;
}

//------------------------------------------------------------------------------
void vtkMiniBayAtmosphere::RequestHaze(const void* owner, bool on, double density,
  const double color[3], double heightFalloff)
{
  this->HazeRequests.erase(std::remove_if(this->HazeRequests.begin(), this->HazeRequests.end(),
                             [owner](const HazeRequest& r) { return r.Owner == owner; }),
    this->HazeRequests.end());
  if (on)
  {
    this->HazeRequests.push_back(
      HazeRequest{ owner, density, { color[0], color[1], color[2] }, heightFalloff });
  }
  this->ApplyHazeRequests();
}

//------------------------------------------------------------------------------
void vtkMiniBayAtmosphere::RemoveHazeRequest(const void* owner)
{
  const double none[3] = { 0, 0, 0 };
  this->RequestHaze(owner, false, 0.0, none, 0.0);
}

//------------------------------------------------------------------------------
void vtkMiniBayAtmosphere::ApplyHazeRequests()
{
  if (this->HazeRequests.empty())
  {
    this->SetHaze(false);
    return;
  }
  const HazeRequest& last = this->HazeRequests.back();
  this->SetHaze(true);
  this->SetHazeDensity(last.Density);
  this->SetHazeColor(last.Color[0], last.Color[1], last.Color[2]);
  this->SetHazeHeightFalloff(last.HeightFalloff);
}

//------------------------------------------------------------------------------
int vtkMiniBayAtmosphere::PrepareFeatures(vtkRenderer* ren)
{
  vtkMiniBayAtmosphere* self = GetFromRenderer(ren);
  if (!self)
  {
    return 0;
  }
  int features = 0;
  if (self->CloudShadows && self->ShadowMap->GetNumberOfVolumes() > 0 &&
    self->ShadowMap->Update(ren))
  {
    features |= SHADOWS;
  }
  if (self->Haze)
  {
    features |= HAZE;
  }
  return features;
}

//------------------------------------------------------------------------------
std::string vtkMiniBayAtmosphere::GetSurfaceDeclarations(int features)
{
  std::string s;
  if (features & SHADOWS)
  {
    s += "// MiniBay cloud shadows (vtkMiniBayAtmosphere): transmittance toward the sun.\n"
         "uniform sampler2D mbShadowMap;\n"
         "uniform vec4 mbShadowU; // view coordinates -> map u\n"
         "uniform vec4 mbShadowV; // view coordinates -> map v\n"
         "uniform float mbShadowStrength;\n"
         "uniform int mbShadowLight; // the sun's light index, -1 for none\n"
         "float mbShadowAt(vec3 vc)\n"
         "{\n"
         "  vec4 p = vec4(vc, 1.0);\n"
         "  vec2 uv = vec2(dot(mbShadowU, p), dot(mbShadowV, p));\n"
         "  if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) { return 1.0; }\n"
         "  return mix(1.0, texture(mbShadowMap, uv).r, mbShadowStrength);\n"
         "}\n";
  }
  if (features & HAZE)
  {
    s += "// MiniBay haze (vtkMiniBayAtmosphere): f = 1 - exp(-tau) along the view ray.\n"
         "uniform float mbHazeDensity;\n"
         "uniform vec3 mbHazeColor;\n"
         "uniform float mbHazeFalloff;\n"
         "uniform vec4 mbHazeZ;   // view coordinates -> world z\n"
         "uniform float mbHazeEyeZ;\n"
         "vec3 mbApplyHaze(vec3 c, vec3 vc)\n"
         "{\n"
         "  float tau = mbHazeDensity * length(vc);\n"
         "  if (mbHazeFalloff > 0.0)\n"
         "  {\n"
         "    float kdz = mbHazeFalloff * (dot(mbHazeZ, vec4(vc, 1.0)) - mbHazeEyeZ);\n"
         "    float m = abs(kdz) > 1e-4 ? (1.0 - exp(-kdz)) / kdz : 1.0 - 0.5 * kdz;\n"
         "    tau *= exp(-mbHazeFalloff * mbHazeEyeZ) * m;\n"
         "  }\n"
         "  return mix(c, mbHazeColor, 1.0 - exp(-tau));\n"
         "}\n";
  }
  return s;
}

//------------------------------------------------------------------------------
std::string vtkMiniBayAtmosphere::GetSurfaceShadowCode(int features)
{
  return (features & SHADOWS) ? "  float mbShadowT = mbShadowAt(vertexVC.xyz);\n" : "";
}

//------------------------------------------------------------------------------
std::string vtkMiniBayAtmosphere::GetSurfaceHazeCode(int features)
{
  return (features & HAZE)
    ? "  gl_FragData[0].rgb = mbApplyHaze(gl_FragData[0].rgb, vertexVC.xyz);\n"
    : "";
}

//------------------------------------------------------------------------------
std::string vtkMiniBayAtmosphere::GetLightFactor(int features, int light)
{
  if (!(features & SHADOWS))
  {
    return "1.0";
  }
  return "(mbShadowLight == " + std::to_string(light) + " ? mbShadowT : 1.0)";
}

//------------------------------------------------------------------------------
void vtkMiniBayAtmosphere::SetSurfaceUniforms(
  vtkShaderProgram* program, vtkRenderer* ren, int features)
{
  vtkMiniBayAtmosphere* self = GetFromRenderer(ren);
  if (!self || !program || !features)
  {
    return;
  }
  if ((features & SHADOWS) && program->IsUniformUsed("mbShadowMap"))
  {
    auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
    vtkTextureObject* texture = self->ShadowMap->GetTexture(window);
    double d[3];
    int light = -1;
    vtkMiniBaySun::FindSunLight(ren, d, &light);
    if (texture)
    {
      texture->Activate();
      program->SetUniformi("mbShadowMap", texture->GetTextureUnit());
    }
    float u[4], v[4];
    self->ShadowMap->GetViewToTexture(ren, u, v);
    program->SetUniform4f("mbShadowU", u);
    program->SetUniform4f("mbShadowV", v);
    program->SetUniformf("mbShadowStrength",
      texture ? static_cast<float>(self->ShadowStrength) : 0.0f);
    program->SetUniformi("mbShadowLight", light);
  }
  if ((features & HAZE) && program->IsUniformUsed("mbHazeDensity"))
  {
    program->SetUniformf("mbHazeDensity", static_cast<float>(self->HazeDensity));
    const float c[3] = { static_cast<float>(self->HazeColor[0]),
      static_cast<float>(self->HazeColor[1]), static_cast<float>(self->HazeColor[2]) };
    program->SetUniform3f("mbHazeColor", c);
    program->SetUniformf("mbHazeFalloff", static_cast<float>(self->HazeHeightFalloff));
    vtkCamera* cam = ren->GetActiveCamera();
    double viewToWorld[16];
    vtkMatrix4x4::Invert(*cam->GetModelViewTransformMatrix()->Element, viewToWorld);
    const float z[4] = { static_cast<float>(viewToWorld[8]), static_cast<float>(viewToWorld[9]),
      static_cast<float>(viewToWorld[10]), static_cast<float>(viewToWorld[11]) };
    program->SetUniform4f("mbHazeZ", z);
    program->SetUniformf("mbHazeEyeZ", static_cast<float>(cam->GetPosition()[2]));
  }
}

//------------------------------------------------------------------------------
void vtkMiniBayAtmosphere::SetCloudUniforms(
  vtkShaderProgram* program, vtkRenderer* ren, const double center[3])
{
  if (!program || !program->IsUniformUsed("hazeDensity"))
  {
    return;
  }
  vtkMiniBayAtmosphere* self = GetFromRenderer(ren);
  const bool on = self && self->Haze;
  program->SetUniformf("hazeDensity", on ? static_cast<float>(self->HazeDensity) : 0.0f);
  const float c[3] = { on ? static_cast<float>(self->HazeColor[0]) : 0.0f,
    on ? static_cast<float>(self->HazeColor[1]) : 0.0f,
    on ? static_cast<float>(self->HazeColor[2]) : 0.0f };
  program->SetUniform3f("hazeColor", c);
  program->SetUniformf("hazeFalloff", on ? static_cast<float>(self->HazeHeightFalloff) : 0.0f);
  const double* eye = ren->GetActiveCamera()->GetPosition();
  const float e[3] = { static_cast<float>(eye[0] - center[0]),
    static_cast<float>(eye[1] - center[1]), static_cast<float>(eye[2] - center[2]) };
  program->SetUniform3f("hazeEye", e);
  program->SetUniformf("hazeCenterZ", static_cast<float>(center[2]));
  program->SetUniformf("hazeEyeZ", static_cast<float>(eye[2]));
}

//------------------------------------------------------------------------------
void vtkMiniBayAtmosphere::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CloudShadows: " << (this->CloudShadows ? "on" : "off") << "\n";
  os << indent << "ShadowStrength: " << this->ShadowStrength << "\n";
  os << indent << "Haze: " << (this->Haze ? "on" : "off") << "\n";
  os << indent << "HazeDensity: " << this->HazeDensity << "\n";
  os << indent << "HazeColor: (" << this->HazeColor[0] << ", " << this->HazeColor[1] << ", "
     << this->HazeColor[2] << ")\n";
  os << indent << "HazeHeightFalloff: " << this->HazeHeightFalloff << "\n";
  os << indent << "ShadowMap:\n";
  this->ShadowMap->PrintSelf(os, indent.GetNextIndent());
}
