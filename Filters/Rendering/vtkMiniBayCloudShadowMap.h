// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayCloudShadowMap
 * @brief   the clouds' transmittance toward the sun, as a 2D texture over their shadow's footprint
 *
 * The sunlight that reaches a point p below the clouds is attenuated by
 * Beer–Lambert along the ray toward the sun: T(p) = exp(−∫ σ·ρ ds), with the
 * density ρ and the extinction σ that vtkMiniBayCloudMapper marches (its
 * Extinction over its reference length, see
 * vtkMiniBayCloudMapper::ComputeMarchParameters). As real-time engines do,
 * T is not marched per pixel: this class marches it once per texel of a
 * top-down map on the horizontal plane through the lowest cloud (z0), each
 * texel's ray going from the plane toward the sun, and the surface shaders
 * look it up by projecting the fragment along the sun direction onto that
 * plane. For every point below the clouds (terrain, buildings, trains) the
 * lookup is exact up to the map's bilinear filtering, since the ray from the
 * projected point passes through the fragment before it meets a cloud;
 * points inside a cloud get the transmittance of the whole column above the
 * plane (an over-estimate of their shadow).
 *
 * The map covers the footprint of the clouds' boxes projected along the sun;
 * outside it T is 1. It is rebuilt by Update() only when a volume, its
 * matrix, its mapper, its grid or the sun changed (vtkSMPTools over rows,
 * trilinear samples at half-voxel steps), so drifting clouds move their
 * shadows and a still scene costs nothing. Soft edges come from the clouds'
 * own density falloff.
 *
 * Volumes whose mapper is not a vtkMiniBayCloudMapper are ignored. A sun
 * below 1° elevation gives no map (T = 1 everywhere).
 *
 * @sa vtkMiniBayAtmosphere, vtkMiniBayCloudMapper, vtkMiniBaySun::FindSunLight
 */
#ifndef vtkMiniBayCloudShadowMap_h
#define vtkMiniBayCloudShadowMap_h

#include "MiniBayRenderingModule.h" // For export macro
#include "vtkObject.h"

#include "MiniBayCloudMapperParameters.h" // For the resolution's default and range

#include <memory> // For std::unique_ptr

class vtkOpenGLRenderWindow;
class vtkRenderer;
class vtkTextureObject;
class vtkVolume;
class vtkWindow;

class MINIBAYRENDERING_EXPORT vtkMiniBayCloudShadowMap : public vtkObject
{
public:
  static vtkMiniBayCloudShadowMap* New();
  vtkTypeMacro(vtkMiniBayCloudShadowMap, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The cloud volumes that cast shadows (held by weak reference; their
  /// mappers must be vtkMiniBayCloudMapper).
  void AddVolume(vtkVolume* volume);
  void RemoveVolume(vtkVolume* volume);
  void RemoveAllVolumes();
  int GetNumberOfVolumes() const;
  ///@}

  ///@{
  /**
   * Texels along the longer side of the footprint, in [16, 4096]; the other
   * side keeps the footprint's aspect. Default 256.
   */
  vtkSetClampMacro(Resolution, int, minibay::CloudShadowParameters::ShadowResolution.IntMin(),
    minibay::CloudShadowParameters::ShadowResolution.IntMax());
  vtkGetMacro(Resolution, int);
  ///@}

  /**
   * Rebuild the map for the renderer's sun (vtkMiniBaySun::FindSunLight) if
   * anything it depends on changed. Returns true when a map is available.
   */
  bool Update(vtkRenderer* ren);

  /// The map's transmittance at world point (x, y, z), filtered as the shaders sample it.
  double GetTransmittance(double x, double y, double z) const;

  /**
   * A direct march (no map) of the same clouds from (x, y, z) toward the sun
   * of the last Update(), with steps of `stepFraction` voxels. For tests.
   */
  double ComputeTransmittance(double x, double y, double z, double stepFraction = 0.25) const;

  ///@{
  /// The map as built: texels, plane height z0, footprint (x0, x1, y0, y1), sun direction.
  int GetWidth() const;
  int GetHeight() const;
  double GetPlaneHeight() const;
  void GetFootprint(double f[4]) const;
  void GetSunDirection(double d[3]) const;
  bool HasMap() const;
  ///@}

  ///@{
  /// Seconds the last rebuild took, and how many rebuilds so far.
  vtkGetMacro(LastBuildSeconds, double);
  vtkGetMacro(BuildCount, int);
  ///@}

  /// How many updates moved the map instead of rebuilding it: when the only
  /// change is one translation common to every cloud volume (a drifting
  /// grid), the footprint and plane follow it and nothing is rebuilt.
  vtkGetMacro(MoveCount, int);

#ifndef __VTK_WRAP__
  /// The map as a single-channel float texture of this window (uploaded when it changed).
  vtkTextureObject* GetTexture(vtkOpenGLRenderWindow* window);

  /**
   * Rows mapping a view-coordinate point (vertexVC, w = 1) of this renderer's
   * camera to the map's texture coordinates: u = dot(rowU, p), v = dot(rowV, p).
   */
  void GetViewToTexture(vtkRenderer* ren, float rowU[4], float rowV[4]) const;
#endif

  /// Free the texture.
  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkMiniBayCloudShadowMap();
  ~vtkMiniBayCloudShadowMap() override;

  int Resolution = minibay::CloudShadowParameters::ShadowResolution.IntDefault();
  double LastBuildSeconds = 0.0;
  int BuildCount = 0;
  int MoveCount = 0;

private:
  vtkMiniBayCloudShadowMap(const vtkMiniBayCloudShadowMap&) = delete;
  void operator=(const vtkMiniBayCloudShadowMap&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
