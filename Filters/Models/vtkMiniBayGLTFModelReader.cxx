// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayGLTFModelReader.h"

#include "MiniBayGLTFCheck.h"
#include "MiniBayImageCheck.h"
#include "MiniBayInputFile.h"

#include "vtkBase64Utilities.h"
#include "vtkCellArray.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkGLTFDocumentLoader.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix4x4.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTransform.h"
#include "vtkUnsignedCharArray.h"

#include <nlohmann/json.hpp>
#include <vtksys/SystemTools.hxx>

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <new>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkMiniBayGLTFModelReader);

namespace
{
uint32_t ReadU32(const std::string& b, size_t at)
{
  uint32_t v = 0;
  std::memcpy(&v, b.data() + at, 4); // glTF is little-endian, as is every platform we build on
  return v;
}

bool Fail(std::string* message, const std::string& file, const std::string& what)
{
  if (message)
  {
    *message = file + ": " + what;
  }
  return false;
}

/// The memory one model may take (MiniBayGLTFCheck.h).
std::uint64_t LoadBudget()
{
  return std::min(minibay::MaxModelLoadBytes, minibay::MemoryLimit() / 2);
}

/// A URI as VTK's loader resolves it: absolute as given, else beside the glTF file.
std::string ResourcePath(const std::string& uri, const std::string& file)
{
  if (vtksys::SystemTools::FileIsFullPath(uri))
  {
    return uri;
  }
  return vtksys::SystemTools::CollapseFullPath(
    uri, vtksys::SystemTools::GetParentDirectory(vtksys::SystemTools::CollapseFullPath(file)));
}

/// Why a resource cannot be read, in words ("not found", "is a FIFO, ...").
std::string Why(const std::string& path, const std::string& error)
{
  struct stat st;
  return path.find('\0') == std::string::npos && stat(path.c_str(), &st) != 0 && errno == ENOENT
    ? "not found"
    : error;
}

/// An external file's size, through the one input-file rule (regular, bounded).
long long ResourceSize(const std::string& uri, const std::string& file, std::uint64_t maxBytes,
  std::string& error)
{
  if (uri.find('\0') != std::string::npos)
  {
    error = "holds a NUL character in its name";
    return -1;
  }
  const std::string path = ResourcePath(uri, file);
  std::uint64_t size = 0;
  if (!minibay::CheckInputFile(path, maxBytes, error, &size))
  {
    error = Why(path, error);
    return -1;
  }
  return static_cast<long long>(size);
}

/// Reads an external file whole, through the same rule.
bool ReadResource(const std::string& uri, const std::string& file, std::uint64_t maxBytes,
  std::string& bytes, std::string& error)
{
  if (ResourceSize(uri, file, maxBytes, error) < 0)
  {
    return false;
  }
  const std::string path = ResourcePath(uri, file);
  if (!minibay::ReadInputFile(path, maxBytes, bytes, error))
  {
    error = Why(path, error);
    return false;
  }
  return true;
}

/// The payload of a base64 data URI ("data:[type];base64,...").
bool DecodeDataURI(const std::string& uri, std::string& bytes, std::string& error)
{
  const auto comma = uri.find(',');
  const auto base64 = uri.rfind(";base64", comma);
  if (comma == std::string::npos || base64 == std::string::npos || base64 + 7 != comma)
  {
    error = "a data URI that is not base64";
    return false;
  }
  const std::size_t in = uri.size() - comma - 1;
  bytes.assign(in / 4 * 3 + 3, '\0');
  const std::size_t out = vtkBase64Utilities::DecodeSafely(
    reinterpret_cast<const unsigned char*>(uri.data() + comma + 1), in,
    reinterpret_cast<unsigned char*>(&bytes[0]), bytes.size());
  bytes.resize(out);
  return true;
}

/// The .glb container, or the .gltf text.
struct Container
{
  std::string JSON;
  bool Binary = false;
  long long BinOffset = -1; ///< of the BIN chunk's data in the file
  long long BinLength = -1;
};

bool ReadContainer(const std::string& bytes, const std::string& file, Container& c, std::string* message)
{
  c.Binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  if (!c.Binary)
  {
    c.JSON = bytes;
    return true;
  }
  if (bytes.size() < 20)
  {
    return Fail(message, file, "truncated .glb: " + std::to_string(bytes.size()) +
        " bytes, shorter than the 20-byte header");
  }
  const uint32_t version = ReadU32(bytes, 4);
  const uint32_t length = ReadU32(bytes, 8);
  if (version != 2)
  {
    return Fail(message, file, "unsupported .glb container version " + std::to_string(version) +
        " (only glTF 2.0 is supported)");
  }
  if (length != bytes.size())
  {
    return Fail(message, file,
      (length > bytes.size() ? "truncated .glb: header says " : "corrupt .glb: header says ") +
        std::to_string(length) + " bytes, the file has " + std::to_string(bytes.size()));
  }
  const uint32_t jsonLength = ReadU32(bytes, 12);
  if (ReadU32(bytes, 16) != 0x4E4F534Au || 20ull + jsonLength > bytes.size())
  {
    return Fail(message, file, "corrupt .glb: the first chunk is not a JSON chunk of valid length");
  }
  c.JSON.assign(bytes.data() + 20, jsonLength);
  // Every further chunk must fit, back to back, up to the end of the file;
  // the BIN chunk, if any, is the second.
  size_t at = 20ull + jsonLength;
  for (int chunk = 1; at < bytes.size(); ++chunk)
  {
    if (at + 8 > bytes.size())
    {
      return Fail(message, file, "truncated .glb: chunk " + std::to_string(chunk) +
          " header at byte " + std::to_string(at) + " runs past the end of the file");
    }
    const uint32_t chunkLength = ReadU32(bytes, at);
    const uint32_t chunkType = ReadU32(bytes, at + 4);
    if (at + 8 + static_cast<size_t>(chunkLength) > bytes.size())
    {
      return Fail(message, file, "truncated .glb: chunk " + std::to_string(chunk) + " (" +
          std::to_string(chunkLength) + " bytes at byte " + std::to_string(at) +
          ") runs past the end of the file");
    }
    if (chunkType == 0x004E4942u)
    {
      if (chunk != 1)
      {
        return Fail(message, file, "corrupt .glb: a BIN chunk other than the second chunk");
      }
      c.BinOffset = static_cast<long long>(at + 8);
      c.BinLength = chunkLength;
    }
    else if (chunkType == 0x4E4F534Au)
    {
      return Fail(message, file, "corrupt .glb: a second JSON chunk");
    }
    at += 8 + static_cast<size_t>(chunkLength);
  }
  return true;
}

/**
 * Every image decodes (MiniBayImageCheck.h) within what is left of the
 * budget: from its file, its data URI or its buffer view (the .glb BIN
 * chunk, a data URI buffer or an external buffer, read on demand).
 */
class ImageChecker
{
public:
  ImageChecker(const nlohmann::json& doc, const std::string& file, const std::string& bytes,
    const Container& container)
    : Doc(doc)
    , File(file)
    , Bytes(bytes)
    , Glb(container)
  {
  }

  bool Run(std::uint64_t budget, std::string& error)
  {
    const auto images = this->Doc.find("images");
    std::uint64_t decoded = 0;
    for (std::size_t i = 0; images != this->Doc.end() && i < images->size(); ++i)
    {
      const nlohmann::json& image = (*images)[i];
      const std::string p = "images[" + std::to_string(i) + "]";
      std::string data, why, name;
      if (image.contains("bufferView"))
      {
        name = p + " (bufferViews[" + std::to_string(image["bufferView"].get<long long>()) + "])";
        if (!this->ViewBytes(image["bufferView"].get<std::size_t>(), data, why))
        {
          error = name + ": " + why;
          return false;
        }
      }
      else
      {
        const std::string uri = image["uri"].get<std::string>();
        const bool inline_ = uri.rfind("data:", 0) == 0;
        name = p + (inline_ ? " (data URI)" : " (" + minibay::QuoteURI(uri) + ")");
        if (!(inline_ ? DecodeDataURI(uri, data, why)
                      : ReadResource(uri, this->File, minibay::MaxImageFileBytes, data, why)))
        {
          error = name + ": " + why;
          return false;
        }
      }
      std::uint64_t bytes = 0;
      const auto* u = reinterpret_cast<const unsigned char*>(data.data());
      if (!minibay::CheckImage(u, data.size(), why, &bytes))
      {
        error = name + ": " + why;
        return false;
      }
      const bool png = minibay::DetectImageType(u, data.size()) == minibay::ImageType::PNG;
      const std::string mime = image.value("mimeType", std::string());
      if (!mime.empty() && mime != (png ? "image/png" : "image/jpeg"))
      {
        error = name + ": mimeType " + mime + " but the image is a " + (png ? "PNG" : "JPEG");
        return false;
      }
      decoded += bytes;
      if (decoded > budget)
      {
        error = name + ": the decoded images take " + std::to_string(decoded >> 20) +
          " MiB, more than the " + std::to_string(budget >> 20) +
          " MiB left of the model's memory budget";
        return false;
      }
    }
    return true;
  }

private:
  bool ViewBytes(std::size_t view, std::string& out, std::string& error)
  {
    const nlohmann::json& v = this->Doc["bufferViews"][view];
    const std::size_t b = v["buffer"].get<std::size_t>();
    const std::size_t offset = v.value("byteOffset", std::size_t(0));
    const std::size_t length = v["byteLength"].get<std::size_t>();
    const nlohmann::json& buffer = this->Doc["buffers"][b];
    if (!buffer.contains("uri"))
    {
      // The .glb BIN chunk (CheckGLTFDocument: it holds the declared bytes).
      out.assign(this->Bytes, static_cast<std::size_t>(this->Glb.BinOffset) + offset, length);
      return true;
    }
    auto cached = this->Buffers.find(b);
    if (cached == this->Buffers.end())
    {
      const std::string uri = buffer["uri"].get<std::string>();
      std::string bytes;
      if (!(uri.rfind("data:", 0) == 0
              ? DecodeDataURI(uri, bytes, error)
              : ReadResource(uri, this->File, minibay::MaxBufferBytes, bytes, error)))
      {
        return false;
      }
      cached = this->Buffers.emplace(b, std::move(bytes)).first;
    }
    if (offset + length > cached->second.size())
    {
      error = "bytes " + std::to_string(offset) + "-" + std::to_string(offset + length) +
        " lie outside buffers[" + std::to_string(b) + "] as read";
      return false;
    }
    out.assign(cached->second, offset, length);
    return true;
  }

  const nlohmann::json& Doc;
  const std::string& File;
  const std::string& Bytes;
  const Container& Glb;
  std::map<std::size_t, std::string> Buffers; ///< external and data URI buffers, as read
};

/// The first value of a float or double array that is NaN or infinite, or
/// beyond `limit` in magnitude: its tuple, or -1 (other types cannot be).
vtkIdType FirstBadValue(vtkDataArray* array, double limit)
{
  const vtkIdType n = array ? array->GetNumberOfValues() : 0;
  const int comps = array ? std::max(1, array->GetNumberOfComponents()) : 1;
  if (auto* f = vtkFloatArray::FastDownCast(array))
  {
    const float* v = f->GetPointer(0);
    for (vtkIdType i = 0; i < n; ++i)
    {
      if (!(std::abs(v[i]) <= limit))
      {
        return i / comps;
      }
    }
  }
  else if (auto* d = vtkDoubleArray::FastDownCast(array))
  {
    const double* v = d->GetPointer(0);
    for (vtkIdType i = 0; i < n; ++i)
    {
      if (!(std::abs(v[i]) <= limit))
      {
        return i / comps;
      }
    }
  }
  return -1;
}

/// The model file, read whole: a regular file of bounded size (FIFOs and devices refused unopened).
bool ReadModelFile(const std::string& file, std::string& bytes, std::string* message)
{
  if (file.empty())
  {
    return Fail(message, "FileName", "no glTF file name given");
  }
  std::string error;
  if (!minibay::ReadInputFile(file, minibay::MaxModelFileBytes, bytes, error))
  {
    error = Why(file, error);
    return Fail(message, file, error == "not found" ? "glTF file not found" : "glTF file " + error);
  }
  if (bytes.empty())
  {
    return Fail(message, file, "empty glTF file");
  }
  return true;
}

/**
 * VTK's loader recurses through the JSON: bound the nesting first, and the
 * number of values (each parsed value takes memory, twice: here and in VTK).
 */
bool CheckJSONSize(
  const std::string& jsonText, const std::string& file, std::size_t& values, std::string* message)
{
  const int depth = minibay::JSONNestingDepth(jsonText.data(), jsonText.size(), minibay::MaxJSONDepth);
  if (depth > minibay::MaxJSONDepth)
  {
    return Fail(message, file, "corrupt glTF: JSON nested deeper than " +
        std::to_string(minibay::MaxJSONDepth) + " levels");
  }
  values = minibay::JSONValueCount(jsonText.data(), jsonText.size(), minibay::MaxJSONValues);
  if (values > minibay::MaxJSONValues)
  {
    return Fail(message, file, "the glTF JSON holds more than " +
        std::to_string(minibay::MaxJSONValues) + " values, the most a model may have");
  }
  return true;
}

/// The JSON parsed, with a glTF 2.x asset.version.
bool ParseDocument(const Container& container, const std::string& file, nlohmann::json& doc,
  std::string* message)
{
  try
  {
    doc = nlohmann::json::parse(container.JSON);
  }
  catch (const nlohmann::json::parse_error& e)
  {
    return Fail(message, file,
      std::string("corrupt glTF: the JSON does not parse (") +
        (container.Binary ? "in the .glb JSON chunk, " : "") + "a syntax error at byte " +
        std::to_string(e.byte) + ")");
  }
  if (!doc.is_object() || !doc.contains("asset") || !doc["asset"].is_object() ||
    !doc["asset"].contains("version") || !doc["asset"]["version"].is_string())
  {
    return Fail(message, file, "corrupt glTF: no asset.version (not a glTF 2.0 file)");
  }
  const std::string version = doc["asset"]["version"].get<std::string>();
  if (version.rfind("2.", 0) != 0)
  {
    return Fail(message, file,
      "unsupported glTF asset.version " + minibay::QuoteURI(version) + " (only 2.x)");
  }
  return true;
}

/// extensionsUsed and extensionsRequired are arrays, and VTK supports every required one.
bool CheckExtensions(const nlohmann::json& doc, const std::string& file, std::string* message)
{
  for (const char* key : { "extensionsUsed", "extensionsRequired" })
  {
    if (doc.contains(key) && !doc[key].is_array())
    {
      return Fail(message, file, std::string("corrupt glTF: ") + key + " is not an array");
    }
  }
  if (!doc.contains("extensionsRequired"))
  {
    return true;
  }
  vtkNew<vtkGLTFDocumentLoader> loader;
  const std::vector<std::string>& supported = loader->GetSupportedExtensions();
  for (const auto& ext : doc["extensionsRequired"])
  {
    const std::string name = ext.is_string() ? ext.get<std::string>() : ext.dump();
    if (std::find(supported.begin(), supported.end(), name) == supported.end())
    {
      return Fail(message, file, "requires glTF extension " + minibay::QuoteURI(name) +
          ", which VTK's glTF loader does not support");
    }
  }
  return true;
}

/**
 * Everything VTK's loader trusts: indices, required keys, buffer, view and
 * accessor bounds, counts, depth, memory (MiniBayGLTFCheck.h), within
 * `budget`; `load` is the memory its buffers take.
 */
bool CheckStructure(const nlohmann::json& doc, const Container& container,
  const std::string& file, std::uint64_t budget, std::uint64_t& load, std::string* message)
{
  std::string error;
  if (minibay::CheckGLTFDocument(doc, container.BinLength,
        [&file](const std::string& uri, std::string& why) {
          return ResourceSize(uri, file, minibay::MaxBufferBytes, why);
        },
        budget, error, &load))
  {
    return true;
  }
  const bool truncated = error.find("truncated") != std::string::npos;
  const bool limit = error.find("more than the") != std::string::npos;
  return Fail(message, file,
    std::string(truncated ? "truncated glTF: " : limit ? "glTF beyond a limit: " : "corrupt glTF: ") +
      error);
}

using Model = vtkGLTFDocumentLoader::Model;

/// Loads the model's structure, buffers and geometry, and its nodes' global transforms.
bool LoadModel(vtkGLTFDocumentLoader* loader, const std::string& file, std::string& error)
{
  std::vector<char> glb;
  if (!loader->LoadModelMetaDataFromFile(file))
  {
    error = file + ": corrupt glTF: VTK could not read its JSON structure";
    return false;
  }
  // Binary or text by content (as CheckFile decided), not by extension.
  char magic[4] = { 0, 0, 0, 0 };
  std::ifstream(file, std::ios::binary).read(magic, 4);
  if (std::memcmp(magic, "glTF", 4) == 0 && !loader->LoadFileBuffer(file, glb))
  {
    error = file + ": corrupt .glb: VTK could not read its binary chunk";
    return false;
  }
  if (!loader->LoadModelData(glb) || !loader->BuildModelVTKGeometry())
  {
    error = file + ": corrupt glTF: VTK could not load its buffers or geometry";
    return false;
  }
  loader->BuildGlobalTransforms();
  return true;
}

/// The nodes to draw from: the default scene's, else the first's, else every root node.
std::vector<int> RootNodes(const Model& model)
{
  if (!model.Scenes.empty())
  {
    const int s =
      (model.DefaultScene >= 0 && model.DefaultScene < static_cast<int>(model.Scenes.size()))
      ? model.DefaultScene
      : 0;
    return { model.Scenes[s].Nodes.begin(), model.Scenes[s].Nodes.end() };
  }
  std::vector<char> child(model.Nodes.size(), 0);
  for (const auto& node : model.Nodes)
  {
    for (int c : node.Children)
    {
      if (c >= 0 && c < static_cast<int>(child.size()))
      {
        child[c] = 1;
      }
    }
  }
  std::vector<int> roots;
  for (size_t n = 0; n < model.Nodes.size(); ++n)
  {
    if (!child[n])
    {
      roots.push_back(static_cast<int>(n));
    }
  }
  return roots;
}

/// The nodes to draw, depth first from the roots (as CheckGLTFDocument counted them).
std::vector<int> DrawnNodes(const Model& model)
{
  const std::vector<int> roots = RootNodes(model);
  std::vector<int> nodes;
  std::vector<int> stack(roots.rbegin(), roots.rend());
  while (!stack.empty())
  {
    const int n = stack.back();
    stack.pop_back();
    if (n < 0 || n >= static_cast<int>(model.Nodes.size()))
    {
      continue;
    }
    nodes.push_back(n);
    const auto& children = model.Nodes[n].Children;
    stack.insert(stack.end(), children.rbegin(), children.rend());
  }
  return nodes;
}

/**
 * Index values are data, not structure: every cell's vertex indices within
 * the vertices, and every attribute a value per vertex.
 */
bool CheckIndices(const std::string& file, int mesh, vtkPolyData* geometry, std::string& error)
{
  const vtkIdType npts = geometry->GetNumberOfPoints();
  std::ostringstream os;
  for (vtkCellArray* cells :
    { geometry->GetVerts(), geometry->GetLines(), geometry->GetPolys(), geometry->GetStrips() })
  {
    vtkDataArray* conn = cells ? cells->GetConnectivityArray() : nullptr;
    if (conn && conn->GetNumberOfTuples() > 0)
    {
      double range[2];
      conn->GetRange(range, 0);
      if (range[0] < 0 || range[1] >= static_cast<double>(npts))
      {
        os << file << ": corrupt glTF: mesh " << mesh << " has a vertex index "
           << (range[0] < 0 ? range[0] : range[1]) << " outside its " << npts << " vertices";
        error = os.str();
        return false;
      }
    }
  }
  for (int a = 0; a < geometry->GetPointData()->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = geometry->GetPointData()->GetAbstractArray(a);
    if (array && array->GetNumberOfTuples() < npts)
    {
      os << file << ": corrupt glTF: mesh " << mesh << " attribute "
         << (array->GetName() ? array->GetName() : "(unnamed)") << " has "
         << array->GetNumberOfTuples() << " values for " << npts << " vertices";
      error = os.str();
      return false;
    }
  }
  return true;
}

/**
 * A primitive's geometry with its node's transform applied to its points
 * (float, within MaxModelCoordinate) and normals; null with an error past
 * the bound.
 */
vtkSmartPointer<vtkPolyData> PlacedGeometry(const std::string& file, int node, int mesh,
  vtkPolyData* geometry, vtkTransform* transform, std::string& error)
{
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->ShallowCopy(geometry);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  transform->TransformPoints(geometry->GetPoints(), points);
  const vtkIdType far = FirstBadValue(points->GetData(), minibay::MaxModelCoordinate);
  if (far >= 0)
  {
    double x[3];
    points->GetPoint(far, x);
    std::ostringstream os;
    os << file << ": nodes[" << node << "]: its transforms put mesh " << mesh << " vertex " << far
       << " at (" << x[0] << ", " << x[1] << ", " << x[2] << "), beyond the "
       << minibay::MaxModelCoordinate << " model units a model may span";
    error = os.str();
    return nullptr;
  }
  poly->SetPoints(points);
  if (vtkDataArray* normals = geometry->GetPointData()->GetNormals())
  {
    vtkNew<vtkFloatArray> n2;
    n2->SetName(normals->GetName());
    n2->SetNumberOfComponents(3);
    transform->TransformNormals(normals, n2);
    poly->GetPointData()->SetNormals(n2);
  }
  return poly;
}

/// One value as a named field-data array of `components` components.
void AddFieldValue(vtkPolyData* poly, const char* name, const double* value, int components)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->InsertNextTuple(value);
  poly->GetFieldData()->AddArray(array);
}

/**
 * The primitive's material: "Colors" (base color times COLOR_0, 8-bit RGB,
 * the active scalars) and field data BaseColor, Metallic and Roughness.
 */
void AddMaterial(const Model& model, const vtkGLTFDocumentLoader::Primitive& primitive,
  vtkPolyData* poly)
{
  double base[4] = { 1, 1, 1, 1 };
  double metallic = 1.0, roughness = 1.0;
  if (primitive.Material >= 0 && primitive.Material < static_cast<int>(model.Materials.size()))
  {
    const auto& pbr = model.Materials[primitive.Material].PbrMetallicRoughness;
    for (size_t c = 0; c < 4 && c < pbr.BaseColorFactor.size(); ++c)
    {
      base[c] = pbr.BaseColorFactor[c];
    }
    metallic = pbr.MetallicFactor;
    roughness = pbr.RoughnessFactor;
  }
  vtkDataArray* vertexColors = primitive.Geometry->GetPointData()->GetArray("COLOR_0");
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("Colors");
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(poly->GetNumberOfPoints());
  for (vtkIdType p = 0; p < poly->GetNumberOfPoints(); ++p)
  {
    for (int c = 0; c < 3; ++c)
    {
      double v = base[c];
      if (vertexColors && vertexColors->GetNumberOfComponents() >= 3)
      {
        v *= vertexColors->GetComponent(p, c);
      }
      colors->SetValue(3 * p + c, static_cast<unsigned char>(std::clamp(v, 0.0, 1.0) * 255.0 + 0.5));
    }
  }
  poly->GetPointData()->AddArray(colors);
  poly->GetPointData()->SetActiveScalars("Colors");
  AddFieldValue(poly, "BaseColor", base, 4);
  AddFieldValue(poly, "Metallic", &metallic, 1);
  AddFieldValue(poly, "Roughness", &roughness, 1);
}
}

//------------------------------------------------------------------------------
bool vtkMiniBayGLTFModelReader::CheckFile(const std::string& file, std::string* message)
{
  // Library exceptions (allocation, JSON) end here as one error line.
  try
  {
    return CheckFileContents(file, message);
  }
  catch (const std::bad_alloc&)
  {
    return Fail(message, file, "out of memory while checking the glTF file");
  }
  catch (const std::exception&)
  {
    return Fail(message, file, "corrupt glTF: a value of an unexpected type");
  }
}

//------------------------------------------------------------------------------
bool vtkMiniBayGLTFModelReader::CheckFileContents(const std::string& file, std::string* message)
{
  std::string bytes;
  Container container;
  std::size_t values = 0;
  nlohmann::json doc;
  if (!ReadModelFile(file, bytes, message) || !ReadContainer(bytes, file, container, message) ||
    !CheckJSONSize(container.JSON, file, values, message) ||
    !ParseDocument(container, file, doc, message) || !CheckExtensions(doc, file, message))
  {
    return false;
  }
  // The file is read twice more by VTK, and its JSON parsed once more.
  const std::uint64_t budget = LoadBudget();
  const std::uint64_t fileCost = 2 * bytes.size() + 100 * values;
  std::uint64_t load = 0;
  if (!CheckStructure(doc, container, file, budget > fileCost ? budget - fileCost : 0, load, message))
  {
    return false;
  }
  // Images last: they are decoded whole, within what is left of the budget.
  std::string error;
  ImageChecker images(doc, file, bytes, container);
  if (!images.Run(budget - std::min(budget, fileCost + load), error))
  {
    return Fail(message, file, error);
  }
  return true;
}

//------------------------------------------------------------------------------
vtkMiniBayGLTFModelReader::vtkMiniBayGLTFModelReader()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkMiniBayGLTFModelReader::~vtkMiniBayGLTFModelReader()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
int vtkMiniBayGLTFModelReader::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Library exceptions (allocation, JSON) end here as one error line.
  const std::string file = this->FileName ? this->FileName : "FileName";
  try
  {
    return this->ReadModel(request, inputVector, outputVector);
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro(<< file << ": out of memory while loading the glTF model");
  }
  catch (const std::exception&)
  {
    vtkErrorMacro(<< file << ": corrupt glTF: VTK's loader met a value it could not use");
  }
  return 0;
}

//------------------------------------------------------------------------------
int vtkMiniBayGLTFModelReader::ReadModel(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(outputVector);
  const std::string file = this->FileName ? this->FileName : "";
  std::string message;
  vtkNew<vtkGLTFDocumentLoader> loader;
  if (!CheckFile(file, &message) || !LoadModel(loader, file, message))
  {
    vtkErrorMacro(<< message);
    return 0;
  }
  const auto model = loader->GetInternalModel();
  unsigned int block = 0;
  for (int n : DrawnNodes(*model))
  {
    const auto& node = model->Nodes[n];
    if (node.Mesh < 0 || node.Mesh >= static_cast<int>(model->Meshes.size()))
    {
      continue;
    }
    vtkNew<vtkTransform> transform;
    if (node.GlobalTransform)
    {
      transform->SetMatrix(node.GlobalTransform);
    }
    for (const auto& primitive : model->Meshes[node.Mesh].Primitives)
    {
      if (!primitive.Geometry || primitive.Geometry->GetNumberOfPoints() == 0)
      {
        continue;
      }
      // Check data before anything downstream follows it. Values too (accessor
      // min/max may lie): a NaN or infinite position, normal or color would
      // draw nothing, silently.
      if (!CheckIndices(file, node.Mesh, primitive.Geometry, message))
      {
        vtkErrorMacro(<< message);
        return 0;
      }
      if (!this->CheckValues(file, node.Mesh, primitive.Geometry))
      {
        return 0;
      }
      auto poly = PlacedGeometry(file, n, node.Mesh, primitive.Geometry, transform, message);
      if (!poly)
      {
        vtkErrorMacro(<< message);
        return 0;
      }
      AddMaterial(*model, primitive, poly);
      output->SetBlock(block, poly);
      output->GetMetaData(block)->Set(
        vtkCompositeDataSet::NAME(), ("primitive-" + std::to_string(block)).c_str());
      ++block;
    }
  }
  if (block == 0)
  {
    vtkErrorMacro(<< file << ": the glTF file holds no mesh geometry");
    return 0;
  }
  return 1;
}

//------------------------------------------------------------------------------
bool vtkMiniBayGLTFModelReader::CheckValues(const std::string& file, int mesh, vtkPolyData* geometry)
{
  std::vector<std::pair<std::string, vtkDataArray*>> arrays = { { "POSITION",
    geometry->GetPoints() ? geometry->GetPoints()->GetData() : nullptr } };
  vtkPointData* pd = geometry->GetPointData();
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = pd->GetArray(a);
    const char* name = array ? array->GetName() : nullptr;
    arrays.emplace_back(name ? name : "attribute " + std::to_string(a), array);
  }
  for (const auto& named : arrays)
  {
    const double limit = named.first == "POSITION" ? minibay::MaxModelCoordinate : VTK_FLOAT_MAX;
    const vtkIdType bad = FirstBadValue(named.second, limit);
    if (bad >= 0)
    {
      vtkErrorMacro(<< file << ": corrupt glTF: mesh " << mesh << " " << named.first
                    << " holds a NaN, infinite or out-of-range value (vertex " << bad << ")");
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkMiniBayGLTFModelReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
