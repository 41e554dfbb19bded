// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayRoadsLOD
 * @brief   the wide roads of draped ribbons: a light stand-in for moving views
 *
 * Input: vtkMiniBayDrape's output (polygons with the cell array `Width`, m).
 * Output: the same points and point data (shared, not copied) with only the
 * polygons at least MinimumWidth wide and their cell data. With the drape's
 * class widths the default 12 m keeps motorway, trunk and primary: the
 * secondary, tertiary and minor streets are most of the triangles. Other
 * cells (vertices, lines, strips) are left out; an input without `Width`
 * fails the request.
 *
 * @sa vtkMiniBayDrape
 */
#ifndef vtkMiniBayRoadsLOD_h
#define vtkMiniBayRoadsLOD_h

#include "MiniBayMapModule.h"     // For export macro
#include "MiniBayMapParameters.h" // For the parameters' defaults and ranges
#include "vtkPolyDataAlgorithm.h"

class MINIBAYMAP_EXPORT vtkMiniBayRoadsLOD : public vtkPolyDataAlgorithm
{
public:
  static vtkMiniBayRoadsLOD* New();
  vtkTypeMacro(vtkMiniBayRoadsLOD, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Narrowest ribbon kept (m). Default 12; 0 keeps every polygon.
  vtkSetClampMacro(MinimumWidth, double, minibay::RoadsLODParameters::MinimumWidth.Min,
    minibay::RoadsLODParameters::MinimumWidth.Max);
  vtkGetMacro(MinimumWidth, double);
  ///@}

protected:
  vtkMiniBayRoadsLOD() = default;
  ~vtkMiniBayRoadsLOD() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double MinimumWidth = minibay::RoadsLODParameters::MinimumWidth.Default;

private:
  vtkMiniBayRoadsLOD(const vtkMiniBayRoadsLOD&) = delete;
  void operator=(const vtkMiniBayRoadsLOD&) = delete;
};

#endif
