// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayWorld
 * @brief   the whole Bay as streamed tiles: keeps a renderer's tile actors
 *          at the level of detail its view asks for
 *
 * The world is a Web Mercator quadtree (MiniBayTileKey.h) over LonLatBox.
 * Each tile holds the terrain (vtkMiniBayTerrainTileSource over the
 * elevation model of the terrain files, MiniBayElevationModel.h) painted
 * with the map's land, water and land cover, the buildings and the roads
 * (vtkMiniBayCityTileSource over TileFolder); a layer is empty where the
 * world has no data for it.
 *
 * Update(renderer) selects the tiles the renderer's active camera needs
 * (MiniBayTileSelection.h: every drawn tile at most MaxScreenError pixels
 * off, at the viewport's size), asks the tile cache (MiniBayTileCache.h:
 * worker threads, MemoryBudget, least recently used dropped first) for
 * them and shows one actor per layer of each tile ChooseDrawn picks: a tile
 * still being built is stood in for by its parent, so an interactive frame
 * never waits. With WaitForTiles on, Update() first waits for every tile the
 * view needs, so a still frame is complete and the same on every run
 * (`minibay render`, test images). AttachTo() calls Update() at the start
 * of every render of a renderer.
 *
 * GetGround() is a coarse mesh of the whole world carrying the elevation
 * model (ElevationModel::StampFieldData): connected to the terrain ports of
 * the ground-clamping filters, it makes them clamp to the full-detail
 * terrain everywhere (MiniBayTerrainProbe).
 *
 * @sa vtkMiniBayTerrainTileSource, vtkMiniBayCityTileSource,
 * MiniBayTileSelection.h, MiniBayTileCache.h
 */
#ifndef vtkMiniBayWorld_h
#define vtkMiniBayWorld_h

#include "MiniBayTileKey.h"     // For the drawn tiles
#include "MiniBayWorldModule.h" // For export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // For the actor factory

#include <functional> // For the actor factory
#include <memory>     // For std::unique_ptr
#include <string>     // For warnings
#include <vector>     // For warnings

class vtkActor;
class vtkPolyData;
class vtkPropCollection;
class vtkRenderer;

namespace minibay
{
class ElevationModel;
struct TileErrorModel;
struct TileView;
}

class MINIBAYWORLD_EXPORT vtkMiniBayWorld : public vtkObject
{
public:
  static vtkMiniBayWorld* New();
  vtkTypeMacro(vtkMiniBayWorld, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The layers of a tile.
  enum Layer
  {
    GroundLayer = 0,
    BuildingsLayer = 1,
    RoadsLayer = 2,
    NumberOfLayers = 3
  };

  ///@{
  /// Elevation sources (any raster GDAL reads, or USGS .dem), finest wins.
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
  /// Land polygons (e.g. the GSHHG shoreline) deciding water inside their extent; empty (default): the terrain's own.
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
  /// Largest screen-space error of a drawn tile, pixels at the viewport's size. Default 2, clamped to [0.25, 1000].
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
  /// Still frames: Update() waits for every tile the view needs. Default off.
  vtkSetMacro(WaitForTiles, bool);
  vtkGetMacro(WaitForTiles, bool);
  vtkBooleanMacro(WaitForTiles, bool);
  ///@}

  /**
   * Makes a tile layer's actor (C++ only): the scene's styles and materials.
   * Default: a plain actor, the ground in its TerrainColors.
   */
  using ActorFactory = std::function<vtkSmartPointer<vtkActor>(int layer, vtkPolyData* data)>;
  void SetActorFactory(ActorFactory factory);

  /// Open the sources; false with a one-line message naming the file when one cannot be used.
  bool Initialize(std::string* error);
  /// Initialize() for the wrappers: the message is reported as an error and kept in GetInitializeError().
  bool Initialize();
  /// The last Initialize()'s message; empty after a success.
  const char* GetInitializeError() const;

  /// Select, load and show the tiles for `renderer`'s active camera (see the class description).
  void Update(vtkRenderer* renderer);
  /**
   * Call Update() at the start of every render of `renderer` (its
   * StartEvent, before it gathers its props; one renderer at a time). The
   * clipping range stays the caller's: it was set before the tiles of this
   * frame were shown.
   */
  void AttachTo(vtkRenderer* renderer);
  void Detach();

  /// Tiles built since the last call (a viewer renders again when true).
  bool TakeNewTiles();
  /// Warnings (a broken tile or file, one line each) not taken yet.
  std::vector<std::string> TakeWarnings();

  /// A coarse mesh of the world carrying the elevation model (see the class description); null before Initialize().
  vtkPolyData* GetGround();
  /// The elevation model (C++ only); null before Initialize().
  std::shared_ptr<const minibay::ElevationModel> GetElevationModel() const;

  /// The tile actors shown by the last Update(), appended to `props`.
  void GetShownActors(vtkPropCollection* props) const;

  ///@{
  /// Statistics of the last Update().
  int GetNumberOfSelectedTiles() const;
  int GetNumberOfDrawnTiles() const;
  long long GetNumberOfDrawnTriangles() const;
  double GetCacheMiB() const;
  double GetPeakCacheMiB() const;
  int GetNumberOfQueuedTiles() const;
  /// Tiles built, and dropped for the budget, since Initialize().
  long long GetNumberOfBuiltTiles() const;
  long long GetNumberOfDroppedTiles() const;
  /// Memory of the built tiles the last Update() asked for (the cache may exceed its budget by it), MiB.
  double GetFrameMiB() const;
  ///@}

  ///@{
  /// The tiles the last Update() selected and drew, and the selection's error model (C++ only; null before Initialize()).
  std::vector<minibay::TileKey> GetSelectedTiles() const;
  std::vector<minibay::TileKey> GetDrawnTiles() const;
  const minibay::TileErrorModel* GetErrorModel() const;
  ///@}

protected:
  vtkMiniBayWorld();
  ~vtkMiniBayWorld() override;

private:
  vtkMiniBayWorld(const vtkMiniBayWorld&) = delete;
  void operator=(const vtkMiniBayWorld&) = delete;

  char* TileFolder = nullptr;
  char* LandFile = nullptr;
  double Origin[3];
  double LonLatBox[4] = { 0, 0, 0, 0 };
  double MaxScreenError = 2.0;
  double MemoryBudget = 768.0;
  int NumberOfThreads = 0;
  bool WaitForTiles = false;

  bool Open(std::string& message);
  void OpenTiles(const std::shared_ptr<minibay::ElevationModel>& model, const double box[4]);
  minibay::TileView MakeView(vtkRenderer* renderer) const;
  double Priority(const minibay::TileView& view, const minibay::TileKey& key) const;
  void ShowTiles(const std::vector<minibay::TileKey>& drawn);

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
