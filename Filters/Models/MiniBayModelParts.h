// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayModelParts.h
 * @brief a model's polygonal parts turned into scene axes and meters
 *
 * One place for the step every instanced model needs (the train cars of
 * vtkMiniBayTrainCars, the glyph cars of the scene's trains and transit):
 * each vtkPolyData part of a model (a multiblock from
 * vtkMiniBayGLTFModelReader, or one polydata) transformed by
 * vtkMiniBayModelPlacement::SceneAxesTransform. Each part keeps its point
 * and cell data and its field data (BaseColor among them); what a caller
 * keeps of them is its own choice.
 */
#ifndef MiniBayModelParts_h
#define MiniBayModelParts_h

#include "MiniBayModelsModule.h" // For export macro

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <vector>

class vtkDataObject;

namespace minibay
{
/**
 * The model's polydata parts in scene axes (`modelAxes`, a
 * vtkMiniBayModelPlacement axes value) scaled by `scale`, in traversal
 * order; empty when the model has none.
 */
MINIBAYMODELS_EXPORT std::vector<vtkSmartPointer<vtkPolyData>> ModelPartsInSceneAxes(
  vtkDataObject* model, int modelAxes, double scale);
}

#endif
