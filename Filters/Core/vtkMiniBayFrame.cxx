// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayFrame.h"

#include "MiniBayMercator.h"

#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"

#include <cmath>
#include <sstream>
#include <string>

vtkStandardNewMacro(vtkMiniBayFrame);

namespace mm = minibay::mercator;

//------------------------------------------------------------------------------
vtkMiniBayFrame::vtkMiniBayFrame()
{
  vtkMiniBayFrame::GetDefaultOrigin(this->Origin);
}

//------------------------------------------------------------------------------
void vtkMiniBayFrame::GetDefaultOrigin(double origin[3])
{
  origin[0] = -122.4375;
  origin[1] = 37.75;
  origin[2] = 0.0;
}

//------------------------------------------------------------------------------
bool vtkMiniBayFrame::IsValid() const
{
  return std::isfinite(this->Origin[0]) && std::abs(this->Origin[0]) <= 180.0 &&
    mm::ValidLatitude(this->Origin[1]) && std::isfinite(this->Origin[2]);
}

//------------------------------------------------------------------------------
bool vtkMiniBayFrame::GeographicToScene(
  const double origin[3], const double lla[3], double xyz[3])
{
  if (!mm::ValidLatitude(lla[1]) || !mm::ValidLatitude(origin[1]) || !std::isfinite(lla[0]) ||
    !std::isfinite(lla[2]))
  {
    return false;
  }
  const double scale = mm::EarthCircumference * std::cos(origin[1] * mm::Pi / 180.0);
  const double dx = mm::XFromLng(lla[0]) - mm::XFromLng(origin[0]);
  const double dy = mm::YFromLat(lla[1]) - mm::YFromLat(origin[1]);
  const double dz = mm::ZFromAltitude(lla[2], lla[1]) - mm::ZFromAltitude(origin[2], origin[1]);
  xyz[0] = dx * scale;
  xyz[1] = -dy * scale; // Mercator y grows south; scene +Y is north.
  xyz[2] = dz * scale;
  return true;
}

//------------------------------------------------------------------------------
bool vtkMiniBayFrame::SceneToGeographic(
  const double origin[3], const double xyz[3], double lla[3])
{
  if (!mm::ValidLatitude(origin[1]) || !std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) ||
    !std::isfinite(xyz[2]))
  {
    return false;
  }
  const double scale = mm::EarthCircumference * std::cos(origin[1] * mm::Pi / 180.0);
  const double x = mm::XFromLng(origin[0]) + xyz[0] / scale;
  const double y = mm::YFromLat(origin[1]) - xyz[1] / scale;
  const double lat = mm::LatFromY(y);
  if (!mm::ValidLatitude(lat))
  {
    return false;
  }
  const double z = mm::ZFromAltitude(origin[2], origin[1]) + xyz[2] / scale;
  lla[0] = mm::LngFromX(x);
  lla[1] = lat;
  lla[2] = mm::AltitudeFromZ(z, y);
  return true;
}

//------------------------------------------------------------------------------
bool vtkMiniBayFrame::GeographicToScene(const double lla[3], double xyz[3]) const
{
  return vtkMiniBayFrame::GeographicToScene(this->Origin, lla, xyz);
}

//------------------------------------------------------------------------------
bool vtkMiniBayFrame::SceneToGeographic(const double xyz[3], double lla[3]) const
{
  return vtkMiniBayFrame::SceneToGeographic(this->Origin, xyz, lla);
}

//------------------------------------------------------------------------------
double vtkMiniBayFrame::AltitudeScale(double lat) const
{
  return std::cos(this->Origin[1] * mm::Pi / 180.0) / std::cos(lat * mm::Pi / 180.0);
}

//------------------------------------------------------------------------------
void vtkMiniBayFrame::StampFieldData(vtkDataObject* data) const
{
  vtkMiniBayFrame::StampFieldData(data, this->Origin);
}

//------------------------------------------------------------------------------
void vtkMiniBayFrame::StampFieldData(vtkDataObject* data, const double origin[3])
{
  if (!data)
  {
    return;
  }
  vtkNew<vtkDoubleArray> array;
  array->SetName(vtkMiniBayFrame::FieldDataName());
  array->SetNumberOfComponents(3);
  array->SetComponentName(0, "Longitude");
  array->SetComponentName(1, "Latitude");
  array->SetComponentName(2, "Altitude");
  array->InsertNextTuple(origin);
  vtkFieldData* fd = data->GetFieldData();
  if (!fd)
  {
    vtkNew<vtkFieldData> newFd;
    data->SetFieldData(newFd);
    fd = newFd;
  }
  fd->RemoveArray(vtkMiniBayFrame::FieldDataName());
  fd->AddArray(array);
}

//------------------------------------------------------------------------------
bool vtkMiniBayFrame::ReadFieldData(vtkDataObject* data, double origin[3])
{
  if (!data || !data->GetFieldData())
  {
    return false;
  }
  vtkDataArray* array = data->GetFieldData()->GetArray(vtkMiniBayFrame::FieldDataName());
  if (!array || array->GetNumberOfComponents() != 3 || array->GetNumberOfTuples() < 1)
  {
    return false;
  }
  array->GetTuple(0, origin);
  return std::isfinite(origin[0]) && mm::ValidLatitude(origin[1]) && std::isfinite(origin[2]);
}

//------------------------------------------------------------------------------
bool vtkMiniBayFrame::SameOrigin(const double a[3], const double b[3])
{
  return std::abs(a[0] - b[0]) <= 1e-9 && std::abs(a[1] - b[1]) <= 1e-9 &&
    std::abs(a[2] - b[2]) <= 1e-3;
}

//------------------------------------------------------------------------------
bool vtkMiniBayFrame::CheckValidOrigin(const double origin[3], std::string* message)
{
  vtkNew<vtkMiniBayFrame> frame;
  frame->SetOrigin(origin);
  if (frame->IsValid())
  {
    return true;
  }
  if (message)
  {
    std::ostringstream m;
    m << "Origin: invalid scene origin (" << origin[0] << ", " << origin[1] << ", " << origin[2]
      << ").";
    *message = m.str();
  }
  return false;
}

//------------------------------------------------------------------------------
bool vtkMiniBayFrame::CheckOrigin(vtkDataObject* data, const double origin[3], std::string* message)
{
  double o[3];
  if (!data || !vtkMiniBayFrame::ReadFieldData(data, o) || vtkMiniBayFrame::SameOrigin(o, origin))
  {
    return true;
  }
  if (message)
  {
    std::ostringstream m;
    m.precision(10);
    m << "its frame origin (" << o[0] << ", " << o[1] << ", " << o[2] << ") differs from Origin ("
      << origin[0] << ", " << origin[1] << ", " << origin[2] << ")";
    *message = m.str();
  }
  return false;
}

//------------------------------------------------------------------------------
bool vtkMiniBayFrame::SetCheckedOrigin(
  const double origin[3], vtkDataObject* terrain, std::string* message)
{
  if (!vtkMiniBayFrame::CheckValidOrigin(origin, message))
  {
    return false;
  }
  this->SetOrigin(origin);
  std::string terrainError;
  if (!vtkMiniBayFrame::CheckOrigin(terrain, origin, &terrainError))
  {
    if (message)
    {
      *message = "terrain: " + terrainError + ".";
    }
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkMiniBayFrame::CheckCompatible(vtkDataObject* const* data, int count, std::string* message)
{
  bool have = false;
  double first[3] = { 0, 0, 0 };
  for (int i = 0; i < count; ++i)
  {
    double o[3];
    if (!vtkMiniBayFrame::ReadFieldData(data[i], o))
    {
      continue;
    }
    if (!have)
    {
      std::copy(o, o + 3, first);
      have = true;
    }
    else if (!vtkMiniBayFrame::SameOrigin(first, o))
    {
      if (message)
      {
        std::ostringstream s;
        s.precision(10);
        s << "scene frames differ: input 0 has origin (" << first[0] << ", " << first[1] << ", "
          << first[2] << "), input " << i << " has (" << o[0] << ", " << o[1] << ", " << o[2]
          << ")";
        *message = s.str();
      }
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkMiniBayFrame::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Origin: (" << this->Origin[0] << ", " << this->Origin[1] << ", "
     << this->Origin[2] << ")\n";
}
