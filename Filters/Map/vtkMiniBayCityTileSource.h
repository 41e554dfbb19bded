// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayCityTileSource
 * @brief   one Web Mercator tile of the city: its ground map, buildings and
 *          roads from a folder of vector tiles
 *
 * Input 0: the tile's terrain (vtkMiniBayTerrainTileSource, or any terrain
 * with the point arrays of vtkMiniBayTerrainSource), in the scene frame it
 * carries as field data (vtkMiniBayFrame; Origin where it carries none).
 * Tile (TileZ, TileX, TileY) is an XYZ tile (row 0 at the north), the
 * numbering of MiniBayTileKey.h and of the map tile folders. TileFolder is a
 * `DataZoom/x/y.pbf` folder of OpenMapTiles vector tiles (zoom 14).
 *
 * Outputs:
 * - port 0, the ground: the terrain painted by vtkMiniBayGroundMap, water
 *   from LandFile's land polygons (optional: without it the terrain's own
 *   `Water` flag stays) and the tiles' `water` layer, land cover from
 *   `landcover`; land colored by GroundColorMode (default TERRAIN_COLORS:
 *   the terrain's own colors with land cover mixed over them, so the city's
 *   ground joins the terrain beyond the vector tiles without a seam);
 * - port 1, the buildings: vtkMiniBayBuildings on the terrain; cell data
 *   `BuildingId` is the footprint's `SourceId` (vtkMiniBayMapLayerReader:
 *   its data tile and index there), the same whatever tile or level built
 *   it, and `Height` etc. as vtkMiniBayBuildings writes them;
 * - port 2, the roads: vtkMiniBayDrape ribbons on the terrain, sampled
 *   every 3 m at DataZoom and every quarter of the level's error (tile
 *   width / 256) at coarser levels.
 *
 * Levels. A tile at DataZoom reads its own data tile. A coarser tile reads
 * every data tile inside it (its bounds shrunk by 1e-9 degrees, so no
 * neighbour is opened) and keeps the buildings at least
 * MinimumBuildingHeight tall (0, the default: automatic, the level's
 * geometric error, the tile's ground width / 64, see
 * AutomaticMinimumBuildingHeight(); at DataZoom and deeper every building)
 * as the readers' attribute filter, and the road classes of RoadClasses
 * (empty, the default: AutomaticRoadClasses(), motorways and trunks at
 * zoom 10 and coarser, every class at DataZoom). A tile deeper than
 * DataZoom reads its ancestor's data tile with every feature cut to its
 * own bounds. Tiles coarser than DataZoom - 6 (more than 4096 data tiles)
 * draw no map layer but LandFile's water.
 *
 * Seams. The data tiles are clipped to their own extent, so every feature
 * piece belongs to one tile; a building cut by a tile edge is two pieces of
 * the same height attribute. The wall faces of a piece that lie on a data
 * tile's edge (or the edge of a tile deeper than DataZoom) are removed, and
 * a cut piece's roof is raised from its own base + height to the lowest
 * ground along its cut + height when that is higher: both pieces see the
 * same cut and the same ground along it, so their roofs meet at one level
 * without a wall or a crack between them. Each piece's walls still reach
 * down to its own lowest ground (vtkMiniBayBuildings's base), so none
 * floats; a cut piece can stand up to the ground's fall under it taller
 * than its height attribute.
 *
 * Missing data tiles are open water (not an error). A data tile that cannot
 * be read gives one warning naming its file and the rest of the tile is
 * built (GetWarnings() lists these lines). A TileFolder that is not a
 * folder, a tile key outside its level, or a LandFile that cannot be read
 * fails the request with one error. The sub-filters' own notes (a few
 * invalid footprints skipped in most data tiles) go to GetNotes(), not to
 * the output window. Instances share nothing: several may run at
 * once on different threads.
 *
 * Map data © OpenStreetMap contributors (ODbL): render it with that credit.
 *
 * @sa vtkMiniBayMapLayerReader, vtkMiniBayBuildings, vtkMiniBayDrape,
 * vtkMiniBayGroundMap, MiniBayTileKey.h
 */
#ifndef vtkMiniBayCityTileSource_h
#define vtkMiniBayCityTileSource_h

#include "MiniBayMapModule.h" // For export macro
#include "MiniBayMapParameters.h" // For the parameters' defaults and ranges
#include "vtkPolyDataAlgorithm.h"

#include <memory> // For std::unique_ptr
#include <string> // For std::string

class vtkStringArray;

class MINIBAYMAP_EXPORT vtkMiniBayCityTileSource : public vtkPolyDataAlgorithm
{
public:
  static vtkMiniBayCityTileSource* New();
  vtkTypeMacro(vtkMiniBayCityTileSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The output ports.
  enum Ports
  {
    GroundPort = 0,
    BuildingsPort = 1,
    RoadsPort = 2
  };

  ///@{
  /// The tile: zoom (default 14), column and row (default 0; each below 2^TileZ).
  vtkSetClampMacro(TileZ, int, minibay::CityTileParameters::TileZ.IntMin(),
    minibay::CityTileParameters::TileZ.IntMax());
  vtkGetMacro(TileZ, int);
  vtkSetClampMacro(TileX, int, minibay::CityTileParameters::TileX.IntMin(),
    minibay::CityTileParameters::TileX.IntMax());
  vtkGetMacro(TileX, int);
  vtkSetClampMacro(TileY, int, minibay::CityTileParameters::TileY.IntMin(),
    minibay::CityTileParameters::TileY.IntMax());
  vtkGetMacro(TileY, int);
  ///@}

  ///@{
  /// The vector-tile folder (DataZoom/x/y.pbf). Default empty (required).
  vtkSetStdStringFromCharMacro(TileFolder);
  vtkGetCharFromStdStringMacro(TileFolder);
  ///@}

  ///@{
  /// The folder's zoom. Default 14.
  vtkSetClampMacro(DataZoom, int, minibay::CityTileParameters::DataZoom.IntMin(),
    minibay::CityTileParameters::DataZoom.IntMax());
  vtkGetMacro(DataZoom, int);
  ///@}

  ///@{
  /// Land polygons (GeoJSON, e.g. GSHHG's). Default empty: the terrain's own water.
  vtkSetStdStringFromCharMacro(LandFile);
  vtkGetCharFromStdStringMacro(LandFile);
  ///@}

  ///@{
  /// Scene frame origin (lon, lat, alt) where the terrain carries none. Default vtkMiniBayFrame's.
  vtkSetVector3Macro(Origin, double);
  vtkGetVector3Macro(Origin, double);
  ///@}

  ///@{
  /// Shortest building kept (m). Default 0: automatic (AutomaticMinimumBuildingHeight).
  vtkSetClampMacro(MinimumBuildingHeight, double,
    minibay::CityTileParameters::MinimumBuildingHeight.Min,
    minibay::CityTileParameters::MinimumBuildingHeight.Max);
  vtkGetMacro(MinimumBuildingHeight, double);
  ///@}

  ///@{
  /**
   * The ground's land colors: vtkMiniBayGroundMap::LandColorMode of port 0.
   * Default vtkMiniBayGroundMap::TERRAIN_COLORS (the terrain's colors, land
   * cover mixed over them); LAND_COLOR paints land the map's flat color.
   */
  vtkSetClampMacro(GroundColorMode, int, minibay::CityTileParameters::GroundColorMode.IntMin(),
    minibay::CityTileParameters::GroundColorMode.IntMax());
  vtkGetMacro(GroundColorMode, int);
  ///@}

  ///@{
  /**
   * Width (m) over which land cover's tint fades out toward the edge of the
   * vector tiles (TERRAIN_COLORS only): a land cover post d m from the
   * nearest missing neighbouring data tile gets min(1, d / width) of the
   * ground map's tint over the terrain's color (the terrain's own color at
   * the edge), so the land cover ends without a straight line where the
   * data does. 0: no fade. Default 1000 m, at most 1500 m (only the 8 data
   * tiles around a post's own are looked at).
   */
  vtkSetClampMacro(CoverageFadeWidth, double, minibay::CityTileParameters::CoverageFadeWidth.Min,
    minibay::CityTileParameters::CoverageFadeWidth.Max);
  vtkGetMacro(CoverageFadeWidth, double);
  ///@}

  ///@{
  /// Comma-separated road classes kept. Default empty: automatic (AutomaticRoadClasses).
  vtkSetStdStringFromCharMacro(RoadClasses);
  vtkGetCharFromStdStringMacro(RoadClasses);
  ///@}

  /**
   * The automatic building rule of tile (z, y) over data of `dataZoom`: 0 at
   * dataZoom and deeper, else the tile's ground width at its middle row
   * (2 pi 6371008.8 m cos(lat) / 2^z) / 64 (m).
   */
  static double AutomaticMinimumBuildingHeight(int z, int y, int dataZoom);
  /// The automatic road classes of zoom z (comma-separated; empty: every class).
  static std::string AutomaticRoadClasses(int z, int dataZoom);

  ///@{
  /// The last run: the building rule used (m), data tiles read and left out
  /// as unreadable, buildings, road ribbons, cut walls removed.
  vtkGetMacro(UsedMinimumBuildingHeight, double);
  vtkGetMacro(NumberOfDataTiles, int);
  vtkGetMacro(NumberOfBadTiles, int);
  vtkGetMacro(NumberOfBuildings, vtkIdType);
  vtkGetMacro(NumberOfRoads, vtkIdType);
  vtkGetMacro(NumberOfCutWalls, vtkIdType);
  ///@}

  /// The warnings of the last run (a data tile left out), one line each, as printed.
  void GetWarnings(vtkStringArray* warnings) const;
  /// The sub-filters' notes of the last run (invalid footprints skipped...), one line each.
  void GetNotes(vtkStringArray* notes) const;

protected:
  vtkMiniBayCityTileSource();
  ~vtkMiniBayCityTileSource() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int TileZ = minibay::CityTileParameters::TileZ.IntDefault();
  int TileX = 0;
  int TileY = 0;
  int DataZoom = minibay::CityTileParameters::DataZoom.IntDefault();
  std::string TileFolder;
  std::string LandFile;
  double Origin[3];
  double MinimumBuildingHeight = minibay::CityTileParameters::MinimumBuildingHeight.Default;
  std::string RoadClasses;
  int GroundColorMode = minibay::CityTileParameters::GroundColorMode.IntDefault();
  double CoverageFadeWidth = minibay::CityTileParameters::CoverageFadeWidth.Default;

  double UsedMinimumBuildingHeight = 0.0;
  int NumberOfDataTiles = 0;
  int NumberOfBadTiles = 0;
  vtkIdType NumberOfBuildings = 0;
  vtkIdType NumberOfRoads = 0;
  vtkIdType NumberOfCutWalls = 0;

private:
  vtkMiniBayCityTileSource(const vtkMiniBayCityTileSource&) = delete;
  void operator=(const vtkMiniBayCityTileSource&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Impl;
  struct TileRequest;
  bool PlanRequest(vtkPolyData* terrain, TileRequest& request, std::string& error);
  bool ReadLayers(const TileRequest& request, std::string& error);
  bool BuildLayers(const TileRequest& request, vtkPolyData* terrain, vtkPolyData* ground,
    vtkPolyData* buildings, vtkPolyData* roads, std::string& error);
  void FadeCoverAtCoverageEdge(const TileRequest& request, vtkPolyData* terrain, vtkPolyData* ground);
};

#endif
