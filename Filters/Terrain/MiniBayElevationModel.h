// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayElevationModel.h
 * @brief Terrain heights at any lon/lat from several elevation rasters, the
 * finer one winning where they overlap and blended across its edge.
 *
 * A source is any raster GDAL opens with a coordinate system (SRTM `.hgt`,
 * GeoTIFF, VRT, ...; band 1) or a USGS native ASCII DEM (`.dem`, read with
 * MiniBayUSGSDEM.h's parser and georeferenced as vtkMiniBayTerrainSource
 * does, so the quads keep their measured accuracy). DEMs that share a UTM
 * grid (zone, datum, spacing) join one mosaic source (MiniBayDEMMosaic.h),
 * so the quads' common edge is seamless and not feathered. Each source is
 * read whole into memory once (at most MaxPostsPerSource posts, checked
 * before reading) and sampled bilinearly on its own post grid (posts at the
 * pixels' centres), after mapping WGS84 lon/lat into the source's
 * coordinate system: none for geographic WGS84 rasters (SRTM), an
 * OGRCoordinateTransformation (PROJ, traditional GIS axis order, one per
 * source behind a mutex) for other rasters, MiniBayGeodesy (datum shift,
 * UTM) for the DEMs.
 *
 * Blend: sources are ordered finest (smallest post spacing) first. A
 * source's weight at a point is smoothstep(d / FeatherWidth), d the
 * distance in meters from its valid area's edge (a chamfer distance over
 * its posts, interpolated bilinearly), and
 * h = w1 h1 + (1 - w1) (w2 h2 + (1 - w2) (...)), divided by the total weight
 * 1 - (1 - w1)(1 - w2)... so that where only one source reaches, it answers
 * alone up to its edge. The valid area ends at voids and one post beyond
 * the raster's border (the border posts are extended that far, their
 * weight falling to zero): two rasters that share their border posts (the
 * SRTM tiles, whose copies of the shared posts differ by up to 1 m) overlap
 * by a post either side and blend there without a step. No-data posts, NaN
 * and heights outside [-500, 9000] m are voids: they take no weight. A
 * FeatherWidth of 0 switches hard: the finest source covering a point wins.
 *
 * Height() is const and thread-safe (the tiles are built on worker threads).
 *
 * Errors (a file missing or unreadable, no coordinate system or
 * geotransform, too large, no valid post) throw std::runtime_error with one
 * line naming the file; the model is then unchanged.
 */
#ifndef MiniBayElevationModel_h
#define MiniBayElevationModel_h

#include "MiniBayTerrainModule.h" // For export macro

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

class vtkDataObject;

namespace minibay
{
class MINIBAYTERRAIN_EXPORT ElevationModel
{
public:
  ElevationModel();
  ~ElevationModel();
  ElevationModel(const ElevationModel&) = delete;
  ElevationModel& operator=(const ElevationModel&) = delete;

  /// Largest source, in posts (about 400 MB of floats).
  static constexpr std::size_t MaxPostsPerSource = 100000000;

  /// Add a source (see the file's description). Throws std::runtime_error naming the file.
  void AddFile(const std::string& fileName);
  int GetNumberOfSources() const;
  /// A source's file name (a DEM mosaic's first file), post spacing (meters, at its
  /// centre, the larger axis) and lon/lat box (west, south, east, north) of its posts.
  /// Sources are numbered in blend order: finest first.
  const std::string& GetSourceFileName(int i) const;
  double GetSourceSpacing(int i) const;
  void GetSourceBox(int i, double box[4]) const;

  /// Width of the blend across a finer source's edge, meters. Default 1000; clamped to [0, 1e5] (NaN: 0).
  void SetFeatherWidth(double meters);
  double GetFeatherWidth() const;

  /// Height in meters above sea level at WGS84 (lon, lat); false where no source has a valid post.
  bool Height(double lon, double lat, double& height) const;
  /// Post spacing of the finest source with weight at (lon, lat), meters; 0 where none covers it.
  double Resolution(double lon, double lat) const;
  /// Union of the sources' boxes (west, south, east, north); all zero when empty.
  void GetBox(double box[4]) const;
  /// Memory the sources hold, bytes.
  std::size_t GetMemorySize() const;

  /**
   * Attach a shared model to a data object (a terrain polydata travelling on
   * a terrain port): MiniBayTerrainProbe::For() then answers heights from
   * the model itself instead of the polydata's triangles. The polydata's own
   * points stay as they are (VerticesNear still lists them). The field data
   * (an int array `MiniBayElevationModel`) holds an id in a process-wide
   * registry of weak references: the stamp does not keep the model alive,
   * and FromFieldData returns null once every owner (the tile sources, the
   * world) has let it go.
   */
  static void StampFieldData(vtkDataObject* data, const std::shared_ptr<const ElevationModel>& model);
  /// The model stamped on `data`, or null.
  static std::shared_ptr<const ElevationModel> FromFieldData(vtkDataObject* data);

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};
}

#endif
