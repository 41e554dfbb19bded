// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayCloudFieldSource.h"

#include "MiniBayCloudModel.h"
#include "MiniBayMercator.h"
#include "vtkMiniBayFrame.h"

#include "vtkObjectFactory.h"

#include <cmath>
#include <random>
#include <sstream>

vtkStandardNewMacro(vtkMiniBayCloudFieldSource);

namespace
{
bool ValidRange(const double r[2])
{
  return std::isfinite(r[0]) && std::isfinite(r[1]) && r[0] <= r[1];
}
}

//------------------------------------------------------------------------------
vtkMiniBayCloudFieldSource::vtkMiniBayCloudFieldSource() = default;

//------------------------------------------------------------------------------
vtkMiniBayCloudFieldSource::~vtkMiniBayCloudFieldSource() = default;

//------------------------------------------------------------------------------
bool vtkMiniBayCloudFieldSource::BuildClouds(
  const double origin[3], std::vector<minibay::CloudSphere>& clouds, std::string& error)
{
  std::ostringstream e;
  if (!ValidRange(this->LongitudeRange) || this->LongitudeRange[0] < -180.0 ||
    this->LongitudeRange[1] > 180.0)
  {
    e << "LongitudeRange: [" << this->LongitudeRange[0] << ", " << this->LongitudeRange[1]
      << "] must be an ordered range within [-180, 180] degrees";
  }
  else if (!ValidRange(this->LatitudeRange) ||
    this->LatitudeRange[0] < -minibay::mercator::MaxLatitude ||
    this->LatitudeRange[1] > minibay::mercator::MaxLatitude)
  {
    const std::string limit = minibay::mercator::MaxLatitudeText();
    e << "LatitudeRange: [" << this->LatitudeRange[0] << ", " << this->LatitudeRange[1]
      << "] must be an ordered range within [-" << limit << ", " << limit << "] degrees";
  }
  else if (!ValidRange(this->AltitudeRange))
  {
    e << "AltitudeRange: [" << this->AltitudeRange[0] << ", " << this->AltitudeRange[1]
      << "] m must be a finite, ordered range";
  }
  else if (!ValidRange(this->RadiusRange) || !(this->RadiusRange[0] > 0.0))
  {
    e << "RadiusRange: [" << this->RadiusRange[0] << ", " << this->RadiusRange[1]
      << "] m must be an ordered range of positive radii";
  }
  if (!e.str().empty())
  {
    error = e.str();
    return false;
  }

  // A stream of its own, so the scatter does not depend on the noise tables.
  std::mt19937 rng(static_cast<std::uint32_t>(this->Seed) ^ 0x9e3779b9u);
  auto uniform = [&rng] { return (rng() >> 8) * (1.0 / 16777216.0); }; // [0, 1), 24 bits
  auto lerp = [](const double r[2], double u) { return r[0] + u * (r[1] - r[0]); };
  clouds.clear();
  clouds.reserve(static_cast<size_t>(this->NumberOfClouds));
  for (int i = 0; i < this->NumberOfClouds; ++i)
  {
    minibay::CloudSphere c;
    c.LonLatAlt[0] = lerp(this->LongitudeRange, uniform());
    c.LonLatAlt[1] = lerp(this->LatitudeRange, uniform());
    c.LonLatAlt[2] = lerp(this->AltitudeRange, uniform());
    c.Radius = lerp(this->RadiusRange, uniform());
    for (double& p : c.Phase)
    {
      p = 256.0 * uniform();
    }
    if (!vtkMiniBayFrame::GeographicToScene(origin, c.LonLatAlt, c.Center))
    {
      error = "LatitudeRange: a cloud center falls outside Web Mercator";
      return false;
    }
    clouds.push_back(c);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkMiniBayCloudFieldSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfClouds: " << this->NumberOfClouds << "\n";
  os << indent << "LongitudeRange: [" << this->LongitudeRange[0] << ", "
     << this->LongitudeRange[1] << "]\n";
  os << indent << "LatitudeRange: [" << this->LatitudeRange[0] << ", " << this->LatitudeRange[1]
     << "]\n";
  os << indent << "AltitudeRange: [" << this->AltitudeRange[0] << ", " << this->AltitudeRange[1]
     << "] m\n";
  os << indent << "RadiusRange: [" << this->RadiusRange[0] << ", " << this->RadiusRange[1]
     << "] m\n";
}
