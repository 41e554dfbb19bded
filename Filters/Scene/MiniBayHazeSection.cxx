// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayHazeSection.h"

#include <MiniBayAtmosphereParameters.h>
#include <vtkMiniBayAtmosphere.h>

namespace minibay
{
void HazeSection::Parse(const nlohmann::json& v, const JsonReader& reader)
{
  const std::string key = "haze";
  if (v.is_boolean())
  {
    this->Enabled = v.get<bool>();
    return;
  }
  if (!v.is_object())
  {
    reader.Fail(key, "expected true, false or an object with enabled, density, color, heightFalloff");
  }
  reader.CheckKeys(v, key, { "enabled", "density", "color", "heightFalloff" });
  this->Enabled = reader.Bool(v, "enabled", key, true);
  // Ranges: the atmosphere's (MiniBayAtmosphereParameters.h); without a key, its default.
  this->Density = reader.Number(v, key, HazeParameters::HazeDensity, this->Density);
  this->HeightFalloff = reader.Number(v, key, HazeParameters::HazeHeightFalloff, this->HeightFalloff);
  if (v.contains("color"))
  {
    reader.Color(v, "color", key, this->Color);
  }
}

void HazeSection::Build(SceneContext& context)
{
  vtkMiniBayAtmosphere* air = context.Atmosphere;
  air->SetHaze(this->Enabled);
  if (this->Density >= 0.0)
  {
    air->SetHazeDensity(this->Density);
  }
  if (this->HeightFalloff >= 0.0)
  {
    air->SetHazeHeightFalloff(this->HeightFalloff);
  }
  if (this->Color[0] >= 0.0)
  {
    air->SetHazeColor(this->Color);
  }
}
}
