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
 * Where several routes run along the same track (their lines within
 * SharedTrackTolerance meters and near parallel over a stretch), each route's
 * line moves sideways so the routes lie side by side, SharedTrackSpacing
 * meters apart, in a stable order (route_sort_order, then route_id: the
 * `RouteSortOrder` and `RouteId` cell arrays), as a transit map draws them;
 * vtkMiniBayGTFSReader runs its trains on the same lines with the same two
 * values (MiniBayTransitSharedTrack.h, one function for both).
 *
 * A Width, Height, SharedTrackSpacing or SharedTrackTolerance that is not
 * finite fails the request with an error, and so, with a spacing, does a
 * line of zero length (naming its cell and route).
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

  ///@{
  /**
   * Meters between neighbouring routes' lines where they share track,
   * 0..1000. Default 0: every line on its own track (the pictures before
   * this property); the ribbon Width draws them edge to edge.
   */
  vtkSetClampMacro(SharedTrackSpacing, double, minibay::TransitLinesParameters::SharedTrackSpacing.Min,
    minibay::TransitLinesParameters::SharedTrackSpacing.Max);
  vtkGetMacro(SharedTrackSpacing, double);
  ///@}

  ///@{
  /// Meters within which two routes' lines share track, 0.01..100. Default 5.
  vtkSetClampMacro(SharedTrackTolerance, double,
    minibay::TransitLinesParameters::SharedTrackTolerance.Min,
    minibay::TransitLinesParameters::SharedTrackTolerance.Max);
  vtkGetMacro(SharedTrackTolerance, double);
  ///@}

protected:
  vtkMiniBayTransitLines() = default;
  ~vtkMiniBayTransitLines() override = default;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int Style = RIBBON;
  double Width = minibay::TransitLinesParameters::Width.Default;
  double Height = minibay::TransitLinesParameters::Height.Default;
  double SharedTrackSpacing = minibay::TransitLinesParameters::SharedTrackSpacing.Default;
  double SharedTrackTolerance = minibay::TransitLinesParameters::SharedTrackTolerance.Default;

private:
  vtkMiniBayTransitLines(const vtkMiniBayTransitLines&) = delete;
  void operator=(const vtkMiniBayTransitLines&) = delete;
};

#endif
