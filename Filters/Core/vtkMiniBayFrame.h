// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayFrame
 * @brief   the scene frame: Mapbox Web Mercator shifted to an origin, in meters
 *
 * Every MiniBay object lives in one frame. A longitude/latitude/altitude is
 * mapped to Mapbox GL's `MercatorCoordinate.fromLngLat`, the Mercator
 * coordinate of the frame's origin is subtracted, and the difference is scaled
 * by `C * cos(originLat)` (C = 2*pi*6371008.8 m), so that one scene unit is one
 * meter at the origin's latitude. +X is east, +Y north, +Z up. Altitudes are
 * scaled like Mapbox's `meterInMercatorCoordinateUnits`: an altitude h at
 * latitude lat becomes `h * cos(originLat) / cos(lat)` scene units, so shapes
 * keep their proportions everywhere in the scene.
 *
 * The origin travels with data as field data (`MiniBayFrameOrigin`, three
 * doubles: lon, lat, alt); use StampFieldData()/ReadFieldData() and
 * CheckCompatible() so that data of two different frames are never combined.
 *
 * The default origin is (-122.4375, 37.75, 0): the middle of the shared edge
 * of the USGS "San Francisco North" and "San Francisco South" quadrangles,
 * near Twin Peaks.
 *
 * @warning Latitudes beyond +/-85.0511 degrees, where Web Mercator ends, are
 * rejected (the conversion functions return false), never turned into NaN.
 *
 * @sa vtkMiniBayGeolocate
 */
#ifndef vtkMiniBayFrame_h
#define vtkMiniBayFrame_h

#include "MiniBayCoreModule.h" // For export macro
#include "vtkObject.h"

#include <string> // For CheckCompatible

class vtkDataObject;

class MINIBAYCORE_EXPORT vtkMiniBayFrame : public vtkObject
{
public:
  static vtkMiniBayFrame* New();
  vtkTypeMacro(vtkMiniBayFrame, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The origin: longitude and latitude in degrees (WGS84), altitude in
   * meters. Default (-122.4375, 37.75, 0).
   */
  vtkSetVector3Macro(Origin, double);
  vtkGetVector3Macro(Origin, double);
  ///@}

  /// Default origin (lon, lat, alt).
  static void GetDefaultOrigin(double origin[3]);

  /**
   * Whether the origin is usable: finite, longitude in [-180, 180], latitude
   * inside Web Mercator's range.
   */
  bool IsValid() const;

  /**
   * Check that `origin` (a filter's Origin property) is usable, as IsValid()
   * does. Otherwise returns false and fills `message` with
   * "Origin: invalid scene origin (lon, lat, alt)."
   */
  static bool CheckValidOrigin(const double origin[3], std::string* message);

  /**
   * Longitude/latitude/altitude (degrees, degrees, meters) to scene
   * coordinates (meters). Returns false, leaving xyz untouched, when the
   * latitude is out of Web Mercator's range or a value is not finite.
   */
  bool GeographicToScene(const double lonLatAlt[3], double xyz[3]) const;

  /// Scene coordinates back to longitude/latitude/altitude.
  bool SceneToGeographic(const double xyz[3], double lonLatAlt[3]) const;

  /// Scene units per meter of altitude at a latitude: cos(originLat)/cos(lat).
  double AltitudeScale(double lat) const;

  ///@{
  /**
   * Static forms of the conversions, for hot loops that hold the origin.
   */
  static bool GeographicToScene(const double origin[3], const double lonLatAlt[3], double xyz[3]);
  static bool SceneToGeographic(const double origin[3], const double xyz[3], double lonLatAlt[3]);
  ///@}

  /// Name of the field-data array that carries the origin.
  static const char* FieldDataName() { return "MiniBayFrameOrigin"; }

  /// Store this frame's origin in the field data of a data object.
  void StampFieldData(vtkDataObject* data) const;
  static void StampFieldData(vtkDataObject* data, const double origin[3]);

  /**
   * Read the origin from a data object's field data. Returns false if the
   * data carries no (or a malformed) frame.
   */
  static bool ReadFieldData(vtkDataObject* data, double origin[3]);

  /**
   * Whether two origins name the same frame (within 1e-9 degrees and 1 mm).
   */
  static bool SameOrigin(const double a[3], const double b[3]);

  /**
   * Check that every given data object that carries a frame carries the same
   * one. On mismatch returns false and fills `message` with both origins.
   */
  static bool CheckCompatible(vtkDataObject* const* data, int count, std::string* message);

  /**
   * Check that `data`, if it carries a frame, is in the frame of `origin`
   * (a filter's Origin property). On mismatch returns false and fills
   * `message` with "its frame origin (...) differs from Origin (...)".
   */
  static bool CheckOrigin(vtkDataObject* data, const double origin[3], std::string* message);

  /**
   * A source's frame set-up in one call: CheckValidOrigin(origin), then
   * SetOrigin(origin), then CheckOrigin(terrain, origin) when a terrain is
   * given. On failure returns false and fills `message` with
   * CheckValidOrigin's message, or "terrain: " and CheckOrigin's message and
   * a period.
   */
  bool SetCheckedOrigin(const double origin[3], vtkDataObject* terrain, std::string* message);

protected:
  vtkMiniBayFrame();
  ~vtkMiniBayFrame() override = default;

  double Origin[3];

private:
  vtkMiniBayFrame(const vtkMiniBayFrame&) = delete;
  void operator=(const vtkMiniBayFrame&) = delete;
};

#endif
