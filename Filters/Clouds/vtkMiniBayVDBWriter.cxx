// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayVDBWriter.h"

#include "MiniBayAtomicFile.h"
#include "MiniBayCloudGrid.h"

#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkExtentTranslator.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkFloatArray.h"
#include "vtkMatrix3x3.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtksys/SystemTools.hxx"

#include <openvdb/io/Archive.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#ifndef MINIBAY_CLOUDS_VERSION
#define MINIBAY_CLOUDS_VERSION "unknown"
#endif

vtkStandardNewMacro(vtkMiniBayVDBWriter);

namespace
{
/// Metadata names OpenVDB manages itself: never copied from field data.
bool Reserved(const std::string& name)
{
  return name == openvdb::GridBase::META_GRID_CLASS ||
    name == openvdb::GridBase::META_GRID_CREATOR || name == openvdb::GridBase::META_GRID_NAME ||
    name == openvdb::GridBase::META_SAVE_HALF_FLOAT ||
    name == openvdb::GridBase::META_IS_LOCAL_SPACE ||
    name == openvdb::GridBase::META_VECTOR_TYPE || name.compare(0, 5, "file_") == 0 ||
    name == "value_type";
}
}

//------------------------------------------------------------------------------
vtkMiniBayVDBWriter::vtkMiniBayVDBWriter()
{
  this->SetArrayName("density");
  this->SetGridName("density");
  minibay::InitializeOpenVDB();
}

//------------------------------------------------------------------------------
vtkMiniBayVDBWriter::~vtkMiniBayVDBWriter()
{
  this->SetFileName(nullptr);
  this->SetArrayName(nullptr);
  this->SetGridName(nullptr);
}

//------------------------------------------------------------------------------
const char* vtkMiniBayVDBWriter::GetCreator()
{
  return "MiniBay " MINIBAY_CLOUDS_VERSION;
}

//------------------------------------------------------------------------------
vtkImageData* vtkMiniBayVDBWriter::GetInput()
{
  return vtkImageData::SafeDownCast(this->Superclass::GetInput());
}

//------------------------------------------------------------------------------
int vtkMiniBayVDBWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkMiniBayVDBWriter::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const int ok = this->Superclass::RequestData(request, inputVector, outputVector);
  return ok && this->GetErrorCode() == vtkErrorCode::NoError ? 1 : 0;
}

namespace
{
/**
 * openvdb::io::File's layout (a seekable archive) written to a stream the
 * caller checks: io::File::write neither reports a failed write nor a
 * failed close, so a full disk would leave a truncated file.
 */
class CheckedArchive : public openvdb::io::Archive
{
public:
  void WriteTo(
    std::ostream& os, const openvdb::GridCPtrVec& grids, const openvdb::MetaMap& meta) const
  {
    this->Archive::write(os, grids, /*seekable=*/true, meta);
  }
};

/// Writes the grids to path; false with why (errno's words) when any byte did not reach the file.
bool WriteGrids(const std::string& path, const openvdb::GridCPtrVec& grids,
  const openvdb::MetaMap& meta, std::string& why)
{
  errno = 0;
  std::ofstream os(path, std::ios::binary | std::ios::trunc);
  try
  {
    if (os)
    {
      CheckedArchive().WriteTo(os, grids, meta);
      os.flush();
    }
  }
  catch (const std::exception&)
  {
    why = "OpenVDB could not write the grid";
    return false;
  }
  const int flushError = errno;
  os.close();
  if (!os)
  {
    const int e = flushError ? flushError : errno;
    why = e ? std::string(std::strerror(e)) : std::string("the write failed");
    return false;
  }
  return true;
}

constexpr int PieceTag = 94710;

/**
 * Sends this process's piece (its extent and density array) to process 0;
 * there, returns the whole grid assembled from every piece (with process 0's
 * transform and field data), or nullptr when no process had a piece.
 */
vtkSmartPointer<vtkImageData> GatherOnFirst(
  vtkMultiProcessController* ctrl, vtkImageData* image, vtkDataArray* array)
{
  vtkNew<vtkImageData> mine;
  if (image && array && array->GetNumberOfComponents() == 1 && image->GetNumberOfPoints() > 0)
  {
    mine->SetExtent(image->GetExtent());
    mine->GetPointData()->AddArray(array);
  }
  else
  {
    mine->SetExtent(0, -1, 0, -1, 0, -1);
  }
  if (ctrl->GetLocalProcessId() != 0)
  {
    ctrl->Send(mine.Get(), 0, PieceTag);
    return nullptr;
  }
  std::vector<vtkSmartPointer<vtkImageData>> pieces{ mine.Get() };
  for (int p = 1; p < ctrl->GetNumberOfProcesses(); ++p)
  {
    auto piece = vtkSmartPointer<vtkImageData>::New();
    ctrl->Receive(piece, p, PieceTag);
    pieces.push_back(piece);
  }
  int whole[6] = { VTK_INT_MAX, VTK_INT_MIN, VTK_INT_MAX, VTK_INT_MIN, VTK_INT_MAX, VTK_INT_MIN };
  for (const auto& piece : pieces)
  {
    const int* e = piece->GetExtent();
    if (e[0] > e[1] || e[2] > e[3] || e[4] > e[5])
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      whole[2 * k] = std::min(whole[2 * k], e[2 * k]);
      whole[2 * k + 1] = std::max(whole[2 * k + 1], e[2 * k + 1]);
    }
  }
  if (whole[0] > whole[1] || !image)
  {
    return nullptr;
  }
  auto all = vtkSmartPointer<vtkImageData>::New();
  all->SetExtent(whole);
  all->SetOrigin(image->GetOrigin());
  all->SetSpacing(image->GetSpacing());
  all->SetDirectionMatrix(image->GetDirectionMatrix());
  all->GetFieldData()->ShallowCopy(image->GetFieldData());
  vtkNew<vtkFloatArray> values;
  values->SetName(array ? array->GetName() : "density");
  values->SetNumberOfTuples(all->GetNumberOfPoints());
  values->FillValue(0.0f);
  const vtkIdType nx = whole[1] - whole[0] + 1, ny = whole[3] - whole[2] + 1;
  for (const auto& piece : pieces)
  {
    const int* e = piece->GetExtent();
    vtkDataArray* a = piece->GetPointData()->GetNumberOfArrays() > 0
      ? piece->GetPointData()->GetArray(0)
      : nullptr;
    if (!a || e[0] > e[1] || e[2] > e[3] || e[4] > e[5])
    {
      continue;
    }
    vtkIdType src = 0;
    for (int k = e[4]; k <= e[5]; ++k)
    {
      for (int j = e[2]; j <= e[3]; ++j)
      {
        vtkIdType dst = ((k - whole[4]) * ny + (j - whole[2])) * nx + (e[0] - whole[0]);
        for (int i = e[0]; i <= e[1]; ++i)
        {
          values->SetValue(dst++, static_cast<float>(a->GetComponent(src++, 0)));
        }
      }
    }
  }
  all->GetPointData()->AddArray(values);
  return all;
}

/// The density grid of an image's array (values as float, x fastest: VTK's order).
openvdb::FloatGrid::Ptr DensityGrid(
  vtkImageData* image, vtkDataArray* array, const std::string& gridName)
{
  std::vector<float> converted;
  const float* data = nullptr;
  const vtkIdType n = array->GetNumberOfTuples();
  if (array->GetDataType() == VTK_FLOAT)
  {
    data = static_cast<const float*>(array->GetVoidPointer(0));
  }
  else
  {
    converted.resize(static_cast<size_t>(n));
    for (vtkIdType i = 0; i < n; ++i)
    {
      converted[static_cast<size_t>(i)] = static_cast<float>(array->GetComponent(i, 0));
    }
    data = converted.data();
  }
  int extent[6];
  image->GetExtent(extent);
  double direction[9];
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      direction[3 * r + c] = image->GetDirectionMatrix()->GetElement(r, c);
    }
  }
  return minibay::MakeDensityGrid(
    n > 0 ? data : nullptr, extent, image->GetOrigin(), image->GetSpacing(), direction, gridName);
}

/// One-tuple field-data arrays (strings, numbers, 3-vectors) as the grid's metadata.
void FieldDataToMeta(vtkFieldData* fd, openvdb::GridBase& grid)
{
  for (int i = 0; fd && i < fd->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* a = fd->GetAbstractArray(i);
    if (!a || !a->GetName() || Reserved(a->GetName()) || a->GetNumberOfTuples() != 1)
    {
      continue;
    }
    const std::string name = a->GetName();
    if (auto* s = vtkStringArray::SafeDownCast(a))
    {
      grid.insertMeta(name, openvdb::StringMetadata(s->GetValue(0)));
    }
    else if (auto* d = vtkDataArray::SafeDownCast(a))
    {
      if (d->GetNumberOfComponents() == 1)
      {
        grid.insertMeta(name, openvdb::DoubleMetadata(d->GetComponent(0, 0)));
      }
      else if (d->GetNumberOfComponents() == 3)
      {
        const double* v = d->GetTuple3(0);
        grid.insertMeta(name, openvdb::Vec3DMetadata(openvdb::Vec3d(v[0], v[1], v[2])));
      }
    }
  }
}
}

//------------------------------------------------------------------------------
vtkTypeBool vtkMiniBayVDBWriter::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  using SDDP = vtkStreamingDemandDrivenPipeline;
  vtkMultiProcessController* ctrl = vtkMultiProcessController::GetGlobalController();
  if (request->Has(SDDP::REQUEST_UPDATE_EXTENT()) && this->GatherPieces && ctrl &&
    ctrl->GetNumberOfProcesses() > 1 && inputVector[0]->GetNumberOfInformationObjects() > 0)
  {
    // Each process writes its piece of the whole extent; process 0 gathers.
    vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
    inInfo->Set(SDDP::UPDATE_PIECE_NUMBER(), ctrl->GetLocalProcessId());
    inInfo->Set(SDDP::UPDATE_NUMBER_OF_PIECES(), ctrl->GetNumberOfProcesses());
    inInfo->Set(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
    if (inInfo->Has(SDDP::WHOLE_EXTENT()))
    {
      // The executive split the request before this call: split it here, as
      // it splits for sources that can produce sub-extents.
      int whole[6], piece[6];
      inInfo->Get(SDDP::WHOLE_EXTENT(), whole);
      vtkNew<vtkExtentTranslator> translator;
      translator->PieceToExtentThreadSafe(ctrl->GetLocalProcessId(), ctrl->GetNumberOfProcesses(),
        0, whole, piece, vtkExtentTranslator::BLOCK_MODE, 0);
      inInfo->Set(SDDP::UPDATE_EXTENT(), piece, 6);
    }
    return 1;
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

//------------------------------------------------------------------------------
void vtkMiniBayVDBWriter::WriteData()
{
  const std::string fileName = this->FileName ? this->FileName : "";
  if (fileName.empty())
  {
    vtkErrorMacro("FileName: no output file given.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return;
  }
  vtkImageData* image = this->GetInput();
  const std::string arrayName = this->ArrayName ? this->ArrayName : "";
  vtkDataArray* array = image ? image->GetPointData()->GetArray(arrayName.c_str()) : nullptr;
  vtkSmartPointer<vtkImageData> gathered;
  vtkMultiProcessController* ctrl = vtkMultiProcessController::GetGlobalController();
  if (this->GatherPieces && ctrl && ctrl->GetNumberOfProcesses() > 1)
  {
    gathered = GatherOnFirst(ctrl, image, array);
    if (ctrl->GetLocalProcessId() != 0)
    {
      return; // process 0 writes the file
    }
    image = gathered;
    array = image ? image->GetPointData()->GetArray(arrayName.c_str()) : nullptr;
  }
  if (!array)
  {
    vtkErrorMacro(<< fileName << ": the input has no point array '" << arrayName << "'.");
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return;
  }
  if (array->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro(<< fileName << ": point array '" << arrayName << "' has "
                  << array->GetNumberOfComponents() << " components; a density has 1.");
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return;
  }
  const std::string gridName = this->GridName && *this->GridName ? this->GridName : "density";
  openvdb::FloatGrid::Ptr grid;
  try
  {
    grid = DensityGrid(image, array, gridName);
    FieldDataToMeta(image->GetFieldData(), *grid);
    grid->setCreator(GetCreator());
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro(<< fileName << ": cannot write: out of memory building the grid.");
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return;
  }
  catch (const std::exception&)
  {
    vtkErrorMacro(<< fileName << ": cannot write: OpenVDB could not build the grid.");
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return;
  }
  std::string error;
  const bool written = minibay::WriteFileAtomically(
    fileName,
    [&](const std::string& temp, std::string& why)
    {
      openvdb::MetaMap fileMeta;
      fileMeta.insertMeta("creator", openvdb::StringMetadata(GetCreator()));
      return WriteGrids(temp, openvdb::GridCPtrVec{ grid }, fileMeta, why);
    },
    error);
  if (!written)
  {
    vtkErrorMacro(<< fileName << ": cannot write: " << error);
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
  }
}

//------------------------------------------------------------------------------
void vtkMiniBayVDBWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "ArrayName: " << (this->ArrayName ? this->ArrayName : "(none)") << "\n";
  os << indent << "GridName: " << (this->GridName ? this->GridName : "(none)") << "\n";
  os << indent << "GatherPieces: " << this->GatherPieces << "\n";
}
