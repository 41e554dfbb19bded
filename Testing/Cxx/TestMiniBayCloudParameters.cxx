// SPDX-License-Identifier: BSD-3-Clause
// The cloud parameter tables (MiniBayCloudParameters.h,
// MiniBayCloudMapperParameters.h) against the ParaView XML: each property of
// the cloud sources and of the Cloud Volume representation that a table
// names has the table's default and range domain, and every one-value
// property with a range domain is in a table. The XML is static; this test
// keeps it and the tables one fact. The classes' defaults and set-clamps
// follow the tables too.
#include "MiniBayParameterXMLCheck.h"
#include "MiniBayTestUtilities.h"

#include <MiniBayCloudMapperParameters.h>
#include <MiniBayCloudParameters.h>
#include <vtkMiniBayCloudFieldSource.h>
#include <vtkMiniBayCloudMapper.h>
#include <vtkMiniBayCloudSource.h>
#include <vtkMiniBayVDBReader.h>
#include <vtkNew.h>

#include <cstdlib>
#include <set>
#include <string>
#include <vector>

int TestMiniBayCloudParameters(int, char*[])
{
  using namespace minibay::test;
  auto clouds = ReadPluginXML("MiniBayClouds.xml");
  auto reps = ReadPluginXML("MiniBayRepresentations.xml");
  MINIBAY_CHECK(clouds && reps);

  namespace S = minibay::CloudSourceParameters;
  int errors = CheckTable("CloudSourceParameters", S::All) +
    CheckTable("CloudFieldParameters", minibay::CloudFieldParameters::All) +
    CheckTable("CloudMapperParameters", minibay::CloudMapperParameters::All) +
    CheckTable("CloudShadowParameters", minibay::CloudShadowParameters::All);
  errors += CheckProxy(clouds, "MiniBayCloudSource", Properties(S::All));

  // The field: the shared parameters but Radius (it has RadiusRange), and its own.
  std::vector<XMLProperty> field;
  for (const XMLProperty& p : Properties(S::All))
  {
    if (p.Entry != &S::Radius)
    {
      field.push_back(p);
    }
  }
  for (const XMLProperty& p : Properties(minibay::CloudFieldParameters::All))
  {
    field.push_back(p);
  }
  errors += CheckProxy(clouds, "MiniBayCloudFieldSource", field);
  errors += CheckTable("VDBReaderParameters", minibay::VDBReaderParameters::All) +
    CheckProxy(clouds, "MiniBayVDBReader", Properties(minibay::VDBReaderParameters::All));

  // The Cloud Volume representation: properties named "Cloud" + the mapper's (or shadows') name;
  // the mapper's parameters that the representation does not show are not required.
  std::vector<XMLProperty> mapper = Properties(minibay::CloudMapperParameters::All, "Cloud");
  for (const XMLProperty& p : Properties(minibay::CloudShadowParameters::All, "Cloud"))
  {
    mapper.push_back(p);
  }
  const std::set<std::string> shown = { "ReferenceLength", "Steps", "MaximumNumberOfSteps",
    "OpacityThreshold", "Extinction", "OpacityPerVoxel", "Ambient", "LightSteps",
    "ShadowStrength", "ShadowResolution" };
  for (XMLProperty& p : mapper)
  {
    p.Required = shown.count(p.Entry->Name) > 0;
  }
  errors += CheckProxy(reps, "MiniBayCloudVolumeRepresentation", mapper);
  MINIBAY_CHECK(errors == 0);

  // The classes start at the tables' defaults and clamp to their ranges.
  vtkNew<vtkMiniBayCloudSource> s;
  MINIBAY_CHECK(s->GetRadius() == S::Radius.Default && s->GetVoxelSize() == S::VoxelSize.Default);
  MINIBAY_CHECK(s->GetFrequency() == 0.0025 && s->GetOctaves() == 4);
  s->SetOctaves(99);
  MINIBAY_CHECK(s->GetOctaves() == S::Octaves.IntMax());
  s->SetMemoryBudget(0.0);
  MINIBAY_CHECK(s->GetMemoryBudget() == S::MemoryBudget.Min);
  vtkNew<vtkMiniBayVDBReader> vdb;
  MINIBAY_CHECK(vdb->GetMemoryBudget() == minibay::VDBReaderParameters::MemoryBudget.Default);
  vdb->SetMemoryBudget(0.0);
  MINIBAY_CHECK(vdb->GetMemoryBudget() == minibay::VDBReaderParameters::MemoryBudget.Min);
  vtkNew<vtkMiniBayCloudFieldSource> f;
  MINIBAY_CHECK(f->GetNumberOfClouds() == 20);
  vtkNew<vtkMiniBayCloudMapper> m;
  MINIBAY_CHECK(m->GetSteps() == minibay::CloudMapperParameters::Steps.IntDefault());
  MINIBAY_CHECK(m->GetMaximumNumberOfSteps() == 1024 && m->GetExtinction() == 10.0);
  m->SetLightSteps(1000);
  MINIBAY_CHECK(m->GetLightSteps() == minibay::CloudMapperParameters::LightSteps.IntMax());
  m->SetReductionFactor(0);
  MINIBAY_CHECK(m->GetReductionFactor() == 1);
  return EXIT_SUCCESS;
}
