// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayMapLayerReader
 * @brief   one layer of a map (GeoJSON or a folder of vector tiles) in the scene frame
 *
 * Reads the points, lines and polygons of one vector layer through GDAL/OGR
 * and maps them to the MiniBay scene frame (Web Mercator scaled to meters at
 * Origin, Z = 0: drape or extrude them on the terrain downstream).
 *
 * FileName is either
 * - a vector file OGR reads (GeoJSON `.geojson`/`.json`; a `.gz` is read
 *   through `/vsigzip/`), any CRS (transformed to WGS84), or
 * - a folder of Mapbox Vector Tiles `Zoom/x/y.pbf` (XYZ scheme, OpenMapTiles
 *   layers): only the tiles that LonLatBox covers are opened (missing tiles
 *   are open water, and so are empty, 0-byte, ones: a valid tile without
 *   layers), each with GDAL's MVT driver clipping to its tile's own
 *   extent, so a feature in a tile's buffer is never read twice.
 *
 * LayerName selects the layer (default: the file's first; required for a
 * tile folder). AttributeFilter is an OGR SQL WHERE clause (for instance
 * `class IN ('primary','secondary')`), empty for all features. LonLatBox
 * (west, south, east, north, degrees) keeps the features whose extent meets
 * it (all zero, the default: the whole file; required for tiles).
 *
 * Output: vertices (points), lines and polygons. A polygon is one polygon
 * cell per ring (the outer ring, then its holes), so holes and multipolygons
 * survive: cell data `FeatureId` (the feature's index in the output),
 * `PartId` (the polygon within a multipolygon) and `RingId` (0 outer, 1.. holes)
 * say how rings belong together. Every attribute of the layer becomes a cell
 * array: numbers as double (NaN where a feature has no value), text as a
 * vtkStringArray. The frame travels as field data (vtkMiniBayFrame), and
 * so does the layer's name (LayerNameFieldName(), the OGR layer read).
 *
 * Requirements on the input, each checked before GDAL reads anything (an
 * input that fails one fails the request with one error line naming the
 * file):
 * - the file, every tile and `metadata.json` are regular files (a FIFO would
 *   block GDAL forever, a device such as /dev/zero never ends);
 * - a vector file is at most 2 GiB, and a `.gz` inflates to at most 2 GiB
 *   (checked by one streaming pass): OGR and the output hold every feature
 *   in memory, about three times the text's size, and the largest layer of
 *   the San Francisco data is about 100 MB;
 * - a vector file is read by OGR's GeoJSON or GeoJSONSeq driver only: their
 *   data is the one file, where other formats (Shapefile sidecars, OGR VRT)
 *   would open files that were never checked;
 * - a tile is at most 16 MiB and, when gzip-compressed, inflates to at most
 *   64 MiB (MVT tiles are usually under 500 KiB; the largest here is
 *   0.7 MiB); GDAL reads a checked copy in memory, never the file itself;
 * - `metadata.json` is at most 64 MiB (minibay::TextFileLimit);
 * - LonLatBox covers at most 4096 tiles at Zoom (64 × 64, about 150 km at
 *   zoom 14), so a world-wide box cannot become 2^28 file lookups.
 *
 * Bad input: a missing file, a file GDAL cannot read, an unknown layer or a
 * bad AttributeFilter fails the request with one error naming the file and
 * layer, with GDAL's reason in words ("x.geojson: cannot open as a map layer
 * (GDAL: ...)"); GDAL itself prints nothing. Bad features (no geometry; non-finite coordinates; a line of fewer
 * than 2 points; a ring that is not closed, has fewer than 3 distinct points
 * or intersects itself) are skipped, counted in NumberOfSkippedFeatures and
 * reported in one warning.
 *
 * Options for tiled worlds, all off by default:
 * - SkipBadTiles: a tile that cannot be read or opened is left out with one
 *   warning per read naming it (GetBadTiles()) instead of failing the read;
 * - AddSourceIds: cell array `SourceId` (vtkIdType), the same for a feature
 *   whichever box or filter read it: for a tile folder of Zoom <= 19,
 *   (x * 2^Zoom + y) * 2^24 + the feature's index in its tile (GDAL's FID,
 *   counted before any filter), else the feature's FID (-1 where it is
 *   2^24 or more in a tile);
 * - ClipToBox: each feature is cut to LonLatBox (GEOS through OGR), keeping
 *   the parts of its own dimension (a polygon touching the box's edge adds
 *   no line), so that features cut by adjacent boxes never overlap.
 *
 * Map data © OpenStreetMap contributors (ODbL): render it with that credit.
 *
 * @sa vtkMiniBayBuildings, vtkMiniBayDrape, vtkMiniBayGroundMap
 */
#ifndef vtkMiniBayMapLayerReader_h
#define vtkMiniBayMapLayerReader_h

#include "MiniBayMapModule.h" // For export macro
#include "MiniBayMapParameters.h" // For the parameters' defaults and ranges
#include "vtkPolyDataAlgorithm.h"

#include <string> // For std::string
#include <vector> // For std::vector

class vtkStringArray;

class MINIBAYMAP_EXPORT vtkMiniBayMapLayerReader : public vtkPolyDataAlgorithm
{
public:
  static vtkMiniBayMapLayerReader* New();
  vtkTypeMacro(vtkMiniBayMapLayerReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The vector file, or the root of a z/x/y.pbf tile folder. Default empty.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /// The layer to read. Default empty: the file's first layer.
  vtkSetStdStringFromCharMacro(LayerName);
  vtkGetCharFromStdStringMacro(LayerName);
  ///@}

  ///@{
  /// OGR SQL WHERE clause on the attributes. Default empty (every feature).
  vtkSetStdStringFromCharMacro(AttributeFilter);
  vtkGetCharFromStdStringMacro(AttributeFilter);
  ///@}

  ///@{
  /// Lon/lat box: west, south, east, north (degrees). Default all 0: no box.
  vtkSetVector4Macro(LonLatBox, double);
  vtkGetVector4Macro(LonLatBox, double);
  ///@}

  ///@{
  /// Zoom level of a tile folder. Default 14.
  vtkSetClampMacro(Zoom, int, minibay::MapLayerParameters::Zoom.IntMin(),
    minibay::MapLayerParameters::Zoom.IntMax());
  vtkGetMacro(Zoom, int);
  ///@}

  ///@{
  /// Scene frame origin (lon, lat, alt). Default vtkMiniBayFrame's default.
  vtkSetVector3Macro(Origin, double);
  vtkGetVector3Macro(Origin, double);
  ///@}

  ///@{
  /// Leave out tiles that cannot be read (with a warning) instead of failing. Default off.
  vtkSetMacro(SkipBadTiles, bool);
  vtkGetMacro(SkipBadTiles, bool);
  vtkBooleanMacro(SkipBadTiles, bool);
  ///@}

  ///@{
  /// Add the cell array `SourceId` (see the class description). Default off.
  vtkSetMacro(AddSourceIds, bool);
  vtkGetMacro(AddSourceIds, bool);
  vtkBooleanMacro(AddSourceIds, bool);
  ///@}

  ///@{
  /// Cut every feature to LonLatBox. Default off.
  vtkSetMacro(ClipToBox, bool);
  vtkGetMacro(ClipToBox, bool);
  vtkBooleanMacro(ClipToBox, bool);
  ///@}

  ///@{
  /// Counts of the last read: features output, features skipped as invalid,
  /// tiles opened, tiles left out as unreadable (SkipBadTiles).
  vtkGetMacro(NumberOfFeatures, vtkIdType);
  vtkGetMacro(NumberOfSkippedFeatures, vtkIdType);
  vtkGetMacro(NumberOfTiles, int);
  vtkGetMacro(NumberOfBadTiles, int);
  ///@}

  /// The tiles left out by the last read, one line each: "path: reason".
  void GetBadTiles(vtkStringArray* lines) const;

  /// The output's field array (one string) naming the layer read, e.g.
  /// `place`: vtkMiniBayMapLabels picks its rules by it.
  static const char* LayerNameFieldName() { return "LayerName"; }

protected:
  vtkMiniBayMapLayerReader();
  ~vtkMiniBayMapLayerReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;
  std::string LayerName;
  std::string AttributeFilter;
  double LonLatBox[4] = { 0, 0, 0, 0 };
  int Zoom = minibay::MapLayerParameters::Zoom.IntDefault();
  double Origin[3];
  vtkIdType NumberOfFeatures = 0;
  vtkIdType NumberOfSkippedFeatures = 0;
  int NumberOfTiles = 0;
  bool SkipBadTiles = false;
  bool AddSourceIds = false;
  bool ClipToBox = false;
  int NumberOfBadTiles = 0;
  std::vector<std::string> BadTiles;

private:
  vtkMiniBayMapLayerReader(const vtkMiniBayMapLayerReader&) = delete;
  void operator=(const vtkMiniBayMapLayerReader&) = delete;
};

#endif
