// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayGLTFModelReader.h"

#include "MiniBayGLTFCheck.h"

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
#include "vtkTransform.h"
#include "vtkUnsignedCharArray.h"

#include <nlohmann/json.hpp>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <new>
#include <vector>

vtkStandardNewMacro(vtkMiniBayGLTFModelReader);

namespace
{
uint32_t ReadU32(const std::vector<char>& b, size_t at)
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

long long FileSize(const std::string& path)
{
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  return in ? static_cast<long long>(in.tellg()) : -1;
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
  catch (const std::exception& e)
  {
    return Fail(message, file, std::string("corrupt glTF: ") + e.what());
  }
}

//------------------------------------------------------------------------------
bool vtkMiniBayGLTFModelReader::CheckFileContents(const std::string& file, std::string* message)
{
  if (file.empty())
  {
    return Fail(message, "FileName", "no glTF file name given");
  }
  if (!vtksys::SystemTools::FileExists(file, true))
  {
    return Fail(message, file, "glTF file not found");
  }
  std::ifstream in(file, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.empty())
  {
    return Fail(message, file, "empty glTF file");
  }

  std::string jsonText;
  long long binLength = -1; // the .glb BIN chunk, if any
  const bool glb = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  if (glb)
  {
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
    jsonText.assign(bytes.data() + 20, jsonLength);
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
        binLength = chunkLength;
      }
      else if (chunkType == 0x4E4F534Au)
      {
        return Fail(message, file, "corrupt .glb: a second JSON chunk");
      }
      at += 8 + static_cast<size_t>(chunkLength);
    }
  }
  else
  {
    jsonText.assign(bytes.begin(), bytes.end());
  }

  // VTK's loader recurses through the JSON: bound the nesting first.
  const int depth = minibay::JSONNestingDepth(jsonText.data(), jsonText.size(), minibay::MaxJSONDepth);
  if (depth > minibay::MaxJSONDepth)
  {
    return Fail(message, file, "corrupt glTF: JSON nested deeper than " +
        std::to_string(minibay::MaxJSONDepth) + " levels");
  }
  nlohmann::json doc;
  try
  {
    doc = nlohmann::json::parse(jsonText);
  }
  catch (const nlohmann::json::exception& e)
  {
    return Fail(message, file,
      std::string("corrupt glTF: the JSON does not parse (") +
        (glb ? "in the .glb JSON chunk, " : "") + e.what() + ")");
  }
  if (!doc.is_object() || !doc.contains("asset") || !doc["asset"].is_object() ||
    !doc["asset"].contains("version") || !doc["asset"]["version"].is_string())
  {
    return Fail(message, file, "corrupt glTF: no asset.version (not a glTF 2.0 file)");
  }
  const std::string version = doc["asset"]["version"].get<std::string>();
  if (version.rfind("2.", 0) != 0)
  {
    return Fail(message, file, "unsupported glTF asset.version '" + version + "' (only 2.x)");
  }

  for (const char* key : { "extensionsUsed", "extensionsRequired" })
  {
    if (doc.contains(key) && !doc[key].is_array())
    {
      return Fail(message, file, std::string("corrupt glTF: ") + key + " is not an array");
    }
  }
  if (doc.contains("extensionsRequired"))
  {
    vtkNew<vtkGLTFDocumentLoader> loader;
    const std::vector<std::string>& supported = loader->GetSupportedExtensions();
    for (const auto& ext : doc["extensionsRequired"])
    {
      const std::string name = ext.is_string() ? ext.get<std::string>() : ext.dump();
      if (std::find(supported.begin(), supported.end(), name) == supported.end())
      {
        return Fail(message, file, "requires glTF extension '" + name +
            "', which VTK's glTF loader does not support");
      }
    }
  }

  // Everything VTK's loader trusts: indices, required keys, buffer, view and
  // accessor bounds (MiniBayGLTFCheck.h).
  const std::string dir = vtksys::SystemTools::GetFilenamePath(file);
  std::string error;
  if (!minibay::CheckGLTFDocument(doc, binLength,
        [&dir](const std::string& uri) {
          return FileSize(dir.empty() ? uri : dir + "/" + uri);
        },
        error))
  {
    const bool truncated = error.find("truncated") != std::string::npos;
    return Fail(message, file, std::string(truncated ? "truncated glTF: " : "corrupt glTF: ") + error);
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
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< file << ": corrupt glTF: " << e.what());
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
  if (!CheckFile(file, &message))
  {
    vtkErrorMacro(<< message);
    return 0;
  }

  vtkNew<vtkGLTFDocumentLoader> loader;
  std::vector<char> glb;
  if (!loader->LoadModelMetaDataFromFile(file))
  {
    vtkErrorMacro(<< file << ": corrupt glTF: VTK could not read its JSON structure");
    return 0;
  }
  // Binary or text by content (as CheckFile decided), not by extension.
  char magic[4] = { 0, 0, 0, 0 };
  std::ifstream(file, std::ios::binary).read(magic, 4);
  if (std::memcmp(magic, "glTF", 4) == 0 && !loader->LoadFileBuffer(file, glb))
  {
    vtkErrorMacro(<< file << ": corrupt .glb: VTK could not read its binary chunk");
    return 0;
  }
  if (!loader->LoadModelData(glb) || !loader->BuildModelVTKGeometry())
  {
    vtkErrorMacro(<< file << ": corrupt glTF: VTK could not load its buffers or geometry");
    return 0;
  }
  loader->BuildGlobalTransforms();
  auto model = loader->GetInternalModel();

  // The nodes to draw: the default scene, else the first, else every node.
  std::vector<int> roots;
  if (!model->Scenes.empty())
  {
    const int s = (model->DefaultScene >= 0 &&
                    model->DefaultScene < static_cast<int>(model->Scenes.size()))
      ? model->DefaultScene
      : 0;
    roots.assign(model->Scenes[s].Nodes.begin(), model->Scenes[s].Nodes.end());
  }
  else
  {
    for (size_t n = 0; n < model->Nodes.size(); ++n)
    {
      roots.push_back(static_cast<int>(n));
    }
  }
  std::vector<int> nodes;
  std::vector<int> stack(roots.rbegin(), roots.rend());
  while (!stack.empty())
  {
    const int n = stack.back();
    stack.pop_back();
    if (n < 0 || n >= static_cast<int>(model->Nodes.size()))
    {
      continue;
    }
    nodes.push_back(n);
    const auto& children = model->Nodes[n].Children;
    stack.insert(stack.end(), children.rbegin(), children.rend());
  }

  unsigned int block = 0;
  for (int n : nodes)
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
      // Index values are data, not structure: check them before anything
      // downstream follows them.
      const vtkIdType npts = primitive.Geometry->GetNumberOfPoints();
      for (vtkCellArray* cells : { primitive.Geometry->GetVerts(), primitive.Geometry->GetLines(),
             primitive.Geometry->GetPolys(), primitive.Geometry->GetStrips() })
      {
        vtkDataArray* conn = cells ? cells->GetConnectivityArray() : nullptr;
        if (conn && conn->GetNumberOfTuples() > 0)
        {
          double range[2];
          conn->GetRange(range, 0);
          if (range[0] < 0 || range[1] >= static_cast<double>(npts))
          {
            vtkErrorMacro(<< file << ": corrupt glTF: mesh " << node.Mesh
                          << " has a vertex index " << (range[0] < 0 ? range[0] : range[1])
                          << " outside its " << npts << " vertices");
            return 0;
          }
        }
      }
      for (int a = 0; a < primitive.Geometry->GetPointData()->GetNumberOfArrays(); ++a)
      {
        vtkAbstractArray* array = primitive.Geometry->GetPointData()->GetAbstractArray(a);
        if (array && array->GetNumberOfTuples() < npts)
        {
          vtkErrorMacro(<< file << ": corrupt glTF: mesh " << node.Mesh << " attribute "
                        << (array->GetName() ? array->GetName() : "(unnamed)") << " has "
                        << array->GetNumberOfTuples() << " values for " << npts << " vertices");
          return 0;
        }
      }
      vtkNew<vtkPolyData> poly;
      poly->ShallowCopy(primitive.Geometry);
      vtkNew<vtkPoints> points;
      points->SetDataTypeToFloat();
      transform->TransformPoints(primitive.Geometry->GetPoints(), points);
      poly->SetPoints(points);
      if (vtkDataArray* normals = primitive.Geometry->GetPointData()->GetNormals())
      {
        vtkNew<vtkFloatArray> n2;
        n2->SetName(normals->GetName());
        n2->SetNumberOfComponents(3);
        transform->TransformNormals(normals, n2);
        poly->GetPointData()->SetNormals(n2);
      }

      double base[4] = { 1, 1, 1, 1 };
      double metallic = 1.0, roughness = 1.0;
      if (primitive.Material >= 0 && primitive.Material < static_cast<int>(model->Materials.size()))
      {
        const auto& pbr = model->Materials[primitive.Material].PbrMetallicRoughness;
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

      vtkNew<vtkDoubleArray> baseColor;
      baseColor->SetName("BaseColor");
      baseColor->SetNumberOfComponents(4);
      baseColor->InsertNextTuple(base);
      vtkNew<vtkDoubleArray> metal;
      metal->SetName("Metallic");
      metal->InsertNextValue(metallic);
      vtkNew<vtkDoubleArray> rough;
      rough->SetName("Roughness");
      rough->InsertNextValue(roughness);
      poly->GetFieldData()->AddArray(baseColor);
      poly->GetFieldData()->AddArray(metal);
      poly->GetFieldData()->AddArray(rough);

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
void vtkMiniBayGLTFModelReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
