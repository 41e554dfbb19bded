// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayStylizedMapper.h"

#include "vtkMiniBayStylizedShading.h"

#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkMiniBayStylizedMapper);

//------------------------------------------------------------------------------
vtkMiniBayStylizedMapper::vtkMiniBayStylizedMapper() = default;

//------------------------------------------------------------------------------
vtkMiniBayStylizedMapper::~vtkMiniBayStylizedMapper() = default;

//------------------------------------------------------------------------------
void vtkMiniBayStylizedMapper::SetShading(vtkMiniBayStylizedShading* shading)
{
  if (vtkMiniBayStylizedShading::Assign(this->Shading, shading))
  {
    this->Modified(); // a new shading may need another shader
  }
}

//------------------------------------------------------------------------------
void vtkMiniBayStylizedMapper::SetStyle(int style)
{
  // The shading's time stamp triggers the rebuild; the mapper's own MTime is
  // left alone so that uniform-only changes never rebuild shaders.
  this->Shading->SetStyle(style);
}

//------------------------------------------------------------------------------
int vtkMiniBayStylizedMapper::GetStyle() const
{
  return this->Shading->GetStyle();
}

//------------------------------------------------------------------------------
void vtkMiniBayStylizedMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ShaderFallback: " << (this->Program.Fallback ? "on" : "off") << "\n";
  os << indent << "ShaderBuildCount: " << this->Program.BuildCount << "\n";
  os << indent << "Shading:\n";
  this->Shading->PrintSelf(os, indent.GetNextIndent());
}
