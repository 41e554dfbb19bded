// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayCloudVolumeRepresentation
 * @brief   ParaView's "Cloud Volume" representation: image data ray-marched as clouds
 *
 * A vtkImageVolumeRepresentation whose volume mapper is vtkMiniBayCloudMapper.
 * The density is the array chosen in Coloring (a point scalar in [0, 1]);
 * with none chosen the array named `density` is used. Everything ParaView
 * does for volumes still applies: data delivery, ordered compositing over
 * each rank's bounds in parallel, the outline LOD, visibility, and state
 * files. The transfer functions of the Volume representation do not apply:
 * the cloud mapper computes color and opacity from the density and the sun.
 *
 * In parallel (pvbatch, pvserver) each rank draws its own piece of the grid
 * and IceT composites the pieces in visibility order. The representation asks
 * upstream for ghost layers as deep as the light reaches (LightOffset, or
 * LightMarchLength in the physically based mode, plus one voxel), hands the
 * mapper the whole extent and the rank's own piece, and orders the ranks by
 * the bounds of their own pieces: shadows cross piece boundaries and the
 * composited image is the serial one. IceT blends 8-bit premultiplied colors,
 * which wrap around when a color exceeds its opacity: the mapper's
 * ClampColorToOpacity is on (on one rank too, so that 1 and N ranks give the
 * same image), which clips over-bright cloud pixels (radiance above 1) before
 * the background is blended in. Sources that ignore ghost requests
 * still render, with shadows cut at piece boundaries.
 *
 * The setters forward to vtkMiniBayCloudMapper, which documents each
 * parameter's unit, range and default; invalid values are reported by the
 * mapper at render time (nothing is drawn, no crash).
 *
 * Cloud shadows: with CastShadows on (the default) the volume is added to
 * the view's vtkMiniBayCloudShadowMap, and every Stylized Surface in the
 * view receives its shadow (ShadowStrength, default 1, and ShadowResolution,
 * default 256 texels, are the view's: the value set last applies). In
 * parallel each rank's surfaces receive the shadows of its own piece only.
 *
 * Interaction: when the view renders interactively with LOD (the request
 * carries vtkPVRenderView::USE_LOD(), e.g. past the view's LOD threshold),
 * the cloud is drawn at 1/InteractiveReduction of the resolution
 * (vtkMiniBayCloudMapper::ReductionFactor, depth-aware upsampling) instead of
 * the outline; every still render is full resolution.
 *
 * @sa vtkMiniBayCloudMapper, vtkImageVolumeRepresentation, vtkMiniBayAtmosphere
 */
#ifndef vtkMiniBayCloudVolumeRepresentation_h
#define vtkMiniBayCloudVolumeRepresentation_h

#include "MiniBayRepresentationsModule.h" // For export macro
#include "vtkImageVolumeRepresentation.h"
#include "vtkWeakPointer.h" // For the view's renderer

#include "MiniBayCloudMapperParameters.h" // For the shadow parameters' defaults

class vtkRenderer;

class vtkMiniBayCloudMapper;

class MINIBAYREPRESENTATIONS_EXPORT vtkMiniBayCloudVolumeRepresentation
  : public vtkImageVolumeRepresentation
{
public:
  static vtkMiniBayCloudVolumeRepresentation* New();
  vtkTypeMacro(vtkMiniBayCloudVolumeRepresentation, vtkImageVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// March: steps across twice the reference length (default 100, a step of
  /// 0.02 of it; or the step as that fraction directly), the step budget
  /// (default 1024), early-exit opacity (default 0.99).
  void SetSteps(int steps);
  void SetStepFraction(double fraction);
  void SetMaximumNumberOfSteps(int steps);
  void SetOpacityThreshold(double threshold);
  ///@}

  ///@{
  /// Ray bounds: 0 sphere (default), 1 box.
  void SetBoundsShape(int shape);
  ///@}

  ///@{
  /// Appearance: extinction per reference length at density 1 (default 10),
  /// cloud color (default white), sky color (default (0.62, 0.72, 0.86)),
  /// ambient factor (default 0.5).
  void SetExtinction(double extinction);
  /// Or the opacity of one voxel at density 1 (default off, 0.8), as a scene file's `opacity`.
  void SetUseOpacityPerVoxel(bool use);
  void SetOpacityPerVoxel(double opacity);
  /// Length unit of the extinction and steps, world units (vtkMiniBayCloudMapper::SetReferenceLength). Default 0: the bounding-sphere radius.
  void SetReferenceLength(double length);
  void SetCloudColor(double r, double g, double b);
  void SetSkyColor(double r, double g, double b);
  void SetCloudAmbient(double ambient);
  ///@}

  ///@{
  /// Lighting: 0 density drop (default), 1 physically based; light-march
  /// steps of the physically based mode (default 6).
  void SetLightingMode(int mode);
  void SetLightSteps(int steps);
  ///@}

  ///@{
  /// Density drop: distance of the second sample toward the sun (fraction of
  /// the reference length, default 0.1) and the drop that counts as fully lit
  /// (default 0.25). In parallel, a longer reach asks upstream for deeper
  /// ghost layers.
  void SetLightOffset(double offset);
  void SetShadowDensityRange(double range);
  ///@}

  ///@{
  /// Physically based: light-march length (fraction of the reference length,
  /// default 1; in parallel, deeper ghost layers), the Henyey–Greenstein
  /// lobes' asymmetries (forward 0.7, backward -0.3) and forward weight (0.7),
  /// and the multiple-scattering octaves (4).
  void SetLightMarchLength(double length);
  void SetForwardG(double g);
  void SetBackwardG(double g);
  void SetForwardWeight(double weight);
  void SetScatterOctaves(int octaves);
  ///@}

  ///@{
  /// Blue-noise dithering of the ray starts. Default on.
  void SetDithering(bool dithering);

  ///@{
  /// Cloud shadows on the view's Stylized Surfaces (see the class description).
  void SetCastShadows(bool cast);
  void SetShadowStrength(double strength);
  void SetShadowResolution(int texels);
  ///@}
  ///@}

  ///@{
  /// Cloud resolution divisor of interactive (LOD) renders, in [1, 8]; 1
  /// keeps full resolution. Default 2.
  vtkSetClampMacro(InteractiveReduction, int, 1, 8);
  vtkGetMacro(InteractiveReduction, int);
  ///@}

  /// The cloud mapper (for tests and C++ users).
  vtkMiniBayCloudMapper* GetCloudMapper() const { return this->CloudMapper; }

protected:
  vtkMiniBayCloudVolumeRepresentation();
  ~vtkMiniBayCloudVolumeRepresentation() override;

  void UpdateMapperParameters() override;
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int ProcessViewRequest(vtkInformationRequestKey* request_type, vtkInformation* inInfo,
    vtkInformation* outInfo) override;
  bool AddToView(vtkView* view) override;
  bool RemoveFromView(vtkView* view) override;
  void UpdateShadows();

  bool CastShadows = true;
  int InteractiveReduction = 2;
  double ShadowStrength = minibay::CloudShadowParameters::ShadowStrength.Default;
  int ShadowResolution = minibay::CloudShadowParameters::ShadowResolution.IntDefault();
  vtkWeakPointer<vtkRenderer> ViewRenderer;

  /// Ghost layers (in voxels) the lighting needs around a piece of `whole`.
  int LightGhostLevels(const int whole[6], const double spacing[3]) const;

  vtkMiniBayCloudMapper* CloudMapper; // owned by VolumeMapper
  int PieceExtent[6] = { 0, -1, 0, -1, 0, -1 }; // this rank's own piece
  double PieceBounds[6] = { 0, -1, 0, -1, 0, -1 };
  int NumberOfPieces = 1;

private:
  vtkMiniBayCloudVolumeRepresentation(const vtkMiniBayCloudVolumeRepresentation&) = delete;
  void operator=(const vtkMiniBayCloudVolumeRepresentation&) = delete;
};

#endif
