// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayStylizedRepresentation
 * @brief   ParaView's "Stylized Surface" representation: a surface drawn with a MiniBay style
 *
 * A vtkGeometryRepresentationWithFaces (the class of ParaView's Surface
 * representation) whose full-resolution and LOD mappers are
 * vtkMiniBayStylizedCompositeMapper instances sharing one
 * vtkMiniBayStylizedShading, so the style (Blinn-Phong, cel, edge, outline,
 * pixel) and its parameters apply while interacting too. Everything else is
 * the Surface representation's: coloring by array, lookup tables, opacity,
 * selection, Shader Replacements (the style lives in the mapper, so it
 * survives them), and state files.
 *
 * The setters forward to vtkMiniBayStylizedShading, which documents each
 * parameter's range and default; out-of-order pairs are rejected there with
 * an error and the previous values kept.
 *
 * Terrain colors: when UseTerrainColors is on (the default) and the input
 * has a `TerrainColors` point array (3-component unsigned char, as
 * vtkMiniBayTerrainSource makes), the surface shows those colors directly,
 * whatever Color By and Map Scalars say, so a terrain looks as in
 * `minibay render`. Turn it off to color the terrain by an array or a solid
 * color; other inputs are not affected.
 *
 * The surface receives the shadows of the view's Cloud Volumes (those with
 * Cast Shadows on) and the view's haze (vtkMiniBayAtmosphere, one per view).
 * Haze is asked for here: the view is hazy while any Stylized Surface in it
 * has Haze on, with the settings of the one changed last; clouds in the view
 * receive the same haze.
 *
 * @sa vtkMiniBayStylizedShading, vtkMiniBayStylizedCompositeMapper
 */
#ifndef vtkMiniBayStylizedRepresentation_h
#define vtkMiniBayStylizedRepresentation_h

#include "MiniBayAtmosphereParameters.h"   // For the haze's defaults and ranges
#include "MiniBayRepresentationsModule.h" // For export macro
#include "vtkGeometryRepresentationWithFaces.h"
#include "vtkMiniBayStylizedShading.h" // For the shading member
#include "vtkSmartPointer.h"           // For the shading member
#include "vtkWeakPointer.h"            // For the view's renderer

class vtkRenderer;


class MINIBAYREPRESENTATIONS_EXPORT vtkMiniBayStylizedRepresentation
  : public vtkGeometryRepresentationWithFaces
{
public:
  static vtkMiniBayStylizedRepresentation* New();
  vtkTypeMacro(vtkMiniBayStylizedRepresentation, vtkGeometryRepresentationWithFaces);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The style (vtkMiniBayStylizedShading::Styles). Default Blinn-Phong (0).
  void SetStyle(int style);
  int GetStyle() const;
  ///@}

  ///@{
  /// Cel: band limits on N.L, strictly decreasing in [0, 1]. Default (0.8, 0.5, 0.2).
  void SetCelThresholds(double t0, double t1, double t2);
  /// Cel: band factors, each in [0, 2]. Default (1, 0.75, 0.5, 0.3).
  void SetCelFactors(double f0, double f1, double f2, double f3);
  ///@}

  ///@{
  /// Edge: threshold in [0.001, 2] (default 0.2), width in pixels in [1, 16]
  /// (default 1), color RGB (default black).
  void SetEdgeThreshold(double threshold);
  void SetEdgeWidth(int width);
  void SetStyleEdgeColor(double r, double g, double b);
  ///@}

  ///@{
  /// Outline: smoothstep edges on |N.V|, edge0 < edge1 in [0, 1] (default
  /// (0.2, 0.4)), and color RGB (default black).
  void SetOutlineRange(double edge0, double edge1);
  void SetOutlineColor(double r, double g, double b);
  ///@}

  ///@{
  /// Pixel: block size in pixels, [1, 256]. Default 10.
  void SetPixelSize(int size);
  ///@}

  ///@{
  /**
   * Ask for haze in this view (see vtkMiniBayAtmosphere): on/off (default
   * off: the view looks as without MiniBay's atmosphere), optical depth per
   * meter at sea level (default 2e-5, in [0, 0.1]), color (default
   * 0.78, 0.84, 0.91) and decay with height per meter (default 5e-4, in [0, 0.1]).
   */
  void SetHaze(bool on);
  void SetHazeDensity(double density);
  void SetHazeColor(double r, double g, double b);
  void SetHazeHeightFalloff(double falloff);
  ///@}

  ///@{
  /// Show an input's `TerrainColors` point array directly. Default on.
  void SetUseTerrainColors(bool on);
  vtkGetMacro(UseTerrainColors, bool);
  ///@}

  /// Overridden to remember the choice (terrain colors set the mappers' color mode).
  void SetMapScalars(int val) override;

  /// The shading shared by both mappers.
  vtkMiniBayStylizedShading* GetShading() const { return this->Shading; }

  ///@{
  /**
   * Polygon offset of this surface against coincident geometry, as
   * vtkMapper::SetRelativeCoincidentTopologyPolygonOffsetParameters (factor,
   * units; negative draws in front). Default (0, 0): ParaView's global offset
   * only. Scenes use it for lines drawn on the water or the ground.
   */
  void SetCoincidentOffset(double factor, double units);
  vtkGetVector2Macro(CoincidentOffset, double);
  ///@}

protected:
  vtkMiniBayStylizedRepresentation();
  ~vtkMiniBayStylizedRepresentation() override;

  bool AddToView(vtkView* view) override;
  bool RemoveFromView(vtkView* view) override;
  void UpdateHazeRequest();
  void UpdateColoringParameters() override;

  vtkSmartPointer<vtkMiniBayStylizedShading> Shading;
  bool UseTerrainColors = true;
  int MapScalars = 1;
  bool Haze = false;
  double HazeDensity = minibay::HazeParameters::HazeDensity.Default;
  double HazeColor[3] = { 0.78, 0.84, 0.91 };
  double HazeHeightFalloff = minibay::HazeParameters::HazeHeightFalloff.Default;
  vtkWeakPointer<vtkRenderer> ViewRenderer;
  double CoincidentOffset[2] = { 0.0, 0.0 };

private:
  vtkMiniBayStylizedRepresentation(const vtkMiniBayStylizedRepresentation&) = delete;
  void operator=(const vtkMiniBayStylizedRepresentation&) = delete;
};

#endif
