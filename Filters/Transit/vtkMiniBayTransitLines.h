// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayTransitLines
 * @brief   a transit network's polylines as ribbons or tubes in their route colors
 *
 * The input is the network of vtkMiniBayGTFSReader (output 0, Network):
 * polylines in the scene frame with cell data (`RouteColor` and the ids).
 * Each polyline is split where the track turns back on itself (successive
 * segments more than 120 degrees apart, as BART's shapes at SFO), since a
 * ribbon cannot bevel a U-turn; the pieces are lifted Height meters above
 * the ground and swept into flat ribbons Width wide (normal +Z) or capped
 * 8-sided tubes Width across. Cell data follows each piece, and
 * `RouteColor` (RGB bytes) is the output's active cell scalars: a mapper
 * drawing them directly (ParaView: Map Scalars off) shows every line in its
 * route color. Field data (the frame origin) is passed.
 *
 * A Width or Height that is not finite fails the request with an error.
 *
 * @sa vtkMiniBayGTFSReader, vtkRibbonFilter, vtkTubeFilter
 */
#ifndef vtkMiniBayTransitLines_h
#define vtkMiniBayTransitLines_h

#include "MiniBayTransitLinesParameters.h" // For the parameters' defaults and ranges
#include "MiniBayTransitModule.h"          // For export macro
#include "vtkPolyDataAlgorithm.h"

class MINIBAYTRANSIT_EXPORT vtkMiniBayTransitLines : public vtkPolyDataAlgorithm
{
public:
  static vtkMiniBayTransitLines* New();
  vtkTypeMacro(vtkMiniBayTransitLines, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// How the lines are drawn.
  enum Styles
  {
    RIBBON = 0, ///< a flat band, normal +Z (default)
    TUBE = 1    ///< an 8-sided capped tube
  };

  ///@{
  /// RIBBON (default) or TUBE.
  vtkSetClampMacro(Style, int, RIBBON, TUBE);
  vtkGetMacro(Style, int);
  void SetStyleToRibbon() { this->SetStyle(RIBBON); }
  void SetStyleToTube() { this->SetStyle(TUBE); }
  ///@}

  ///@{
  /// Width of a ribbon, diameter of a tube, meters. Default 30.
  vtkSetClampMacro(Width, double, minibay::TransitLinesParameters::Width.Min,
    minibay::TransitLinesParameters::Width.Max);
  vtkGetMacro(Width, double);
  ///@}

  ///@{
  /// Lift above the input's points, meters (scene units). Default 2.
  vtkSetClampMacro(Height, double, minibay::TransitLinesParameters::Height.Min,
    minibay::TransitLinesParameters::Height.Max);
  vtkGetMacro(Height, double);
  ///@}

protected:
  vtkMiniBayTransitLines() = default;
  ~vtkMiniBayTransitLines() override = default;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int Style = RIBBON;
  double Width = minibay::TransitLinesParameters::Width.Default;
  double Height = minibay::TransitLinesParameters::Height.Default;

private:
  vtkMiniBayTransitLines(const vtkMiniBayTransitLines&) = delete;
  void operator=(const vtkMiniBayTransitLines&) = delete;
};

#endif
