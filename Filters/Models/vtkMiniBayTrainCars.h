// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayTrainCars
 * @brief   a copy of a car model at every car of vtkMiniBayTrainSource, as one polydata
 *
 * Input 0 is the cars: points in the scene frame with an `Orientation`
 * quaternion (w, x, y, z) per point, as vtkMiniBayTrainSource makes them
 * (`TrainId` and `CarIndex`, when present, are copied to the cells of each
 * copy). Input 1 is the car model in its own units: polydata, or a composite
 * of polydata such as vtkMiniBayGLTFModelReader's output. The copies keep
 * the model's colors: each part's point array `Colors`, or else its
 * `BaseColor` (field data, RGBA in [0, 1]) as point `Colors` (RGB).
 *
 * Each car is `T(point) * R(orientation) * S(Scale) * A(ModelAxes)` applied
 * to the model: A turns glTF's axes (+Y up, +Z forward) or Z-up axes into
 * scene axes, as vtkMiniBayModelPlacement does. Normals are rotated with the
 * geometry.
 *
 * This is the geometry itself, for renderers that draw polydata (ParaView's
 * Surface and Stylized Surface representations, the stylized mapper); for
 * thousands of cars draw the points with vtkGlyph3DMapper instead (one draw
 * for all copies).
 *
 * Bad input (no `Orientation` array or one with other than 4 components, a
 * model without polygons, Scale <= 0) fails the request with an error.
 *
 * @sa vtkMiniBayTrainSource, vtkMiniBayModelPlacement, vtkGlyph3DMapper
 */
#ifndef vtkMiniBayTrainCars_h
#define vtkMiniBayTrainCars_h

#include "MiniBayModelsModule.h" // For export macro
#include "MiniBayModelsParameters.h" // For the parameters' defaults and ranges
#include "vtkPolyDataAlgorithm.h"

class MINIBAYMODELS_EXPORT vtkMiniBayTrainCars : public vtkPolyDataAlgorithm
{
public:
  static vtkMiniBayTrainCars* New();
  vtkTypeMacro(vtkMiniBayTrainCars, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The car model (input port 1).
  void SetModelConnection(vtkAlgorithmOutput* port) { this->SetInputConnection(1, port); }
  void SetModelData(vtkDataObject* model) { this->SetInputData(1, model); }

  ///@{
  /// Axes of the model: vtkMiniBayModelPlacement::GLTF_Y_UP (default) or Z_UP.
  vtkSetClampMacro(ModelAxes, int, 0, 1);
  vtkGetMacro(ModelAxes, int);
  ///@}

  ///@{
  /// Meters per model unit. Default 1; must be > 0 and finite (TrainCarsParameters::Scale).
  vtkSetMacro(Scale, double);
  vtkGetMacro(Scale, double);
  ///@}

protected:
  vtkMiniBayTrainCars();
  ~vtkMiniBayTrainCars() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int ModelAxes = 0;
  double Scale = minibay::TrainCarsParameters::Scale.Default;

private:
  vtkMiniBayTrainCars(const vtkMiniBayTrainCars&) = delete;
  void operator=(const vtkMiniBayTrainCars&) = delete;
};

#endif
