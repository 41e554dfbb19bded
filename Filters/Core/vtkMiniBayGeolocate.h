// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayGeolocate
 * @brief   move a point set between longitude/latitude/altitude and the scene frame
 *
 * In the forward direction (ToScene, the default) the input's points are read
 * as (longitude, latitude, altitude): degrees on InputDatum and meters; they
 * are shifted to WGS84 where needed (see MiniBayGeodesy.h for the NAD27
 * shift's accuracy) and mapped into the scene frame of vtkMiniBayFrame with
 * Origin. The output carries the frame as field data.
 *
 * In the inverse direction (ToGeographic) scene coordinates are mapped back to
 * longitude/latitude/altitude on InputDatum. The frame is read from the
 * input's field data when it has one (UseInputFrame, default on), else Origin
 * is used; the output's frame field data is removed.
 *
 * Output points are double precision (float would cost about 1 m at these
 * magnitudes). The work is parallel over points (vtkSMPTools).
 *
 * @warning A latitude beyond +/-85.0511 degrees, or a non-finite coordinate,
 * fails the request with an error naming the first offending point.
 *
 * @sa vtkMiniBayFrame
 */
#ifndef vtkMiniBayGeolocate_h
#define vtkMiniBayGeolocate_h

#include "MiniBayCoreModule.h" // For export macro
#include "vtkPointSetAlgorithm.h"

class MINIBAYCORE_EXPORT vtkMiniBayGeolocate : public vtkPointSetAlgorithm
{
public:
  static vtkMiniBayGeolocate* New();
  vtkTypeMacro(vtkMiniBayGeolocate, vtkPointSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum DirectionType
  {
    TO_SCENE = 0,
    TO_GEOGRAPHIC = 1
  };

  ///@{
  /// Direction of the mapping. Default TO_SCENE.
  vtkSetClampMacro(Direction, int, TO_SCENE, TO_GEOGRAPHIC);
  vtkGetMacro(Direction, int);
  void SetDirectionToScene() { this->SetDirection(TO_SCENE); }
  void SetDirectionToGeographic() { this->SetDirection(TO_GEOGRAPHIC); }
  ///@}

  enum DatumType
  {
    WGS84 = 0,
    NAD83 = 1,
    NAD27 = 2
  };

  ///@{
  /// Datum of the geographic side. Default WGS84.
  vtkSetClampMacro(InputDatum, int, WGS84, NAD27);
  vtkGetMacro(InputDatum, int);
  ///@}

  ///@{
  /// Scene frame origin (lon, lat, alt). Default vtkMiniBayFrame's default.
  vtkSetVector3Macro(Origin, double);
  vtkGetVector3Macro(Origin, double);
  ///@}

  ///@{
  /// In TO_GEOGRAPHIC, take the frame from the input's field data if present. Default on.
  vtkSetMacro(UseInputFrame, bool);
  vtkGetMacro(UseInputFrame, bool);
  vtkBooleanMacro(UseInputFrame, bool);
  ///@}

protected:
  vtkMiniBayGeolocate();
  ~vtkMiniBayGeolocate() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Direction = TO_SCENE;
  int InputDatum = WGS84;
  double Origin[3];
  bool UseInputFrame = true;

private:
  vtkMiniBayGeolocate(const vtkMiniBayGeolocate&) = delete;
  void operator=(const vtkMiniBayGeolocate&) = delete;
};

#endif
