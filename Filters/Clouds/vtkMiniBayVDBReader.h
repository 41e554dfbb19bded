// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayVDBReader
 * @brief   reads a float grid of an OpenVDB file into vtkImageData
 *
 * Loads the float grid named GridName (default `density`; empty: the file's
 * first float grid) of any `.vdb` (ours, Blender's, Houdini's) into
 * vtkImageData over the grid's active bounding box: the image extent is the
 * grid's index box, spacing and origin come from its linear transform
 * (scale, rotation and translation: the image's spacing, direction matrix
 * and origin; sheared or non-linear transforms are refused), and
 * the values go into the point array named like the grid. Grid metadata
 * become one-tuple field-data arrays (numbers: double, vectors: three
 * components, strings: string arrays), so a vtkMiniBayVDBWriter file gives
 * back its scene frame (`MiniBayFrameOrigin`) and cloud parameters.
 *
 * The file is read once in RequestInformation, whole into memory, then
 * parsed from there through a stream that fails at the first short read (so
 * a truncated file is an error, not a hang), and cached by file name,
 * modification time and grid name. The sparse grid itself is kept
 * (GetGrid(), C++). The reader supports CAN_PRODUCE_SUB_EXTENT.
 *
 * Requirements, checked before the memory is allocated (each failure is a
 * one-line error naming the file):
 * - FileName is a regular file (minibay::CheckInputFile: a FIFO, a device,
 *   a socket or a folder is refused before it is opened, so nothing blocks
 *   or reads forever), of at most MemoryBudget and half this process's
 *   memory (minibay::MemoryLimit()): the file is held whole while OpenVDB
 *   builds trees at least as large as its voxel data;
 * - the trees (estimated by MiniBayVDBCheck) fit MemoryBudget, and with the
 *   file's bytes this process's memory;
 * - the grid's active voxels lie within index +-2^30 on every axis, so the
 *   image extent, its voxel counts and VTK's extent arithmetic fit 32-bit
 *   integers with a margin (OpenVDB allows +-2^31);
 * - the dense image fits MemoryBudget and, beside the tree, this process's
 *   memory. An allocation that fails anyway fails the request.
 *
 * Before OpenVDB reads the file, its whole structure is walked
 * (MiniBayVDBCheck.h): every declared size (strings, metadata, grid and node
 * counts, compressed chunks) is checked against the file's own size and what
 * it must be, bools must be 0 or 1, grid types must be float, double, int or
 * vec3 trees, and the sparse trees' estimated memory must fit MemoryBudget.
 * Only file format versions 222-224 (OpenVDB 3 and later) are read.
 *
 * A missing, truncated or corrupt file, a file without float grids or
 * without the requested grid fails the request with a one-line error naming
 * the file (and the byte offset and field at fault).
 *
 * @sa vtkMiniBayVDBWriter vtkMiniBayCloudSource
 */
#ifndef vtkMiniBayVDBReader_h
#define vtkMiniBayVDBReader_h

#include "MiniBayCloudParameters.h" // For the parameters' defaults and ranges
#include "MiniBayCloudsModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <memory> // For std::unique_ptr

#ifndef __VTK_WRAP__
#include <openvdb/openvdb.h> // For GetGrid (C++ only)
#endif

class MINIBAYCLOUDS_EXPORT vtkMiniBayVDBReader : public vtkImageAlgorithm
{
public:
  static vtkMiniBayVDBReader* New();
  vtkTypeMacro(vtkMiniBayVDBReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The .vdb file. No default.
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}

  ///@{
  /// Float grid to read; empty for the first float grid. Default `density`.
  vtkSetStringMacro(GridName);
  vtkGetStringMacro(GridName);
  ///@}

  ///@{
  /// Largest dense image allowed, in MiB (checked before allocating), 0.001-1e7. Default 4096.
  vtkSetClampMacro(MemoryBudget, double, minibay::VDBReaderParameters::MemoryBudget.Min,
    minibay::VDBReaderParameters::MemoryBudget.Max);
  vtkGetMacro(MemoryBudget, double);
  ///@}

  /// Whether a file looks like OpenVDB (its magic number).
  static bool CanReadFile(const char* fileName);

#ifndef __VTK_WRAP__
  /// The sparse grid of the last read (shared, not copied), or null.
  openvdb::FloatGrid::Ptr GetGrid() const;
#endif

protected:
  vtkMiniBayVDBReader();
  ~vtkMiniBayVDBReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  char* GridName = nullptr;
  double MemoryBudget = minibay::VDBReaderParameters::MemoryBudget.Default;

private:
  vtkMiniBayVDBReader(const vtkMiniBayVDBReader&) = delete;
  void operator=(const vtkMiniBayVDBReader&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
