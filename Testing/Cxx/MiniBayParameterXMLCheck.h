// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayParameterXMLCheck.h
 * @brief A parameter table (MiniBayParameter.h) against a proxy of the ParaView XML.
 *
 * The XML (Plugin/MiniBay*.xml) is static: these checks keep it and the tables one
 * fact. Each property a table names must have the table's default_values
 * and range domain (IntRangeDomain for Int and IdType properties,
 * DoubleRangeDomain for Double ones; a missing min or max is the property
 * type's limit), be one value, and be an Int or IdType property exactly when
 * the parameter is Integer. Every other one-value property of the proxy
 * with a range domain must be in a table too (or named as not in one).
 * Mismatches are printed, one line each, and counted.
 */
#ifndef MiniBayParameterXMLCheck_h
#define MiniBayParameterXMLCheck_h

#include <MiniBayParameter.h>

#include <vtkSmartPointer.h>
#include <vtkType.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLUtilities.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace minibay
{
namespace test
{
/// One property of a proxy and the parameter it is.
struct XMLProperty
{
  std::string Name;           ///< the XML property's name
  const minibay::Parameter* Entry; ///< its table entry
  bool Required = true;       ///< the proxy must have it
};

/// The parameters of a table, each the property prefix + its Name (all required).
template <typename Table>
std::vector<XMLProperty> Properties(const Table& all, const std::string& prefix = "")
{
  std::vector<XMLProperty> out;
  for (const minibay::Parameter* p : all)
  {
    out.push_back({ prefix + p->Name, p, true });
  }
  return out;
}

/// Plugin/<file> of the source tree (MINIBAY_SOURCE_DIR), parsed; null when it cannot be read.
inline vtkSmartPointer<vtkXMLDataElement> ReadPluginXML(const std::string& file)
{
  vtkSmartPointer<vtkXMLDataElement> root;
  root.TakeReference(vtkXMLUtilities::ReadElementFromFile(
    (std::string(MINIBAY_SOURCE_DIR) + "/Plugin/" + file).c_str()));
  if (!root)
  {
    std::cerr << "Plugin/" << file << ": cannot be read\n";
  }
  return root;
}

inline vtkXMLDataElement* FindProxy(vtkXMLDataElement* root, const std::string& name)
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

inline bool Same(double a, double b)
{
  return a == b || std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b));
}

inline double Attribute(vtkXMLDataElement* e, const char* name)
{
  const char* v = e ? e->GetAttribute(name) : nullptr;
  return v ? std::strtod(v, nullptr) : std::nan("");
}

/// A range domain's bound: the attribute, or the property type's limit without one.
inline double Bound(vtkXMLDataElement* range, const char* name, const std::string& tag)
{
  if (range && !range->GetAttribute(name))
  {
    const bool max = std::string(name) == "max";
    if (tag == "IntVectorProperty")
    {
      return max ? VTK_INT_MAX : VTK_INT_MIN;
    }
    if (tag == "IdTypeVectorProperty")
    {
      return max ? static_cast<double>(VTK_ID_MAX) : static_cast<double>(VTK_ID_MIN);
    }
    return max ? std::numeric_limits<double>::max() : -std::numeric_limits<double>::max();
  }
  return Attribute(range, name);
}

/**
 * Check `properties` against the proxy `proxyName` of `root`; `notInTable`
 * names one-value properties with a range domain that no table holds (e.g.
 * a position that every door checks otherwise). Returns the mismatches.
 */
inline int CheckProxy(vtkXMLDataElement* root, const std::string& proxyName,
  const std::vector<XMLProperty>& properties, const std::set<std::string>& notInTable = {})
{
  vtkXMLDataElement* proxy = FindProxy(root, proxyName);
  if (!proxy)
  {
    std::cerr << proxyName << ": no such proxy in the XML\n";
    return 1;
  }
  std::map<std::string, const minibay::Parameter*> byName;
  for (const XMLProperty& p : properties)
  {
    byName[p.Name] = p.Entry;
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
    const bool integer = tag == "IntVectorProperty" || tag == "IdTypeVectorProperty";
    vtkXMLDataElement* range =
      prop->FindNestedElementWithName(integer ? "IntRangeDomain" : "DoubleRangeDomain");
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
    const double lo = Bound(range, "min", tag), hi = Bound(range, "max", tag);
    if (!scalar || !range || !Same(def, p.Default) || !Same(lo, p.Min) || !Same(hi, p.Max) ||
      integer != p.Integer)
    {
      std::cerr << proxyName << "." << name << ": XML default " << def << ", range [" << lo
                << ", " << hi << "]" << (range ? "" : " (no range domain)") << "; the table says "
                << p.Default << ", [" << p.Min << ", " << p.Max << "]"
                << (p.Integer ? " (integer)" : "") << "\n";
      ++errors;
    }
  }
  for (const XMLProperty& p : properties)
  {
    if (p.Required && seen.count(p.Name) == 0)
    {
      std::cerr << proxyName << ": no property " << p.Name << "\n";
      ++errors;
    }
  }
  return errors;
}

/// The proxies of `root` with a one-value property that has a range domain.
inline void ProxiesWithRanges(vtkXMLDataElement* root, std::set<std::string>& out)
{
  if (!root)
  {
    return;
  }
  const std::string tag = root->GetName();
  const char* name = root->GetAttribute("name");
  if (name && tag.find("Proxy") != std::string::npos)
  {
    for (int i = 0; i < root->GetNumberOfNestedElements(); ++i)
    {
      vtkXMLDataElement* prop = root->GetNestedElement(i);
      const std::string ptag = prop->GetName();
      const char* elements = prop->GetAttribute("number_of_elements");
      const bool integer = ptag == "IntVectorProperty" || ptag == "IdTypeVectorProperty";
      if (ptag.find("VectorProperty") != std::string::npos && elements &&
        std::string(elements) == "1" &&
        prop->FindNestedElementWithName(integer ? "IntRangeDomain" : "DoubleRangeDomain"))
      {
        out.insert(name);
        break;
      }
    }
  }
  for (int i = 0; i < root->GetNumberOfNestedElements(); ++i)
  {
    ProxiesWithRanges(root->GetNestedElement(i), out);
  }
}

/// The table's own sanity: Min <= Default <= Max, integers whole, Positive defaults > 0.
template <typename Table>
int CheckTable(const char* tableName, const Table& all)
{
  int errors = 0;
  for (const minibay::Parameter* p : all)
  {
    const bool whole = !p->Integer ||
      (p->Default == std::floor(p->Default) && p->Min == std::floor(p->Min) &&
        p->Max == std::floor(p->Max));
    if (!(p->Min <= p->Max) || !p->Accepts(p->Default) || !whole)
    {
      std::cerr << tableName << "::" << p->Name << ": default " << p->Default << " and range ["
                << p->Min << ", " << p->Max << "] do not agree\n";
      ++errors;
    }
  }
  return errors;
}
}
}

#endif
