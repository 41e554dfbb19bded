// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayGLTFModelReader
 * @brief   reads a glTF 2.0 model (.gltf or .glb) with its materials, one block per primitive
 *
 * The file is loaded with VTK's own vtkGLTFImporter, so every feature VTK
 * supports is supported here. Each imported mesh primitive becomes one
 * vtkPolyData block of the output multiblock, in model units with the node
 * transforms applied (glTF's axes: +Y up, +Z forward). The material travels
 * with the block:
 *
 * - point data `Colors` (unsigned char RGB): the base color factor times any
 *   vertex colors, so a plain mapper with direct scalars shows the model's
 *   colors;
 * - field data `BaseColor` (RGBA, 0..1), `Metallic`, `Roughness`, and the
 *   block's vtkCompositeDataSet::NAME() meta-data (`primitive-<i>`).
 *
 * Before VTK sees the file it is checked, so that bad input gets a one-line
 * error naming the file: a missing file, a .glb whose header or chunk
 * lengths do not match the file (truncated), JSON that does not parse
 * (corrupt), an asset version other than 2.x, an external buffer that is
 * missing or shorter than declared, and any `extensionsRequired` entry that
 * VTK's glTF loader does not support (named, e.g. KHR_draco_mesh_compression).
 * VTK's loader does not validate what it indexes, so the document is checked
 * against the glTF 2.0 specification first (MiniBayGLTFCheck.h: JSON nesting
 * at most 64 deep, indices in range, required keys, buffer views inside their
 * buffers, accessors inside their views, nodes forming a tree; sparse and
 * zero-filled accessors are refused), and after loading every vertex index
 * and attribute is checked against the vertex count. Exceptions (out of
 * memory) are caught. Each is a vtkErrorMacro naming the file and the field,
 * and a failed request.
 *
 * Hostile input is refused before anything is allocated for it. Requirements
 * (reasons in MiniBayGLTFCheck.h and MiniBayImageCheck.h; docs/models.md):
 * - the model, its buffers and images are regular files (no FIFO, device,
 *   folder, NUL in the name), at most 1 GiB (model, buffer) and 256 MiB
 *   (image file);
 * - at most 4 million JSON values, 100,000 entries per collection, 100,000
 *   primitives (in all, and drawn), 64 morph targets per primitive, a node
 *   hierarchy 256 deep; scenes list roots, once each;
 * - the memory loading takes, estimated from the declared counts, within
 *   min(4 GiB, half of minibay::MemoryLimit());
 * - node transforms finite and bounded (translation 1e7, scale 1e6, unit
 *   rotation, affine matrix);
 * - textures are PNG or JPEG, at most 16384 pixels a side and 256 MiB
 *   decoded, and decode whole without a library error;
 * - loaded attributes are finite and positions, after the node transforms,
 *   within 1e7 model units.
 *
 * @sa vtkMiniBayModelPlacement, vtkGLTFImporter
 */
#ifndef vtkMiniBayGLTFModelReader_h
#define vtkMiniBayGLTFModelReader_h

#include "MiniBayModelsModule.h" // For export macro
#include "vtkMultiBlockDataSetAlgorithm.h"

#include <string> // For CheckFile

class vtkPolyData;

class MINIBAYMODELS_EXPORT vtkMiniBayGLTFModelReader : public vtkMultiBlockDataSetAlgorithm
{
public:
  static vtkMiniBayGLTFModelReader* New();
  vtkTypeMacro(vtkMiniBayGLTFModelReader, vtkMultiBlockDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The .gltf or .glb file. Default none.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /**
   * Check a glTF file without loading its geometry. Returns true if VTK can
   * load it; otherwise false with a one-line reason (naming the file) in
   * `message`.
   */
  static bool CheckFile(const std::string& fileName, std::string* message);

protected:
  vtkMiniBayGLTFModelReader();
  ~vtkMiniBayGLTFModelReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;

private:
  // RequestData's and CheckFile's work; they turn exceptions into errors.
  int ReadModel(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  static bool CheckFileContents(const std::string& fileName, std::string* message);
  // Every float attribute finite, positions within MaxModelCoordinate.
  bool CheckValues(const std::string& fileName, int mesh, vtkPolyData* geometry);

  vtkMiniBayGLTFModelReader(const vtkMiniBayGLTFModelReader&) = delete;
  void operator=(const vtkMiniBayGLTFModelReader&) = delete;
};

#endif
