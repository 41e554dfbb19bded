// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBaySun
 * @brief   a directional scene light placed by azimuth and elevation
 *
 * The sun of a MiniBay scene: a directional vtkLight (scene light, not
 * positional) whose direction comes from an azimuth in degrees clockwise from
 * north and an elevation in degrees above the horizon, in the scene frame
 * (+X east, +Y north, +Z up). Mappers that need the sun (the stylized and
 * cloud mappers) read its direction with GetDirectionToSun().
 *
 * @sa vtkMiniBayFrame
 */
#ifndef vtkMiniBaySun_h
#define vtkMiniBaySun_h

#include "MiniBayRenderingModule.h" // For export macro
#include "vtkLight.h"

class vtkRenderer;

class MINIBAYRENDERING_EXPORT vtkMiniBaySun : public vtkLight
{
public:
  static vtkMiniBaySun* New();
  vtkTypeMacro(vtkMiniBaySun, vtkLight);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Degrees clockwise from north, in [-360, 360]. Default 225 (south-west).
  void SetAzimuth(double a);
  vtkGetMacro(Azimuth, double);
  ///@}

  ///@{
  /// Degrees above the horizon, in [-90, 90]. Default 35.
  void SetElevation(double e);
  vtkGetMacro(Elevation, double);
  ///@}

  /**
   * The real sun: azimuth and elevation computed (NOAA's solar position
   * algorithm, refraction included) for a UTC date (year, month 1-12, day)
   * and time (seconds of that UTC day) seen from a longitude and latitude
   * (degrees; the scene origin, say). A night sun gets its negative elevation.
   */
  void SetDateTime(int year, int month, int day, double utcSeconds, double lon, double lat);

  /// The same computation without a light: azimuth and elevation in degrees.
  static void ComputeSolarPosition(int year, int month, int day, double utcSeconds, double lon,
    double lat, double& azimuth, double& elevation);

  /// Unit vector from the scene toward the sun.
  void GetDirectionToSun(double d[3]) const;

  /// Direction toward the sun of any vtkLight (its position minus focal point, normalized).
  static void GetDirectionToLight(vtkLight* light, double d[3]);

  /**
   * The sun of a renderer: its first switched-on directional light. Returns
   * it (nullptr when there is none: then `d` is +Z) and stores in `d` the unit
   * vector toward it in world coordinates (headlights and camera lights use
   * their transformed geometry). `shaderIndex`, when given, receives the
   * light's index among the switched-on lights, the numbering of VTK's
   * shader uniforms (lightColor0, lightColor1, ...), or -1.
   * The cloud mapper, its shadows and the surface shading all use this one
   * choice, so that they agree on where the sun is.
   */
  static vtkLight* FindSunLight(vtkRenderer* ren, double d[3], int* shaderIndex = nullptr);

protected:
  vtkMiniBaySun();
  ~vtkMiniBaySun() override = default;

  void UpdateDirection();

  double Azimuth = 225.0;
  double Elevation = 35.0;

private:
  vtkMiniBaySun(const vtkMiniBaySun&) = delete;
  void operator=(const vtkMiniBaySun&) = delete;
};

#endif
