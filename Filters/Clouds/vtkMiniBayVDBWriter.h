// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayVDBWriter
 * @brief   writes a density volume (vtkImageData) as an OpenVDB fog-volume grid
 *
 * The point array ArrayName (default `density`, one component, any numeric
 * type, stored as float) becomes a sparse `openvdb::FloatGrid` named
 * GridName (default `density`), class fog volume, background 0, zero voxels
 * inactive and constant tiles pruned, with a linear transform in scene
 * meters: world = image origin + direction * (index * spacing), index being
 * VTK's structured (global) point index. This is what Blender, Houdini and
 * OpenVDB's tools expect of a cloud.
 *
 * Metadata: `creator` is "MiniBay <version>" (never "Houdini...", which
 * would make Blender treat the file as Y-up); every one-tuple field-data
 * array of the input becomes grid metadata of the same name (one component:
 * double, three: vec3d; string arrays: string), which carries the scene
 * frame origin (`MiniBayFrameOrigin`) and vtkMiniBayCloudSource's cloud
 * parameters. vtkMiniBayVDBReader maps them back.
 *
 * The file is written through minibay::WriteFileAtomically: to a temporary
 * name beside FileName, through a stream whose every write, flush and close
 * is checked (OpenVDB's io::File reports none of them, so a full disk would
 * pass), flushed to disk and renamed over FileName when complete. A failure
 * (a full disk, a file size limit, a FIFO or device as FileName) leaves
 * neither a partial file nor a damaged old one, sets the error code and
 * fails the request with a one-line error naming the file.
 *
 * In parallel (GatherPieces on, and a global vtkMultiProcessController with
 * more than one process, as in pvbatch or pvserver), each process asks
 * upstream for its own piece (piece = process id, so a source that can
 * produce sub-extents, like vtkMiniBayCloudSource, bakes only that part),
 * every process's piece is sent to process 0, which writes the one file of the whole grid (the
 * pieces' values at their global indices, the first process's transform and
 * field data); the other processes write nothing. The file equals the one
 * written from the whole grid in one process.
 *
 * @sa vtkMiniBayVDBReader vtkMiniBayCloudSource
 */
#ifndef vtkMiniBayVDBWriter_h
#define vtkMiniBayVDBWriter_h

#include "MiniBayCloudsModule.h" // For export macro
#include "vtkWriter.h"

class vtkImageData;

class MINIBAYCLOUDS_EXPORT vtkMiniBayVDBWriter : public vtkWriter
{
public:
  static vtkMiniBayVDBWriter* New();
  vtkTypeMacro(vtkMiniBayVDBWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Output file (.vdb). No default.
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}

  ///@{
  /// Point array to write. Default `density`.
  vtkSetStringMacro(ArrayName);
  vtkGetStringMacro(ArrayName);
  ///@}

  ///@{
  /// Name of the grid in the file. Default `density`.
  vtkSetStringMacro(GridName);
  vtkGetStringMacro(GridName);
  ///@}

  ///@{
  /// Gather the pieces of a parallel run on process 0 (see above). Default
  /// off: each process writes its own input. ParaView's writer turns it on.
  vtkSetMacro(GatherPieces, bool);
  vtkGetMacro(GatherPieces, bool);
  vtkBooleanMacro(GatherPieces, bool);
  ///@}

  vtkImageData* GetInput();

  /// The `creator` metadata value written: "MiniBay <version>".
  static const char* GetCreator();

protected:
  vtkMiniBayVDBWriter();
  ~vtkMiniBayVDBWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  vtkTypeBool ProcessRequest(
    vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;
  void WriteData() override;

  char* FileName = nullptr;
  char* ArrayName = nullptr;
  char* GridName = nullptr;
  bool GatherPieces = false;

private:
  vtkMiniBayVDBWriter(const vtkMiniBayVDBWriter&) = delete;
  void operator=(const vtkMiniBayVDBWriter&) = delete;
};

#endif
