// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayStylizedMapper.h"

#include "vtkMiniBayStylizedShading.h"

#include <vtkObjectFactory.h>
#include <vtkOpenGLHelper.h>
#include <vtkRenderer.h>
#include <vtkShader.h>

vtkStandardNewMacro(vtkMiniBayStylizedMapper);

//------------------------------------------------------------------------------
vtkMiniBayStylizedMapper::vtkMiniBayStylizedMapper()
  : Shading(vtkSmartPointer<vtkMiniBayStylizedShading>::New())
{
}

//------------------------------------------------------------------------------
vtkMiniBayStylizedMapper::~vtkMiniBayStylizedMapper() = default;

//------------------------------------------------------------------------------
void vtkMiniBayStylizedMapper::SetShading(vtkMiniBayStylizedShading* shading)
{
  vtkSmartPointer<vtkMiniBayStylizedShading> s = shading;
  if (!s)
  {
    s = vtkSmartPointer<vtkMiniBayStylizedShading>::New();
  }
  if (s != this->Shading)
  {
    this->Shading = s;
    this->Modified(); // a new shading may need another shader
  }
}

//------------------------------------------------------------------------------
void vtkMiniBayStylizedMapper::SetStyle(int style)
{
  // The shading's time stamp triggers the rebuild; the mapper's own MTime is
  // left alone so that uniform-only changes never rebuild shaders.
  this->Shading->SetStyle(style);
}

//------------------------------------------------------------------------------
int vtkMiniBayStylizedMapper::GetStyle() const
{
  return this->Shading->GetStyle();
}

//------------------------------------------------------------------------------
void vtkMiniBayStylizedMapper::RenderPiece(vtkRenderer* ren, vtkActor* act)
{
  if (!this->Program.Fallback && this->Shading->NeedsScreenPass(ren, act))
  {
    this->Shading->RenderScreenPass(ren, act, [&]() { this->Superclass::RenderPiece(ren, act); });
  }
  else
  {
    this->Superclass::RenderPiece(ren, act);
  }
}

//------------------------------------------------------------------------------
void vtkMiniBayStylizedMapper::ReplaceShaderValues(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act)
{
  if (!this->Program.Fallback)
  {
    const primitiveInfo& info = this->PrimitiveInfo[this->LastBoundBO];
    this->Shading->ReplaceShaderValues(
      this->Program, shaders, ren, info.LastLightComplexity, info.LastLightCount);
  }
  this->Superclass::ReplaceShaderValues(shaders, ren, act);
  if (!this->Program.Fallback)
  {
    this->Shading->FinishShaderValues(this->Program, shaders);
  }
}

//------------------------------------------------------------------------------
bool vtkMiniBayStylizedMapper::GetNeedToRebuildShaders(
  vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act)
{
  if (this->Superclass::GetNeedToRebuildShaders(cellBO, ren, act))
  {
    return true;
  }
  return this->Shading->NeedToRebuild(this->Program, cellBO.ShaderSourceTime.GetMTime(), ren);
}

//------------------------------------------------------------------------------
void vtkMiniBayStylizedMapper::UpdateShaders(
  vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act)
{
  this->LastBoundBO = &cellBO;
  this->Shading->PrepareProgram(
    this->Program, ren, [&]() { return this->GetNeedToRebuildShaders(cellBO, ren, act); },
    [&](std::map<vtkShader::Type, vtkShader*>& shaders) { this->BuildShaders(shaders, ren, act); });
  this->Superclass::UpdateShaders(cellBO, ren, act);
}

//------------------------------------------------------------------------------
void vtkMiniBayStylizedMapper::SetMapperShaderParameters(
  vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act)
{
  this->Superclass::SetMapperShaderParameters(cellBO, ren, act);
  if (!this->Program.Fallback)
  {
    this->Shading->SetShaderParameters(this->Program, cellBO.Program, ren);
  }
}

//------------------------------------------------------------------------------
void vtkMiniBayStylizedMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Shading->ReleaseGraphicsResources(window);
  this->Superclass::ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
void vtkMiniBayStylizedMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ShaderFallback: " << (this->Program.Fallback ? "on" : "off") << "\n";
  os << indent << "ShaderBuildCount: " << this->Program.BuildCount << "\n";
  os << indent << "Shading:\n";
  this->Shading->PrintSelf(os, indent.GetNextIndent());
}
