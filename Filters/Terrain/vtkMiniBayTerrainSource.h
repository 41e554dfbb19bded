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
 * Output point arrays: `Elevation` (float, meters above sea level), `Water`
 * (unsigned char, 1 at or below SeaLevel) and `Normals`. Void posts
 * (-32767) are filled from their valid neighbours (never drawn as pits);
 * voids that cannot be filled are left as holes. The frame travels as field
 * data (vtkMiniBayFrame).
 *
 * Optional decimation (vtkDecimatePro, topology not preserved) to
 * TargetTriangleCount; 0 keeps every post.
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
 * @sa vtkMiniBayFrame
 */
#ifndef vtkMiniBayTerrainSource_h
#define vtkMiniBayTerrainSource_h

#include "MiniBayTerrainModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // For std::unique_ptr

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
  /// Decimate to about this many triangles; 0 (default) keeps every post.
  vtkSetClampMacro(TargetTriangleCount, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(TargetTriangleCount, vtkIdType);
  ///@}

  ///@{
  /// Posts at or below this elevation (meters, default 0) are water and are
  /// flattened to it.
  vtkSetMacro(SeaLevel, double);
  vtkGetMacro(SeaLevel, double);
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
  vtkIdType TargetTriangleCount = 0;
  double SeaLevel = 0.0;
  vtkIdType SharedPosts = 0;
  double SharedPostMaxDifference = 0.0;
  vtkIdType FilledVoidPosts = 0;
  vtkIdType SeamGapPosts = 0;

private:
  vtkMiniBayTerrainSource(const vtkMiniBayTerrainSource&) = delete;
  void operator=(const vtkMiniBayTerrainSource&) = delete;

  // RequestData's work; RequestData turns its exceptions into errors.
  int BuildMosaic(vtkInformation*, vtkInformationVector**, vtkInformationVector*);

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
