// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayDEMMosaic.h
 * @brief USGS DEM quads merged into one post grid, seams and voids filled (no VTK).
 *
 * The data core of vtkMiniBayTerrainSource. BuildDEMMosaic() puts the posts
 * of one or more parsed DEMs (MiniBayUSGSDEM) on their common UTM post grid:
 * a post shared by two quads (their common edge) is kept once, and the
 * largest difference between the two copies is reported. FillSeamGaps()
 * then marks gaps of one or two posts inside a column (where one quad's
 * profile ends a post short of the other's first post) as voids, and
 * FillVoids() fills voids from their valid neighbours, one ring per pass.
 * ReadDEMMosaic() does all of it from file names.
 *
 * Checks (each failure is one line naming the file and the field): every
 * DEM shares UTM zone, datum (NAD27, WGS84 or NAD83) and post spacing, every
 * profile starts on the post grid, and the grid holds at most
 * MosaicPostsPerPost times the posts present (and MaxMosaicPosts posts), so
 * scattered profiles (corrupt coordinates) are an error, not gigabytes of
 * empty grid.
 */
#ifndef MiniBayDEMMosaic_h
#define MiniBayDEMMosaic_h

#include "MiniBayGeodesy.h"
#include "MiniBayTerrainModule.h" // For export macro
#include "MiniBayUSGSDEM.h"

#include <cstddef>
#include <string>
#include <vector>

namespace minibay
{
struct DEMMosaic
{
  /// A post of the grid: no DEM has it, it has an elevation, or it is a void.
  enum PostState : unsigned char
  {
    NO_POST = 0,
    VALID_POST = 1,
    VOID_POST = 2
  };

  int Zone = 0;                                      ///< UTM zone (northern hemisphere)
  geodesy::Datum Datum = geodesy::Datum::NAD27;      ///< the DEMs' horizontal datum
  double Spacing[2] = { 0.0, 0.0 };                  ///< post spacing east, north (meters)
  long long IMin = 0, JMin = 0;                      ///< grid index of post (0, 0)
  long long NX = 0, NY = 0;                          ///< posts east, north
  std::vector<float> Elevation;                      ///< meters, NX * NY, row-major from the south
  std::vector<unsigned char> State;                  ///< PostState per post

  long long SharedPosts = 0;            ///< posts present in two DEMs
  double SharedPostMaxDifference = 0.0; ///< largest difference between the two copies (meters)
  long long SeamGapPosts = 0;           ///< posts added by FillSeamGaps
  long long FilledVoidPosts = 0;        ///< voids filled by FillVoids

  size_t Index(long long i, long long j) const { return static_cast<size_t>(j * this->NX + i); }
  /// UTM coordinates of post (i, j), meters.
  double Easting(long long i) const { return (i + this->IMin) * this->Spacing[0]; }
  double Northing(long long j) const { return (j + this->JMin) * this->Spacing[1]; }
};

/// Limits of the mosaic grid (see the file's description).
constexpr long long MosaicPostsPerPost = 4;
constexpr long long MaxMosaicPosts = 400000000LL;

/// The datum of a Record A datum code; false for codes without a shift (WGS72).
MINIBAYTERRAIN_EXPORT bool DEMDatum(int code, geodesy::Datum& datum);

/**
 * Merges the DEMs' posts into `mosaic` (its statistics reset). False with a
 * one-line `error` when the DEMs cannot share one grid.
 */
MINIBAYTERRAIN_EXPORT bool BuildDEMMosaic(
  const std::vector<const USGSDEM*>& dems, DEMMosaic& mosaic, std::string& error);

/// Marks gaps of one or two posts inside a column as voids (counted in SeamGapPosts).
MINIBAYTERRAIN_EXPORT void FillSeamGaps(DEMMosaic& mosaic);

/**
 * Fills voids with the mean of their valid 8-neighbours (at least 3 of
 * them), a ring at a time, at most maxPasses rings; voids left over stay
 * voids (holes in the surface).
 */
MINIBAYTERRAIN_EXPORT void FillVoids(DEMMosaic& mosaic, int maxPasses = 64);

/// Reads the files, then BuildDEMMosaic, FillSeamGaps and FillVoids.
MINIBAYTERRAIN_EXPORT bool ReadDEMMosaic(
  const std::vector<std::string>& fileNames, DEMMosaic& mosaic, std::string& error);
}

#endif
