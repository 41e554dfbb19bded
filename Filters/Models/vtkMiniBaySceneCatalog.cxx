// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBaySceneCatalog.h"

#include "vtkMiniBayFrame.h"
#include "vtkMiniBayModelPlacement.h"

#include "vtkAlgorithmOutput.h"
#include "vtkDataObject.h"
#include "vtkObjectFactory.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTimeStamp.h"

#include <algorithm>
#include <unordered_map>
#include <vector>

vtkStandardNewMacro(vtkMiniBaySceneCatalog);

struct vtkMiniBaySceneCatalog::Internals
{
  struct Entry
  {
    vtkSmartPointer<vtkMiniBayModelPlacement> Placement;
    std::string Shading;
    vtkTimeStamp ShadingTime;
  };
  std::unordered_map<std::string, Entry> Entries;
  vtkSmartPointer<vtkAlgorithmOutput> Terrain;

  Entry* Find(const std::string& id)
  {
    auto it = this->Entries.find(id);
    return it == this->Entries.end() ? nullptr : &it->second;
  }
};

#define MINIBAY_CATALOG_ENTRY(entry, id, ret)                                                    \
  Internals::Entry* entry = this->Impl->Find(id);                                                \
  if (!entry)                                                                                    \
  {                                                                                              \
    vtkErrorMacro("unknown id '" << id << "'");                                                  \
    return ret;                                                                                  \
  }

//------------------------------------------------------------------------------
vtkMiniBaySceneCatalog::vtkMiniBaySceneCatalog()
  : Impl(new Internals)
{
  vtkMiniBayFrame::GetDefaultOrigin(this->Origin);
}

//------------------------------------------------------------------------------
vtkMiniBaySceneCatalog::~vtkMiniBaySceneCatalog() = default;

//------------------------------------------------------------------------------
void vtkMiniBaySceneCatalog::SetOrigin(double lon, double lat, double alt)
{
  if (this->Origin[0] == lon && this->Origin[1] == lat && this->Origin[2] == alt)
  {
    return;
  }
  this->Origin[0] = lon;
  this->Origin[1] = lat;
  this->Origin[2] = alt;
  for (auto& kv : this->Impl->Entries)
  {
    kv.second.Placement->SetOrigin(this->Origin);
  }
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkMiniBaySceneCatalog::SetTerrainConnection(vtkAlgorithmOutput* terrain)
{
  this->Impl->Terrain = terrain;
  for (auto& kv : this->Impl->Entries)
  {
    kv.second.Placement->SetInputConnection(1, terrain);
  }
  this->Modified();
}

//------------------------------------------------------------------------------
std::string vtkMiniBaySceneCatalog::ListId(const std::string& prefix, int i)
{
  return prefix + "-" + std::to_string(i);
}

//------------------------------------------------------------------------------
bool vtkMiniBaySceneCatalog::AddEntry(const std::string& id, vtkDataObject* data)
{
  if (id.empty())
  {
    vtkErrorMacro("empty id: every catalog entry needs a unique id");
    return false;
  }
  if (!data)
  {
    vtkErrorMacro("entry '" << id << "': no data");
    return false;
  }
  auto inserted = this->Impl->Entries.emplace(id, Internals::Entry());
  if (!inserted.second)
  {
    vtkErrorMacro("duplicate id '" << id << "': an entry with this id already exists");
    return false;
  }
  Internals::Entry& e = inserted.first->second;
  e.Placement = vtkSmartPointer<vtkMiniBayModelPlacement>::New();
  e.Placement->SetOrigin(this->Origin);
  e.Placement->SetPosition(this->Origin[0], this->Origin[1], this->Origin[2]);
  e.Placement->SetInputDataObject(0, data);
  if (this->Impl->Terrain)
  {
    e.Placement->SetInputConnection(1, this->Impl->Terrain);
  }
  e.ShadingTime.Modified();
  this->Modified();
  return true;
}

//------------------------------------------------------------------------------
bool vtkMiniBaySceneCatalog::AddEntryConnection(const std::string& id, vtkAlgorithmOutput* port)
{
  if (!port)
  {
    vtkErrorMacro("entry '" << id << "': no input connection");
    return false;
  }
  if (id.empty())
  {
    vtkErrorMacro("empty id: every catalog entry needs a unique id");
    return false;
  }
  if (this->Impl->Find(id))
  {
    vtkErrorMacro("duplicate id '" << id << "': an entry with this id already exists");
    return false;
  }
  Internals::Entry& e = this->Impl->Entries[id];
  e.Placement = vtkSmartPointer<vtkMiniBayModelPlacement>::New();
  e.Placement->SetOrigin(this->Origin);
  e.Placement->SetPosition(this->Origin[0], this->Origin[1], this->Origin[2]);
  e.Placement->SetInputConnection(0, port);
  if (this->Impl->Terrain)
  {
    e.Placement->SetInputConnection(1, this->Impl->Terrain);
  }
  e.ShadingTime.Modified();
  this->Modified();
  return true;
}

//------------------------------------------------------------------------------
bool vtkMiniBaySceneCatalog::AddEntries(const std::string& prefix, int count, vtkDataObject* data)
{
  if (prefix.empty() || count < 0 || !data)
  {
    vtkErrorMacro("AddEntries: need a non-empty prefix, a count >= 0 and data");
    return false;
  }
  for (int i = 0; i < count; ++i)
  {
    if (this->Impl->Find(ListId(prefix, i)))
    {
      vtkErrorMacro("duplicate id '" << ListId(prefix, i) << "': an entry with this id already exists");
      return false;
    }
  }
  this->Impl->Entries.reserve(this->Impl->Entries.size() + count);
  for (int i = 0; i < count; ++i)
  {
    this->AddEntry(ListId(prefix, i), data);
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkMiniBaySceneCatalog::RemoveEntry(const std::string& id)
{
  if (this->Impl->Entries.erase(id) == 0)
  {
    vtkErrorMacro("unknown id '" << id << "'");
    return false;
  }
  this->Modified();
  return true;
}

//------------------------------------------------------------------------------
void vtkMiniBaySceneCatalog::RemoveAllEntries()
{
  this->Impl->Entries.clear();
  this->Modified();
}

//------------------------------------------------------------------------------
bool vtkMiniBaySceneCatalog::HasEntry(const std::string& id) const
{
  return this->Impl->Find(id) != nullptr;
}

//------------------------------------------------------------------------------
int vtkMiniBaySceneCatalog::GetNumberOfEntries() const
{
  return static_cast<int>(this->Impl->Entries.size());
}

//------------------------------------------------------------------------------
void vtkMiniBaySceneCatalog::GetIds(vtkStringArray* ids) const
{
  std::vector<std::string> all;
  all.reserve(this->Impl->Entries.size());
  for (const auto& kv : this->Impl->Entries)
  {
    all.push_back(kv.first);
  }
  std::sort(all.begin(), all.end());
  ids->SetNumberOfValues(static_cast<vtkIdType>(all.size()));
  for (size_t i = 0; i < all.size(); ++i)
  {
    ids->SetValue(static_cast<vtkIdType>(i), all[i]);
  }
}

//------------------------------------------------------------------------------
bool vtkMiniBaySceneCatalog::SetPosition(const std::string& id, double lon, double lat, double alt)
{
  MINIBAY_CATALOG_ENTRY(e, id, false);
  std::string message;
  vtkMiniBayModelPlacement* p = e->Placement;
  if (!vtkMiniBayModelPlacement::CheckPlacement(
        lon, lat, alt, p->GetHeading(), p->GetPitch(), p->GetRoll(), p->GetScale(), &message))
  {
    vtkErrorMacro("entry '" << id << "': " << message);
    return false;
  }
  p->SetPosition(lon, lat, alt);
  return true;
}

//------------------------------------------------------------------------------
bool vtkMiniBaySceneCatalog::SetRotation(
  const std::string& id, double heading, double pitch, double roll)
{
  MINIBAY_CATALOG_ENTRY(e, id, false);
  std::string message;
  vtkMiniBayModelPlacement* p = e->Placement;
  if (!vtkMiniBayModelPlacement::CheckPlacement(p->GetLongitude(), p->GetLatitude(),
        p->GetAltitude(), heading, pitch, roll, p->GetScale(), &message))
  {
    vtkErrorMacro("entry '" << id << "': " << message);
    return false;
  }
  p->SetHeading(heading);
  p->SetPitch(pitch);
  p->SetRoll(roll);
  return true;
}

//------------------------------------------------------------------------------
bool vtkMiniBaySceneCatalog::SetScale(const std::string& id, double metersPerUnit)
{
  MINIBAY_CATALOG_ENTRY(e, id, false);
  std::string message;
  vtkMiniBayModelPlacement* p = e->Placement;
  if (!vtkMiniBayModelPlacement::CheckPlacement(p->GetLongitude(), p->GetLatitude(),
        p->GetAltitude(), p->GetHeading(), p->GetPitch(), p->GetRoll(), metersPerUnit, &message))
  {
    vtkErrorMacro("entry '" << id << "': " << message);
    return false;
  }
  p->SetScale(metersPerUnit);
  return true;
}

//------------------------------------------------------------------------------
bool vtkMiniBaySceneCatalog::SetAltitudeMode(const std::string& id, int mode)
{
  MINIBAY_CATALOG_ENTRY(e, id, false);
  if (mode != vtkMiniBayModelPlacement::ABSOLUTE &&
    mode != vtkMiniBayModelPlacement::RELATIVE_TO_TERRAIN)
  {
    vtkErrorMacro("entry '" << id << "': AltitudeMode " << mode << " is not ABSOLUTE or RELATIVE_TO_TERRAIN");
    return false;
  }
  e->Placement->SetAltitudeMode(mode);
  return true;
}

//------------------------------------------------------------------------------
bool vtkMiniBaySceneCatalog::SetModelAxes(const std::string& id, int axes)
{
  MINIBAY_CATALOG_ENTRY(e, id, false);
  if (axes != vtkMiniBayModelPlacement::GLTF_Y_UP && axes != vtkMiniBayModelPlacement::Z_UP)
  {
    vtkErrorMacro("entry '" << id << "': ModelAxes " << axes << " is not GLTF_Y_UP or Z_UP");
    return false;
  }
  e->Placement->SetModelAxes(axes);
  return true;
}

//------------------------------------------------------------------------------
bool vtkMiniBaySceneCatalog::SetShading(const std::string& id, const std::string& shading)
{
  MINIBAY_CATALOG_ENTRY(e, id, false);
  if (e->Shading != shading)
  {
    e->Shading = shading;
    e->ShadingTime.Modified();
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkMiniBaySceneCatalog::SetData(const std::string& id, vtkDataObject* data)
{
  MINIBAY_CATALOG_ENTRY(e, id, false);
  if (!data)
  {
    vtkErrorMacro("entry '" << id << "': no data");
    return false;
  }
  e->Placement->SetInputDataObject(0, data);
  return true;
}

//------------------------------------------------------------------------------
std::string vtkMiniBaySceneCatalog::GetShading(const std::string& id) const
{
  MINIBAY_CATALOG_ENTRY(e, id, std::string());
  return e->Shading;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkMiniBaySceneCatalog::GetShadingTime(const std::string& id) const
{
  MINIBAY_CATALOG_ENTRY(e, id, 0);
  return e->ShadingTime.GetMTime();
}

//------------------------------------------------------------------------------
vtkMiniBayModelPlacement* vtkMiniBaySceneCatalog::GetPlacement(const std::string& id) const
{
  MINIBAY_CATALOG_ENTRY(e, id, nullptr);
  return e->Placement;
}

//------------------------------------------------------------------------------
vtkAlgorithmOutput* vtkMiniBaySceneCatalog::GetOutputPort(const std::string& id) const
{
  MINIBAY_CATALOG_ENTRY(e, id, nullptr);
  return e->Placement->GetOutputPort();
}

//------------------------------------------------------------------------------
void vtkMiniBaySceneCatalog::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Origin: (" << this->Origin[0] << ", " << this->Origin[1] << ", "
     << this->Origin[2] << ")\n";
  os << indent << "NumberOfEntries: " << this->Impl->Entries.size() << "\n";
}
