// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayGLBWriter
 * @brief   writes polydata (or a multiblock of polydata) as a binary glTF 2.0 (.glb) model
 *
 * Each polydata leaf becomes one mesh with one triangle primitive and its
 * own material: the base color comes from the leaf's field data `BaseColor`
 * (RGBA in [0, 1], default light gray), `Metallic` (default 0) and
 * `Roughness` (default 0.6), the arrays vtkMiniBayGLTFModelReader produces.
 * Positions, normals (computed if absent) and 32-bit indices go in the BIN
 * chunk. Coordinates are written as given: build models in glTF's axes
 * (+Y up, +Z forward, meters). The file is written to a temporary name and
 * renamed, so a failed write never leaves a half-written model.
 *
 * @sa vtkMiniBayGLTFModelReader
 */
#ifndef vtkMiniBayGLBWriter_h
#define vtkMiniBayGLBWriter_h

#include "MiniBayModelsModule.h" // For export macro
#include "vtkWriter.h"

class MINIBAYMODELS_EXPORT vtkMiniBayGLBWriter : public vtkWriter
{
public:
  static vtkMiniBayGLBWriter* New();
  vtkTypeMacro(vtkMiniBayGLBWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Output file (.glb). Default none.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * The asset.generator string. Default "MiniBay".
   */
  vtkSetStringMacro(Generator);
  vtkGetStringMacro(Generator);
  ///@}

protected:
  vtkMiniBayGLBWriter();
  ~vtkMiniBayGLBWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  char* FileName = nullptr;
  char* Generator = nullptr;

private:
  vtkMiniBayGLBWriter(const vtkMiniBayGLBWriter&) = delete;
  void operator=(const vtkMiniBayGLBWriter&) = delete;
};

#endif
