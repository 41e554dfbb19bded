// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayWorldSource
 * @brief   the whole-Bay world's tiles chosen for one view, as a multiblock
 *          of three merged layers (Ground, Buildings, Roads)
 *
 * A pipeline source over vtkMiniBayWorld: the world's data properties
 * (terrain files, TileFolder, LandFile, Origin, LonLatBox, MemoryBudget,
 * NumberOfThreads) and a view (CameraPosition, CameraFocalPoint,
 * CameraViewUp, ViewAngle, ViewSize in pixels) for which the tiles are
 * chosen, every drawn tile at most MaxScreenError pixels off at ViewSize.
 * RequestData waits for every tile of that view (the world's WaitForTiles)
 * and appends each drawn tile's layers into block 0 "Ground" (its
 * TerrainColors point array kept: color by it with Map Scalars off),
 * block 1 "Buildings" and block 2 "Roads"; each block carries the scene
 * frame's origin (vtkMiniBayFrame::StampFieldData).
 *
 * The output is a snapshot for the given view: it is not refined when a
 * renderer's camera moves. The world and its tile cache are kept between
 * executions, so a new view reuses the tiles already built; only a change
 * of a data property opens the world again.
 *
 * Errors (no terrain file, a file that cannot be read, an empty ViewSize,
 * a degenerate camera) fail the request with one line naming the property
 * or the file, kept in GetErrorMessage().
 *
 * @sa vtkMiniBayWorld
 */
#ifndef vtkMiniBayWorldSource_h
#define vtkMiniBayWorldSource_h

#include "MiniBayWorldModule.h" // For export macro
#include "vtkMultiBlockDataSetAlgorithm.h"

#include <memory> // For std::unique_ptr
#include <string> // For the error message

class vtkMiniBayWorld;

class MINIBAYWORLD_EXPORT vtkMiniBayWorldSource : public vtkMultiBlockDataSetAlgorithm
{
public:
  static vtkMiniBayWorldSource* New();
  vtkTypeMacro(vtkMiniBayWorldSource, vtkMultiBlockDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The output's blocks.
  enum Block
  {
    GroundBlock = 0,
    BuildingsBlock = 1,
    RoadsBlock = 2
  };

  ///@{
  /// Elevation sources (SRTM .hgt, GeoTIFF, USGS .dem ...), finest wins; at least one.
  void AddTerrainFile(const char* fileName);
  void RemoveAllTerrainFiles();
  int GetNumberOfTerrainFiles() const;
  const char* GetTerrainFile(int i) const;
  ///@}

  ///@{
  /// The z14 vector-tile folder of the city (z/x/y.pbf); empty (default): terrain only.
  vtkSetStringMacro(TileFolder);
  vtkGetStringMacro(TileFolder);
  ///@}

  ///@{
  /// Land polygons deciding water (e.g. GSHHG); empty (default): the terrain's own.
  vtkSetStringMacro(LandFile);
  vtkGetStringMacro(LandFile);
  ///@}

  ///@{
  /// Scene frame origin (lon, lat, alt). Default vtkMiniBayFrame's default.
  vtkSetVector3Macro(Origin, double);
  vtkGetVector3Macro(Origin, double);
  ///@}

  ///@{
  /// The world's extent (west, south, east, north, degrees); all zero (default): the terrain files' union.
  vtkSetVector4Macro(LonLatBox, double);
  vtkGetVector4Macro(LonLatBox, double);
  ///@}

  ///@{
  /// Largest screen-space error of a drawn tile, pixels at ViewSize. Default 2, clamped to [0.25, 1000].
  vtkSetClampMacro(MaxScreenError, double, 0.25, 1000.0);
  vtkGetMacro(MaxScreenError, double);
  ///@}

  ///@{
  /// Tile cache budget, MiB. Default 768, clamped to [16, 1048576].
  vtkSetClampMacro(MemoryBudget, double, 16.0, 1048576.0);
  vtkGetMacro(MemoryBudget, double);
  ///@}

  ///@{
  /// Worker threads building tiles; 0 (default): the machine's cores. Clamped to [0, 64].
  vtkSetClampMacro(NumberOfThreads, int, 0, 64);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /// The view's camera, scene frame meters. Default 20 km above the origin looking down, north up.
  vtkSetVector3Macro(CameraPosition, double);
  vtkGetVector3Macro(CameraPosition, double);
  vtkSetVector3Macro(CameraFocalPoint, double);
  vtkGetVector3Macro(CameraFocalPoint, double);
  vtkSetVector3Macro(CameraViewUp, double);
  vtkGetVector3Macro(CameraViewUp, double);
  ///@}

  ///@{
  /// The camera's vertical view angle, degrees. Default 30, clamped to [1, 179].
  vtkSetClampMacro(ViewAngle, double, 1.0, 179.0);
  vtkGetMacro(ViewAngle, double);
  ///@}

  ///@{
  /// The view's size in pixels (the selection's screen). Default 1280 x 720; both must be positive.
  vtkSetVector2Macro(ViewSize, int);
  vtkGetVector2Macro(ViewSize, int);
  ///@}

  ///@{
  /// Statistics of the last execution: tiles selected and drawn, the tile cache (MiB).
  int GetNumberOfSelectedTiles() const;
  int GetNumberOfDrawnTiles() const;
  int GetDeepestDrawnZoom() const;
  double GetCacheMiB() const;
  ///@}

  /// The last execution's error (one line), empty after a success.
  const char* GetErrorMessage() const { return this->ErrorMessage.c_str(); }

protected:
  vtkMiniBayWorldSource();
  ~vtkMiniBayWorldSource() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkMiniBayWorldSource(const vtkMiniBayWorldSource&) = delete;
  void operator=(const vtkMiniBayWorldSource&) = delete;

  char* TileFolder = nullptr;
  char* LandFile = nullptr;
  double Origin[3];
  double LonLatBox[4] = { 0, 0, 0, 0 };
  double MaxScreenError = 2.0;
  double MemoryBudget = 768.0;
  int NumberOfThreads = 0;
  double CameraPosition[3] = { 0.0, 0.0, 20000.0 };
  double CameraFocalPoint[3] = { 0.0, 0.0, 0.0 };
  double CameraViewUp[3] = { 0.0, 1.0, 0.0 };
  double ViewAngle = 30.0;
  int ViewSize[2] = { 1280, 720 };
  std::string ErrorMessage;

  bool Fail(const std::string& message);
  bool CheckView();
  bool OpenWorld();
  std::string DataSignature() const;

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
