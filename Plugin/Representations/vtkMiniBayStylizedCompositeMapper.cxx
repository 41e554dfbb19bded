// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayStylizedCompositeMapper.h"

#include "vtkMiniBayStylizedHooks.h"
#include "vtkMiniBayStylizedShading.h"

#include <vtkCompositeMapperHelper2.h>
#include <vtkObjectFactory.h>

namespace
{
/**
 * The per-block drawing of vtkMiniBayStylizedCompositeMapper: the hooks of
 * vtkMiniBayStylizedMapper (vtkMiniBayStylizedHooks) over VTK's helper, with
 * the mapper's shading and a program state of its own.
 */
class vtkMiniBayStylizedCompositeHelper
  : public vtkMiniBayStylizedHooks<vtkCompositeMapperHelper2>
{
public:
  static vtkMiniBayStylizedCompositeHelper* New();
  vtkTypeMacro(vtkMiniBayStylizedCompositeHelper, vtkCompositeMapperHelper2);

  void SetShading(vtkMiniBayStylizedShading* shading)
  {
    if (vtkMiniBayStylizedShading::Assign(this->Shading, shading))
    {
      this->Modified();
    }
  }

protected:
  vtkMiniBayStylizedCompositeHelper() = default;
  ~vtkMiniBayStylizedCompositeHelper() override = default;

private:
  vtkMiniBayStylizedCompositeHelper(const vtkMiniBayStylizedCompositeHelper&) = delete;
  void operator=(const vtkMiniBayStylizedCompositeHelper&) = delete;
};

vtkStandardNewMacro(vtkMiniBayStylizedCompositeHelper);
}

vtkStandardNewMacro(vtkMiniBayStylizedCompositeMapper);

vtkMiniBayStylizedCompositeMapper::vtkMiniBayStylizedCompositeMapper()
  : Shading(vtkSmartPointer<vtkMiniBayStylizedShading>::New())
{
}

vtkMiniBayStylizedCompositeMapper::~vtkMiniBayStylizedCompositeMapper() = default;

void vtkMiniBayStylizedCompositeMapper::SetShading(vtkMiniBayStylizedShading* shading)
{
  if (vtkMiniBayStylizedShading::Assign(this->Shading, shading))
  {
    this->Modified(); // helpers pick it up in CopyMapperValuesToHelper
  }
}

vtkMiniBayStylizedShading* vtkMiniBayStylizedCompositeMapper::GetShading() const
{
  return this->Shading;
}

vtkCompositeMapperHelper2* vtkMiniBayStylizedCompositeMapper::CreateHelper()
{
  auto* helper = vtkMiniBayStylizedCompositeHelper::New();
  helper->SetShading(this->Shading);
  return helper;
}

void vtkMiniBayStylizedCompositeMapper::CopyMapperValuesToHelper(vtkCompositeMapperHelper2* helper)
{
  this->Superclass::CopyMapperValuesToHelper(helper);
  if (auto* stylized = vtkMiniBayStylizedCompositeHelper::SafeDownCast(helper))
  {
    stylized->SetShading(this->Shading);
  }
}

void vtkMiniBayStylizedCompositeMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Shading->ReleaseGraphicsResources(window);
  this->Superclass::ReleaseGraphicsResources(window);
}

void vtkMiniBayStylizedCompositeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Shading:\n";
  this->Shading->PrintSelf(os, indent.GetNextIndent());
}
