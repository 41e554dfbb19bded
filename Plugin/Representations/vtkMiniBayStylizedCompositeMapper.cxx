// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayStylizedCompositeMapper.h"

#include "vtkMiniBayStylizedShading.h"

#include <vtkCompositeMapperHelper2.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLHelper.h>
#include <vtkRenderer.h>
#include <vtkShader.h>

namespace
{
/**
 * The per-block drawing of vtkMiniBayStylizedCompositeMapper: the same five
 * hooks as vtkMiniBayStylizedMapper, all delegated to the shared shading.
 */
class vtkMiniBayStylizedCompositeHelper : public vtkCompositeMapperHelper2
{
public:
  static vtkMiniBayStylizedCompositeHelper* New();
  vtkTypeMacro(vtkMiniBayStylizedCompositeHelper, vtkCompositeMapperHelper2);

  void SetShading(vtkMiniBayStylizedShading* shading)
  {
    if (shading != this->Shading)
    {
      this->Shading = shading;
      this->Modified();
    }
  }

  void RenderPiece(vtkRenderer* ren, vtkActor* act) override
  {
    if (this->Shading && !this->Program.Fallback && this->Shading->NeedsScreenPass(ren, act))
    {
      this->Shading->RenderScreenPass(ren, act, [&]() { this->Superclass::RenderPiece(ren, act); });
    }
    else
    {
      this->Superclass::RenderPiece(ren, act);
    }
  }

  void ReleaseGraphicsResources(vtkWindow* window) override
  {
    if (this->Shading)
    {
      this->Shading->ReleaseGraphicsResources(window);
    }
    this->Superclass::ReleaseGraphicsResources(window);
  }

protected:
  vtkMiniBayStylizedCompositeHelper() = default;
  ~vtkMiniBayStylizedCompositeHelper() override = default;

  void ReplaceShaderValues(
    std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act) override
  {
    if (this->Shading && !this->Program.Fallback)
    {
      const primitiveInfo& info = this->PrimitiveInfo[this->LastBoundBO];
      this->Shading->ReplaceShaderValues(
        this->Program, shaders, ren, info.LastLightComplexity, info.LastLightCount);
    }
    this->Superclass::ReplaceShaderValues(shaders, ren, act);
    if (this->Shading && !this->Program.Fallback)
    {
      this->Shading->FinishShaderValues(this->Program, shaders);
    }
  }

  bool GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override
  {
    if (this->Superclass::GetNeedToRebuildShaders(cellBO, ren, act))
    {
      return true;
    }
    return this->Shading &&
      this->Shading->NeedToRebuild(this->Program, cellBO.ShaderSourceTime.GetMTime(), ren);
  }

  void UpdateShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override
  {
    this->LastBoundBO = &cellBO;
    if (this->Shading)
    {
      // The shared compile check: a stylized program that fails falls back
      // to stock shading until the style changes.
      this->Shading->PrepareProgram(
        this->Program, ren, [&]() { return this->GetNeedToRebuildShaders(cellBO, ren, act); },
        [&](std::map<vtkShader::Type, vtkShader*>& shaders)
        { this->BuildShaders(shaders, ren, act); });
    }
    this->Superclass::UpdateShaders(cellBO, ren, act);
  }

  void SetMapperShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override
  {
    this->Superclass::SetMapperShaderParameters(cellBO, ren, act);
    if (this->Shading && !this->Program.Fallback)
    {
      this->Shading->SetShaderParameters(this->Program, cellBO.Program, ren);
    }
  }

private:
  vtkMiniBayStylizedCompositeHelper(const vtkMiniBayStylizedCompositeHelper&) = delete;
  void operator=(const vtkMiniBayStylizedCompositeHelper&) = delete;

  vtkSmartPointer<vtkMiniBayStylizedShading> Shading;
  vtkMiniBayStylizedShading::ProgramState Program; // this helper's own
};

vtkStandardNewMacro(vtkMiniBayStylizedCompositeHelper);
}

vtkStandardNewMacro(vtkMiniBayStylizedCompositeMapper);

vtkMiniBayStylizedCompositeMapper::vtkMiniBayStylizedCompositeMapper()
  : Shading(vtkSmartPointer<vtkMiniBayStylizedShading>::New())
{
}

vtkMiniBayStylizedCompositeMapper::~vtkMiniBayStylizedCompositeMapper() = default;

void vtkMiniBayStylizedCompositeMapper::SetShading(vtkMiniBayStylizedShading* shading)
{
  vtkSmartPointer<vtkMiniBayStylizedShading> s = shading;
  if (!s)
  {
    s = vtkSmartPointer<vtkMiniBayStylizedShading>::New();
  }
  if (s != this->Shading)
  {
    this->Shading = s;
    this->Modified(); // helpers pick it up in CopyMapperValuesToHelper
  }
}

vtkMiniBayStylizedShading* vtkMiniBayStylizedCompositeMapper::GetShading() const
{
  return this->Shading;
}

vtkCompositeMapperHelper2* vtkMiniBayStylizedCompositeMapper::CreateHelper()
{
  auto* helper = vtkMiniBayStylizedCompositeHelper::New();
  helper->SetShading(this->Shading);
  return helper;
}

void vtkMiniBayStylizedCompositeMapper::CopyMapperValuesToHelper(vtkCompositeMapperHelper2* helper)
{
  this->Superclass::CopyMapperValuesToHelper(helper);
  if (auto* stylized = vtkMiniBayStylizedCompositeHelper::SafeDownCast(helper))
  {
    stylized->SetShading(this->Shading);
  }
}

void vtkMiniBayStylizedCompositeMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Shading->ReleaseGraphicsResources(window);
  this->Superclass::ReleaseGraphicsResources(window);
}

void vtkMiniBayStylizedCompositeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Shading:\n";
  this->Shading->PrintSelf(os, indent.GetNextIndent());
}
