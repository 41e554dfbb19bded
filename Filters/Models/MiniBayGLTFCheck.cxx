// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayGLTFCheck.h"

#include <MiniBayMessage.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>
#include <map>
#include <vector>

namespace minibay
{
namespace
{
/// One pass over JSON text outside its strings: the deepest nesting and the
/// values (every value but the first follows a comma or opens a container),
/// stopping once either passes its limit.
void ScanJSON(const char* text, std::size_t size, int depthLimit, std::size_t valueLimit,
  int& deepest, std::size_t& values)
{
  int depth = 0;
  deepest = 0;
  values = 1;
  bool inString = false;
  for (std::size_t i = 0; i < size && deepest <= depthLimit && values <= valueLimit; ++i)
  {
    const char c = text[i];
    if (inString)
    {
      if (c == '\\')
      {
        ++i;
      }
      else if (c == '"')
      {
        inString = false;
      }
      continue;
    }
    if (c == '"')
    {
      inString = true;
    }
    else if (c == '[' || c == '{')
    {
      deepest = std::max(deepest, ++depth);
      ++values;
    }
    else if (c == ']' || c == '}')
    {
      --depth;
    }
    else if (c == ',')
    {
      ++values;
    }
  }
}
}

int JSONNestingDepth(const char* text, std::size_t size, int limit)
{
  int deepest = 0;
  std::size_t values = 0;
  ScanJSON(text, size, limit, std::numeric_limits<std::size_t>::max(), deepest, values);
  return deepest;
}

std::string QuoteURI(const std::string& uri)
{
  return "'" + PrintableLine(uri, 200) + "'";
}

std::size_t JSONValueCount(const char* text, std::size_t size, std::size_t limit)
{
  int deepest = 0;
  std::size_t values = 0;
  ScanJSON(text, size, std::numeric_limits<int>::max(), limit, deepest, values);
  return values;
}

namespace
{
using json = nlohmann::json;

std::string At(const std::string& path, const std::string& key)
{
  return path.empty() ? key : path + "." + key;
}

std::string At(const std::string& path, std::size_t i)
{
  return path + "[" + std::to_string(i) + "]";
}

int ComponentSize(long long type)
{
  switch (type)
  {
    case 5120:
    case 5121:
      return 1;
    case 5122:
    case 5123:
      return 2;
    case 5125:
    case 5126:
      return 4;
    default:
      return 0;
  }
}

int ComponentsOf(const std::string& type)
{
  static const std::map<std::string, int> n = { { "SCALAR", 1 }, { "VEC2", 2 }, { "VEC3", 3 },
    { "VEC4", 4 }, { "MAT2", 4 }, { "MAT3", 9 }, { "MAT4", 16 } };
  const auto it = n.find(type);
  return it == n.end() ? 0 : it->second;
}

/// Bytes of one element; matrix columns start on 4-byte boundaries.
long long ElementSize(const std::string& type, int componentSize)
{
  if (type.rfind("MAT", 0) == 0)
  {
    const int n = type[3] - '0';
    const long long column = (static_cast<long long>(n) * componentSize + 3) / 4 * 4;
    return n * column;
  }
  return static_cast<long long>(ComponentsOf(type)) * componentSize;
}

/// Decoded size of a base64 payload (-1 when it is not base64).
long long Base64Size(const std::string& payload)
{
  long long chars = 0, pad = 0;
  for (char c : payload)
  {
    if ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '+' ||
      c == '/')
    {
      if (pad)
      {
        return -1;
      }
      ++chars;
    }
    else if (c == '=')
    {
      ++pad;
    }
    else
    {
      return -1;
    }
  }
  if (pad > 2)
  {
    return -1;
  }
  return chars * 6 / 8;
}

struct Accessor
{
  long long Count = 0;
  long long ComponentType = 0;
  std::string Type;

  /// Bytes VTK's loader allocates for it (it decodes to float or int arrays).
  double Decoded() const { return static_cast<double>(this->Count) * ComponentsOf(this->Type) * 4.0; }
};

/// Per mesh: what drawing it once costs.
struct MeshCost
{
  long long Primitives = 0;
  double Vertices = 0; ///< over its primitives
};

/// Bytes of the drawn copy of one vertex: float points and normals, RGB colors.
constexpr double DrawnVertexBytes = 12 + 12 + 3;
/// Bytes VTK's cell array takes per vertex index (64-bit connectivity and offsets).
constexpr double CellIndexBytes = 16;

std::string Bytes(double b)
{
  const double mib = b / (1024.0 * 1024.0);
  return mib >= 1024 ? std::to_string(static_cast<long long>(mib / 102.4) / 10) + "." +
      std::to_string(static_cast<long long>(mib / 102.4) % 10) + " GiB"
                     : std::to_string(static_cast<long long>(mib + 0.5)) + " MiB";
}

class Checker
{
public:
  Checker(const json& doc, std::uint64_t budget, std::string& error)
    : Doc(doc)
    , Budget(static_cast<double>(budget))
    , Error(error)
  {
  }

  /// The estimated bytes of loading and drawing the document.
  double LoadBytes() const { return this->Load; }

  bool Fail(const std::string& path, const std::string& what)
  {
    this->Error = path + ": " + what;
    return false;
  }

  /// A top-level collection: absent, or an array of objects.
  bool Collection(const char* name)
  {
    const auto it = this->Doc.find(name);
    if (it == this->Doc.end())
    {
      this->Sizes[name] = 0;
      return true;
    }
    if (!it->is_array())
    {
      return this->Fail(name, "expected an array");
    }
    if (static_cast<long long>(it->size()) > MaxGLTFEntries)
    {
      return this->Fail(name, std::to_string(it->size()) + " entries, more than the " +
          std::to_string(MaxGLTFEntries) + " a model may have");
    }
    for (std::size_t i = 0; i < it->size(); ++i)
    {
      if (!(*it)[i].is_object())
      {
        return this->Fail(At(name, i), "expected an object");
      }
    }
    this->Sizes[name] = static_cast<long long>(it->size());
    return true;
  }

  const json& Items(const char* name) const
  {
    static const json empty = json::array();
    const auto it = this->Doc.find(name);
    return it == this->Doc.end() ? empty : *it;
  }

  /// An integer in [lo, hi]; `present` tells whether the key was there.
  bool Int(const json& obj, const char* key, const std::string& path, bool required,
    long long lo, long long hi, long long& out, bool* present = nullptr)
  {
    const auto it = obj.find(key);
    if (present)
    {
      *present = it != obj.end();
    }
    if (it == obj.end())
    {
      return required ? this->Fail(At(path, key), "required key missing") : true;
    }
    if (!it->is_number_integer())
    {
      return this->Fail(At(path, key), "expected an integer, got " + std::string(it->type_name()));
    }
    const bool isUnsigned = it->is_number_unsigned();
    if ((isUnsigned && it->get<unsigned long long>() > static_cast<unsigned long long>(hi)) ||
      (!isUnsigned && (it->get<long long>() < lo || it->get<long long>() > hi)))
    {
      return this->Fail(At(path, key), it->dump() + " is outside " + std::to_string(lo) + "-" +
          std::to_string(hi));
    }
    out = it->get<long long>();
    return true;
  }

  /// An index into a top-level collection (-1 when absent and optional).
  bool Index(const json& obj, const char* key, const std::string& path, bool required,
    const char* collection, long long& out)
  {
    out = -1;
    bool present = false;
    if (!this->Int(obj, key, path, required, 0, INT_MAX, out, &present))
    {
      return false;
    }
    if (!present)
    {
      out = -1;
      return true;
    }
    const long long n = this->Sizes[collection];
    if (out >= n)
    {
      return this->Fail(At(path, key), "index " + std::to_string(out) + " but " + collection +
          " has " + std::to_string(n) + (n == 1 ? " entry" : " entries"));
    }
    return true;
  }

  bool Number(const json& obj, const char* key, const std::string& path, bool required,
    double lo = -1e300, double hi = 1e300)
  {
    const auto it = obj.find(key);
    if (it == obj.end())
    {
      return required ? this->Fail(At(path, key), "required key missing") : true;
    }
    if (!it->is_number())
    {
      return this->Fail(At(path, key), "expected a number, got " + std::string(it->type_name()));
    }
    const double v = it->get<double>();
    if (!std::isfinite(v) || v < lo || v > hi)
    {
      return this->Fail(At(path, key), it->dump() + " is out of range");
    }
    return true;
  }

  bool Numbers(const json& obj, const char* key, const std::string& path, std::size_t n)
  {
    const auto it = obj.find(key);
    if (it == obj.end())
    {
      return true;
    }
    if (!it->is_array() || (n > 0 && it->size() != n))
    {
      return this->Fail(At(path, key),
        n > 0 ? "expected an array of " + std::to_string(n) + " numbers" : "expected an array");
    }
    for (std::size_t i = 0; i < it->size(); ++i)
    {
      if (!(*it)[i].is_number() || !std::isfinite((*it)[i].get<double>()))
      {
        return this->Fail(At(At(path, key), i), "expected a number");
      }
    }
    return true;
  }

  bool String(const json& obj, const char* key, const std::string& path, bool required,
    std::string& out)
  {
    const auto it = obj.find(key);
    if (it == obj.end())
    {
      return required ? this->Fail(At(path, key), "required key missing") : true;
    }
    if (!it->is_string())
    {
      return this->Fail(At(path, key), "expected a string, got " + std::string(it->type_name()));
    }
    out = it->get<std::string>();
    return true;
  }

  /// A nested object: nullptr (and true) when absent and optional.
  bool Object(const json& obj, const char* key, const std::string& path, bool required,
    const json*& out)
  {
    out = nullptr;
    const auto it = obj.find(key);
    if (it == obj.end())
    {
      return required ? this->Fail(At(path, key), "required key missing") : true;
    }
    if (!it->is_object())
    {
      return this->Fail(At(path, key), "expected an object, got " + std::string(it->type_name()));
    }
    out = &*it;
    return true;
  }

  bool Bool(const json& obj, const char* key, const std::string& path)
  {
    const auto it = obj.find(key);
    if (it != obj.end() && !it->is_boolean())
    {
      return this->Fail(At(path, key), "expected true or false");
    }
    return true;
  }

  /// An array of indices into a collection.
  bool IndexArray(const json& obj, const char* key, const std::string& path, bool required,
    const char* collection, std::vector<long long>& out)
  {
    out.clear();
    const auto it = obj.find(key);
    if (it == obj.end())
    {
      return required ? this->Fail(At(path, key), "required key missing") : true;
    }
    if (!it->is_array() || (required && it->empty()))
    {
      return this->Fail(At(path, key), required ? "expected a non-empty array of indices"
                                                : "expected an array of indices");
    }
    const long long n = this->Sizes[collection];
    for (std::size_t i = 0; i < it->size(); ++i)
    {
      const json& v = (*it)[i];
      if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() >= n)
      {
        return this->Fail(At(At(path, key), i),
          v.dump() + " is not an index into " + collection + " (" + std::to_string(n) + ")");
      }
      out.push_back(v.get<long long>());
    }
    return true;
  }

  bool Run(long long binLength, const GLTFResourceSize& externalSize)
  {
    for (const char* c : { "accessors", "animations", "buffers", "bufferViews", "cameras",
           "images", "materials", "meshes", "nodes", "samplers", "scenes", "skins", "textures" })
    {
      if (!this->Collection(c))
      {
        return false;
      }
    }
    return this->Lights() && this->Buffers(binLength, externalSize) && this->BufferViews() &&
      this->Accessors() && this->Images() && this->Textures() && this->Materials() &&
      this->Meshes() && this->Cameras() && this->Skins() && this->Nodes() && this->Scenes() &&
      this->Animations() && this->Memory();
  }

  /// The estimate against the budget.
  bool Memory()
  {
    if (this->Load > this->Budget)
    {
      return this->Fail("buffers, accessors, meshes", "loading needs about " + Bytes(this->Load) +
          " (buffers, decoded accessors, cells, drawn copies), more than the " +
          Bytes(this->Budget) + " budget for one model");
    }
    return true;
  }

  bool Lights()
  {
    this->Sizes["lights"] = 0;
    const json* ext = nullptr;
    const json* punctual = nullptr;
    if (!this->Object(this->Doc, "extensions", "", false, ext) || !ext ||
      !this->Object(*ext, "KHR_lights_punctual", "extensions", false, punctual) || !punctual)
    {
      return this->Error.empty();
    }
    const std::string path = "extensions.KHR_lights_punctual";
    const auto it = punctual->find("lights");
    if (it == punctual->end() || !it->is_array())
    {
      return this->Fail(At(path, "lights"), "expected an array");
    }
    if (static_cast<long long>(it->size()) > MaxGLTFEntries)
    {
      return this->Fail(At(path, "lights"), std::to_string(it->size()) +
          " entries, more than the " + std::to_string(MaxGLTFEntries) + " a model may have");
    }
    for (std::size_t i = 0; i < it->size(); ++i)
    {
      const json& l = (*it)[i];
      const std::string p = At(At(path, "lights"), i);
      std::string type;
      const json* spot = nullptr;
      if (!l.is_object())
      {
        return this->Fail(p, "expected an object");
      }
      if (!this->String(l, "type", p, true, type))
      {
        return false;
      }
      if (type != "directional" && type != "point" && type != "spot")
      {
        return this->Fail(At(p, "type"), QuoteURI(type) + " is not directional, point or spot");
      }
      if (!this->Numbers(l, "color", p, 3) || !this->Number(l, "intensity", p, false) ||
        !this->Number(l, "range", p, false, 0.0) ||
        !this->Object(l, "spot", p, type == "spot", spot))
      {
        return false;
      }
      if (spot &&
        (!this->Number(*spot, "innerConeAngle", At(p, "spot"), false) ||
          !this->Number(*spot, "outerConeAngle", At(p, "spot"), false)))
      {
        return false;
      }
    }
    this->Sizes["lights"] = static_cast<long long>(it->size());
    return true;
  }

  bool Buffers(long long binLength, const GLTFResourceSize& externalSize)
  {
    const json& buffers = this->Items("buffers");
    for (std::size_t i = 0; i < buffers.size(); ++i)
    {
      const json& b = buffers[i];
      const std::string p = At("buffers", i);
      long long declared = 0;
      std::string uri;
      bool hasUri = false;
      if (!this->Int(b, "byteLength", p, true, 0, MaxBufferBytes, declared) ||
        !this->String(b, "uri", p, false, uri))
      {
        return false;
      }
      hasUri = b.contains("uri");
      long long available = -1;
      std::string where;
      if (!hasUri)
      {
        if (i != 0 || binLength < 0)
        {
          return this->Fail(p, "no uri, and only buffers[0] of a .glb may use its BIN chunk");
        }
        available = binLength;
        where = "the .glb BIN chunk holds ";
      }
      else if (uri.rfind("data:", 0) == 0)
      {
        const auto comma = uri.find(',');
        if (comma == std::string::npos || uri.rfind(";base64", comma) == std::string::npos ||
          uri.rfind(";base64", comma) + 7 != comma)
        {
          return this->Fail(At(p, "uri"), "a data URI that is not base64");
        }
        available = Base64Size(uri.substr(comma + 1));
        if (available < 0)
        {
          return this->Fail(At(p, "uri"), "the data URI's base64 payload is corrupt");
        }
        where = "its data URI holds ";
      }
      else
      {
        std::string why;
        available = externalSize(uri, why);
        if (available < 0)
        {
          return this->Fail(At(p, "uri"), "external buffer " + QuoteURI(uri) + " " + why);
        }
        where = QuoteURI(uri) + " holds ";
      }
      if (available < declared)
      {
        return this->Fail(p, "truncated: declares " + std::to_string(declared) + " bytes, " +
            where + std::to_string(available));
      }
      this->BufferLengths.push_back(declared);
      this->Load += static_cast<double>(declared);
    }
    return true;
  }

  bool BufferViews()
  {
    const json& views = this->Items("bufferViews");
    for (std::size_t i = 0; i < views.size(); ++i)
    {
      const json& v = views[i];
      const std::string p = At("bufferViews", i);
      long long buffer = -1, length = 0, offset = 0, stride = 0, target = 0;
      bool hasStride = false;
      if (!this->Index(v, "buffer", p, true, "buffers", buffer) ||
        !this->Int(v, "byteLength", p, true, 1, INT_MAX, length) ||
        !this->Int(v, "byteOffset", p, false, 0, INT_MAX, offset) ||
        !this->Int(v, "byteStride", p, false, 4, 252, stride, &hasStride) ||
        !this->Int(v, "target", p, false, 0, INT_MAX, target))
      {
        return false;
      }
      // VTK's loader drops a view with another target, shifting every later index.
      if (target != 0 && target != 34962 && target != 34963)
      {
        return this->Fail(At(p, "target"), std::to_string(target) +
            " is neither ARRAY_BUFFER (34962) nor ELEMENT_ARRAY_BUFFER (34963)");
      }
      if (offset + length > this->BufferLengths[buffer])
      {
        return this->Fail(p, "bytes " + std::to_string(offset) + "-" +
            std::to_string(offset + length) + " lie outside buffers[" + std::to_string(buffer) +
            "] (" + std::to_string(this->BufferLengths[buffer]) + " bytes)");
      }
      this->Views.emplace_back(length, hasStride ? stride : 0);
    }
    return true;
  }

  /// Bytes [offset, offset + stride * (count - 1) + element) inside the view.
  bool InView(const std::string& p, long long view, long long offset, long long count,
    long long element, long long stride)
  {
    const long long step = stride > 0 ? stride : element;
    if (stride > 0 && stride < element)
    {
      return this->Fail(p, "bufferViews[" + std::to_string(view) + "].byteStride " +
          std::to_string(stride) + " is smaller than one element (" + std::to_string(element) +
          " bytes)");
    }
    const long long end = offset + step * (count - 1) + element;
    if (end > this->Views[view].first)
    {
      return this->Fail(p, std::to_string(count) + " elements of " + std::to_string(element) +
          " bytes from byte " + std::to_string(offset) + " need " + std::to_string(end) +
          " bytes, bufferViews[" + std::to_string(view) + "] has " +
          std::to_string(this->Views[view].first));
    }
    return true;
  }

  bool Accessors()
  {
    const json& accessors = this->Items("accessors");
    for (std::size_t i = 0; i < accessors.size(); ++i)
    {
      const json& a = accessors[i];
      const std::string p = At("accessors", i);
      Accessor acc;
      long long view = -1, offset = 0;
      if (!this->Int(a, "componentType", p, true, 0, INT_MAX, acc.ComponentType) ||
        !this->Int(a, "count", p, true, 1, INT_MAX, acc.Count) ||
        !this->String(a, "type", p, true, acc.Type) ||
        !this->Index(a, "bufferView", p, false, "bufferViews", view) ||
        !this->Int(a, "byteOffset", p, false, 0, INT_MAX, offset) ||
        !this->Bool(a, "normalized", p))
      {
        return false;
      }
      const int csize = ComponentSize(acc.ComponentType);
      const int ncomp = ComponentsOf(acc.Type);
      if (csize == 0)
      {
        return this->Fail(At(p, "componentType"), std::to_string(acc.ComponentType) +
            " is not a glTF component type");
      }
      if (ncomp == 0)
      {
        return this->Fail(At(p, "type"), QuoteURI(acc.Type) + " is not a glTF accessor type");
      }
      if (!this->Numbers(a, "min", p, ncomp) || !this->Numbers(a, "max", p, ncomp))
      {
        return false;
      }
      if (a.contains("sparse"))
      {
        return this->Fail(At(p, "sparse"), "sparse accessors are not supported");
      }
      if (view < 0)
      {
        return this->Fail(p, "no bufferView (zero-filled accessors are not supported)");
      }
      if (offset % csize != 0)
      {
        return this->Fail(At(p, "byteOffset"), std::to_string(offset) +
            " is not a multiple of the component size " + std::to_string(csize));
      }
      if (!this->InView(p, view, offset, acc.Count, ElementSize(acc.Type, csize),
            this->Views[view].second))
      {
        return false;
      }
      this->AccessorInfo.push_back(acc);
    }
    return true;
  }

  bool Images()
  {
    const json& images = this->Items("images");
    for (std::size_t i = 0; i < images.size(); ++i)
    {
      const std::string p = At("images", i);
      std::string s;
      long long view = -1;
      std::string mime;
      if (!this->Index(images[i], "bufferView", p, false, "bufferViews", view) ||
        !this->String(images[i], "uri", p, view < 0, s) ||
        !this->String(images[i], "mimeType", p, view >= 0, mime))
      {
        return false;
      }
      if (images[i].contains("mimeType") && mime != "image/png" && mime != "image/jpeg")
      {
        return this->Fail(At(p, "mimeType"), QuoteURI(mime) + " is neither image/png nor image/jpeg");
      }
    }
    return true;
  }

  bool Textures()
  {
    const json& textures = this->Items("textures");
    for (std::size_t i = 0; i < textures.size(); ++i)
    {
      const std::string p = At("textures", i);
      long long k = -1;
      if (textures[i].empty())
      {
        return this->Fail(p, "an empty texture (VTK's loader drops it, shifting later indices)");
      }
      if (!this->Index(textures[i], "source", p, false, "images", k) ||
        !this->Index(textures[i], "sampler", p, false, "samplers", k))
      {
        return false;
      }
    }
    const json& samplers = this->Items("samplers");
    for (std::size_t i = 0; i < samplers.size(); ++i)
    {
      const std::string p = At("samplers", i);
      long long v = 0;
      for (const char* key : { "magFilter", "minFilter", "wrapS", "wrapT" })
      {
        if (!this->Int(samplers[i], key, p, false, 0, 65535, v))
        {
          return false;
        }
      }
    }
    return true;
  }

  bool TextureInfo(const json& owner, const char* key, const std::string& path)
  {
    const json* info = nullptr;
    long long k = -1;
    if (!this->Object(owner, key, path, false, info))
    {
      return false;
    }
    return !info ||
      (this->Index(*info, "index", At(path, key), true, "textures", k) &&
        this->Int(*info, "texCoord", At(path, key), false, 0, 31, k) &&
        this->Number(*info, "scale", At(path, key), false) &&
        this->Number(*info, "strength", At(path, key), false));
  }

  bool Materials()
  {
    const json& materials = this->Items("materials");
    for (std::size_t i = 0; i < materials.size(); ++i)
    {
      const json& m = materials[i];
      const std::string p = At("materials", i);
      const json* pbr = nullptr;
      std::string s;
      // Optional in glTF, required by VTK's loader (it looks the key up unchecked).
      if (!this->Object(m, "pbrMetallicRoughness", p, true, pbr) ||
        !this->TextureInfo(m, "normalTexture", p) || !this->TextureInfo(m, "occlusionTexture", p) ||
        !this->TextureInfo(m, "emissiveTexture", p) || !this->Numbers(m, "emissiveFactor", p, 3) ||
        !this->String(m, "alphaMode", p, false, s) || !this->Number(m, "alphaCutoff", p, false) ||
        !this->Bool(m, "doubleSided", p))
      {
        return false;
      }
      const std::string pp = At(p, "pbrMetallicRoughness");
      if (pbr &&
        (!this->Numbers(*pbr, "baseColorFactor", pp, 4) ||
          !this->Number(*pbr, "metallicFactor", pp, false) ||
          !this->Number(*pbr, "roughnessFactor", pp, false) ||
          !this->TextureInfo(*pbr, "baseColorTexture", pp) ||
          !this->TextureInfo(*pbr, "metallicRoughnessTexture", pp)))
      {
        return false;
      }
    }
    return true;
  }

  /// The types the specification allows for a vertex attribute.
  bool AttributeType(const std::string& p, const std::string& name, const Accessor& a)
  {
    const long long t = a.ComponentType;
    const bool f = t == 5126, ub = t == 5121, us = t == 5123;
    bool ok = true;
    if (name == "POSITION" || name == "NORMAL")
    {
      ok = a.Type == "VEC3" && f;
    }
    else if (name == "TANGENT")
    {
      ok = a.Type == "VEC4" && f;
    }
    else if (name.rfind("TEXCOORD_", 0) == 0)
    {
      ok = a.Type == "VEC2" && (f || ub || us);
    }
    else if (name.rfind("COLOR_", 0) == 0)
    {
      ok = (a.Type == "VEC3" || a.Type == "VEC4") && (f || ub || us);
    }
    else if (name.rfind("JOINTS_", 0) == 0)
    {
      ok = a.Type == "VEC4" && (ub || us);
    }
    else if (name.rfind("WEIGHTS_", 0) == 0)
    {
      ok = a.Type == "VEC4" && (f || ub || us);
    }
    return ok ? true
              : this->Fail(p, "a " + a.Type + " accessor of component type " +
                  std::to_string(t) + " is not allowed for " + name);
  }

  bool Attributes(const json& prim, const char* key, const std::string& p, long long& count,
    bool checkTypes = true)
  {
    const json* attrs = nullptr;
    if (!this->Object(prim, key, p, true, attrs))
    {
      return false;
    }
    for (auto it = attrs->begin(); it != attrs->end(); ++it)
    {
      long long a = -1;
      if (!this->Index(*attrs, it.key().c_str(), At(p, key), true, "accessors", a) ||
        (checkTypes &&
          !this->AttributeType(At(At(p, key), it.key()), it.key(), this->AccessorInfo[a])))
      {
        return false;
      }
      const long long n = this->AccessorInfo[a].Count;
      this->Load += this->AccessorInfo[a].Decoded();
      if (count >= 0 && n != count)
      {
        return this->Fail(At(At(p, key), it.key()), "accessor count " + std::to_string(n) +
            " differs from the primitive's other attributes (" + std::to_string(count) + ")");
      }
      count = n;
    }
    return true;
  }

  bool Meshes()
  {
    const json& meshes = this->Items("meshes");
    for (std::size_t i = 0; i < meshes.size(); ++i)
    {
      const std::string p = At("meshes", i);
      const auto prims = meshes[i].find("primitives");
      if (prims == meshes[i].end() || !prims->is_array() || prims->empty())
      {
        return this->Fail(At(p, "primitives"), "expected a non-empty array");
      }
      if (!this->Numbers(meshes[i], "weights", p, 0))
      {
        return false;
      }
      long long targets = 0;
      MeshCost cost;
      cost.Primitives = static_cast<long long>(prims->size());
      this->Primitives += cost.Primitives;
      if (this->Primitives > MaxGLTFPrimitives)
      {
        return this->Fail(At(p, "primitives"), "more than " + std::to_string(MaxGLTFPrimitives) +
            " primitives in all meshes, the most a model may have");
      }
      for (std::size_t k = 0; k < prims->size(); ++k)
      {
        const json& prim = (*prims)[k];
        const std::string pp = At(At(p, "primitives"), k);
        long long count = -1, idx = -1, mode = 4, mat = -1;
        if (!prim.is_object())
        {
          return this->Fail(pp, "expected an object");
        }
        if (!this->Attributes(prim, "attributes", pp, count) ||
          !this->Index(prim, "indices", pp, false, "accessors", idx) ||
          !this->Index(prim, "material", pp, false, "materials", mat) ||
          !this->Int(prim, "mode", pp, false, 0, 6, mode))
        {
          return false;
        }
        if (idx >= 0)
        {
          const Accessor& a = this->AccessorInfo[idx];
          if (a.Type != "SCALAR" ||
            (a.ComponentType != 5121 && a.ComponentType != 5123 && a.ComponentType != 5125))
          {
            return this->Fail(At(pp, "indices"), "expected a SCALAR accessor of unsigned integers");
          }
        }
        // The cells: one index per vertex without indices (VTK generates them).
        const double vertices = static_cast<double>(std::max<long long>(count, 0));
        this->Load += CellIndexBytes *
          (idx >= 0 ? static_cast<double>(this->AccessorInfo[idx].Count) : vertices);
        cost.Vertices += vertices;
        const auto t = prim.find("targets");
        if (t != prim.end())
        {
          if (!t->is_array())
          {
            return this->Fail(At(pp, "targets"), "expected an array");
          }
          if (static_cast<long long>(t->size()) > MaxMorphTargets)
          {
            return this->Fail(At(pp, "targets"), std::to_string(t->size()) +
                " morph targets, more than the " + std::to_string(MaxMorphTargets) +
                " a primitive may have");
          }
          for (std::size_t j = 0; j < t->size(); ++j)
          {
            if (!(*t)[j].is_object())
            {
              return this->Fail(At(At(pp, "targets"), j), "expected an object");
            }
            long long tcount = count;
            const std::string key = "targets[" + std::to_string(j) + "]";
            const json holder = json{ { key, (*t)[j] } };
            if (!this->Attributes(holder, key.c_str(), pp, tcount, false))
            {
              return false;
            }
          }
          targets = std::max<long long>(targets, static_cast<long long>(t->size()));
        }
      }
      this->MorphTargets.push_back(targets);
      this->MeshCosts.push_back(cost);
    }
    return true;
  }

  bool Cameras()
  {
    const json& cameras = this->Items("cameras");
    for (std::size_t i = 0; i < cameras.size(); ++i)
    {
      const std::string p = At("cameras", i);
      std::string type;
      const json* proj = nullptr;
      if (!this->String(cameras[i], "type", p, true, type))
      {
        return false;
      }
      if (type != "perspective" && type != "orthographic")
      {
        return this->Fail(At(p, "type"), QuoteURI(type) + " is not perspective or orthographic");
      }
      if (!this->Object(cameras[i], type.c_str(), p, true, proj))
      {
        return false;
      }
      const std::string pp = At(p, type);
      const bool ok = type == "perspective"
        ? this->Number(*proj, "yfov", pp, true, 1e-9) && this->Number(*proj, "znear", pp, true, 1e-12) &&
          this->Number(*proj, "zfar", pp, false, 1e-12) &&
          this->Number(*proj, "aspectRatio", pp, false, 1e-12)
        : this->Number(*proj, "xmag", pp, true) && this->Number(*proj, "ymag", pp, true) &&
          this->Number(*proj, "zfar", pp, true, 1e-12) && this->Number(*proj, "znear", pp, true, 0.0);
      if (!ok)
      {
        return false;
      }
    }
    return true;
  }

  bool Skins()
  {
    const json& skins = this->Items("skins");
    for (std::size_t i = 0; i < skins.size(); ++i)
    {
      const std::string p = At("skins", i);
      std::vector<long long> joints;
      long long ibm = -1, skeleton = -1;
      if (!this->IndexArray(skins[i], "joints", p, true, "nodes", joints) ||
        !this->Index(skins[i], "inverseBindMatrices", p, false, "accessors", ibm) ||
        !this->Index(skins[i], "skeleton", p, false, "nodes", skeleton))
      {
        return false;
      }
      if (ibm >= 0)
      {
        const Accessor& a = this->AccessorInfo[ibm];
        if (a.Type != "MAT4" || a.ComponentType != 5126 ||
          a.Count < static_cast<long long>(joints.size()))
        {
          return this->Fail(At(p, "inverseBindMatrices"),
            "expected a MAT4 float accessor with one matrix per joint (" +
              std::to_string(joints.size()) + ")");
        }
        this->Load += a.Decoded() * 2; // the values, then one vtkMatrix4x4 per joint
      }
    }
    return true;
  }

  /// Numbers at `key`, each at most `limit` in magnitude (`what` names them).
  bool Bounded(const json& n, const char* key, const std::string& p, std::size_t count,
    double limit, const char* what)
  {
    if (!this->Numbers(n, key, p, count))
    {
      return false;
    }
    const auto it = n.find(key);
    for (std::size_t i = 0; it != n.end() && i < count; ++i)
    {
      if (std::abs((*it)[i].get<double>()) > limit)
      {
        return this->Fail(At(At(p, key), i), (*it)[i].dump() + " is beyond the " +
            json(limit).dump() + " a node " + what + " may be");
      }
    }
    return true;
  }

  /// A node's matrix or TRS: finite, bounded, affine, a unit rotation.
  bool NodeTransform(const json& n, const std::string& p)
  {
    if (!this->Bounded(n, "translation", p, 3, MaxNodeTranslation, "translation") ||
      !this->Bounded(n, "scale", p, 3, MaxNodeScale, "scale") ||
      !this->Bounded(n, "rotation", p, 4, 2.0, "rotation component") ||
      !this->Numbers(n, "matrix", p, 16))
    {
      return false;
    }
    const auto r = n.find("rotation");
    if (r != n.end())
    {
      double norm = 0;
      for (const json& q : *r)
      {
        norm += q.get<double>() * q.get<double>();
      }
      if (std::abs(std::sqrt(norm) - 1.0) > 0.01)
      {
        return this->Fail(At(p, "rotation"), "not a unit quaternion (length " +
            json(std::sqrt(norm)).dump() + ")");
      }
    }
    const auto m = n.find("matrix");
    for (std::size_t i = 0; m != n.end() && i < 16; ++i)
    {
      // Column-major: 3, 7, 11, 15 are the bottom row, 12-14 the translation.
      const double v = (*m)[i].get<double>();
      const bool bottom = i % 4 == 3;
      const double limit = i >= 12 ? MaxNodeTranslation : MaxNodeScale;
      if (bottom ? std::abs(v - (i == 15 ? 1.0 : 0.0)) > 1e-6 : std::abs(v) > limit)
      {
        return this->Fail(At(At(p, "matrix"), i), (*m)[i].dump() +
            (bottom ? std::string(": the bottom row must be 0 0 0 1 (an affine transform)")
                    : " is beyond the " + json(limit).dump() + " a node " +
                  (i >= 12 ? "translation" : "matrix entry") + " may be"));
      }
    }
    return true;
  }

  bool Nodes()
  {
    const json& nodes = this->Items("nodes");
    std::vector<long long>& parent = this->Parent;
    parent.assign(nodes.size(), -1);
    for (std::size_t i = 0; i < nodes.size(); ++i)
    {
      const json& n = nodes[i];
      const std::string p = At("nodes", i);
      std::vector<long long> children;
      long long k = -1;
      if (!this->IndexArray(n, "children", p, false, "nodes", children) ||
        !this->Index(n, "mesh", p, false, "meshes", k) ||
        !this->Index(n, "skin", p, false, "skins", k) ||
        !this->Index(n, "camera", p, false, "cameras", k) || !this->NodeTransform(n, p) ||
        !this->Numbers(n, "weights", p, 0))
      {
        return false;
      }
      if (n.contains("matrix") && n.contains("skin"))
      {
        return this->Fail(At(p, "matrix"), "a skinned node may not have a matrix");
      }
      for (long long c : children)
      {
        if (c == static_cast<long long>(i) || parent[c] >= 0)
        {
          return this->Fail(At(p, "children"), "node " + std::to_string(c) +
              (c == static_cast<long long>(i) ? " is its own child" : " has two parents") +
              " (nodes must form a tree)");
        }
        parent[c] = static_cast<long long>(i);
      }
      const json* ext = nullptr;
      const json* light = nullptr;
      if (!this->Object(n, "extensions", p, false, ext) ||
        (ext && !this->Object(*ext, "KHR_lights_punctual", At(p, "extensions"), false, light)) ||
        (light &&
          !this->Index(*light, "light", At(p, "extensions.KHR_lights_punctual"), true, "lights", k)))
      {
        return false;
      }
    }
    // One parent each: a cycle is a loop of parents. The depth of each node
    // is that of the first ancestor already known, plus the steps to it.
    std::vector<int>& depth = this->Depth;
    depth.assign(nodes.size(), -1);
    std::vector<long long> path;
    for (std::size_t i = 0; i < nodes.size(); ++i)
    {
      path.clear();
      long long n = static_cast<long long>(i);
      for (; n >= 0 && depth[n] < 0; n = parent[n])
      {
        if (path.size() > nodes.size())
        {
          return this->Fail(At("nodes", i), "lies on a cycle of children (nodes must form a tree)");
        }
        path.push_back(n);
      }
      int d = n >= 0 ? depth[n] : -1;
      for (auto it = path.rbegin(); it != path.rend(); ++it)
      {
        depth[*it] = ++d;
      }
      if (depth[i] >= MaxNodeDepth)
      {
        return this->Fail(At("nodes", i), "lies " + std::to_string(depth[i] + 1) +
            " levels deep, more than the " + std::to_string(MaxNodeDepth) +
            " a node hierarchy may have");
      }
    }
    return true;
  }

  /// What drawing the scene (the reader's: the default, else the first, else
  /// every root node) costs, from each node's subtree.
  bool Drawn(const std::vector<long long>& roots)
  {
    const json& nodes = this->Items("nodes");
    std::vector<double> blocks(nodes.size(), 0), vertices(nodes.size(), 0);
    std::vector<long long> order(nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i)
    {
      order[i] = static_cast<long long>(i);
      const auto mesh = nodes[i].find("mesh");
      if (mesh != nodes[i].end())
      {
        blocks[i] = static_cast<double>(this->MeshCosts[mesh->get<long long>()].Primitives);
        vertices[i] = this->MeshCosts[mesh->get<long long>()].Vertices;
      }
    }
    // Deepest first, so each subtree is summed before its parent.
    std::sort(order.begin(), order.end(),
      [this](long long a, long long b) { return this->Depth[a] > this->Depth[b]; });
    for (long long n : order)
    {
      if (this->Parent[n] >= 0)
      {
        blocks[this->Parent[n]] += blocks[n];
        vertices[this->Parent[n]] += vertices[n];
      }
    }
    double b = 0, v = 0;
    for (long long r : roots)
    {
      b += blocks[r];
      v += vertices[r];
    }
    if (b > MaxGLTFPrimitives)
    {
      return this->Fail("scenes", "the drawn scene has " +
          std::to_string(static_cast<long long>(std::min(b, 9e18))) +
          " primitives (nodes times their meshes' primitives), more than the " +
          std::to_string(MaxGLTFPrimitives) + " a model may draw");
    }
    this->Load += v * DrawnVertexBytes;
    return true;
  }

  bool Scenes()
  {
    const json& scenes = this->Items("scenes");
    std::vector<long long> roots, drawn;
    std::vector<char> listed(this->Parent.size(), 0);
    long long s = -1;
    if (!this->Index(this->Doc, "scene", "", false, "scenes", s))
    {
      return false;
    }
    s = s >= 0 ? s : 0;
    for (std::size_t i = 0; i < scenes.size(); ++i)
    {
      const std::string p = At("scenes", i);
      if (scenes[i].empty())
      {
        return this->Fail(p, "an empty scene (VTK's loader drops it, shifting later indices)");
      }
      if (!this->IndexArray(scenes[i], "nodes", p, false, "nodes", roots))
      {
        return false;
      }
      std::fill(listed.begin(), listed.end(), 0);
      for (std::size_t k = 0; k < roots.size(); ++k)
      {
        const long long n = roots[k];
        if (this->Parent[n] >= 0 || listed[n])
        {
          return this->Fail(At(At(p, "nodes"), k), "node " + std::to_string(n) +
              (listed[n] ? " is listed twice" : " is a child of node " + std::to_string(this->Parent[n])) +
              " (a scene lists root nodes, each once)");
        }
        listed[n] = 1;
      }
      if (static_cast<long long>(i) == s)
      {
        drawn = roots;
      }
    }
    if (scenes.empty())
    {
      for (std::size_t n = 0; n < this->Parent.size(); ++n)
      {
        if (this->Parent[n] < 0)
        {
          drawn.push_back(static_cast<long long>(n));
        }
      }
    }
    return this->Drawn(drawn);
  }

  /// An animation sampler's accessors and interpolation, as checked.
  struct AnimationSampler
  {
    long long Input = -1, Output = -1;
    std::string Interpolation = "LINEAR";
  };

  bool Animations()
  {
    const json& animations = this->Items("animations");
    for (std::size_t i = 0; i < animations.size(); ++i)
    {
      if (!this->Animation(animations[i], At("animations", i)))
      {
        return false;
      }
    }
    return true;
  }

  /// One animation: its samplers, counted over all animations, then its channels.
  bool Animation(const json& anim, const std::string& p)
  {
    const auto samplers = anim.find("samplers");
    const auto channels = anim.find("channels");
    if (samplers == anim.end() || !samplers->is_array())
    {
      return this->Fail(At(p, "samplers"), "expected an array");
    }
    if (channels == anim.end() || !channels->is_array())
    {
      return this->Fail(At(p, "channels"), "expected an array");
    }
    this->Samplers += static_cast<long long>(samplers->size());
    this->Channels += static_cast<long long>(channels->size());
    if (this->Samplers > MaxGLTFEntries || this->Channels > MaxGLTFEntries)
    {
      return this->Fail(p, "more than " + std::to_string(MaxGLTFEntries) +
          " animation samplers or channels in all, the most a model may have");
    }
    std::vector<AnimationSampler> checked(samplers->size());
    for (std::size_t k = 0; k < samplers->size(); ++k)
    {
      if (!this->Sampler((*samplers)[k], At(At(p, "samplers"), k), checked[k]))
      {
        return false;
      }
    }
    for (std::size_t k = 0; k < channels->size(); ++k)
    {
      if (!this->Channel((*channels)[k], At(At(p, "channels"), k), p, checked))
      {
        return false;
      }
    }
    return true;
  }

  /// A sampler: a SCALAR float input with max, a float output; their decoded bytes to Load.
  bool Sampler(const json& s, const std::string& sp, AnimationSampler& out)
  {
    if (!s.is_object())
    {
      return this->Fail(sp, "expected an object");
    }
    std::string& mode = out.Interpolation;
    if (!this->Index(s, "input", sp, true, "accessors", out.Input) ||
      !this->Index(s, "output", sp, true, "accessors", out.Output) ||
      !this->String(s, "interpolation", sp, false, mode))
    {
      return false;
    }
    if (mode != "LINEAR" && mode != "STEP" && mode != "CUBICSPLINE")
    {
      return this->Fail(At(sp, "interpolation"), QuoteURI(mode) + " is not LINEAR, STEP or CUBICSPLINE");
    }
    const Accessor& a = this->AccessorInfo[out.Input];
    if (a.Type != "SCALAR" || a.ComponentType != 5126 ||
      !this->Items("accessors")[out.Input].contains("max"))
    {
      return this->Fail(At(sp, "input"), "expected a SCALAR float accessor with max");
    }
    if (this->AccessorInfo[out.Output].ComponentType != 5126)
    {
      return this->Fail(At(sp, "output"), "expected a float accessor");
    }
    this->Load += this->AccessorInfo[out.Input].Decoded() + this->AccessorInfo[out.Output].Decoded();
    return true;
  }

  /**
   * The accessor type a channel's target path animates, and the values per
   * key frame (a weights target: one per morph target of the node's mesh);
   * false for an unknown path.
   */
  bool TargetValues(const std::string& path, long long node, std::string& type, long long& per)
  {
    per = 1;
    if (path == "translation" || path == "scale")
    {
      type = "VEC3";
    }
    else if (path == "rotation")
    {
      type = "VEC4";
    }
    else if (path == "weights")
    {
      type = "SCALAR";
      const long long mesh = node >= 0 && this->Items("nodes")[node].contains("mesh")
        ? this->Items("nodes")[node]["mesh"].get<long long>()
        : -1;
      if (mesh >= 0)
      {
        per = std::max<long long>(1, this->MorphTargets[mesh]);
      }
    }
    else
    {
      return false;
    }
    return true;
  }

  /// A channel: its sampler of its animation (`p`), its target, and enough output values.
  bool Channel(const json& c, const std::string& cp, const std::string& p,
    const std::vector<AnimationSampler>& samplers)
  {
    long long sampler = -1, node = -1;
    const json* target = nullptr;
    std::string path;
    if (!c.is_object())
    {
      return this->Fail(cp, "expected an object");
    }
    if (!this->Int(c, "sampler", cp, true, 0, INT_MAX, sampler) ||
      !this->Object(c, "target", cp, true, target) ||
      !this->Index(*target, "node", At(cp, "target"), false, "nodes", node) ||
      !this->String(*target, "path", At(cp, "target"), true, path))
    {
      return false;
    }
    if (sampler >= static_cast<long long>(samplers.size()))
    {
      return this->Fail(At(cp, "sampler"), "index " + std::to_string(sampler) + " but " + p +
          " has " + std::to_string(samplers.size()) + " samplers");
    }
    long long per = 0;
    std::string type;
    if (!this->TargetValues(path, node, type, per))
    {
      return this->Fail(At(cp, "target.path"), QuoteURI(path) + " is not translation, rotation, scale or weights");
    }
    const AnimationSampler& s = samplers[sampler];
    const Accessor& in = this->AccessorInfo[s.Input];
    const Accessor& out = this->AccessorInfo[s.Output];
    const long long need = in.Count * per * (s.Interpolation == "CUBICSPLINE" ? 3 : 1);
    if (out.Type != type || out.Count < need)
    {
      return this->Fail(At(p, "samplers[" + std::to_string(sampler) + "].output"),
        "expected " + std::to_string(need) + " " + type + " values for " + path + ", got " +
          std::to_string(out.Count) + " " + out.Type);
    }
    return true;
  }

private:
  const json& Doc;
  const double Budget;
  std::string& Error;
  double Load = 0;             ///< estimated bytes of loading and drawing
  long long Primitives = 0;    ///< over all meshes
  long long Samplers = 0;      ///< over all animations
  long long Channels = 0;      ///< over all animations
  std::vector<MeshCost> MeshCosts;
  std::vector<long long> Parent; ///< per node, -1 for a root
  std::vector<int> Depth;        ///< per node, 0 for a root
  std::map<std::string, long long> Sizes;
  std::vector<long long> BufferLengths;
  std::vector<std::pair<long long, long long>> Views; ///< byteLength, byteStride (0: packed)
  std::vector<Accessor> AccessorInfo;
  std::vector<long long> MorphTargets; ///< per mesh
};
}

bool CheckGLTFDocument(const nlohmann::json& doc, long long binLength,
  const GLTFResourceSize& externalSize, std::uint64_t memoryBudget, std::string& error,
  std::uint64_t* loadBytes)
{
  error.clear();
  if (!doc.is_object())
  {
    error = "(top level): expected an object";
    return false;
  }
  Checker checker(doc, memoryBudget, error);
  const bool ok = checker.Run(binLength, externalSize);
  if (loadBytes)
  {
    *loadBytes = static_cast<std::uint64_t>(checker.LoadBytes());
  }
  return ok;
}
}
