// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayVDBReader.h"

#include "MiniBayCloudGrid.h"
#include "MiniBayInputFile.h"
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

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <istream>
#include <sstream>
#include <streambuf>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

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
  double TreeBytes = 0.0; ///< the file's trees in memory (MiniBayVDBCheck's estimate)
  // The grid, read with the header (OpenVDB streams cannot skip voxel data safely).
  openvdb::FloatGrid::Ptr Data;

  /// Read the file within the budget and its grid's header; false with what is wrong.
  bool ReadHeader(const std::string& file, const std::string& requested, std::uint64_t size,
    double budgetMiB, std::string& what);
  /// The grid's image geometry, extent and metadata; false with what is wrong.
  bool SetGrid(openvdb::FloatGrid::Ptr grid, std::string& what);
};

namespace
{
/// Index coordinates allowed in a grid's active box: |i| <= 2^30 (see the class docs).
constexpr int MaxIndex = 1 << 30;

/// A read-only stream buffer over bytes in memory (OpenVDB parses the bytes already checked).
class MemoryBuffer : public std::streambuf
{
public:
  MemoryBuffer(const char* data, std::size_t size)
  {
    char* p = const_cast<char*>(data); // only read
    this->setg(p, p, p + size);
  }

protected:
  pos_type seekoff(off_type off, std::ios_base::seekdir dir, std::ios_base::openmode) override
  {
    const off_type base = dir == std::ios_base::beg ? 0
      : dir == std::ios_base::cur                  ? this->gptr() - this->eback()
                                                   : this->egptr() - this->eback();
    return this->seekpos(pos_type(base + off), std::ios_base::in);
  }
  pos_type seekpos(pos_type pos, std::ios_base::openmode) override
  {
    if (pos < 0 || pos > this->egptr() - this->eback())
    {
      return pos_type(off_type(-1));
    }
    this->setg(this->eback(), this->eback() + pos, this->egptr());
    return pos;
  }
};

/// The largest .vdb file read (whole, into memory): MemoryBudget, and half this process's memory.
std::uint64_t FileLimit(double budgetMiB)
{
  const double budget = budgetMiB * static_cast<double>(minibay::MiB);
  const double half = 0.5 * static_cast<double>(minibay::MemoryLimit());
  const double limit = half > 0.0 ? std::min(budget, half) : budget;
  return static_cast<std::uint64_t>(limit);
}

std::string Describe(const openvdb::GridPtrVec& grids)
{
  std::ostringstream s;
  for (size_t i = 0; i < grids.size(); ++i)
  {
    s << (i ? ", " : "") << "'" << grids[i]->getName() << "' (" << grids[i]->valueType() << ")";
  }
  return grids.empty() ? std::string("none") : s.str();
}

/// The grid to read: the one named `requested`, else the first float grid;
/// nullptr with error set when there is none.
openvdb::GridBase::Ptr ChooseGrid(
  const openvdb::GridPtrVec& grids, const std::string& requested, std::string& error)
{
  for (const auto& g : grids)
  {
    if ((requested.empty() && g->isType<openvdb::FloatGrid>()) ||
      (!requested.empty() && g->getName() == requested))
    {
      return g;
    }
  }
  error = requested.empty() ? "no float grid (grids: " + Describe(grids) + ")."
                            : "no grid named '" + requested + "' (grids: " + Describe(grids) + ").";
  return nullptr;
}

/// An affine map's index axes as vtkImageData's spacing, origin and
/// direction matrix; what is wrong when it holds none (nullptr: fine).
/// Row vectors: world = index * M + t. Row r is index axis r in world
/// units: its length is the spacing, its direction a column of the image's
/// direction matrix. The axes must be orthogonal (no shear).
const char* ImageAxes(const openvdb::Mat4d& m, double spacing[3], double origin[3], double direction[9])
{
  double axis[3][3];
  for (int r = 0; r < 3; ++r)
  {
    const double len = std::sqrt(m[r][0] * m[r][0] + m[r][1] * m[r][1] + m[r][2] * m[r][2]);
    if (!(len > 0.0) || !std::isfinite(len))
    {
      return "has a zero voxel size.";
    }
    for (int c = 0; c < 3; ++c)
    {
      axis[r][c] = m[r][c] / len;
    }
    spacing[r] = len;
    origin[r] = m[3][r];
  }
  for (int a = 0; a < 3; ++a)
  {
    for (int b = a + 1; b < 3; ++b)
    {
      const double dot = axis[a][0] * axis[b][0] + axis[a][1] * axis[b][1] + axis[a][2] * axis[b][2];
      if (std::abs(dot) > 1e-9)
      {
        return "has a sheared transform (index axes not orthogonal), which vtkImageData cannot hold.";
      }
    }
  }
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      direction[3 * c + r] = axis[r][c]; // column r of VTK's direction matrix
    }
  }
  return nullptr;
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

/// A key of a file's modification time and size (the header cache's).
long long FileKey(const vtksys::SystemTools::Stat_t& st)
{
  // Unsigned: the shifted size of a file of gigabytes wraps, as a key may.
  return static_cast<long long>(
    (static_cast<unsigned long long>(st.st_mtim.tv_sec) * 1000000000ULL +
      static_cast<unsigned long long>(st.st_mtim.tv_nsec)) ^
    (static_cast<unsigned long long>(st.st_size) << 40));
}

/**
 * OpenVDB trusts the sizes a file declares: walk its structure first
 * (MiniBayVDBCheck.h), and refuse a tree larger than the budget. The file
 * is read once, whole, within a size known before reading. False with what
 * is wrong; the trees' memory in `treeBytes`.
 */
bool ReadCheckedFile(const std::string& file, std::uint64_t size, double budgetMiB,
  std::string& bytes, double& treeBytes, std::string& what)
{
  const std::uint64_t limit = FileLimit(budgetMiB);
  std::ostringstream os;
  if (size > limit)
  {
    os << minibay::FormatBytes(size) << " file, over the " << minibay::FormatBytes(limit)
       << " this reader may hold (the MemoryBudget of " << budgetMiB
       << " MiB, and half this process's memory).";
    what = os.str();
    return false;
  }
  std::string error;
  if (!minibay::ReadInputFile(file, limit, bytes, error))
  {
    what = error + ".";
    return false;
  }
  minibay::VDBFileSummary summary;
  if (!minibay::CheckVDBFile(bytes.data(), bytes.size(), summary, error))
  {
    what = "corrupt OpenVDB file: " + error + ".";
    return false;
  }
  const double treeMiB = summary.TreeBytes / (1024.0 * 1024.0);
  if (treeMiB > budgetMiB ||
    summary.TreeBytes + bytes.size() > static_cast<double>(minibay::MemoryLimit()))
  {
    os << "its grids need " << treeMiB << " MiB as sparse trees, over the MemoryBudget of "
       << budgetMiB << " MiB or this process's memory.";
    what = os.str();
    return false;
  }
  treeBytes = summary.TreeBytes;
  return true;
}

/// The float grid to read from the checked bytes (ChooseGrid); null with what is wrong.
openvdb::FloatGrid::Ptr ReadFloatGrid(
  const std::string& bytes, const std::string& requested, std::string& what)
{
  // A stream over the bytes checked that throws at the first short read:
  // OpenVDB's readers do not check for the end of input.
  MemoryBuffer buffer(bytes.data(), bytes.size());
  std::istream in(&buffer);
  in.exceptions(std::ios::failbit | std::ios::badbit);
  openvdb::io::Stream stream(in, /*delayLoad=*/false);
  openvdb::GridPtrVecPtr grids = stream.getGrids();
  if (!grids)
  {
    what = "cannot read the OpenVDB file (no grids).";
    return nullptr;
  }
  openvdb::GridBase::Ptr chosen = ChooseGrid(*grids, requested, what);
  if (!chosen)
  {
    return nullptr;
  }
  if (!chosen->isType<openvdb::FloatGrid>())
  {
    std::ostringstream os;
    os << "grid '" << chosen->getName() << "' holds " << chosen->valueType()
       << " values, not float.";
    what = os.str();
    return nullptr;
  }
  return openvdb::gridPtrCast<openvdb::FloatGrid>(chosen);
}
}

//------------------------------------------------------------------------------
bool vtkMiniBayVDBReader::Internals::SetGrid(openvdb::FloatGrid::Ptr grid, std::string& what)
{
  std::ostringstream os;
  const openvdb::math::Transform& xform = grid->transform();
  if (!xform.isLinear())
  {
    os << "grid '" << grid->getName() << "' has a non-linear transform (" << xform.mapType()
       << "), which vtkImageData cannot hold.";
    what = os.str();
    return false;
  }
  if (const char* why = ImageAxes(
        xform.baseMap()->getAffineMap()->getMat4(), this->Spacing, this->Origin, this->Direction))
  {
    what = "grid '" + grid->getName() + "' " + why;
    return false;
  }
  this->Data = grid;
  const openvdb::CoordBBox box = grid->evalActiveVoxelBoundingBox();
  for (int a = 0; a < 3; ++a)
  {
    if (!box.empty() && (box.min()[a] < -MaxIndex || box.max()[a] > MaxIndex))
    {
      os << "grid '" << grid->getName() << "' has active voxels at index " << box.min() << " to "
         << box.max() << ", outside +-2^30 (image extents "
         << "and voxel counts must fit 32-bit integers).";
      what = os.str();
      this->Data = nullptr;
      return false;
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    this->Extent[2 * a] = box.empty() ? 0 : box.min()[a];
    this->Extent[2 * a + 1] = box.empty() ? -1 : box.max()[a];
  }
  this->Meta = openvdb::MetaMap(*grid);
  this->Grid = grid->getName();
  return true;
}

//------------------------------------------------------------------------------
bool vtkMiniBayVDBReader::Internals::ReadHeader(const std::string& file,
  const std::string& requested, std::uint64_t size, double budgetMiB, std::string& what)
{
  try
  {
    std::string bytes;
    if (!ReadCheckedFile(file, size, budgetMiB, bytes, this->TreeBytes, what))
    {
      return false;
    }
    openvdb::FloatGrid::Ptr grid = ReadFloatGrid(bytes, requested, what);
    return grid && this->SetGrid(grid, what);
  }
  catch (const std::ios_base::failure&)
  {
    what = "cannot read the OpenVDB file: truncated or corrupt.";
  }
  catch (const std::bad_alloc&)
  {
    what = "cannot read the OpenVDB file: out of memory.";
  }
  catch (const std::exception&)
  {
    what = "cannot read the OpenVDB file: OpenVDB found it corrupt.";
  }
  this->Data = nullptr;
  return false;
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
  // Regular files only (a FIFO would block, a device never end), checked
  // before opening; O_NONBLOCK should the name change in between.
  std::string error;
  if (!fileName || !minibay::CheckInputFile(fileName, UINT64_MAX, error))
  {
    return false;
  }
  const int fd = open(fileName, O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0)
  {
    return false;
  }
  struct stat st;
  unsigned char magic[8] = { 0 };
  const bool read8 = fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && read(fd, magic, 8) == 8;
  close(fd);
  // OpenVDB's magic number 0x56444220 ("VDB "), little endian, as an int64.
  return read8 && magic[0] == 0x20 && magic[1] == 0x42 && magic[2] == 0x44 && magic[3] == 0x56;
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
  std::string error;
  std::uint64_t size = 0;
  vtksys::SystemTools::Stat_t st;
  if (!minibay::CheckInputFile(file, UINT64_MAX, error, &size) ||
    vtksys::SystemTools::Stat(file, &st) != 0)
  {
    vtkErrorMacro(<< file << ": " << (error.empty() ? "cannot read" : error) << ".");
    return 0;
  }
  const long long key = FileKey(st);
  if (!I.HeaderValid || I.File != file || I.FileKey != key || I.Requested != requested)
  {
    I.HeaderValid = false;
    I.Data = nullptr;
    if (!CanReadFile(file.c_str()))
    {
      vtkErrorMacro(<< file << ": not an OpenVDB file (bad magic number).");
      return 0;
    }
    if (!I.ReadHeader(file, requested, size, this->MemoryBudget, error))
    {
      vtkErrorMacro(<< file << ": " << error);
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
  const long long nx = std::max(0LL, static_cast<long long>(extent[1]) - extent[0] + 1);
  const long long ny = std::max(0LL, static_cast<long long>(extent[3]) - extent[2] + 1);
  const long long nz = std::max(0LL, static_cast<long long>(extent[5]) - extent[4] + 1);
  const double bytes = static_cast<double>(nx) * ny * nz * sizeof(float);
  const double mib = bytes / static_cast<double>(minibay::MiB);
  const double memory = static_cast<double>(minibay::MemoryLimit());
  if (mib > this->MemoryBudget || (memory > 0.0 && bytes + I.TreeBytes > memory))
  {
    vtkErrorMacro(<< I.File << ": grid '" << I.Grid << "' needs " << nx << " x " << ny << " x "
                  << nz << " voxels (" << mib << " MiB) as an image, over the MemoryBudget of "
                  << this->MemoryBudget << " MiB or, beside its tree, this process's memory ("
                  << minibay::FormatBytes(static_cast<std::uint64_t>(memory)) << ").");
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
    if (!values->SetNumberOfValues(static_cast<vtkIdType>(nx * ny * nz)) ||
      (nx * ny * nz > 0 && !values->GetPointer(0)))
    {
      throw std::bad_alloc();
    }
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
  catch (const std::exception&)
  {
    I.Data = nullptr;
    vtkErrorMacro(<< I.File << ": cannot read grid '" << I.Grid << "': OpenVDB failed to copy it.");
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
