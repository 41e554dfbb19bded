// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayCloudRendering.h"

#include <MiniBayCloudMapperParameters.h>
#include <vtkMiniBayCloudMapper.h>

namespace minibay
{
void CloudRenderSettings::Parse(
  const nlohmann::json& value, const JsonReader& reader, const std::string& path)
{
  reader.RequireObject(value, path);
  reader.CheckKeys(value, path, { "steps", "maxSteps", "lighting", "dithering", "bounds" });
  const Parameter& steps = CloudMapperParameters::Steps;
  const Parameter& maxSteps = CloudMapperParameters::MaximumNumberOfSteps;
  this->Steps =
    reader.Integer(value, steps.Key, path, this->Steps, steps.IntMin(), steps.IntMax());
  this->MaxSteps =
    reader.Integer(value, maxSteps.Key, path, this->MaxSteps, maxSteps.IntMin(), maxSteps.IntMax());
  const std::string lighting = reader.String(value, "lighting", path,
    this->PhysicallyBased ? "physical" : "densityDrop");
  if (lighting != "densityDrop" && lighting != "physical")
  {
    reader.Fail(JsonReader::Join(path, "lighting"),
      "expected \"densityDrop\" or \"physical\", got \"" + lighting + "\"");
  }
  this->PhysicallyBased = lighting == "physical";
  this->Dithering = reader.Bool(value, "dithering", path, this->Dithering);
  const std::string bounds = reader.String(value, "bounds", path, this->Box ? "box" : "sphere");
  if (bounds != "sphere" && bounds != "box")
  {
    reader.Fail(JsonReader::Join(path, "bounds"),
      "expected \"sphere\" or \"box\", got \"" + bounds + "\"");
  }
  this->Box = bounds == "box";
}

void CloudRenderSettings::Apply(vtkMiniBayCloudMapper* mapper, double radius) const
{
  mapper->SetReferenceLength(radius);
  mapper->SetSteps(this->Steps);
  mapper->SetMaximumNumberOfSteps(this->MaxSteps);
  mapper->SetLightingMode(this->PhysicallyBased ? vtkMiniBayCloudMapper::PhysicallyBased
                                                : vtkMiniBayCloudMapper::DensityDrop);
  mapper->SetDithering(this->Dithering);
  mapper->SetBoundsShape(this->Box ? vtkMiniBayCloudMapper::Box : vtkMiniBayCloudMapper::Sphere);
}
}
