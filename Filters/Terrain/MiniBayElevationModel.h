// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayElevationModel.h
 * @brief Terrain heights at any lon/lat from several elevation rasters, the
 * finer one winning where they overlap and blended across its edge.
 *
 * A source is any raster GDAL opens with a coordinate system (SRTM `.hgt`,
 * GeoTIFF, VRT, ...) or a USGS native ASCII DEM (`.dem`, read with
 * MiniBayUSGSDEM.h's parser and georeferenced as vtkMiniBayTerrainSource
 * does, so the quads keep their measured accuracy). Each source is read
 * whole into memory once (at most MaxPostsPerSource posts) and sampled
 * bilinearly on its own post grid, after mapping WGS84 lon/lat into the
 * source's coordinate system (PROJ through GDAL/OGR for rasters,
 * GeographicLib for the DEMs).
 *
 * Where several sources cover a point, the finest (smallest post spacing)
 * wins; within FeatherWidth of its edge (its valid area's edge: the raster's
 * border or the start of its voids) its weight falls smoothly to zero, so
 * the coarser source takes over without a step. No-data posts, NaN and
 * heights outside [-500, 9000] m are voids: they take no weight.
 *
 * Height() is const and thread-safe (the tiles are built on worker threads).
 *
 * Errors (a file missing or unreadable, no coordinate system, too large,
 * no valid post) throw std::runtime_error with one line naming the file.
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
  /// A source's file name, post spacing (meters, at its centre) and lon/lat box (west, south, east, north).
  const std::string& GetSourceFileName(int i) const;
  double GetSourceSpacing(int i) const;
  void GetSourceBox(int i, double box[4]) const;

  /// Width of the blend across a finer source's edge, meters. Default 1000; clamped to [0, 1e5].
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
   * points stay as they are (VerticesNear still lists them).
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
