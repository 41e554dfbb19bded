// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayVDBReader.h"

#include "MiniBayCloudGrid.h"
#include "MiniBayVDBCheck.h"
#include "vtkMiniBayFrame.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtksys/SystemTools.hxx"

#include <openvdb/io/Stream.h>
#include <openvdb/tools/Dense.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMiniBayVDBReader);

struct vtkMiniBayVDBReader::Internals
{
  // Header cache: valid for (file, modification key, requested grid name).
  std::string File;
  long long FileKey = 0;
  std::string Requested;
  bool HeaderValid = false;
  std::string Grid;
  int Extent[6] = { 0, -1, 0, -1, 0, -1 };
  double Origin[3] = { 0, 0, 0 };
  double Spacing[3] = { 1, 1, 1 };
  double Direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 }; ///< row-major, VTK's direction matrix
  openvdb::MetaMap Meta;
  // The grid, read with the header (OpenVDB streams cannot skip voxel data safely).
  openvdb::FloatGrid::Ptr Data;
};

namespace
{
std::string Describe(const openvdb::GridPtrVec& grids)
{
  std::ostringstream s;
  for (size_t i = 0; i < grids.size(); ++i)
  {
    s << (i ? ", " : "") << "'" << grids[i]->getName() << "' (" << grids[i]->valueType() << ")";
  }
  return grids.empty() ? std::string("none") : s.str();
}

bool Reserved(const std::string& name)
{
  return name == openvdb::GridBase::META_GRID_NAME ||
    name == openvdb::GridBase::META_GRID_CLASS || name.compare(0, 5, "file_") == 0 ||
    name == openvdb::GridBase::META_SAVE_HALF_FLOAT ||
    name == openvdb::GridBase::META_IS_LOCAL_SPACE || name == openvdb::GridBase::META_VECTOR_TYPE;
}

void MetaToFieldData(const openvdb::MetaMap& meta, vtkFieldData* fd)
{
  for (auto it = meta.beginMeta(); it != meta.endMeta(); ++it)
  {
    const std::string& name = it->first;
    const openvdb::Metadata::Ptr& m = it->second;
    if (!m || Reserved(name))
    {
      continue;
    }
    if (name == vtkMiniBayFrame::FieldDataName())
    {
      if (auto v = openvdb::DynamicPtrCast<openvdb::Vec3DMetadata>(m))
      {
        const double o[3] = { v->value()[0], v->value()[1], v->value()[2] };
        vtkNew<vtkDoubleArray> a;
        a->SetName(name.c_str());
        a->SetNumberOfComponents(3);
        a->SetComponentName(0, "Longitude");
        a->SetComponentName(1, "Latitude");
        a->SetComponentName(2, "Altitude");
        a->InsertNextTuple(o);
        fd->AddArray(a);
      }
      continue;
    }
    const std::string type = m->typeName();
    if (type == "string")
    {
      vtkNew<vtkStringArray> a;
      a->SetName(name.c_str());
      a->InsertNextValue(m->str());
      fd->AddArray(a);
    }
    else if (type == "vec3d" || type == "vec3s" || type == "vec3i")
    {
      openvdb::Vec3d v(0.0);
      if (auto d = openvdb::DynamicPtrCast<openvdb::Vec3DMetadata>(m))
      {
        v = d->value();
      }
      else if (auto s = openvdb::DynamicPtrCast<openvdb::Vec3SMetadata>(m))
      {
        v = openvdb::Vec3d(s->value());
      }
      else if (auto i = openvdb::DynamicPtrCast<openvdb::Vec3IMetadata>(m))
      {
        v = openvdb::Vec3d(i->value()[0], i->value()[1], i->value()[2]);
      }
      vtkNew<vtkDoubleArray> a;
      a->SetName(name.c_str());
      a->SetNumberOfComponents(3);
      a->InsertNextTuple3(v[0], v[1], v[2]);
      fd->AddArray(a);
    }
    else if (type == "double" || type == "float" || type == "int32" || type == "int64" ||
      type == "bool")
    {
      vtkNew<vtkDoubleArray> a;
      a->SetName(name.c_str());
      double value = 0.0;
      if (auto d = openvdb::DynamicPtrCast<openvdb::DoubleMetadata>(m))
      {
        value = d->value();
      }
      else if (auto f = openvdb::DynamicPtrCast<openvdb::FloatMetadata>(m))
      {
        value = f->value();
      }
      else if (auto i = openvdb::DynamicPtrCast<openvdb::Int32Metadata>(m))
      {
        value = i->value();
      }
      else if (auto l = openvdb::DynamicPtrCast<openvdb::Int64Metadata>(m))
      {
        value = static_cast<double>(l->value());
      }
      else
      {
        value = m->asBool() ? 1.0 : 0.0;
      }
      a->InsertNextValue(value);
      fd->AddArray(a);
    }
  }
}
}

//------------------------------------------------------------------------------
vtkMiniBayVDBReader::vtkMiniBayVDBReader()
  : Internal(new Internals)
{
  this->SetNumberOfInputPorts(0);
  this->SetGridName("density");
  minibay::InitializeOpenVDB();
}

//------------------------------------------------------------------------------
vtkMiniBayVDBReader::~vtkMiniBayVDBReader()
{
  this->SetFileName(nullptr);
  this->SetGridName(nullptr);
}

//------------------------------------------------------------------------------
openvdb::FloatGrid::Ptr vtkMiniBayVDBReader::GetGrid() const
{
  return this->Internal->Data;
}

//------------------------------------------------------------------------------
bool vtkMiniBayVDBReader::CanReadFile(const char* fileName)
{
  std::ifstream in(fileName ? fileName : "", std::ios::binary);
  unsigned char magic[8] = { 0 };
  in.read(reinterpret_cast<char*>(magic), 8);
  // OpenVDB's magic number 0x56444220 ("VDB "), little endian, as an int64.
  return in.gcount() == 8 && magic[0] == 0x20 && magic[1] == 0x42 && magic[2] == 0x44 &&
    magic[3] == 0x56;
}

//------------------------------------------------------------------------------
int vtkMiniBayVDBReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  Internals& I = *this->Internal;
  const std::string file = this->FileName ? this->FileName : "";
  const std::string requested = this->GridName ? this->GridName : "";
  if (file.empty())
  {
    vtkErrorMacro("FileName: no .vdb file given.");
    return 0;
  }
  vtksys::SystemTools::Stat_t st;
  if (vtksys::SystemTools::Stat(file, &st) != 0 || !vtksys::SystemTools::FileExists(file, true))
  {
    vtkErrorMacro(<< file << ": file not found.");
    return 0;
  }
  const long long key = (static_cast<long long>(st.st_mtim.tv_sec) * 1000000000LL +
                          static_cast<long long>(st.st_mtim.tv_nsec)) ^
    (static_cast<long long>(st.st_size) << 40);
  if (!I.HeaderValid || I.File != file || I.FileKey != key || I.Requested != requested)
  {
    I.HeaderValid = false;
    I.Data = nullptr;
    if (!CanReadFile(file.c_str()))
    {
      vtkErrorMacro(<< file << ": not an OpenVDB file (bad magic number).");
      return 0;
    }
    try
    {
      // OpenVDB trusts the sizes a file declares: walk its structure first
      // (MiniBayVDBCheck.h), and refuse a tree larger than the budget.
      {
        std::ifstream whole(file, std::ios::binary);
        const std::vector<char> bytes(
          (std::istreambuf_iterator<char>(whole)), std::istreambuf_iterator<char>());
        minibay::VDBFileSummary summary;
        std::string error;
        if (!minibay::CheckVDBFile(bytes.data(), bytes.size(), summary, error))
        {
          vtkErrorMacro(<< file << ": corrupt OpenVDB file: " << error << ".");
          return 0;
        }
        const double treeMiB = summary.TreeBytes / (1024.0 * 1024.0);
        if (treeMiB > this->MemoryBudget)
        {
          vtkErrorMacro(<< file << ": its grids need " << treeMiB
                        << " MiB as sparse trees, over the MemoryBudget of " << this->MemoryBudget
                        << " MiB.");
          return 0;
        }
      }
      // A stream that throws at the first short read: OpenVDB's readers do not
      // check for the end of input, so a truncated file could otherwise loop.
      std::ifstream in(file, std::ios::binary);
      in.exceptions(std::ios::failbit | std::ios::badbit);
      openvdb::io::Stream stream(in, /*delayLoad=*/false);
      openvdb::GridPtrVecPtr grids = stream.getGrids();
      if (!grids)
      {
        vtkErrorMacro(<< file << ": cannot read the OpenVDB file (no grids).");
        return 0;
      }
      openvdb::GridBase::Ptr chosen;
      for (const auto& g : *grids)
      {
        if ((requested.empty() && g->isType<openvdb::FloatGrid>()) ||
          (!requested.empty() && g->getName() == requested))
        {
          chosen = g;
          break;
        }
      }
      if (!chosen)
      {
        if (requested.empty())
        {
          vtkErrorMacro(<< file << ": no float grid (grids: " << Describe(*grids) << ").");
        }
        else
        {
          vtkErrorMacro(<< file << ": no grid named '" << requested << "' (grids: "
                        << Describe(*grids) << ").");
        }
        return 0;
      }
      if (!chosen->isType<openvdb::FloatGrid>())
      {
        vtkErrorMacro(<< file << ": grid '" << chosen->getName() << "' holds "
                      << chosen->valueType() << " values, not float.");
        return 0;
      }
      const openvdb::math::Transform& xform = chosen->transform();
      if (!xform.isLinear())
      {
        vtkErrorMacro(<< file << ": grid '" << chosen->getName()
                      << "' has a non-linear transform (" << xform.mapType()
                      << "), which vtkImageData cannot hold.");
        return 0;
      }
      // Row vectors: world = index * M + t. Row r is index axis r in world
      // units: its length is the spacing, its direction a column of the
      // image's direction matrix. The axes must be orthogonal (no shear).
      const openvdb::Mat4d m = xform.baseMap()->getAffineMap()->getMat4();
      double axis[3][3];
      for (int r = 0; r < 3; ++r)
      {
        const double len = std::sqrt(m[r][0] * m[r][0] + m[r][1] * m[r][1] + m[r][2] * m[r][2]);
        if (!(len > 0.0) || !std::isfinite(len))
        {
          vtkErrorMacro(<< file << ": grid '" << chosen->getName() << "' has a zero voxel size.");
          return 0;
        }
        for (int c = 0; c < 3; ++c)
        {
          axis[r][c] = m[r][c] / len;
        }
        I.Spacing[r] = len;
        I.Origin[r] = m[3][r];
      }
      for (int a = 0; a < 3; ++a)
      {
        for (int b = a + 1; b < 3; ++b)
        {
          const double dot =
            axis[a][0] * axis[b][0] + axis[a][1] * axis[b][1] + axis[a][2] * axis[b][2];
          if (std::abs(dot) > 1e-9)
          {
            vtkErrorMacro(<< file << ": grid '" << chosen->getName()
                          << "' has a sheared transform (index axes not orthogonal), which "
                             "vtkImageData cannot hold.");
            return 0;
          }
        }
      }
      for (int r = 0; r < 3; ++r)
      {
        for (int c = 0; c < 3; ++c)
        {
          I.Direction[3 * c + r] = axis[r][c]; // column r of VTK's direction matrix
        }
      }
      I.Data = openvdb::gridPtrCast<openvdb::FloatGrid>(chosen);
      const openvdb::CoordBBox box = I.Data->evalActiveVoxelBoundingBox();
      for (int a = 0; a < 3; ++a)
      {
        I.Extent[2 * a] = box.empty() ? 0 : box.min()[a];
        I.Extent[2 * a + 1] = box.empty() ? -1 : box.max()[a];
      }
      I.Meta = openvdb::MetaMap(*chosen);
      I.Grid = chosen->getName();
    }
    catch (const std::ios_base::failure&)
    {
      I.Data = nullptr;
      vtkErrorMacro(<< file << ": cannot read the OpenVDB file: truncated or corrupt.");
      return 0;
    }
    catch (const std::bad_alloc&)
    {
      I.Data = nullptr;
      vtkErrorMacro(<< file << ": cannot read the OpenVDB file: out of memory.");
      return 0;
    }
    catch (const std::exception& e)
    {
      I.Data = nullptr;
      vtkErrorMacro(<< file << ": cannot read the OpenVDB file (corrupt?): " << e.what());
      return 0;
    }
    I.File = file;
    I.FileKey = key;
    I.Requested = requested;
    I.HeaderValid = true;
  }

  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), I.Extent, 6);
  outInfo->Set(vtkDataObject::SPACING(), I.Spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), I.Origin, 3);
  outInfo->Set(vtkDataObject::DIRECTION(), I.Direction, 9);
  outInfo->Set(CAN_PRODUCE_SUB_EXTENT(), 1);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkMiniBayVDBReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  Internals& I = *this->Internal;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  if (!I.HeaderValid)
  {
    vtkErrorMacro(<< I.File << ": no header read.");
    return 0;
  }
  int extent[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
  const long long nx = std::max(0, extent[1] - extent[0] + 1);
  const long long ny = std::max(0, extent[3] - extent[2] + 1);
  const long long nz = std::max(0, extent[5] - extent[4] + 1);
  const double mib = static_cast<double>(nx) * ny * nz * sizeof(float) / (1024.0 * 1024.0);
  if (mib > this->MemoryBudget)
  {
    vtkErrorMacro(<< I.File << ": grid '" << I.Grid << "' needs " << nx << " x " << ny << " x "
                  << nz << " voxels (" << mib << " MiB) as an image, over the MemoryBudget of "
                  << this->MemoryBudget << " MiB.");
    return 0;
  }
  try
  {
    if (!I.Data)
    {
      vtkErrorMacro(<< I.File << ": grid '" << I.Grid << "' was not read.");
      return 0;
    }
    vtkNew<vtkFloatArray> values;
    values->SetName(I.Grid.c_str());
    values->SetNumberOfValues(static_cast<vtkIdType>(nx * ny * nz));
    if (nx * ny * nz > 0)
    {
      const openvdb::CoordBBox bbox(openvdb::Coord(extent[0], extent[2], extent[4]),
        openvdb::Coord(extent[1], extent[3], extent[5]));
      openvdb::tools::Dense<float, openvdb::tools::LayoutXYZ> dense(bbox, values->GetPointer(0));
      openvdb::tools::copyToDense(*I.Data, dense);
    }
    output->SetExtent(extent);
    output->SetSpacing(I.Spacing);
    output->SetOrigin(I.Origin);
    output->SetDirectionMatrix(I.Direction);
    output->GetPointData()->SetScalars(values);
    output->GetFieldData()->Initialize();
    MetaToFieldData(I.Meta, output->GetFieldData());
  }
  catch (const std::bad_alloc&)
  {
    I.Data = nullptr;
    vtkErrorMacro(<< I.File << ": cannot read grid '" << I.Grid << "': out of memory.");
    return 0;
  }
  catch (const std::exception& e)
  {
    I.Data = nullptr;
    vtkErrorMacro(<< I.File << ": cannot read grid '" << I.Grid << "': " << e.what());
    return 0;
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkMiniBayVDBReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "GridName: " << (this->GridName ? this->GridName : "(none)") << "\n";
  os << indent << "MemoryBudget: " << this->MemoryBudget << " MiB\n";
}
