// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayBuildingsLOD
 * @brief   distance culling of buildings too small to see from a camera
 *
 * Input: vtkMiniBayBuildings' output (cells of a building contiguous, cell
 * data `BuildingId` and `Height`). A building is kept when its height seen
 * from CameraPosition covers at least MinPixels pixels on a view ViewHeight
 * pixels high with vertical view angle ViewAngle:
 * Height / distance × ViewHeight / (2 tan(ViewAngle / 2)) ≥ MinPixels.
 * MinPixels 0 keeps everything.
 *
 * Output: the same points and point data (shared, not copied) with only the
 * kept buildings' cells and their cell data; NumberOfKeptBuildings counts
 * them. Small far buildings are what the city has most of (houses of 7-10 m
 * seen from kilometers away, a pixel or two): culling them takes most of the
 * triangles out of a whole-city view.
 *
 * @sa vtkMiniBayBuildings
 */
#ifndef vtkMiniBayBuildingsLOD_h
#define vtkMiniBayBuildingsLOD_h

#include "MiniBayMapModule.h" // For export macro
#include "MiniBayMapParameters.h" // For the parameters' defaults and ranges
#include "vtkPolyDataAlgorithm.h"

class MINIBAYMAP_EXPORT vtkMiniBayBuildingsLOD : public vtkPolyDataAlgorithm
{
public:
  static vtkMiniBayBuildingsLOD* New();
  vtkTypeMacro(vtkMiniBayBuildingsLOD, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The camera (scene frame, m). Default (0, 0, 0).
  vtkSetVector3Macro(CameraPosition, double);
  vtkGetVector3Macro(CameraPosition, double);
  ///@}

  ///@{
  /// Vertical view angle (degrees). Default 30.
  vtkSetClampMacro(ViewAngle, double, minibay::BuildingsLODParameters::ViewAngle.Min,
    minibay::BuildingsLODParameters::ViewAngle.Max);
  vtkGetMacro(ViewAngle, double);
  ///@}

  ///@{
  /// View height (pixels). Default 720.
  vtkSetClampMacro(ViewHeight, int, minibay::BuildingsLODParameters::ViewHeight.IntMin(),
    minibay::BuildingsLODParameters::ViewHeight.IntMax());
  vtkGetMacro(ViewHeight, int);
  ///@}

  ///@{
  /// Smallest on-screen height (pixels) of a building kept. Default 1.5; 0 keeps all.
  vtkSetClampMacro(MinPixels, double, minibay::BuildingsLODParameters::MinPixels.Min,
    minibay::BuildingsLODParameters::MinPixels.Max);
  vtkGetMacro(MinPixels, double);
  ///@}

  /// Buildings kept by the last run.
  vtkGetMacro(NumberOfKeptBuildings, vtkIdType);

protected:
  vtkMiniBayBuildingsLOD() = default;
  ~vtkMiniBayBuildingsLOD() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double CameraPosition[3] = { 0, 0, 0 };
  double ViewAngle = minibay::BuildingsLODParameters::ViewAngle.Default;
  int ViewHeight = minibay::BuildingsLODParameters::ViewHeight.IntDefault();
  double MinPixels = minibay::BuildingsLODParameters::MinPixels.Default;
  vtkIdType NumberOfKeptBuildings = 0;

private:
  vtkMiniBayBuildingsLOD(const vtkMiniBayBuildingsLOD&) = delete;
  void operator=(const vtkMiniBayBuildingsLOD&) = delete;
};

#endif
