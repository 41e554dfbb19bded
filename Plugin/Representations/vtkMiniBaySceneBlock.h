// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBaySceneBlock
 * @brief   one object of a MiniBay scene multiblock, by its block name
 *
 * Passes on the block of its input vtkMultiBlockDataSet whose name
 * (vtkCompositeDataSet::NAME()) is BlockName, as that block's own type (the
 * polydata of a surface or labels object, the image data of a cloud field),
 * shallow-copied. vtkMiniBaySceneReader names each block of its multiblock
 * by the object's id, so vtkMiniBaySceneRepresentation feeds each of its
 * sub-representations through one of these. A missing block gives an empty
 * output of the type asked for by OutputType (default polydata), so the
 * representation downstream draws nothing instead of failing. An input that
 * is not a multiblock (a reader of one object) is passed on as it is. An
 * image block's extent, origin and spacing are the output's WHOLE_EXTENT,
 * ORIGIN and SPACING: a multiblock has none to pass on, so they are taken
 * from the input's data when it is already there (the reader has run
 * before its output is shown) and set again when the filter executes.
 *
 * Time: a requested time outside the input's TIME_RANGE is asked upstream as
 * the nearest end of the range, so a view whose time is before the scene's
 * start (pvpython's 0 s, say) draws the scene at its start, as
 * `minibay render` does without --time.
 *
 * @sa vtkMiniBaySceneRepresentation, vtkMiniBaySceneReader
 */
#ifndef vtkMiniBaySceneBlock_h
#define vtkMiniBaySceneBlock_h

#include "MiniBayRepresentationsModule.h" // For export macro
#include "vtkDataObjectAlgorithm.h"

#include <string> // For the block name

class vtkImageData;

class MINIBAYREPRESENTATIONS_EXPORT vtkMiniBaySceneBlock : public vtkDataObjectAlgorithm
{
public:
  static vtkMiniBaySceneBlock* New();
  vtkTypeMacro(vtkMiniBaySceneBlock, vtkDataObjectAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The name of the block to pass on (a scene object's id). Default empty.
  vtkSetStdStringFromCharMacro(BlockName);
  vtkGetCharFromStdStringMacro(BlockName);
  ///@}

  ///@{
  /// The output's data type (VTK_POLY_DATA or VTK_IMAGE_DATA). Default VTK_POLY_DATA.
  vtkSetMacro(OutputType, int);
  vtkGetMacro(OutputType, int);
  ///@}

protected:
  vtkMiniBaySceneBlock();
  ~vtkMiniBaySceneBlock() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkMiniBaySceneBlock(const vtkMiniBaySceneBlock&) = delete;
  /// The output's DATA_TIME_STEP is the time requested of it; an image's extent is its whole extent.
  void DescribeOutput(vtkDataObject* output, vtkInformationVector* outputVector);
  /// The named block of a multiblock (or the input itself when it is not one), if of the output's type.
  vtkDataObject* FindBlock(vtkDataObject* input) const;
  /// An image's extent, origin and spacing as the pipeline information of a whole image.
  static void SetImageInformation(vtkImageData* image, vtkInformation* info);
  void operator=(const vtkMiniBaySceneBlock&) = delete;

  std::string BlockName;
  int OutputType;
};

#endif
