// SPDX-License-Identifier: BSD-3-Clause
// The cloud parameter tables (MiniBayCloudParameters.h,
// MiniBayCloudMapperParameters.h) against the ParaView XML: each property of
// the cloud sources and of the Cloud Volume representation that a table
// names has the table's default and range domain, and every one-value
// property with a range domain is in a table. The XML is static; this test
// keeps it and the tables one fact. The classes' defaults and set-clamps
// follow the tables too.
#include "MiniBayTestUtilities.h"

#include <MiniBayCloudMapperParameters.h>
#include <MiniBayCloudParameters.h>
#include <vtkMiniBayCloudFieldSource.h>
#include <vtkMiniBayCloudMapper.h>
#include <vtkMiniBayCloudSource.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLUtilities.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace
{
vtkXMLDataElement* FindProxy(vtkXMLDataElement* root, const std::string& name)
{
  if (!root)
  {
    return nullptr;
  }
  const char* n = root->GetAttribute("name");
  const std::string tag = root->GetName();
  if (n && name == n && tag.find("Proxy") != std::string::npos)
  {
    return root;
  }
  for (int i = 0; i < root->GetNumberOfNestedElements(); ++i)
  {
    if (vtkXMLDataElement* found = FindProxy(root->GetNestedElement(i), name))
    {
      return found;
    }
  }
  return nullptr;
}

bool Same(double a, double b)
{
  return a == b || std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b));
}

double Attribute(vtkXMLDataElement* e, const char* name)
{
  const char* v = e ? e->GetAttribute(name) : nullptr;
  return v ? std::strtod(v, nullptr) : std::nan("");
}

/// A range domain's bound: the attribute, or unbounded (±max double) without one.
double Bound(vtkXMLDataElement* range, const char* name)
{
  if (range && !range->GetAttribute(name))
  {
    return std::string(name) == "max" ? std::numeric_limits<double>::max()
                                      : -std::numeric_limits<double>::max();
  }
  return Attribute(range, name);
}

/**
 * Check the properties of `proxy` named prefix + parameter name against the
 * parameters; `required` must all be there. Returns the number of mismatches.
 */
int CheckProxy(vtkXMLDataElement* root, const std::string& proxyName, const std::string& prefix,
  const std::vector<const minibay::Parameter*>& parameters, const std::set<std::string>& required,
  const std::set<std::string>& notInTable)
{
  vtkXMLDataElement* proxy = FindProxy(root, proxyName);
  if (!proxy)
  {
    std::cerr << proxyName << ": no such proxy in the XML\n";
    return 1;
  }
  std::map<std::string, const minibay::Parameter*> byName;
  for (const minibay::Parameter* p : parameters)
  {
    byName[prefix + p->Name] = p;
  }
  int errors = 0;
  std::set<std::string> seen;
  for (int i = 0; i < proxy->GetNumberOfNestedElements(); ++i)
  {
    vtkXMLDataElement* prop = proxy->GetNestedElement(i);
    const std::string tag = prop->GetName();
    const char* nameAttr = prop->GetAttribute("name");
    if (!nameAttr || tag.find("VectorProperty") == std::string::npos)
    {
      continue;
    }
    const std::string name = nameAttr;
    vtkXMLDataElement* range = prop->FindNestedElementWithName(
      tag == "IntVectorProperty" ? "IntRangeDomain" : "DoubleRangeDomain");
    const char* elements = prop->GetAttribute("number_of_elements");
    const bool scalar = elements && std::string(elements) == "1";
    auto it = byName.find(name);
    if (it == byName.end())
    {
      if (scalar && range && notInTable.count(name) == 0)
      {
        std::cerr << proxyName << "." << name << ": a range domain without a table entry\n";
        ++errors;
      }
      continue;
    }
    seen.insert(name);
    const minibay::Parameter& p = *it->second;
    const double def = Attribute(prop, "default_values");
    const double lo = Bound(range, "min"), hi = Bound(range, "max");
    if (!scalar || !Same(def, p.Default) || !Same(lo, p.Min) || !Same(hi, p.Max) ||
      (tag == "IntVectorProperty") != p.Integer)
    {
      std::cerr << proxyName << "." << name << ": XML default " << def << ", range [" << lo
                << ", " << hi << "]; the table says " << p.Default << ", [" << p.Min << ", "
                << p.Max << "]" << (p.Integer ? " (integer)" : "") << "\n";
      ++errors;
    }
  }
  for (const std::string& name : required)
  {
    if (seen.count(prefix + name) == 0)
    {
      std::cerr << proxyName << ": no property " << prefix << name << "\n";
      ++errors;
    }
  }
  return errors;
}
}

int TestMiniBayCloudParameters(int, char*[])
{
  const std::string plugin = std::string(MINIBAY_SOURCE_DIR) + "/Plugin/";
  vtkSmartPointer<vtkXMLDataElement> clouds;
  clouds.TakeReference(vtkXMLUtilities::ReadElementFromFile((plugin + "MiniBayClouds.xml").c_str()));
  vtkSmartPointer<vtkXMLDataElement> reps;
  reps.TakeReference(
    vtkXMLUtilities::ReadElementFromFile((plugin + "MiniBayRepresentations.xml").c_str()));
  MINIBAY_CHECK(clouds && reps);

  namespace S = minibay::CloudSourceParameters;
  std::vector<const minibay::Parameter*> source(std::begin(S::All), std::end(S::All));
  std::set<std::string> sourceNames;
  for (const minibay::Parameter* p : source)
  {
    sourceNames.insert(p->Name);
  }
  int errors = CheckProxy(clouds, "MiniBayCloudSource", "", source, sourceNames, {});

  // The field: the shared parameters but Radius (it has RadiusRange), and its own.
  std::vector<const minibay::Parameter*> field;
  std::set<std::string> fieldNames;
  for (const minibay::Parameter* p : source)
  {
    if (p != &S::Radius)
    {
      field.push_back(p);
      fieldNames.insert(p->Name);
    }
  }
  for (const minibay::Parameter* p : minibay::CloudFieldParameters::All)
  {
    field.push_back(p);
    fieldNames.insert(p->Name);
  }
  errors += CheckProxy(clouds, "MiniBayCloudFieldSource", "", field, fieldNames, {});

  // The Cloud Volume representation: properties named "Cloud" + the mapper's (or shadows') name.
  std::vector<const minibay::Parameter*> mapper(std::begin(minibay::CloudMapperParameters::All),
    std::end(minibay::CloudMapperParameters::All));
  for (const minibay::Parameter* p : minibay::CloudShadowParameters::All)
  {
    mapper.push_back(p);
  }
  errors += CheckProxy(reps, "MiniBayCloudVolumeRepresentation", "Cloud", mapper,
    { "ReferenceLength", "Steps", "MaximumNumberOfSteps", "OpacityThreshold", "Extinction",
      "OpacityPerVoxel", "Ambient", "LightSteps", "ShadowStrength", "ShadowResolution" },
    {});
  MINIBAY_CHECK(errors == 0);

  // The classes start at the tables' defaults and clamp to their ranges.
  vtkNew<vtkMiniBayCloudSource> s;
  MINIBAY_CHECK(s->GetRadius() == S::Radius.Default && s->GetVoxelSize() == S::VoxelSize.Default);
  MINIBAY_CHECK(s->GetFrequency() == 0.0025 && s->GetOctaves() == 4);
  s->SetOctaves(99);
  MINIBAY_CHECK(s->GetOctaves() == S::Octaves.IntMax());
  s->SetMemoryBudget(0.0);
  MINIBAY_CHECK(s->GetMemoryBudget() == S::MemoryBudget.Min);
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
