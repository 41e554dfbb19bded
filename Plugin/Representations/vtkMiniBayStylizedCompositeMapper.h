// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayStylizedCompositeMapper
 * @brief   a composite polydata mapper that draws every block with a MiniBay style
 *
 * ParaView 5.11's surface representations feed their mapper composite data
 * (a vtkCompositePolyDataMapper2); the per-block drawing is done by
 * vtkCompositeMapperHelper2 instances. This mapper creates helpers that do
 * the stylized shading exactly as vtkMiniBayStylizedMapper does, with the
 * same hooks (vtkMiniBayStylizedHooks) and the same vtkMiniBayStylizedShading object (GLSL injected in the fragment
 * shader, uniforms per frame, the screen pass for the edge and pixel styles,
 * and stock shading as the fallback when the stylized shader fails to
 * compile). All helpers share the mapper's shading; several mappers may
 * share one shading too (vtkMiniBayStylizedRepresentation gives one to its
 * full-resolution and LOD mappers).
 *
 * The replacements are made in the mapper, not on the actor's shader
 * property, so ParaView's own Shader Replacements property (which clears
 * the actor's replacements) does not remove the style.
 *
 * @sa vtkMiniBayStylizedShading, vtkMiniBayStylizedHooks, vtkMiniBayStylizedMapper,
 *     vtkMiniBayStylizedRepresentation
 */
#ifndef vtkMiniBayStylizedCompositeMapper_h
#define vtkMiniBayStylizedCompositeMapper_h

#include "MiniBayRepresentationsModule.h" // For export macro
#include "vtkCompositePolyDataMapper2.h"
#include "vtkMiniBayStylizedShading.h" // For the shading member
#include "vtkSmartPointer.h"           // For the shading member


class MINIBAYREPRESENTATIONS_EXPORT vtkMiniBayStylizedCompositeMapper
  : public vtkCompositePolyDataMapper2
{
public:
  static vtkMiniBayStylizedCompositeMapper* New();
  vtkTypeMacro(vtkMiniBayStylizedCompositeMapper, vtkCompositePolyDataMapper2);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The style and its parameters. Never null: a mapper starts with its own
   * Blinn-Phong shading; setting nullptr gives it a new default one.
   */
  void SetShading(vtkMiniBayStylizedShading* shading);
  vtkMiniBayStylizedShading* GetShading() const;
  ///@}

  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkMiniBayStylizedCompositeMapper();
  ~vtkMiniBayStylizedCompositeMapper() override;

  vtkCompositeMapperHelper2* CreateHelper() override;
  void CopyMapperValuesToHelper(vtkCompositeMapperHelper2* helper) override;

  vtkSmartPointer<vtkMiniBayStylizedShading> Shading;

private:
  vtkMiniBayStylizedCompositeMapper(const vtkMiniBayStylizedCompositeMapper&) = delete;
  void operator=(const vtkMiniBayStylizedCompositeMapper&) = delete;
};

#endif
