// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayStylizedHooks
 * @brief   the stylized shading's hooks into an OpenGL polydata mapper, written once
 *
 * vtkMiniBayStylizedHooks<MapperBase> derives from a vtkOpenGLPolyDataMapper
 * (or a subclass of it, such as vtkCompositeMapperHelper2) and overrides the
 * six methods through which vtkMiniBayStylizedShading joins VTK's drawing:
 * RenderPiece (the screen pass of the edge and pixel styles),
 * ReleaseGraphicsResources, ReplaceShaderValues (the GLSL injection),
 * GetNeedToRebuildShaders, UpdateShaders (the compile check and the stock
 * fallback) and SetMapperShaderParameters (the uniforms). Each one delegates
 * to the shading held in `Shading`, with this mapper's own `Program` state.
 *
 * vtkMiniBayStylizedMapper is vtkMiniBayStylizedHooks<vtkOpenGLPolyDataMapper>;
 * the per-block helper of vtkMiniBayStylizedCompositeMapper is
 * vtkMiniBayStylizedHooks<vtkCompositeMapperHelper2>. The template is not
 * wrapped: the wrappers see those classes' VTK bases, and the hooks add no
 * public API of their own.
 *
 * @sa vtkMiniBayStylizedShading, vtkMiniBayStylizedMapper, vtkMiniBayStylizedCompositeMapper
 */
#ifndef vtkMiniBayStylizedHooks_h
#define vtkMiniBayStylizedHooks_h

#include "vtkMiniBayStylizedShading.h" // for the Shading member and ProgramState

#include <vtkOpenGLHelper.h> // for vtkOpenGLHelper
#include <vtkShader.h>       // for vtkShader::Type
#include <vtkSmartPointer.h> // for vtkSmartPointer

#include <map> // for the shader map

class vtkActor;
class vtkRenderer;
class vtkWindow;

template <class MapperBase>
class vtkMiniBayStylizedHooks : public MapperBase
{
public:
  void RenderPiece(vtkRenderer* ren, vtkActor* act) override
  {
    if (!this->Program.Fallback && this->Shading->NeedsScreenPass(ren, act))
    {
      this->Shading->RenderScreenPass(ren, act, [&]() { this->MapperBase::RenderPiece(ren, act); });
    }
    else
    {
      this->MapperBase::RenderPiece(ren, act);
    }
  }

  void ReleaseGraphicsResources(vtkWindow* window) override
  {
    this->Shading->ReleaseGraphicsResources(window);
    this->MapperBase::ReleaseGraphicsResources(window);
  }

protected:
  vtkMiniBayStylizedHooks()
    : Shading(vtkSmartPointer<vtkMiniBayStylizedShading>::New())
  {
  }
  ~vtkMiniBayStylizedHooks() override = default;

  void ReplaceShaderValues(
    std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act) override
  {
    if (!this->Program.Fallback)
    {
      const auto& info = this->PrimitiveInfo[this->LastBoundBO];
      this->Shading->ReplaceShaderValues(
        this->Program, shaders, ren, info.LastLightComplexity, info.LastLightCount);
    }
    this->MapperBase::ReplaceShaderValues(shaders, ren, act);
    if (!this->Program.Fallback)
    {
      this->Shading->FinishShaderValues(this->Program, shaders);
    }
  }

  bool GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override
  {
    if (this->MapperBase::GetNeedToRebuildShaders(cellBO, ren, act))
    {
      return true;
    }
    return this->Shading->NeedToRebuild(this->Program, cellBO.ShaderSourceTime.GetMTime(), ren);
  }

  void UpdateShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override
  {
    this->LastBoundBO = &cellBO;
    // The compile check first: a stylized program that fails falls back to
    // stock shading until the style (or the custom code) changes.
    this->Shading->PrepareProgram(
      this->Program, ren, [&]() { return this->GetNeedToRebuildShaders(cellBO, ren, act); },
      [&](std::map<vtkShader::Type, vtkShader*>& shaders) { this->BuildShaders(shaders, ren, act); });
    this->MapperBase::UpdateShaders(cellBO, ren, act);
  }

  void SetMapperShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override
  {
    this->MapperBase::SetMapperShaderParameters(cellBO, ren, act);
    if (!this->Program.Fallback)
    {
      this->Shading->SetShaderParameters(this->Program, cellBO.Program, ren);
    }
  }

  /// The style settings; never null (may be shared with other mappers).
  vtkSmartPointer<vtkMiniBayStylizedShading> Shading;
  /// This mapper's own bookkeeping of the stylized program (never shared).
  vtkMiniBayStylizedShading::ProgramState Program;

private:
  vtkMiniBayStylizedHooks(const vtkMiniBayStylizedHooks&) = delete;
  void operator=(const vtkMiniBayStylizedHooks&) = delete;
};

#endif
