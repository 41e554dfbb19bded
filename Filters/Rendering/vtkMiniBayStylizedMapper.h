// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayStylizedMapper
 * @brief   VTK's OpenGL polydata mapper with MiniBay's stylized shading.
 *
 * vtkMiniBayStylizedMapper draws polydata like vtkOpenGLPolyDataMapper (scalar
 * colors, the actor's property and textures, every scene light, clipping
 * planes, picking, depth peeling) and re-lights each fragment with one of
 * the styles of vtkMiniBayStylizedShading: Blinn-Phong, cel, edge, outline
 * or pixel. The style and its parameters live in the shading object
 * (GetShading()), which several mappers may share; SetStyle() is a shortcut.
 *
 * Changing the style rebuilds the shader once; the other parameters are
 * uniforms updated every frame. The edge and pixel styles render the object
 * into its own color + depth image first and composite the result with the
 * object's depth, so they are per object and depth-correct.
 *
 * If the stylized shader fails to compile (for instance a broken
 * CustomFragmentCode), the GLSL log is reported once, GetShaderFallback()
 * becomes true and the object is drawn with VTK's stock shading until the
 * style or the custom code changes.
 *
 * The hooks into vtkOpenGLPolyDataMapper are vtkMiniBayStylizedHooks's,
 * shared with vtkMiniBayStylizedCompositeMapper's per-block helpers.
 *
 * @sa vtkMiniBayStylizedShading, vtkMiniBayStylizedHooks, vtkOpenGLPolyDataMapper
 */
#ifndef vtkMiniBayStylizedMapper_h
#define vtkMiniBayStylizedMapper_h

#include "MiniBayRenderingModule.h" // for export macro

#include "vtkMiniBayStylizedHooks.h" // for the hooks base
#include <vtkOpenGLPolyDataMapper.h>

class vtkMiniBayStylizedShading;

class MINIBAYRENDERING_EXPORT vtkMiniBayStylizedMapper
#ifndef __VTK_WRAP__
  : public vtkMiniBayStylizedHooks<vtkOpenGLPolyDataMapper>
#else
  : public vtkOpenGLPolyDataMapper // the hooks add no wrapped API
#endif
{
public:
  static vtkMiniBayStylizedMapper* New();
  vtkTypeMacro(vtkMiniBayStylizedMapper, vtkOpenGLPolyDataMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The style settings. Never null: setting null installs a new default
   * shading (Blinn-Phong). Several mappers may share one shading.
   */
  void SetShading(vtkMiniBayStylizedShading* shading);
  vtkMiniBayStylizedShading* GetShading() const { return this->Shading; }
  ///@}

  ///@{
  /**
   * Shortcuts for GetShading()->SetStyle() / GetStyle()
   * (vtkMiniBayStylizedShading::Styles). Default BLINN_PHONG.
   */
  void SetStyle(int style);
  int GetStyle() const;
  ///@}

  /// True while the stylized shader failed to compile and stock shading is used.
  bool GetShaderFallback() const { return this->Program.Fallback; }

  /// How many times a stylized shader source was built (tests use it to check rebuilds).
  int GetShaderBuildCount() const { return this->Program.BuildCount; }

protected:
  vtkMiniBayStylizedMapper();
  ~vtkMiniBayStylizedMapper() override;

private:
  vtkMiniBayStylizedMapper(const vtkMiniBayStylizedMapper&) = delete;
  void operator=(const vtkMiniBayStylizedMapper&) = delete;
};

#endif
