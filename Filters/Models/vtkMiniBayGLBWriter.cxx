// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayGLBWriter.h"

#include "MiniBayAtomicFile.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkSmartPointer.h"
#include "vtkTriangleFilter.h"

#include <nlohmann/json.hpp>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkMiniBayGLBWriter);

namespace
{
void Append(std::vector<char>& bin, const void* data, size_t n)
{
  const char* c = static_cast<const char*>(data);
  bin.insert(bin.end(), c, c + n);
}
void Pad(std::vector<char>& b, char with)
{
  while (b.size() % 4)
  {
    b.push_back(with);
  }
}
void U32(std::vector<char>& b, uint32_t v)
{
  Append(b, &v, 4);
}

/// The input's polydata: itself, or a composite's polydata leaves.
std::vector<vtkSmartPointer<vtkPolyData>> Leaves(vtkDataObject* input)
{
  std::vector<vtkSmartPointer<vtkPolyData>> leaves;
  if (auto* composite = vtkCompositeDataSet::SafeDownCast(input))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(composite->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      if (auto* pd = vtkPolyData::SafeDownCast(it->GetCurrentDataObject()))
      {
        leaves.emplace_back(pd);
      }
    }
  }
  else if (auto* pd = vtkPolyData::SafeDownCast(input))
  {
    leaves.emplace_back(pd);
  }
  return leaves;
}

/// A leaf's polygons as triangles, with point normals (its own, else computed).
vtkSmartPointer<vtkPolyData> Triangles(vtkPolyData* leaf)
{
  vtkNew<vtkTriangleFilter> tri;
  tri->SetInputData(leaf);
  tri->PassVertsOff();
  tri->PassLinesOff();
  if (leaf->GetPointData()->GetNormals())
  {
    tri->Update();
    return tri->GetOutput();
  }
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(tri->GetOutputPort());
  normals->SplittingOff();
  normals->ConsistencyOff();
  normals->AutoOrientNormalsOff();
  normals->Update();
  return normals->GetOutput();
}

/// The triangles' vertex indices, three a triangle.
std::vector<uint32_t> TriangleIndices(vtkPolyData* mesh)
{
  std::vector<uint32_t> idx;
  idx.reserve(3 * mesh->GetNumberOfPolys());
  auto iter = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    iter->GetCurrentCell(size, ids);
    if (size == 3)
    {
      for (int k = 0; k < 3; ++k)
      {
        idx.push_back(static_cast<uint32_t>(ids[k]));
      }
    }
  }
  return idx;
}

/// A leaf's glTF material: field data BaseColor, Metallic and Roughness, else light grey.
nlohmann::json Material(vtkPolyData* leaf, int index)
{
  double base[4] = { 0.8, 0.8, 0.8, 1.0 };
  if (vtkDataArray* bc = leaf->GetFieldData()->GetArray("BaseColor"))
  {
    for (int c = 0; c < 4 && c < bc->GetNumberOfComponents(); ++c)
    {
      base[c] = bc->GetComponent(0, c);
    }
  }
  double metallic = 0.0, roughness = 0.6;
  if (vtkDataArray* m = leaf->GetFieldData()->GetArray("Metallic"))
  {
    metallic = m->GetComponent(0, 0);
  }
  if (vtkDataArray* r = leaf->GetFieldData()->GetArray("Roughness"))
  {
    roughness = r->GetComponent(0, 0);
  }
  return { { "name", "material-" + std::to_string(index) },
    { "pbrMetallicRoughness",
      { { "baseColorFactor", { base[0], base[1], base[2], base[3] } },
        { "metallicFactor", metallic }, { "roughnessFactor", roughness } } } };
}

/// The glTF document and its binary buffer, built one mesh (part) per leaf.
struct GLBDocument
{
  nlohmann::json Nodes = nlohmann::json::array(), Meshes = nlohmann::json::array(),
                 Materials = nlohmann::json::array(), Accessors = nlohmann::json::array(),
                 Views = nlohmann::json::array(), SceneNodes = nlohmann::json::array();
  std::vector<char> Bin;

  int AddView(const void* data, size_t bytes, int target)
  {
    Pad(this->Bin, 0);
    this->Views.push_back({ { "buffer", 0 }, { "byteOffset", this->Bin.size() },
      { "byteLength", bytes }, { "target", target } });
    Append(this->Bin, data, bytes);
    return static_cast<int>(this->Views.size()) - 1;
  }

  /// POSITION (with its bounds), NORMAL and indices accessors; the first one's index.
  int AddAccessors(vtkPolyData* mesh)
  {
    const vtkIdType np = mesh->GetNumberOfPoints();
    std::vector<float> pos(3 * np), nrm(3 * np);
    float lo[3] = { std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
      std::numeric_limits<float>::max() };
    float hi[3] = { -lo[0], -lo[1], -lo[2] };
    vtkDataArray* n = mesh->GetPointData()->GetNormals();
    for (vtkIdType i = 0; i < np; ++i)
    {
      double p[3];
      mesh->GetPoint(i, p);
      double nn[3] = { 0, 0, 1 };
      if (n)
      {
        n->GetTuple(i, nn);
      }
      for (int c = 0; c < 3; ++c)
      {
        pos[3 * i + c] = static_cast<float>(p[c]);
        nrm[3 * i + c] = static_cast<float>(nn[c]);
        lo[c] = std::min(lo[c], pos[3 * i + c]);
        hi[c] = std::max(hi[c], pos[3 * i + c]);
      }
    }
    const std::vector<uint32_t> idx = TriangleIndices(mesh);
    const int pv = this->AddView(pos.data(), pos.size() * 4, 34962);
    const int nv = this->AddView(nrm.data(), nrm.size() * 4, 34962);
    const int iv = this->AddView(idx.data(), idx.size() * 4, 34963);
    this->Accessors.push_back({ { "bufferView", pv }, { "componentType", 5126 }, { "count", np },
      { "type", "VEC3" }, { "min", { lo[0], lo[1], lo[2] } }, { "max", { hi[0], hi[1], hi[2] } } });
    this->Accessors.push_back(
      { { "bufferView", nv }, { "componentType", 5126 }, { "count", np }, { "type", "VEC3" } });
    this->Accessors.push_back({ { "bufferView", iv }, { "componentType", 5125 },
      { "count", idx.size() }, { "type", "SCALAR" } });
    return static_cast<int>(this->Accessors.size()) - 3;
  }

  /// A leaf's triangles as a mesh, its material and a node; nothing if it has none.
  void AddPart(vtkPolyData* leaf)
  {
    const vtkSmartPointer<vtkPolyData> mesh = Triangles(leaf);
    if (mesh->GetNumberOfPolys() == 0)
    {
      return;
    }
    const int a = this->AddAccessors(mesh);
    const int index = static_cast<int>(this->Meshes.size());
    this->Materials.push_back(Material(leaf, index));
    this->Meshes.push_back({ { "primitives",
      { { { "attributes", { { "POSITION", a }, { "NORMAL", a + 1 } } }, { "indices", a + 2 },
        { "material", index }, { "mode", 4 } } } } });
    this->Nodes.push_back({ { "mesh", index }, { "name", "part-" + std::to_string(index) } });
    this->SceneNodes.push_back(index);
  }

  /// The .glb file: header, JSON chunk, BIN chunk.
  std::vector<char> Container(const char* generator)
  {
    nlohmann::json doc;
    doc["asset"] = { { "version", "2.0" }, { "generator", generator ? generator : "" } };
    doc["scene"] = 0;
    Pad(this->Bin, 0);
    doc["scenes"] = { { { "nodes", this->SceneNodes } } };
    doc["nodes"] = this->Nodes;
    doc["meshes"] = this->Meshes;
    doc["materials"] = this->Materials;
    doc["accessors"] = this->Accessors;
    doc["bufferViews"] = this->Views;
    doc["buffers"] = { { { "byteLength", this->Bin.size() } } };

    std::vector<char> json;
    const std::string text = doc.dump();
    Append(json, text.data(), text.size());
    Pad(json, ' ');
    std::vector<char> out;
    U32(out, 0x46546C67u); // "glTF"
    U32(out, 2);
    U32(out, static_cast<uint32_t>(12 + 8 + json.size() + 8 + this->Bin.size()));
    U32(out, static_cast<uint32_t>(json.size()));
    U32(out, 0x4E4F534Au); // JSON
    Append(out, json.data(), json.size());
    U32(out, static_cast<uint32_t>(this->Bin.size()));
    U32(out, 0x004E4942u); // BIN
    Append(out, this->Bin.data(), this->Bin.size());
    return out;
  }
};
}

//------------------------------------------------------------------------------
vtkMiniBayGLBWriter::vtkMiniBayGLBWriter()
{
  this->SetGenerator("MiniBay");
}

//------------------------------------------------------------------------------
vtkMiniBayGLBWriter::~vtkMiniBayGLBWriter()
{
  this->SetFileName(nullptr);
  this->SetGenerator(nullptr);
}

//------------------------------------------------------------------------------
int vtkMiniBayGLBWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
  return 1;
}

//------------------------------------------------------------------------------
void vtkMiniBayGLBWriter::WriteData()
{
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("FileName: no output file given.");
    this->SetErrorCode(1);
    return;
  }
  GLBDocument glb;
  for (auto& leaf : Leaves(this->GetInput()))
  {
    glb.AddPart(leaf);
  }
  if (glb.Meshes.empty())
  {
    vtkErrorMacro(<< this->FileName << ": no triangles to write.");
    this->SetErrorCode(1);
    return;
  }
  const std::vector<char> out = glb.Container(this->Generator);
  const std::string file = this->FileName;
  std::string error;
  if (!minibay::WriteBytesAtomically(file, out.data(), out.size(), error))
  {
    vtkErrorMacro(<< file << ": cannot write the model: " << error);
    this->SetErrorCode(1);
  }
}

//------------------------------------------------------------------------------
void vtkMiniBayGLBWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Generator: " << (this->Generator ? this->Generator : "(none)") << "\n";
}
