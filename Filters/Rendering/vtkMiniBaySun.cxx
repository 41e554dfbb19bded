// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBaySun.h"

#include "MiniBaySolarPosition.h"
#include "vtkMath.h"
#include "vtkLightCollection.h"
#include "vtkObjectFactory.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkMiniBaySun);

//------------------------------------------------------------------------------
vtkMiniBaySun::vtkMiniBaySun()
{
  this->SetLightTypeToSceneLight();
  this->PositionalOff();
  this->SetColor(1.0, 0.97, 0.9);
  this->UpdateDirection();
}

//------------------------------------------------------------------------------
void vtkMiniBaySun::SetAzimuth(double a)
{
  a = std::min(360.0, std::max(-360.0, a));
  if (a != this->Azimuth)
  {
    this->Azimuth = a;
    this->UpdateDirection();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkMiniBaySun::SetElevation(double e)
{
  e = std::min(90.0, std::max(-90.0, e));
  if (e != this->Elevation)
  {
    this->Elevation = e;
    this->UpdateDirection();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkMiniBaySun::ComputeSolarPosition(int year, int month, int day, double utcSeconds,
  double lon, double lat, double& azimuth, double& elevation)
{
  const minibay::sun::SolarPosition p =
    minibay::sun::Compute(year, month, day, utcSeconds, lon, lat);
  azimuth = p.Azimuth;
  elevation = p.Elevation;
}

//------------------------------------------------------------------------------
void vtkMiniBaySun::SetDateTime(int year, int month, int day, double utcSeconds, double lon, double lat)
{
  double az, el;
  vtkMiniBaySun::ComputeSolarPosition(year, month, day, utcSeconds, lon, lat, az, el);
  this->SetAzimuth(az);
  this->SetElevation(el);
}

//------------------------------------------------------------------------------
void vtkMiniBaySun::GetDirectionToSun(double d[3]) const
{
  const double az = vtkMath::RadiansFromDegrees(this->Azimuth);
  const double el = vtkMath::RadiansFromDegrees(this->Elevation);
  d[0] = std::sin(az) * std::cos(el);
  d[1] = std::cos(az) * std::cos(el);
  d[2] = std::sin(el);
}

//------------------------------------------------------------------------------
namespace
{
/// Unit vector from focal point f to position p; +Z when they coincide.
void UnitFromTo(const double f[3], const double p[3], double d[3])
{
  for (int i = 0; i < 3; ++i)
  {
    d[i] = p[i] - f[i];
  }
  if (vtkMath::Normalize(d) == 0.0)
  {
    d[0] = d[1] = 0.0;
    d[2] = 1.0;
  }
}
}

//------------------------------------------------------------------------------
void vtkMiniBaySun::GetDirectionToLight(vtkLight* light, double d[3])
{
  UnitFromTo(light->GetFocalPoint(), light->GetPosition(), d);
}

//------------------------------------------------------------------------------
vtkLight* vtkMiniBaySun::FindSunLight(vtkRenderer* ren, double d[3], int* shaderIndex)
{
  d[0] = d[1] = 0.0;
  d[2] = 1.0;
  if (shaderIndex)
  {
    *shaderIndex = -1;
  }
  if (!ren)
  {
    return nullptr;
  }
  vtkLightCollection* lights = ren->GetLights();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  int index = 0;
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (!light->GetSwitch())
    {
      continue;
    }
    if (light->GetPositional())
    {
      ++index;
      continue;
    }
    if (light->LightTypeIsSceneLight())
    {
      vtkMiniBaySun::GetDirectionToLight(light, d);
    }
    else
    {
      // Headlights and camera lights: their transformed geometry is in world coordinates.
      double pos[3], focal[3];
      light->GetTransformedPosition(pos);
      light->GetTransformedFocalPoint(focal);
      UnitFromTo(focal, pos, d);
    }
    if (shaderIndex)
    {
      *shaderIndex = index;
    }
    return light;
  }
  return nullptr;
}

//------------------------------------------------------------------------------
void vtkMiniBaySun::UpdateDirection()
{
  double d[3];
  this->GetDirectionToSun(d);
  this->SetFocalPoint(0.0, 0.0, 0.0);
  this->SetPosition(d);
}

//------------------------------------------------------------------------------
void vtkMiniBaySun::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Azimuth: " << this->Azimuth << "\n";
  os << indent << "Elevation: " << this->Elevation << "\n";
}
