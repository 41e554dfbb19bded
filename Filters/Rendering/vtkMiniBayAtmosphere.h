// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayAtmosphere
 * @brief   the air of a renderer: cloud shadows on surfaces and distance haze
 *
 * One vtkMiniBayAtmosphere is attached to a renderer (SetOnRenderer) and every
 * MiniBay mapper drawing in that renderer reads it: vtkMiniBayStylizedMapper
 * (every style, and the `stock` style that keeps VTK's own lighting), the
 * Stylized Surface representation's mapper in ParaView, and
 * vtkMiniBayCloudMapper. Without one, nothing changes: the shaders are VTK's
 * and MiniBay's as before, pixel for pixel.
 *
 * **Cloud shadows.** The sun's light (vtkMiniBaySun::FindSunLight: the
 * renderer's first switched-on directional light) reaching a surface point is
 * multiplied by 1 − s·(1 − T), T the clouds' transmittance toward the sun from
 * the ShadowMap (vtkMiniBayCloudShadowMap) and s the ShadowStrength. Other
 * lights and the ambient term are not shadowed; a cel style bands the
 * shadowed light like any other.
 *
 * **Haze (aerial perspective).** A surface color c seen at distance d becomes
 * mix(c, HazeColor, f) with f = 1 − exp(−τ), τ the haze's optical depth
 * along the view ray. With HazeHeightFalloff k = 0 the haze is uniform,
 * τ = HazeDensity·d; with k > 0 its density decays with height z (scene
 * frame, meters above sea level) as HazeDensity·exp(−k·z), and
 * τ = HazeDensity·d·exp(−k·z_eye)·(1 − exp(−k·Δz))/(k·Δz), Δz = z − z_eye.
 * The cloud mapper applies the same mix to each sample's radiance at that
 * sample's distance, so clouds and surfaces sit in the same air. The
 * distance is measured from the camera position (for parallel projection,
 * from the camera's position point).
 *
 * @sa vtkMiniBayCloudShadowMap, vtkMiniBayStylizedShading, vtkMiniBayCloudMapper
 */
#ifndef vtkMiniBayAtmosphere_h
#define vtkMiniBayAtmosphere_h

#include "MiniBayAtmosphereParameters.h" // For the haze's defaults and ranges
#include "MiniBayRenderingModule.h" // For export macro
#include "vtkObject.h"
#include "vtkMiniBayCloudShadowMap.h" // For the shadow map
#include "vtkSmartPointer.h"          // For the shadow map

#include <string> // For GLSL
#include <vector> // For haze requests

class vtkInformationObjectBaseKey;
class vtkRenderer;
class vtkShaderProgram;

class MINIBAYRENDERING_EXPORT vtkMiniBayAtmosphere : public vtkObject
{
public:
  static vtkMiniBayAtmosphere* New();
  vtkTypeMacro(vtkMiniBayAtmosphere, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Cloud shadows on surfaces. Default on (they need volumes in the ShadowMap).
  vtkSetMacro(CloudShadows, bool);
  vtkGetMacro(CloudShadows, bool);
  vtkBooleanMacro(CloudShadows, bool);
  ///@}

  ///@{
  /// How much of the clouds' shadow reaches the surface, in [0, 1]: 0 none, 1 Beer–Lambert. Default 1.
  vtkSetClampMacro(ShadowStrength, double, minibay::CloudShadowParameters::ShadowStrength.Min,
    minibay::CloudShadowParameters::ShadowStrength.Max);
  vtkGetMacro(ShadowStrength, double);
  ///@}

  ///@{
  /// The clouds' transmittance map. Never null (a default one is created).
  void SetShadowMap(vtkMiniBayCloudShadowMap* map);
  vtkMiniBayCloudShadowMap* GetShadowMap() const { return this->ShadowMap; }
  ///@}

  ///@{
  /// Distance haze. Default off at this level (scene files turn it on).
  vtkSetMacro(Haze, bool);
  vtkGetMacro(Haze, bool);
  vtkBooleanMacro(Haze, bool);
  ///@}

  ///@{
  /// Haze optical depth per meter at sea level, in [0, 0.1]. Default 2e-5 (f = 0.18 over 10 km at sea level).
  vtkSetClampMacro(HazeDensity, double, minibay::HazeParameters::HazeDensity.Min,
    minibay::HazeParameters::HazeDensity.Max);
  vtkGetMacro(HazeDensity, double);
  ///@}

  ///@{
  /// The color far surfaces fade to, RGB in [0, 1]. Default (0.78, 0.84, 0.91), a pale horizon.
  vtkSetVector3Macro(HazeColor, double);
  vtkGetVector3Macro(HazeColor, double);
  ///@}

  ///@{
  /// Decay of the haze with height, per meter, in [0, 0.1]; 0 is uniform haze. Default 5e-4 (a 2 km scale height).
  vtkSetClampMacro(HazeHeightFalloff, double, minibay::HazeParameters::HazeHeightFalloff.Min,
    minibay::HazeParameters::HazeHeightFalloff.Max);
  vtkGetMacro(HazeHeightFalloff, double);
  ///@}

  /// The haze fraction f for a point at distance d (m) and height z seen from height zEye.
  double ComputeHazeFactor(double distance, double zEye, double z) const;

  ///@{
  /// The atmosphere a renderer's mappers use (kept in the renderer's information), or nullptr.
  static void SetOnRenderer(vtkRenderer* ren, vtkMiniBayAtmosphere* atmosphere);
  static vtkMiniBayAtmosphere* GetFromRenderer(vtkRenderer* ren);
  static vtkInformationObjectBaseKey* ATMOSPHERE();
  /// The renderer's atmosphere, created (with haze off) and attached if it has none.
  static vtkMiniBayAtmosphere* GetOrCreate(vtkRenderer* ren);
  ///@}

  ///@{
  /**
   * Haze asked for by several owners (e.g. ParaView representations sharing
   * a view): the haze is on when any owner asks for it, with the settings of
   * the owner that asked last; with no owner asking it is off. An owner
   * asking for no haze withdraws its request.
   */
  void RequestHaze(const void* owner, bool on, double density, const double color[3],
    double heightFalloff);
  void RemoveHazeRequest(const void* owner);
  ///@}

#ifndef __VTK_WRAP__
  // ---- For mappers ---------------------------------------------------

  /// Shader features in use: a bit mask of these.
  enum Features
  {
    SHADOWS = 1,
    HAZE = 2
  };

  /**
   * The features the renderer's atmosphere asks for in this frame (0 without
   * one). Updates the shadow map when shadows are on (cheap when nothing
   * changed). Shaders must be rebuilt when the mask changes.
   */
  static int PrepareFeatures(vtkRenderer* ren);

  /// GLSL declarations for a surface fragment shader (at //VTK::Light::Dec).
  static std::string GetSurfaceDeclarations(int features);
  /// GLSL at the start of main (after vertexVC): defines float mbShadowT.
  static std::string GetSurfaceShadowCode(int features);
  /// GLSL applying haze to gl_FragData[0] of a surface.
  static std::string GetSurfaceHazeCode(int features);
  /// The GLSL factor of light `i` (VTK's uniform numbering): "mbSunShadow(i)".
  static std::string GetLightFactor(int features, int light);

  /// Set the uniforms of GetSurfaceDeclarations for this renderer.
  static void SetSurfaceUniforms(vtkShaderProgram* program, vtkRenderer* ren, int features);

  /**
   * The cloud mapper's haze uniforms (hazeDensity, hazeColor, hazeFalloff,
   * hazeEye in the mapper's local frame, hazeCenterZ, hazeEyeZ). `center` is
   * the local frame's origin in world coordinates.
   */
  static void SetCloudUniforms(vtkShaderProgram* program, vtkRenderer* ren, const double center[3]);
#endif

protected:
  vtkMiniBayAtmosphere();
  ~vtkMiniBayAtmosphere() override;

  bool CloudShadows = true;
  double ShadowStrength = minibay::CloudShadowParameters::ShadowStrength.Default;
  bool Haze = false;
  double HazeDensity = minibay::HazeParameters::HazeDensity.Default;
  double HazeColor[3] = { 0.78, 0.84, 0.91 };
  double HazeHeightFalloff = minibay::HazeParameters::HazeHeightFalloff.Default;
  vtkSmartPointer<vtkMiniBayCloudShadowMap> ShadowMap;

private:
  struct HazeRequest
  {
    const void* Owner;
    double Density, Color[3], HeightFalloff;
  };
  std::vector<HazeRequest> HazeRequests; // oldest first
  void ApplyHazeRequests();

  vtkMiniBayAtmosphere(const vtkMiniBayAtmosphere&) = delete;
  void operator=(const vtkMiniBayAtmosphere&) = delete;
};

#endif
