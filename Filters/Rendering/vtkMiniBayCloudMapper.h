// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayCloudMapper
 * @brief   ray-marches cloud density grids (vtkImageData) with OpenGL
 *
 * A volume mapper for clouds: each pixel of a screen quad covering the
 * volume's projected bounds marches a ray through a density grid (a scalar
 * point array, default `density`, values expected in [0, 1]) stored in a 3D
 * float texture and sampled trilinearly in the volume's model space (the
 * inverse of the vtkVolume's matrix, then the image's physical-to-index
 * matrix). The algorithm:
 *
 * - the ray is clipped to the grid's bounding sphere (center and radius of
 *   the transformed bounds; roots of t² + 2bt + c = 0, discriminant b² − c)
 *   or, with SetBoundsShapeToBox(), to the grid's box, and to the depth of
 *   the opaque geometry already drawn (the depth buffer is copied to a
 *   texture, as vtkOpenGLGPUVolumeRayCastMapper does);
 * - uniform steps of StepFraction × L (L is ReferenceLength, by default the
 *   bounding-sphere radius), at most MaximumNumberOfSteps;
 * - per step, opacity a = 1 − exp(−Extinction · density · step / L) (or, with
 *   UseOpacityPerVoxel, the extinction that gives one voxel OpacityPerVoxel) and color
 *   c = radiance · a, blended front to back: C ← C + c(1 − α),
 *   α ← α + a(1 − α); the march stops once α ≥ OpacityThreshold;
 * - lighting, LightingMode DensityDrop (default): the drop of density from p
 *   to p + LightOffset·L toward the sun, over ShadowDensityRange, is the lit
 *   fraction; radiance = CloudColor · (ambient + sun · lit). LightingMode
 *   PhysicallyBased: Beer–Lambert transmittance of a LightSteps-step march
 *   toward the sun over LightMarchLength·L, a dual-lobe Henyey–Greenstein phase
 *   (ForwardG, BackwardG, ForwardWeight; scaled so that isotropic is 1),
 *   ScatterOctaves octaves of multiple scattering (a = b = c = 1/2) and a sky
 *   ambient brighter at the top of the grid;
 * - dithering: the first sample of each ray is offset by a blue-noise value
 *   (MiniBayBlueNoise, void-and-cluster) per pixel, shifted by the
 *   golden-ratio sequence of the frame's dither index; without dithering
 *   samples sit at the middle of each step. The index is DitherFrame (default
 *   0), plus, with Accumulate, the frame's place in a still average: a frame
 *   depends only on what is drawn, never on how many times the view was
 *   rendered before (an application or ParaView rendering a view twice gets
 *   the same pixels twice).
 *
 * The sun is the renderer's first switched-on directional light (direction
 * from vtkMiniBaySun::GetDirectionToLight, diffuse color, intensity); without
 * one, light comes from +Z, white. The ambient term is Ambient × SkyColor.
 * The output is premultiplied color composited over the frame buffer, so
 * several volumes (sort them back to front: vtkFrustumCoverageCuller's
 * SetSortingStyleToBackToFront), the camera inside a cloud and parallel
 * projection all work.
 *
 * Bad input (no or empty grid, a zero extent along an axis, a missing or
 * non-scalar density array, StepFraction ≤ 0, MaximumNumberOfSteps outside
 * [1, 65536], a grid larger than the GPU's 3D textures) reports one
 * vtkErrorMacro per render and draws nothing; a shader that does not compile
 * is reported once per shader change. The rest of the scene is drawn
 * normally and no OpenGL error is left behind.
 *
 * Parallel rendering (one piece of the grid per rank, images composited in
 * visibility order, as ParaView's IceT ordered compositing does): give each
 * rank's mapper the WholeExtent of the grid and the PieceExtent it owns. The
 * sphere, L, the sky gradient and the step lattice along each ray then come
 * from the whole grid, and each rank takes only the samples inside its piece,
 * so the composited pieces equal the whole grid drawn at once (up to the
 * early exit at OpacityThreshold, which a rank decides on its own samples).
 * Input beyond the PieceExtent (ghost layers) is only read by the lighting,
 * so that shadows cross piece boundaries.
 *
 * Empty space is skipped exactly: steps outside the grid's support and
 * through 8³-cell blocks whose trilinear reads are all zero are not taken,
 * which changes no pixel.
 *
 * Frame budget: with ReductionFactor f > 1 the rays are marched into an
 * offscreen layer of 1/f of the viewport's width and height and composited
 * with depth-aware upsampling (MiniBayCloudUpsampleFS: bilinear where the
 * opaque depth under the four nearest layer texels agrees within 5 %, the
 * texel of nearest depth across an opaque edge); about f² fewer rays. With
 * Accumulate on, frames whose rays are unchanged (same camera, volume,
 * input, parameters, viewport and factor) are averaged in that layer (the
 * n-th frame of an average takes dither index DitherFrame + n − 1, so the
 * average converges to the undithered integral: the progressive refinement
 * of `minibay view`); any change, or ResetAccumulation() (call it when the
 * opaque scene moves), starts again at DitherFrame. Both default off: the
 * frame is then drawn exactly as before, straight into the frame buffer.
 *
 * Every numeric parameter's unit, default and range is one entry of
 * MiniBayCloudMapperParameters.h, which the scene file's checks and the
 * Cloud Volume representation's XML follow.
 *
 * @warning the grid is uploaded as 32-bit floats (4 bytes per voxel).
 * @sa vtkMiniBaySun, vtkOpenGLGPUVolumeRayCastMapper
 */
#ifndef vtkMiniBayCloudMapper_h
#define vtkMiniBayCloudMapper_h

#include "MiniBayRenderingModule.h" // For export macro
#include "vtkVolumeMapper.h"

#include "MiniBayCloudMapperParameters.h" // For the parameters' defaults and ranges

#include <memory> // For std::unique_ptr
#include <string> // For std::string

#ifndef __VTK_WRAP__
#include "MiniBayCloudMarch.h" // For MarchParameters
#endif

class vtkImageData;
class vtkOpenGLQuadHelper;
class vtkRenderer;
class vtkTextureObject;
class vtkVolume;
class vtkWindow;

class MINIBAYRENDERING_EXPORT vtkMiniBayCloudMapper : public vtkVolumeMapper
{
public:
  static vtkMiniBayCloudMapper* New();
  vtkTypeMacro(vtkMiniBayCloudMapper, vtkVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum BoundsShapes
  {
    Sphere = 0,
    Box = 1
  };
  enum LightingModes
  {
    DensityDrop = 0,
    PhysicallyBased = 1
  };

  ///@{
  /// Name of the point scalar array holding the density (one component,
  /// values in [0, 1]). Default "density".
  vtkSetStdStringFromCharMacro(DensityArrayName);
  vtkGetCharFromStdStringMacro(DensityArrayName);
  ///@}

  ///@{
  /// Region each ray is clipped to: the bounding sphere (default) or the box.
  vtkSetClampMacro(BoundsShape, int, Sphere, Box);
  vtkGetMacro(BoundsShape, int);
  void SetBoundsShapeToSphere() { this->SetBoundsShape(Sphere); }
  void SetBoundsShapeToBox() { this->SetBoundsShape(Box); }
  ///@}

  ///@{
  /// Length unit L of the relative lengths below, in world units. Default 0:
  /// the bounding-sphere radius R. Set it (for example to a typical cloud's
  /// radius) when one grid holds a whole cloud field.
  vtkSetClampMacro(ReferenceLength, double, minibay::CloudMapperParameters::ReferenceLength.Min,
    minibay::CloudMapperParameters::ReferenceLength.Max);
  vtkGetMacro(ReferenceLength, double);
  ///@}

  ///@{
  /// Index extent of the whole grid the input is a piece of (parallel
  /// rendering). It must contain the input's extent. Default: empty, the
  /// input is the whole grid.
  vtkSetVector6Macro(WholeExtent, int);
  vtkGetVector6Macro(WholeExtent, int);
  ///@}

  ///@{
  /// Index extent of the part of the input this mapper draws (parallel
  /// rendering: the rank's own piece, without its ghost layers). It must lie
  /// inside the input's extent. Default: empty, the whole input.
  vtkSetVector6Macro(PieceExtent, int);
  vtkGetVector6Macro(PieceExtent, int);
  ///@}

  ///@{
  /// Clip each sample's radiance to white, so that every pixel's
  /// premultiplied color is at most its opacity. Needed when the images are
  /// composited by 8-bit premultiplied blending (IceT, in parallel), which
  /// wraps around on brighter pixels; clipping per sample keeps the blend of
  /// pieces equal to the whole ray. Default off: in one window over-bright
  /// pixels saturate only after the background is blended in.
  vtkSetMacro(ClampColorToOpacity, bool);
  vtkGetMacro(ClampColorToOpacity, bool);
  vtkBooleanMacro(ClampColorToOpacity, bool);
  ///@}

  ///@{
  /// Ray step as a fraction of L. Default 0.02. Must be > 0 (an error at
  /// render time otherwise, nothing drawn).
  vtkSetMacro(StepFraction, double);
  vtkGetMacro(StepFraction, double);
  ///@}

  ///@{
  /**
   * The ray step as a number of steps across 2 L (a cloud's diameter when L
   * is its radius): SetSteps(n) sets StepFraction to 2 / n, n in [1, 65536].
   * GetSteps() is 2 / StepFraction rounded (100 for the default 0.02).
   */
  void SetSteps(int steps);
  int GetSteps() const;
  ///@}

  ///@{
  /// Maximum number of steps per ray. Default 1024. Must be in [1, 65536]
  /// (an error at render time otherwise, nothing drawn).
  vtkSetMacro(MaximumNumberOfSteps, int);
  vtkGetMacro(MaximumNumberOfSteps, int);
  ///@}

  ///@{
  /// Accumulated opacity at which a ray stops, in [0, 1]. Default 0.99.
  vtkSetClampMacro(OpacityThreshold, double, minibay::CloudMapperParameters::OpacityThreshold.Min,
    minibay::CloudMapperParameters::OpacityThreshold.Max);
  vtkGetMacro(OpacityThreshold, double);
  ///@}

  ///@{
  /// Optical depth per length L at density 1, ≥ 0. Default 10. Not used
  /// with UseOpacityPerVoxel on.
  vtkSetClampMacro(Extinction, double, minibay::CloudMapperParameters::Extinction.Min,
    minibay::CloudMapperParameters::Extinction.Max);
  vtkGetMacro(Extinction, double);
  ///@}

  ///@{
  /**
   * Give the extinction as the opacity of one voxel at density 1 instead:
   * with UseOpacityPerVoxel on (default off), the extinction per world unit
   * is −ln(1 − OpacityPerVoxel) / voxel, the voxel being the input's shortest
   * lattice step in world units, and Extinction is not used. OpacityPerVoxel
   * in [0, 1] (values above 0.999999 count as 0.999999), default 0.8; it does
   * not depend on L, so a grid baked at another voxel size keeps its look
   * per voxel.
   */
  vtkSetMacro(UseOpacityPerVoxel, bool);
  vtkGetMacro(UseOpacityPerVoxel, bool);
  vtkBooleanMacro(UseOpacityPerVoxel, bool);
  vtkSetClampMacro(OpacityPerVoxel, double, minibay::CloudMapperParameters::OpacityPerVoxel.Min,
    minibay::CloudMapperParameters::OpacityPerVoxel.Max);
  vtkGetMacro(OpacityPerVoxel, double);
  ///@}

  ///@{
  /// Albedo of the cloud, RGB in [0, 1]. Default (1, 1, 1).
  vtkSetVector3Macro(CloudColor, double);
  vtkGetVector3Macro(CloudColor, double);
  ///@}

  ///@{
  /// Sky (ambient) light color, RGB. Default (0.62, 0.72, 0.86).
  vtkSetVector3Macro(SkyColor, double);
  vtkGetVector3Macro(SkyColor, double);
  ///@}

  ///@{
  /// Ambient intensity (multiplies SkyColor), ≥ 0. Default 0.5.
  vtkSetClampMacro(Ambient, double, minibay::CloudMapperParameters::Ambient.Min,
    minibay::CloudMapperParameters::Ambient.Max);
  vtkGetMacro(Ambient, double);
  ///@}

  ///@{
  /// Lighting model: DensityDrop (default) or PhysicallyBased.
  vtkSetClampMacro(LightingMode, int, DensityDrop, PhysicallyBased);
  vtkGetMacro(LightingMode, int);
  void SetLightingModeToDensityDrop() { this->SetLightingMode(DensityDrop); }
  void SetLightingModeToPhysicallyBased() { this->SetLightingMode(PhysicallyBased); }
  ///@}

  ///@{
  /// DensityDrop: distance toward the sun of the second sample, as a fraction
  /// of L, in (0, 1]. Default 0.1.
  vtkSetClampMacro(LightOffset, double, minibay::CloudMapperParameters::LightOffset.Min,
    minibay::CloudMapperParameters::LightOffset.Max);
  vtkGetMacro(LightOffset, double);
  ///@}

  ///@{
  /// DensityDrop: density drop that counts as fully lit, in (0, 1]. Default 0.25.
  vtkSetClampMacro(ShadowDensityRange, double,
    minibay::CloudMapperParameters::ShadowDensityRange.Min,
    minibay::CloudMapperParameters::ShadowDensityRange.Max);
  vtkGetMacro(ShadowDensityRange, double);
  ///@}

  ///@{
  /// PhysicallyBased: number of light-march steps toward the sun, in [1, 64]. Default 6.
  vtkSetClampMacro(LightSteps, int, minibay::CloudMapperParameters::LightSteps.IntMin(),
    minibay::CloudMapperParameters::LightSteps.IntMax());
  vtkGetMacro(LightSteps, int);
  ///@}

  ///@{
  /// PhysicallyBased: length of the light march as a fraction of L, in (0, 4]. Default 1.
  vtkSetClampMacro(LightMarchLength, double, minibay::CloudMapperParameters::LightMarchLength.Min,
    minibay::CloudMapperParameters::LightMarchLength.Max);
  vtkGetMacro(LightMarchLength, double);
  ///@}

  ///@{
  /// PhysicallyBased: Henyey–Greenstein asymmetry of the forward lobe, in
  /// [0, 0.99] (default 0.7), of the backward lobe, in [-0.99, 0] (default
  /// -0.3), and the forward lobe's weight, in [0, 1] (default 0.7).
  vtkSetClampMacro(ForwardG, double, minibay::CloudMapperParameters::ForwardG.Min,
    minibay::CloudMapperParameters::ForwardG.Max);
  vtkGetMacro(ForwardG, double);
  vtkSetClampMacro(BackwardG, double, minibay::CloudMapperParameters::BackwardG.Min,
    minibay::CloudMapperParameters::BackwardG.Max);
  vtkGetMacro(BackwardG, double);
  vtkSetClampMacro(ForwardWeight, double, minibay::CloudMapperParameters::ForwardWeight.Min,
    minibay::CloudMapperParameters::ForwardWeight.Max);
  vtkGetMacro(ForwardWeight, double);
  ///@}

  ///@{
  /// PhysicallyBased: multiple-scattering octaves, in [1, 8]. Default 4.
  vtkSetClampMacro(ScatterOctaves, int, minibay::CloudMapperParameters::ScatterOctaves.IntMin(),
    minibay::CloudMapperParameters::ScatterOctaves.IntMax());
  vtkGetMacro(ScatterOctaves, int);
  ///@}

  ///@{
  /// Blue-noise dithering of each ray's first sample. Default on.
  vtkSetMacro(Dithering, bool);
  vtkGetMacro(Dithering, bool);
  vtkBooleanMacro(Dithering, bool);
  ///@}

  ///@{
  /**
   * Dither index of the temporal offset, fract(index × 0.618…)
   * (minibay::CloudDitherOffset). Default 0. Every frame drawn without
   * Accumulate takes this index, however many frames were drawn before: an
   * application that wants a new pattern per picture (the frames of an
   * animation, say) sets it itself. The mapper never changes it. Clamped to
   * [0, 2^30], so that DitherFrame plus a still average's place never
   * overflows an int.
   */
  vtkSetClampMacro(DitherFrame, int, 0, 1 << 30);
  vtkGetMacro(DitherFrame, int);
  ///@}

  ///@{
  /**
   * With Accumulate on, advance the dither index through a still average:
   * its n-th frame takes DitherFrame + n − 1, so that the average converges
   * (an average that starts again, because anything changed, starts again at
   * DitherFrame). Default on. Off, every accumulated frame takes DitherFrame.
   * Frames drawn without Accumulate always take DitherFrame.
   */
  vtkSetMacro(AutoAdvanceDither, bool);
  vtkGetMacro(AutoAdvanceDither, bool);
  vtkBooleanMacro(AutoAdvanceDither, bool);
  ///@}

  /// The dither index the last frame was drawn with (DitherFrame, plus its
  /// place in the average with Accumulate and AutoAdvanceDither).
  int GetDrawnDitherFrame() const;

  ///@{
  /// March at 1/ReductionFactor of the viewport's resolution and upsample
  /// with the opaque depth, in [1, 8]. Default 1 (full resolution, direct).
  /// Ignored with a custom fragment shader. A render-time setting: changing
  /// it does not modify the mapper (its MTime), so that what depends on the
  /// clouds (the cloud shadow map) is not rebuilt when an application
  /// switches it at every interaction.
  void SetReductionFactor(int f)
  {
    const minibay::Parameter& p = minibay::CloudMapperParameters::ReductionFactor;
    this->ReductionFactor = f < p.IntMin() ? p.IntMin() : (f > p.IntMax() ? p.IntMax() : f);
  }
  vtkGetMacro(ReductionFactor, int);
  ///@}

  ///@{
  /// Average successive unchanged frames (a still camera) in the cloud layer,
  /// up to MaximumAccumulatedFrames (then a running average of that many).
  /// Default off; 64 frames. Render-time settings, as ReductionFactor.
  void SetAccumulate(bool on) { this->Accumulate = on; }
  vtkGetMacro(Accumulate, bool);
  void AccumulateOn() { this->SetAccumulate(true); }
  void AccumulateOff() { this->SetAccumulate(false); }
  void SetMaximumAccumulatedFrames(int n)
  {
    const minibay::Parameter& p = minibay::CloudMapperParameters::MaximumAccumulatedFrames;
    this->MaximumAccumulatedFrames =
      n < p.IntMin() ? p.IntMin() : (n > p.IntMax() ? p.IntMax() : n);
  }
  vtkGetMacro(MaximumAccumulatedFrames, int);
  ///@}

  /// Forget the accumulated frames (the next frame starts a new average).
  void ResetAccumulation();
  /// Frames averaged in the last image (1 without accumulation, 0 before any).
  int GetAccumulatedFrames() const;

  ///@{
  /// Replace the built-in fragment shader (GLSL source, see
  /// Shaders/MiniBayCloudFS.glsl for its uniforms). nullptr or empty: built-in.
  void SetFragmentShaderCode(const char* code);
  const char* GetFragmentShaderCode() const { return this->FragmentShaderCode.c_str(); }
  ///@}

  void Render(vtkRenderer* ren, vtkVolume* vol) override;
  void ReleaseGraphicsResources(vtkWindow* win) override;

#ifndef __VTK_WRAP__
  /**
   * Everything one frame's rays depend on, as the shader receives it
   * (MiniBayCloudMarch.h). The test suite's CPU reference renderer and
   * vtkMiniBayCloudShadowMap use it to march the same rays.
   */
  using MarchParameters = minibay::CloudMarchParameters;

  /// The properties a march depends on, as MiniBayCloudMarch takes them.
  minibay::CloudMarchSettings GetMarchSettings() const;

  /**
   * Fill `p` for this renderer and volume (input updated and validated).
   * Returns false, with a vtkErrorMacro, on bad input or parameters.
   */
  bool ComputeMarchParameters(vtkRenderer* ren, vtkVolume* vol, MarchParameters& p);
#endif

protected:
  vtkMiniBayCloudMapper();
  ~vtkMiniBayCloudMapper() override;

  vtkImageData* ValidateInput();
  bool UploadDensity(vtkRenderer* ren, vtkImageData* image);
  /// The offscreen layer readied for this frame, which joins the average or
  /// starts a new one (ReductionFactor, Accumulate); returns the frame's place
  /// in the average, from 0.
  int StartLayerFrame(vtkRenderer* ren, vtkVolume* vol, const void* marchParameters);
  /// The march into the offscreen layer and its composite.
  void RenderLayered(vtkRenderer* ren, const void* marchParameters);

  std::string DensityArrayName = "density";
  int BoundsShape = Sphere;
  double ReferenceLength = minibay::CloudMapperParameters::ReferenceLength.Default;
  int WholeExtent[6] = { 0, -1, 0, -1, 0, -1 };
  int PieceExtent[6] = { 0, -1, 0, -1, 0, -1 };
  bool ClampColorToOpacity = false;
  double StepFraction = 2.0 / minibay::CloudMapperParameters::Steps.Default;
  int MaximumNumberOfSteps = minibay::CloudMapperParameters::MaximumNumberOfSteps.IntDefault();
  double OpacityThreshold = minibay::CloudMapperParameters::OpacityThreshold.Default;
  double Extinction = minibay::CloudMapperParameters::Extinction.Default;
  bool UseOpacityPerVoxel = false;
  double OpacityPerVoxel = minibay::CloudMapperParameters::OpacityPerVoxel.Default;
  double CloudColor[3] = { 1.0, 1.0, 1.0 };
  double SkyColor[3] = { 0.62, 0.72, 0.86 };
  double Ambient = minibay::CloudMapperParameters::Ambient.Default;
  int LightingMode = DensityDrop;
  double LightOffset = minibay::CloudMapperParameters::LightOffset.Default;
  double ShadowDensityRange = minibay::CloudMapperParameters::ShadowDensityRange.Default;
  int LightSteps = minibay::CloudMapperParameters::LightSteps.IntDefault();
  double LightMarchLength = minibay::CloudMapperParameters::LightMarchLength.Default;
  double ForwardG = minibay::CloudMapperParameters::ForwardG.Default;
  double BackwardG = minibay::CloudMapperParameters::BackwardG.Default;
  double ForwardWeight = minibay::CloudMapperParameters::ForwardWeight.Default;
  int ScatterOctaves = minibay::CloudMapperParameters::ScatterOctaves.IntDefault();
  bool Dithering = true;
  int DitherFrame = 0;
  bool AutoAdvanceDither = true;
  std::string FragmentShaderCode;
  int ReductionFactor = minibay::CloudMapperParameters::ReductionFactor.IntDefault();
  bool Accumulate = false;
  int MaximumAccumulatedFrames =
    minibay::CloudMapperParameters::MaximumAccumulatedFrames.IntDefault();

  struct Internals;
  std::unique_ptr<Internals> Internal;

private:
  vtkMiniBayCloudMapper(const vtkMiniBayCloudMapper&) = delete;
  void operator=(const vtkMiniBayCloudMapper&) = delete;
};

#endif
