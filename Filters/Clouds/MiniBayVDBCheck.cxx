// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayVDBCheck.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <map>
#include <set>
#include <tuple>
#include <vector>

namespace minibay
{
namespace
{
constexpr int64_t Magic = 0x56444220;
constexpr unsigned MinVersion = 222; // node-mask compression, per-grid compression flags
constexpr unsigned MaxVersion = 224; // OpenVDB 10
constexpr uint32_t CompressZip = 0x1, CompressActiveMask = 0x2, CompressBlosc = 0x4;
constexpr std::size_t MaxName = 1 << 16;

struct ValueKind
{
  const char* Tree;
  std::size_t Bytes; ///< sizeof(ValueType)
  std::size_t Components;
  bool Real; ///< saved as half floats when the grid asks
};

const ValueKind Kinds[] = {
  { "Tree_float_5_4_3", 4, 1, true },
  { "Tree_double_5_4_3", 8, 1, true },
  { "Tree_int32_5_4_3", 4, 1, false },
  { "Tree_int64_5_4_3", 8, 1, false },
  { "Tree_vec3s_5_4_3", 12, 3, true },
  { "Tree_vec3d_5_4_3", 24, 3, true },
  { "Tree_vec3i_5_4_3", 12, 3, false },
};

std::size_t FixedMetadataSize(const std::string& type)
{
  static const std::map<std::string, std::size_t> sizes = { { "bool", 1 }, { "int32", 4 },
    { "int64", 8 }, { "float", 4 }, { "double", 8 }, { "vec2i", 8 }, { "vec2s", 8 },
    { "vec2d", 16 }, { "vec3i", 12 }, { "vec3s", 12 }, { "vec3d", 24 }, { "vec4i", 16 },
    { "vec4s", 16 }, { "vec4d", 32 }, { "mat4s", 64 }, { "mat4d", 128 } };
  const auto it = sizes.find(type);
  return it == sizes.end() ? 0 : it->second;
}

int PopCount(const unsigned char* bytes, std::size_t n)
{
  int count = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    count += __builtin_popcount(bytes[i]);
  }
  return count;
}

uint32_t LE32(const unsigned char* p)
{
  uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

class Walker
{
public:
  Walker(const char* data, std::size_t size, std::string& error)
    : D(reinterpret_cast<const unsigned char*>(data))
    , N(size)
    , Error(error)
  {
  }

  bool Fail(const std::string& what, const std::string& why, std::size_t at)
  {
    this->Error = "byte " + std::to_string(at) + ": " + what + ": " + why;
    return false;
  }
  bool Fail(const std::string& what, const std::string& why)
  {
    return this->Fail(what, why, this->Pos);
  }

  bool Need(std::size_t n, const std::string& what)
  {
    if (this->N - this->Pos < n)
    {
      return this->Fail(what, "needs " + std::to_string(n) + " bytes, the file ends at byte " +
          std::to_string(this->N) + " (truncated)");
    }
    return true;
  }

  template <class T>
  bool Get(T& v, const std::string& what)
  {
    if (!this->Need(sizeof(T), what))
    {
      return false;
    }
    std::memcpy(&v, this->D + this->Pos, sizeof(T));
    this->Pos += sizeof(T);
    return true;
  }

  bool Skip(std::size_t n, const std::string& what)
  {
    if (!this->Need(n, what))
    {
      return false;
    }
    this->Pos += n;
    return true;
  }

  bool String(std::string& s, const std::string& what, std::size_t maxLength = MaxName)
  {
    uint32_t length = 0;
    const std::size_t at = this->Pos;
    if (!this->Get(length, what + " length"))
    {
      return false;
    }
    if (length > maxLength)
    {
      return this->Fail(what, "length " + std::to_string(length) + " is over " +
          std::to_string(maxLength), at);
    }
    if (!this->Need(length, what))
    {
      return false;
    }
    s.assign(reinterpret_cast<const char*>(this->D + this->Pos), length);
    this->Pos += length;
    return true;
  }

  bool Header(VDBFileSummary& summary)
  {
    int64_t magic = 0;
    uint32_t version = 0, major = 0, minor = 0;
    char offsets = 0;
    if (!this->Get(magic, "magic number") || magic != Magic)
    {
      return this->Error.empty() ? this->Fail("magic number", "not an OpenVDB file", 0) : false;
    }
    const std::size_t at = this->Pos;
    if (!this->Get(version, "file format version"))
    {
      return false;
    }
    if (version < MinVersion || version > MaxVersion)
    {
      return this->Fail("file format version", std::to_string(version) + " is outside " +
          std::to_string(MinVersion) + "-" + std::to_string(MaxVersion) +
          " (OpenVDB 3 to 10 files)", at);
    }
    this->Version = summary.FileVersion = version;
    if (!this->Get(major, "library version") || !this->Get(minor, "library version") ||
      !this->Get(offsets, "grid offsets flag") || !this->Need(36, "UUID"))
    {
      return false;
    }
    for (int i = 0; i < 36; ++i)
    {
      const char c = static_cast<char>(this->D[this->Pos + i]);
      const bool dash = i == 8 || i == 13 || i == 18 || i == 23;
      if (dash ? c != '-' : !std::isxdigit(static_cast<unsigned char>(c)))
      {
        return this->Fail("UUID", "not a 36-character UUID");
      }
    }
    this->Pos += 36;
    return true;
  }

  /// OpenVDB's DelayedLoadMetadata: a mask byte and (optionally) a chunk size per leaf.
  bool DelayedLoad(std::size_t end, const std::string& what)
  {
    uint32_t count = 0, bytes = 0;
    if (!this->Get(count, what + " count") || !this->Get(bytes, what + " mask size"))
    {
      return false;
    }
    if (count > this->N)
    {
      return this->Fail(what, std::to_string(count) + " leaves in a file of " +
          std::to_string(this->N) + " bytes");
    }
    auto blosc = [&](uint32_t chunk, std::size_t expected, const char* part) {
      if (chunk < 16 || this->Pos + chunk > end)
      {
        return this->Fail(what, std::string(part) + " chunk of " + std::to_string(chunk) +
            " bytes does not fit in the metadata");
      }
      // OpenVDB pads buffers under 128 bytes to 128 before blosc compresses them.
      const std::size_t nbytes = LE32(this->D + this->Pos + 4);
      if (nbytes < expected || nbytes > std::max<std::size_t>(expected, 128) ||
        LE32(this->D + this->Pos + 12) != chunk)
      {
        return this->Fail(what, std::string(part) + " chunk's blosc header disagrees with its size");
      }
      this->Pos += chunk;
      return true;
    };
    if (bytes > 0)
    {
      if (!blosc(bytes, count, "mask"))
      {
        return false;
      }
    }
    else if (this->Pos + count > end || !this->Skip(count, what + " masks"))
    {
      return this->Error.empty() ? this->Fail(what, "masks run past the metadata") : false;
    }
    if (this->Pos + 4 > end || !this->Get(bytes, what + " sizes size"))
    {
      return this->Error.empty() ? this->Fail(what, "runs past the metadata") : false;
    }
    if (bytes != UINT32_MAX)
    {
      if (bytes > 0)
      {
        if (!blosc(bytes, static_cast<std::size_t>(count) * 8, "size"))
        {
          return false;
        }
      }
      else if (this->Pos + static_cast<std::size_t>(count) * 8 > end)
      {
        return this->Fail(what, "chunk sizes run past the metadata");
      }
      else
      {
        this->Pos += static_cast<std::size_t>(count) * 8;
      }
    }
    if (this->Pos > end)
    {
      return this->Fail(what, "runs past the metadata");
    }
    this->Pos = end;
    return true;
  }

  bool Metadata(const std::string& owner)
  {
    uint32_t count = 0;
    const std::size_t at = this->Pos;
    if (!this->Get(count, owner + " metadata count"))
    {
      return false;
    }
    if (static_cast<std::size_t>(count) * 12 > this->N - this->Pos)
    {
      return this->Fail(owner + " metadata count", std::to_string(count) +
          " entries do not fit in the file", at);
    }
    for (uint32_t i = 0; i < count; ++i)
    {
      std::string name, type;
      uint32_t bytes = 0;
      if (!this->String(name, owner + " metadata name") ||
        !this->String(type, owner + " metadata '" + name + "' type"))
      {
        return false;
      }
      const std::string what = owner + " metadata '" + name + "' (" + type + ")";
      const std::size_t sizeAt = this->Pos;
      if (!this->Get(bytes, what + " size") || !this->Need(bytes, what))
      {
        return false;
      }
      const std::size_t fixed = FixedMetadataSize(type);
      if (fixed && bytes != fixed)
      {
        return this->Fail(what, std::to_string(bytes) + " bytes, a " + type + " has " +
            std::to_string(fixed), sizeAt);
      }
      if (type == "bool" && this->D[this->Pos] > 1)
      {
        return this->Fail(what, "a bool that is neither 0 nor 1");
      }
      if (type == "__delayedload" && bytes > 0)
      {
        if (!this->DelayedLoad(this->Pos + bytes, what))
        {
          return false;
        }
        continue;
      }
      this->Pos += bytes;
    }
    return true;
  }

  bool Map(int depth)
  {
    std::string type;
    if (!this->String(type, "transform map type"))
    {
      return false;
    }
    auto doubles = [&](std::size_t n) {
      for (std::size_t k = 0; k < n; ++k)
      {
        double v = 0;
        if (!this->Get(v, "transform '" + type + "'"))
        {
          return false;
        }
        if (!(v == v) || v - v != 0.0)
        {
          return this->Fail("transform '" + type + "'", "a value that is not finite");
        }
      }
      return true;
    };
    if (type == "AffineMap" || type == "UnitaryMap")
    {
      return doubles(16);
    }
    if (type == "TranslationMap")
    {
      return doubles(3);
    }
    // Scale maps store their scale, voxel size and three derived vectors.
    if (type == "ScaleMap" || type == "UniformScaleMap")
    {
      return doubles(15);
    }
    if (type == "ScaleTranslateMap" || type == "UniformScaleTranslateMap")
    {
      return doubles(18);
    }
    if (type == "NonlinearFrustumMap" && depth < 2)
    {
      return doubles(8) && this->Map(depth + 1);
    }
    return this->Fail("transform map type", "'" + type + "' is not an OpenVDB map");
  }

  /// io::readCompressedValues for `count` values under a value mask.
  bool Values(const unsigned char* mask, std::size_t count, const std::string& what)
  {
    int8_t meta = 6;
    const std::size_t at = this->Pos;
    if (!this->Get(meta, what + " compression code"))
    {
      return false;
    }
    if (meta < 0 || meta > 6)
    {
      return this->Fail(what + " compression code", std::to_string(meta) + " is outside 0-6", at);
    }
    if (meta == 2 || meta == 4 || meta == 5)
    {
      if (!this->Skip(this->Kind->Bytes * (meta == 5 ? 2 : 1), what + " inactive values"))
      {
        return false;
      }
    }
    if (meta == 3 || meta == 4 || meta == 5)
    {
      if (!this->Skip(count / 8, what + " selection mask"))
      {
        return false;
      }
    }
    std::size_t n = count;
    if ((this->Compression & CompressActiveMask) && meta != 6)
    {
      n = static_cast<std::size_t>(PopCount(mask, count / 8));
    }
    const bool half = this->Half && this->Kind->Real;
    if (half && n < 1)
    {
      return true; // OpenVDB's half reader reads nothing at all then
    }
    const std::size_t bytes = n * (half ? 2 * this->Kind->Components : this->Kind->Bytes);
    if (this->Compression & (CompressBlosc | CompressZip))
    {
      const bool blosc = this->Compression & CompressBlosc;
      int64_t chunk = 0;
      const std::size_t chunkAt = this->Pos;
      if (!this->Get(chunk, what + " chunk size"))
      {
        return false;
      }
      if (chunk <= 0)
      {
        if (static_cast<uint64_t>(-chunk) != bytes)
        {
          return this->Fail(what + " chunk size", "an uncompressed chunk of " +
              std::to_string(-chunk) + " bytes where " + std::to_string(bytes) + " are due",
            chunkAt);
        }
        return this->Skip(bytes, what + " values");
      }
      if (static_cast<uint64_t>(chunk) > this->N - this->Pos)
      {
        return this->Fail(what + " chunk size", "a compressed chunk of " + std::to_string(chunk) +
            " bytes, the file ends at byte " + std::to_string(this->N) + " (truncated)", chunkAt);
      }
      if (blosc &&
        (chunk < 16 || LE32(this->D + this->Pos + 4) != bytes ||
          LE32(this->D + this->Pos + 12) != static_cast<uint64_t>(chunk)))
      {
        return this->Fail(what + " blosc chunk", "its header disagrees with the " +
            std::to_string(bytes) + " bytes due and the " + std::to_string(chunk) +
            "-byte chunk");
      }
      this->Pos += static_cast<std::size_t>(chunk);
      return true;
    }
    return this->Skip(bytes, what + " values");
  }

  struct RootChild
  {
    std::array<int32_t, 3> Origin;
    std::vector<int> LeavesPerNode; ///< leaves of each 16^3 node, in order
  };

  bool Topology(const std::string& grid, std::vector<RootChild>& children)
  {
    int32_t buffers = 0;
    uint32_t tiles = 0, nchildren = 0;
    const std::size_t vb = this->Kind->Bytes;
    if (!this->Get(buffers, grid + " buffer count") || !this->Skip(vb, grid + " background") ||
      !this->Get(tiles, grid + " root tile count") || !this->Get(nchildren, grid + " root child count"))
    {
      return false;
    }
    if (static_cast<std::size_t>(tiles) * (13 + vb) > this->N - this->Pos ||
      static_cast<std::size_t>(nchildren) * (12 + 8192) > this->N - this->Pos)
    {
      return this->Fail(grid + " root node", std::to_string(tiles) + " tiles and " +
          std::to_string(nchildren) + " children do not fit in the file");
    }
    std::set<std::array<int32_t, 3>> origins;
    for (uint32_t t = 0; t < tiles; ++t)
    {
      std::array<int32_t, 3> o;
      uint8_t active = 0;
      if (!this->Get(o, grid + " root tile origin") || !this->Skip(vb, grid + " root tile value"))
      {
        return false;
      }
      if (!this->Get(active, grid + " root tile active flag"))
      {
        return false;
      }
      if (active > 1)
      {
        return this->Fail(grid + " root tile active flag", "a bool that is neither 0 nor 1",
          this->Pos - 1);
      }
      if (!origins.insert(o).second)
      {
        return this->Fail(grid + " root tile", "two root entries at one origin");
      }
    }
    for (uint32_t c = 0; c < nchildren; ++c)
    {
      RootChild child;
      if (!this->Get(child.Origin, grid + " root child origin"))
      {
        return false;
      }
      if ((child.Origin[0] & 4095) || (child.Origin[1] & 4095) || (child.Origin[2] & 4095))
      {
        return this->Fail(grid + " root child origin", "not a multiple of 4096", this->Pos - 12);
      }
      if (!origins.insert(child.Origin).second)
      {
        return this->Fail(grid + " root child", "two root entries at one origin", this->Pos - 12);
      }
      // 32^3 node: child and value masks, values, then its 16^3 children.
      const std::string n5 = grid + " 32^3 node";
      if (!this->Need(8192, n5 + " masks"))
      {
        return false;
      }
      const unsigned char* childMask5 = this->D + this->Pos;
      const unsigned char* valueMask5 = childMask5 + 4096;
      this->Pos += 8192;
      if (!this->Values(valueMask5, 32768, n5))
      {
        return false;
      }
      const int n4count = PopCount(childMask5, 4096);
      this->Nodes5 += 1;
      for (int k = 0; k < n4count; ++k)
      {
        const std::string n4 = grid + " 16^3 node";
        if (!this->Need(1024, n4 + " masks"))
        {
          return false;
        }
        const unsigned char* childMask4 = this->D + this->Pos;
        const unsigned char* valueMask4 = childMask4 + 512;
        this->Pos += 1024;
        if (!this->Values(valueMask4, 4096, n4))
        {
          return false;
        }
        const int leaves = PopCount(childMask4, 512);
        if (!this->Skip(static_cast<std::size_t>(leaves) * 64, grid + " leaf value masks"))
        {
          return false;
        }
        child.LeavesPerNode.push_back(leaves);
        this->Nodes4 += 1;
        this->Leaves += leaves;
      }
      children.push_back(std::move(child));
    }
    return true;
  }

  bool Buffers(const std::string& grid, std::vector<RootChild>& children)
  {
    // RootNode::readBuffers visits its children in origin order (a std::map of Coord).
    std::sort(children.begin(), children.end(),
      [](const RootChild& a, const RootChild& b) { return a.Origin < b.Origin; });
    for (const RootChild& child : children)
    {
      for (int leaves : child.LeavesPerNode)
      {
        for (int l = 0; l < leaves; ++l)
        {
          if (!this->Need(64, grid + " leaf value mask"))
          {
            return false;
          }
          const unsigned char* mask = this->D + this->Pos;
          this->Pos += 64;
          if (!this->Values(mask, 512, grid + " leaf"))
          {
            return false;
          }
        }
      }
    }
    return true;
  }

  bool Grid(int index, VDBFileSummary& summary)
  {
    std::string name, type, parent;
    const std::string g = "grid " + std::to_string(index + 1);
    if (!this->String(name, g + " name") || !this->String(type, g + " type"))
    {
      return false;
    }
    const std::string grid = "grid '" + name + "'";
    const std::size_t typeAt = this->Pos;
    this->Half = type.size() > 10 && type.compare(type.size() - 10, 10, "_HalfFloat") == 0;
    if (this->Half)
    {
      type.erase(type.size() - 10);
    }
    this->Kind = nullptr;
    for (const ValueKind& k : Kinds)
    {
      if (type == k.Tree)
      {
        this->Kind = &k;
      }
    }
    if (!this->Kind)
    {
      return this->Fail(grid + " type", "'" + type +
          "' is not a float, double, int32, int64 or vec3 tree of 5-4-3 nodes", typeAt);
    }
    if (!this->String(parent, grid + " instance parent") || !this->Skip(24, grid + " offsets") ||
      !this->Get(this->Compression, grid + " compression flags"))
    {
      return false;
    }
    if (this->Compression & ~(CompressZip | CompressActiveMask | CompressBlosc))
    {
      return this->Fail(grid + " compression flags", "unknown flags " +
          std::to_string(this->Compression), this->Pos - 4);
    }
    if (!this->Metadata(grid) || !this->Map(0))
    {
      return false;
    }
    if (!parent.empty())
    {
      return true; // an instance: shares its parent's tree
    }
    std::vector<RootChild> children;
    if (!this->Topology(grid, children) || !this->Buffers(grid, children))
    {
      return false;
    }
    const double slot = static_cast<double>(std::max<std::size_t>(8, this->Kind->Bytes));
    summary.TreeBytes += this->Nodes5 * (32768.0 * slot + 8192.0) +
      this->Nodes4 * (4096.0 * slot + 1024.0) + this->Leaves * (512.0 * this->Kind->Bytes + 128.0);
    this->Nodes5 = this->Nodes4 = this->Leaves = 0;
    return true;
  }

  bool Run(VDBFileSummary& summary)
  {
    if (!this->Header(summary) || !this->Metadata("file"))
    {
      return false;
    }
    int32_t grids = 0;
    const std::size_t at = this->Pos;
    if (!this->Get(grids, "grid count"))
    {
      return false;
    }
    if (grids < 0 || static_cast<std::size_t>(grids) * 40 > this->N - this->Pos)
    {
      return this->Fail("grid count", std::to_string(grids) + " grids do not fit in the file", at);
    }
    summary.Grids = grids;
    for (int32_t i = 0; i < grids; ++i)
    {
      if (!this->Grid(i, summary))
      {
        return false;
      }
    }
    return true;
  }

private:
  const unsigned char* D;
  std::size_t N;
  std::size_t Pos = 0;
  std::string& Error;
  unsigned Version = 0;
  uint32_t Compression = 0;
  bool Half = false;
  const ValueKind* Kind = nullptr;
  double Nodes5 = 0, Nodes4 = 0, Leaves = 0;
};
}

bool CheckVDBFile(const char* data, std::size_t size, VDBFileSummary& summary, std::string& error)
{
  summary = VDBFileSummary();
  error.clear();
  Walker walker(data, size, error);
  return walker.Run(summary);
}
}
