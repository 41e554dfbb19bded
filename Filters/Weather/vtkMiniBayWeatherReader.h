// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayWeatherReader
 * @brief   one field of a forecast grid (GRIB2, netCDF) reprojected onto the scene frame
 *
 * Reads one 2-D field of a weather file with GDAL (GRIB and netCDF
 * drivers, or any raster GDAL opens) and warps it from the file's own grid
 * (Lambert conformal, polar stereographic, lon/lat, or a netCDF file's
 * geolocation arrays as WRF writes them) onto a regular grid of the scene
 * frame (vtkMiniBayFrame: Web Mercator as Mapbox GL, meters at the
 * origin's latitude) over LonLatBox, Spacing meters apart. The frame is a
 * spherical Mercator, so the warp's target is a PROJ Mercator on Mapbox's
 * sphere with scale cos(origin latitude): GDAL's own transformer takes
 * every pixel exactly to scene x, y. Longitudes and latitudes of the
 * weather model's sphere are taken as the scene's (no datum shift, as
 * weather data are used everywhere).
 *
 * The output is vtkImageData of one layer (z extent 0) whose point (i, j)
 * is at scene (i, j, 0) * Spacing: the lattice is anchored at the scene
 * origin like the clouds'. Point scalars, float, are named after the
 * variable (`TCDC`), NaN where the file has no data or the box leaves the
 * grid. Field data: the frame, `MiniBayWeatherValidTime` (seconds since
 * 1970-01-01 UTC, NaN when the file does not say), `MiniBayWeatherVariable`
 * and `MiniBayWeatherUnit`.
 *
 * Variable picks the field: a band number ("3"), a GRIB element
 * (GRIB_ELEMENT, e.g. "TCDC", "CLWMR", "HGT"), a band description, or a
 * netCDF variable ("QCLOUD", opened as its subdataset). Level picks among
 * the bands that match (0 the first: GFS's pressure levels in the file's
 * order, a netCDF variable's (time, level) bands); GetNumberOfLevels() and
 * GetLevelName() tell what is there after UpdateInformation().
 *
 * Errors fail the request with one line naming the file or the parameter:
 * no such file (or not a regular file, or over 4 GiB), a file GDAL cannot
 * open, a grid of more than 2^28 cells, no such variable or level, no
 * coordinate system, a LonLatBox that
 * is not a [west, south, east, north] box or lies outside the file's grid,
 * a grid over MaxPixels.
 *
 * With HeightVariable set, a 3-D field on levels (GFS's CLWMR on pressure
 * levels with HGT on the same levels; WRF's QCLOUD with "PH+PHB" and
 * HeightScale 1/9.81, the staggered levels averaged, Level then the time
 * index) is resampled in height onto the scene lattice; the output then has
 * a z extent, VerticalSpacing apart. netCDF files from WRF give their valid
 * time from `Times`.
 *
 * A ParaView proxy is not written yet.
 *
 * @sa vtkMiniBayWeatherCloudSource vtkMiniBayFrame
 */
#ifndef vtkMiniBayWeatherReader_h
#define vtkMiniBayWeatherReader_h

#include "MiniBayWeatherModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <memory> // For std::unique_ptr
#include <string> // For the variable's name
#include <vector> // For ReadLevels

class MINIBAYWEATHER_EXPORT vtkMiniBayWeatherReader : public vtkImageAlgorithm
{
public:
  static vtkMiniBayWeatherReader* New();
  vtkTypeMacro(vtkMiniBayWeatherReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The weather file (GRIB2, netCDF, any GDAL raster). Default none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// The field: band number, GRIB element, band description or netCDF variable. Default "" (band 1).
  vtkSetStringMacro(Variable);
  vtkGetStringMacro(Variable);
  ///@}

  ///@{
  /// Which of the bands matching Variable, 0-based, 0-100000. Default 0.
  vtkSetClampMacro(Level, int, 0, 100000);
  vtkGetMacro(Level, int);
  ///@}

  ///@{
  /**
   * 3-D fields: the variable holding each level's height (geopotential
   * height, e.g. "HGT" for GFS), matched to Variable's bands by level
   * (GRIB_SHORT_NAME). Empty (default): a 2-D field, Level picks the band.
   * Set: every level of Variable is read and interpolated linearly in
   * height onto the scene lattice k · VerticalSpacing within AltitudeRange;
   * NaN below the lowest and above the highest level.
   */
  vtkSetStringMacro(HeightVariable);
  vtkGetStringMacro(HeightVariable);
  ///@}

  ///@{
  /**
   * Factor from the height variable to meters, 0-1e6: 1 for geopotential
   * height (default), 1 / 9.81 for geopotential (WRF's PH + PHB, m²/s²).
   */
  vtkSetClampMacro(HeightScale, double, 0.0, 1.0e6);
  vtkGetMacro(HeightScale, double);
  ///@}

  ///@{
  /// Vertical spacing of a 3-D field's lattice in meters, 1-1e5. Default 250.
  vtkSetClampMacro(VerticalSpacing, double, 1.0, 1.0e5);
  vtkGetMacro(VerticalSpacing, double);
  ///@}

  ///@{
  /// Altitudes (meters) a 3-D field is resampled over. Default [0, 12000].
  vtkSetVector2Macro(AltitudeRange, double);
  vtkGetVector2Macro(AltitudeRange, double);
  ///@}

  ///@{
  /// Scene frame origin (lon, lat in degrees, alt in meters). Default vtkMiniBayFrame's default.
  vtkSetVector3Macro(Origin, double);
  vtkGetVector3Macro(Origin, double);
  ///@}

  ///@{
  /// The box read: west, south, east, north (degrees). Default the Bay, (-123, 37, -121.5, 38.5).
  vtkSetVector4Macro(LonLatBox, double);
  vtkGetVector4Macro(LonLatBox, double);
  ///@}

  ///@{
  /// Spacing of the output grid in scene meters, 10-1e6. Default 500.
  vtkSetClampMacro(Spacing, double, 10.0, 1.0e6);
  vtkGetMacro(Spacing, double);
  ///@}

  /// Resampling of the warp.
  enum ResamplingModes
  {
    Nearest = 0,
    Bilinear = 1,
    Cubic = 2,
    CubicSpline = 3,
    Average = 4
  };

  ///@{
  /// Resampling of the warp (ResamplingModes). Default Bilinear.
  vtkSetClampMacro(Resampling, int, Nearest, Average);
  vtkGetMacro(Resampling, int);
  ///@}

  ///@{
  /// Most output pixels, 1-2^28: a larger grid fails (raise Spacing). Default 2^24.
  vtkSetClampMacro(MaxPixels, double, 1.0, 268435456.0);
  vtkGetMacro(MaxPixels, double);
  ///@}

  /// Valid time of the field, seconds since 1970-01-01 UTC (NaN when unknown), after UpdateInformation().
  double GetValidTime() const;
  /// The valid time as ISO 8601 UTC ("2026-06-16T13:00:00Z"), empty when unknown.
  std::string GetValidTimeString() const;
  /// The variable's name as the file gives it (GRIB element, netCDF variable), after UpdateInformation().
  std::string GetVariableName() const;
  /// The unit as the file gives it ("%", "kg kg-1"), after UpdateInformation().
  std::string GetUnit() const;
  /// Bands matching Variable (levels, times), after UpdateInformation().
  int GetNumberOfLevels() const;
  /// The picked band's level as the file names it (GRIB_SHORT_NAME, "100000-ISBL"), after UpdateInformation().
  std::string GetLevelName() const;

protected:
  vtkMiniBayWeatherReader();
  ~vtkMiniBayWeatherReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

#ifndef __VTK_WRAP__
  /// The 3-D path's vertical extent (scene lattice k over AltitudeRange); false with a reason.
  bool VerticalExtent(int extent[6], std::string& error) const;
  /// The 2-D field over `extent` into `out` (x fastest, rows from the south); false with a reason.
  bool ReadLayer(const int extent[6], std::vector<float>& out, std::string& error) const;
  /// The 3-D field over `extent` into `out` (x fastest); false with a reason.
  bool ReadLevels(const int extent[6], std::vector<float>& out, std::string& error) const;
#endif

  char* FileName = nullptr;
  char* Variable = nullptr;
  int Level = 0;
  char* HeightVariable = nullptr;
  double HeightScale = 1.0;
  double VerticalSpacing = 250.0;
  double AltitudeRange[2] = { 0.0, 12000.0 };
  double Origin[3];
  double LonLatBox[4] = { -123.0, 37.0, -121.5, 38.5 };
  double Spacing = 500.0;
  int Resampling = Bilinear;
  double MaxPixels = 16777216.0;

private:
  vtkMiniBayWeatherReader(const vtkMiniBayWeatherReader&) = delete;
  void operator=(const vtkMiniBayWeatherReader&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
