// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayTerrainTileSource
 * @brief   the terrain of one Web Mercator tile (z, x, y) in the scene frame
 *
 * Samples an elevation model (MiniBayElevationModel.h: any GDAL raster, the
 * USGS DEMs, several blended) on a regular grid of (GridSize + 1)^2 posts
 * spaced evenly in Web Mercator over the tile (MiniBayTileKey.h's bounds),
 * places them in the scene frame (vtkMiniBayFrame, Origin) and joins them
 * with two triangles per cell, all cut along the same diagonal (north-west
 * to south-east). Posts where no source has data lie at SeaLevel (water),
 * never NaN.
 *
 * Output point arrays, as vtkMiniBayTerrainSource's: `Elevation` (float,
 * meters, the active scalars), `Water` (1 at or below SeaLevel, flattened to
 * it), `Normals` and, unless GenerateTerrainColors is off, `TerrainColors`
 * (the same ramp: vtkMiniBayTerrainSource::GetLandTint, GetWaterColor). The
 * normals come from central differences of the post grid, with one more ring
 * of posts sampled beyond the tile, so two neighbouring tiles of one level
 * and grid size have the same normals (and heights) on their shared edge.
 *
 * Skirts: each edge post is repeated SkirtDepth meters lower (0, the
 * default, is automatic: 3 times the tile's GeometricError, at least 5 m)
 * and joined to its neighbours by vertical quads (two triangles), so the
 * cracks between tiles of different levels show terrain, never background.
 * The skirt posts carry their edge post's arrays.
 *
 * Field data: the frame (vtkMiniBayFrame::StampFieldData), the model
 * (ElevationModel::StampFieldData: MiniBayTerrainProbe then answers heights
 * from the model itself), `GeometricError` (double, meters: the largest
 * |model height - mesh height| at the cells' centres and the edges'
 * midpoints, both clamped to SeaLevel as the mesh is), `ElevationRange`
 * (min, max of Elevation, meters), `TileKey` (int z, x, y) and `SeaLevel`
 * (double, meters).
 *
 * The model comes from SetElevationModel (C++: one model shared by every
 * tile) or else from the FileNames (a model built once and shared by every
 * tile source given the same files and FeatherWidth).
 *
 * @warning A key outside the tile pyramid (TileX or TileY not below
 * 2^TileZ), no model and no files, or a file the model cannot read fail the
 * request with one error line naming the parameter or the file.
 *
 * @sa vtkMiniBayTerrainSource, MiniBayElevationModel.h, MiniBayTileKey.h
 */
#ifndef vtkMiniBayTerrainTileSource_h
#define vtkMiniBayTerrainTileSource_h

#include "MiniBayTerrainModule.h"     // For export macro
#include "MiniBayTerrainParameters.h" // For the parameters' defaults and ranges
#include "vtkPolyDataAlgorithm.h"

#include <memory> // For std::shared_ptr

namespace minibay
{
class ElevationModel;
}

class MINIBAYTERRAIN_EXPORT vtkMiniBayTerrainTileSource : public vtkPolyDataAlgorithm
{
public:
  static vtkMiniBayTerrainTileSource* New();
  vtkTypeMacro(vtkMiniBayTerrainTileSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The tile: zoom [0, 24], column and row in [0, 2^zoom). Default (0, 0, 0).
  vtkSetClampMacro(TileZ, int, minibay::TerrainTileSourceParameters::TileZ.IntMin(),
    minibay::TerrainTileSourceParameters::TileZ.IntMax());
  vtkGetMacro(TileZ, int);
  vtkSetClampMacro(TileX, int, minibay::TerrainTileSourceParameters::TileX.IntMin(),
    minibay::TerrainTileSourceParameters::TileX.IntMax());
  vtkGetMacro(TileX, int);
  vtkSetClampMacro(TileY, int, minibay::TerrainTileSourceParameters::TileY.IntMin(),
    minibay::TerrainTileSourceParameters::TileY.IntMax());
  vtkGetMacro(TileY, int);
  /// All three at once.
  void SetTile(int z, int x, int y);
  ///@}

  ///@{
  /// Scene frame origin (lon, lat, alt). Default vtkMiniBayFrame's default.
  vtkSetVector3Macro(Origin, double);
  vtkGetVector3Macro(Origin, double);
  ///@}

  ///@{
  /// Grid cells per tile side. Default 64, clamped to [2, 512].
  vtkSetClampMacro(GridSize, int, minibay::TerrainTileSourceParameters::GridSize.IntMin(),
    minibay::TerrainTileSourceParameters::GridSize.IntMax());
  vtkGetMacro(GridSize, int);
  ///@}

  ///@{
  /// Skirt depth below the edge posts, meters. Default 0 (automatic), clamped to [0, 1e4].
  vtkSetClampMacro(SkirtDepth, double, minibay::TerrainTileSourceParameters::SkirtDepth.Min,
    minibay::TerrainTileSourceParameters::SkirtDepth.Max);
  vtkGetMacro(SkirtDepth, double);
  ///@}

  ///@{
  /// Posts at or below this elevation (meters, default 0, clamped to [-500, 500]) are water.
  vtkSetClampMacro(SeaLevel, double, minibay::TerrainTileSourceParameters::SeaLevel.Min,
    minibay::TerrainTileSourceParameters::SeaLevel.Max);
  vtkGetMacro(SeaLevel, double);
  ///@}

  ///@{
  /// Add the `TerrainColors` point array (default on).
  vtkSetMacro(GenerateTerrainColors, bool);
  vtkGetMacro(GenerateTerrainColors, bool);
  vtkBooleanMacro(GenerateTerrainColors, bool);
  ///@}

  ///@{
  /// Elevation files of the model built from them (any GDAL raster, USGS .dem).
  void AddFileName(const char* fileName);
  void RemoveAllFileNames();
  int GetNumberOfFileNames() const;
  const char* GetFileName(int i) const;
  ///@}

  ///@{
  /// The blend width of the model built from the files, meters. Default 1000, clamped to [0, 1e5].
  vtkSetClampMacro(FeatherWidth, double, minibay::TerrainTileSourceParameters::FeatherWidth.Min,
    minibay::TerrainTileSourceParameters::FeatherWidth.Max);
  vtkGetMacro(FeatherWidth, double);
  ///@}

#if !defined(__VTK_WRAP__)
  ///@{
  /**
   * The model to sample (C++ only), shared by all tiles; it takes the place
   * of the files. Null clears it. GetElevationModel: the model of the last
   * request (the given one, or the one built from the files).
   */
  void SetElevationModel(std::shared_ptr<const minibay::ElevationModel> model);
  std::shared_ptr<const minibay::ElevationModel> GetElevationModel() const;
  ///@}
#endif

  /// The last output's GeometricError (meters).
  vtkGetMacro(GeometricError, double);

protected:
  vtkMiniBayTerrainTileSource();
  ~vtkMiniBayTerrainTileSource() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int TileZ = minibay::TerrainTileSourceParameters::TileZ.IntDefault();
  int TileX = minibay::TerrainTileSourceParameters::TileX.IntDefault();
  int TileY = minibay::TerrainTileSourceParameters::TileY.IntDefault();
  double Origin[3];
  int GridSize = minibay::TerrainTileSourceParameters::GridSize.IntDefault();
  double SkirtDepth = minibay::TerrainTileSourceParameters::SkirtDepth.Default;
  double SeaLevel = minibay::TerrainTileSourceParameters::SeaLevel.Default;
  bool GenerateTerrainColors = true;
  double FeatherWidth = minibay::TerrainTileSourceParameters::FeatherWidth.Default;
  double GeometricError = 0.0;

private:
  vtkMiniBayTerrainTileSource(const vtkMiniBayTerrainTileSource&) = delete;
  void operator=(const vtkMiniBayTerrainTileSource&) = delete;

  bool CheckRequest(std::shared_ptr<const minibay::ElevationModel>& model);
  int BuildTile(vtkInformationVector* outputVector);

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
