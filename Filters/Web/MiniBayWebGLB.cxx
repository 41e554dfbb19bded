// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayWebGLB.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace minibay
{
namespace
{
constexpr int ArrayBuffer = 34962;
constexpr int ElementArrayBuffer = 34963;
constexpr int Float = 5126;
constexpr int UnsignedShort = 5123;
constexpr int UnsignedInt = 5125;

/// The BIN chunk and the JSON's bufferViews and accessors as they grow.
class BinaryBuilder
{
public:
  explicit BinaryBuilder(nlohmann::json& doc)
    : Doc(doc)
  {
    doc["bufferViews"] = nlohmann::json::array();
    doc["accessors"] = nlohmann::json::array();
  }

  /// A view of `bytes` bytes and its accessor; returns the accessor's index.
  template <class T>
  int Add(const std::vector<T>& values, int components, int componentType, const char* type,
    int target, bool normalized, bool bounds)
  {
    while (this->Bin.size() % 4)
    {
      this->Bin.push_back(0);
    }
    const std::size_t offset = this->Bin.size();
    const std::size_t bytes = values.size() * sizeof(T);
    this->Bin.resize(offset + bytes);
    std::memcpy(this->Bin.data() + offset, values.data(), bytes);
    nlohmann::json view = { { "buffer", 0 }, { "byteOffset", offset }, { "byteLength", bytes },
      { "target", target } };
    this->Doc["bufferViews"].push_back(view);
    nlohmann::json accessor = { { "bufferView", this->Doc["bufferViews"].size() - 1 },
      { "componentType", componentType }, { "count", values.size() / components },
      { "type", type } };
    if (normalized)
    {
      accessor["normalized"] = true;
    }
    if (bounds)
    {
      std::vector<double> lo(components, std::numeric_limits<double>::max());
      std::vector<double> hi(components, std::numeric_limits<double>::lowest());
      for (std::size_t i = 0; i < values.size(); ++i)
      {
        lo[i % components] = std::min(lo[i % components], static_cast<double>(values[i]));
        hi[i % components] = std::max(hi[i % components], static_cast<double>(values[i]));
      }
      accessor["min"] = lo;
      accessor["max"] = hi;
    }
    this->Doc["accessors"].push_back(accessor);
    return static_cast<int>(this->Doc["accessors"].size() - 1);
  }

  std::vector<char> Bin;

private:
  nlohmann::json& Doc;
};

void Check(const WebPrimitive& p)
{
  const std::size_t n = p.Positions.size() / 3;
  if (p.Positions.size() % 3 || p.Indices.size() % 3 ||
    (!p.Normals.empty() && p.Normals.size() != 3 * n) ||
    (!p.Colors.empty() && p.Colors.size() != 4 * n))
  {
    throw std::invalid_argument("glTF primitive " + p.Name + ": array sizes disagree");
  }
  for (std::uint32_t i : p.Indices)
  {
    if (i >= n)
    {
      throw std::invalid_argument("glTF primitive " + p.Name + ": index out of range");
    }
  }
}

void AppendU32(std::vector<char>& out, std::uint32_t v)
{
  char b[4];
  std::memcpy(b, &v, 4);
  out.insert(out.end(), b, b + 4);
}
}

double SrgbToLinear(double c)
{
  c = std::min(1.0, std::max(0.0, c));
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

std::vector<char> MakeGLB(
  const std::vector<WebPrimitive>& primitives, const double translation[3], const std::string& generator)
{
  nlohmann::json doc;
  doc["asset"] = { { "version", "2.0" }, { "generator", generator } };
  BinaryBuilder bin(doc);
  nlohmann::json gltfPrimitives = nlohmann::json::array();
  doc["materials"] = nlohmann::json::array();
  for (const WebPrimitive& p : primitives)
  {
    Check(p);
    if (p.Indices.empty())
    {
      continue;
    }
    nlohmann::json attributes;
    attributes["POSITION"] = bin.Add(p.Positions, 3, Float, "VEC3", ArrayBuffer, false, true);
    if (!p.Normals.empty())
    {
      attributes["NORMAL"] = bin.Add(p.Normals, 3, Float, "VEC3", ArrayBuffer, false, false);
    }
    if (!p.Colors.empty())
    {
      attributes["COLOR_0"] = bin.Add(p.Colors, 4, UnsignedShort, "VEC4", ArrayBuffer, true, false);
    }
    const int indices = bin.Add(p.Indices, 1, UnsignedInt, "SCALAR", ElementArrayBuffer, false, false);
    nlohmann::json material = { { "name", p.Name },
      { "pbrMetallicRoughness",
        { { "baseColorFactor", { p.BaseColor[0], p.BaseColor[1], p.BaseColor[2], p.BaseColor[3] } },
          { "metallicFactor", 0.0 }, { "roughnessFactor", p.Roughness } } } };
    doc["materials"].push_back(material);
    gltfPrimitives.push_back({ { "attributes", attributes }, { "indices", indices },
      { "material", doc["materials"].size() - 1 }, { "mode", 4 } });
  }
  if (gltfPrimitives.empty())
  {
    throw std::invalid_argument("glTF: no triangle to write");
  }
  while (bin.Bin.size() % 4)
  {
    bin.Bin.push_back(0);
  }
  doc["buffers"] = { { { "byteLength", bin.Bin.size() } } };
  doc["meshes"] = { { { "primitives", gltfPrimitives } } };
  doc["nodes"] = { { { "mesh", 0 },
    { "translation", { translation[0], translation[1], translation[2] } } } };
  doc["scenes"] = { { { "nodes", { 0 } } } };
  doc["scene"] = 0;

  std::string json = doc.dump();
  while (json.size() % 4)
  {
    json.push_back(' ');
  }
  std::vector<char> out;
  out.reserve(28 + json.size() + bin.Bin.size());
  AppendU32(out, 0x46546C67); // "glTF"
  AppendU32(out, 2);
  AppendU32(out, static_cast<std::uint32_t>(28 + json.size() + bin.Bin.size()));
  AppendU32(out, static_cast<std::uint32_t>(json.size()));
  AppendU32(out, 0x4E4F534A); // "JSON"
  out.insert(out.end(), json.begin(), json.end());
  AppendU32(out, static_cast<std::uint32_t>(bin.Bin.size()));
  AppendU32(out, 0x004E4942); // "BIN\0"
  out.insert(out.end(), bin.Bin.begin(), bin.Bin.end());
  return out;
}
}
