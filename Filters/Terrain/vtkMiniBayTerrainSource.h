// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayTerrainSource
 * @brief   one seamless terrain surface in the scene frame from USGS DEMs
 *
 * Reads one or more USGS native ASCII DEMs (UTM, any of NAD27/WGS72/WGS84/
 * NAD83, feet or meters) and mosaics them on their common UTM post grid: a
 * post shared by two quads (their common edge) is emitted once, so the
 * surface has no crack, overlap or step. Georeferencing comes from each
 * file's Record A and each profile's own first-post coordinates in double
 * precision (vtkDEMReader stores corners as floats and never reads the
 * datum). Posts are mapped UTM -> geographic on the datum's ellipsoid
 * (GeographicLib) -> WGS84 (3-parameter shift for NAD27) -> scene frame.
 *
 * Output point arrays: `Elevation` (float, meters above sea level, the
 * active scalars), `Water` (unsigned char, 1 at or below SeaLevel),
 * `Normals` and, unless GenerateTerrainColors is off, `TerrainColors`
 * (unsigned char RGB, for direct coloring): the water color on water posts,
 * elsewhere a hypsometric tint interpolated linearly in RGB between
 *
 * | elevation (m) | color (RGB 0-1)    |
 * |---------------|--------------------|
 * | water         | 0.17, 0.39, 0.58   |
 * | <= 0          | 0.78, 0.72, 0.55   |
 * | 5             | 0.58, 0.62, 0.44   |
 * | 40            | 0.42, 0.55, 0.33   |
 * | 140           | 0.33, 0.47, 0.27   |
 * | 240           | 0.50, 0.45, 0.33   |
 * | >= 400        | 0.68, 0.64, 0.58   |
 *
 * (GetWaterColor, GetLandColor, GetLandTint). Void posts (-32767) are
 * filled from their valid neighbours (never drawn as pits); voids that
 * cannot be filled are left as holes. The frame travels as field data
 * (vtkMiniBayFrame).
 *
 * Optional decimation (vtkDecimatePro, topology not preserved) to
 * TargetTriangleCount; 0 keeps every post.
 *
 * The steps: the DEM mosaic (MiniBayDEMMosaic.h: one post grid, seams and
 * voids filled, no VTK), then the mesh: posts projected into the scene
 * frame, two triangles per grid cell, decimation, normals, colors.
 *
 * Parsed files are cached by name and modification time, so changing the
 * origin or the triangle target does not re-read them.
 *
 * @warning All files must share UTM zone, datum and post spacing; anything
 * else fails the request with an error naming the file and the field.
 * Coordinates are range-checked by the parser (UTM easting 0-1e6 m, northing
 * 0-1e7 m, spacing 0.01-1e5 m) and the mosaic grid may hold at most 4 times
 * the posts present (and 4e8): scattered profiles are an error, not gigabytes
 * of empty grid. An exception (out of memory) fails the request too.
 *
 * @sa vtkMiniBayFrame, MiniBayDEMMosaic.h, MiniBayTerrainProbe.h
 */
#ifndef vtkMiniBayTerrainSource_h
#define vtkMiniBayTerrainSource_h

#include "MiniBayTerrainModule.h" // For export macro
#include "MiniBayTerrainParameters.h" // For the parameters' defaults and ranges
#include "vtkPolyDataAlgorithm.h"

#include <memory> // For std::unique_ptr
#include <vector> // For ReadFiles

namespace minibay
{
struct USGSDEM;
}

class MINIBAYTERRAIN_EXPORT vtkMiniBayTerrainSource : public vtkPolyDataAlgorithm
{
public:
  static vtkMiniBayTerrainSource* New();
  vtkTypeMacro(vtkMiniBayTerrainSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The DEM files to mosaic.
  void AddFileName(const char* fileName);
  void RemoveAllFileNames();
  int GetNumberOfFileNames() const;
  const char* GetFileName(int i) const;
  /// Replace the list by one file (nullptr clears it).
  void SetFileName(const char* fileName);
  ///@}

  ///@{
  /// Scene frame origin (lon, lat, alt). Default vtkMiniBayFrame's default.
  vtkSetVector3Macro(Origin, double);
  vtkGetVector3Macro(Origin, double);
  ///@}

  ///@{
  /// Decimate to about this many triangles, at most 1e9; 0 (default) keeps every post.
  vtkSetClampMacro(TargetTriangleCount, vtkIdType,
    static_cast<vtkIdType>(minibay::TerrainSourceParameters::TargetTriangleCount.Min),
    static_cast<vtkIdType>(minibay::TerrainSourceParameters::TargetTriangleCount.Max));
  vtkGetMacro(TargetTriangleCount, vtkIdType);
  ///@}

  ///@{
  /// Posts at or below this elevation (meters, default 0, clamped to
  /// [-500, 500]) are water and are flattened to it.
  vtkSetClampMacro(SeaLevel, double, minibay::TerrainSourceParameters::SeaLevel.Min,
    minibay::TerrainSourceParameters::SeaLevel.Max);
  vtkGetMacro(SeaLevel, double);
  ///@}

  ///@{
  /// Add the `TerrainColors` point array (default on).
  vtkSetMacro(GenerateTerrainColors, bool);
  vtkGetMacro(GenerateTerrainColors, bool);
  vtkBooleanMacro(GenerateTerrainColors, bool);
  ///@}

  ///@{
  /**
   * The colors of `TerrainColors`: the water color, the land tint's points
   * (elevation in meters, RGB in [0, 1]; GetLandColor is false past the
   * last) and the land tint at an elevation.
   */
  static void GetWaterColor(double rgb[3]);
  static int GetNumberOfLandColors();
  static bool GetLandColor(int i, double& elevation, double rgb[3]);
  static void GetLandTint(double elevation, double rgb[3]);
  ///@}

  ///@{
  /// Statistics of the last mosaic: posts shared by two files and the
  /// largest elevation difference between the two copies (meters).
  vtkGetMacro(SharedPosts, vtkIdType);
  vtkGetMacro(SharedPostMaxDifference, double);
  vtkGetMacro(FilledVoidPosts, vtkIdType);
  vtkGetMacro(SeamGapPosts, vtkIdType);
  ///@}

protected:
  vtkMiniBayTerrainSource();
  ~vtkMiniBayTerrainSource() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Origin[3];
  vtkIdType TargetTriangleCount =
    minibay::TerrainSourceParameters::TargetTriangleCount.IntDefault();
  double SeaLevel = minibay::TerrainSourceParameters::SeaLevel.Default;
  bool GenerateTerrainColors = true;
  vtkIdType SharedPosts = 0;
  double SharedPostMaxDifference = 0.0;
  vtkIdType FilledVoidPosts = 0;
  vtkIdType SeamGapPosts = 0;

private:
  vtkMiniBayTerrainSource(const vtkMiniBayTerrainSource&) = delete;
  void operator=(const vtkMiniBayTerrainSource&) = delete;

  // RequestData's work; RequestData turns its exceptions into errors.
  int BuildMosaic(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  // Parses the files, or takes them from the cache.
  bool ReadFiles(std::vector<const minibay::USGSDEM*>& dems);

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
