// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayUSGSDEM.h
 * @brief A strict reader of USGS "native" ASCII DEMs (Record A and B), no VTK.
 *
 * Reads the fixed 1024-byte-block layout of the USGS National Mapping
 * Program's DEM standard (Part 2, "Standards for Digital Elevation Models",
 * 1997): Record A (header) and one Record B per profile. Georeferencing comes
 * straight from the header and from each profile's own first-post
 * coordinates, in double precision. Elevations are returned in meters (feet
 * are converted); void posts are flagged, not drawn as pits.
 */
#ifndef MiniBayUSGSDEM_h
#define MiniBayUSGSDEM_h

#include <cstdint>
#include <string>
#include <vector>

namespace minibay
{
struct USGSDEMProfile
{
  int Row = 0;
  int Column = 0;
  double X = 0.0; ///< planimetric coordinate of the profile's first (southern) post
  double Y = 0.0;
  std::vector<double> Elevations; ///< meters; NaN for void posts
};

struct USGSDEM
{
  std::string FileName;
  std::string Name; ///< quadrangle name (Record A bytes 1-40)
  int Level = 0;
  int GroundSystem = 0; ///< 0 geographic, 1 UTM, 2 State Plane
  int Zone = 0;
  int PlanimetricUnits = 0; ///< 0 radians, 1 feet, 2 meters, 3 arc-seconds
  int ElevationUnits = 0;   ///< 1 feet, 2 meters
  int HorizontalDatum = 0;  ///< 0/blank or 1 NAD27, 2 WGS72, 3 WGS84, 4 NAD83
  double Corners[4][2] = {}; ///< SW, NW, NE, SE in planimetric units
  double MinElevation = 0.0; ///< meters
  double MaxElevation = 0.0;
  double Resolution[3] = { 0, 0, 0 }; ///< x, y (planimetric units), z (elevation units)
  int NumberOfProfiles = 0;
  int VoidPosts = 0;
  std::vector<USGSDEMProfile> Profiles;

  /// Datum name for the header's code (blank means NAD27 in old-format files).
  const char* DatumName() const;
};

/**
 * The largest DEM file read, in bytes: 256 MiB. A 7.5-minute quad is about
 * 1 MiB and a 1-degree DEM about 10 MiB; the limit is checked from the
 * file's size before anything is read.
 */
constexpr std::uint64_t MaxDEMFileSize = std::uint64_t(256) << 20;

/**
 * Read a DEM. On failure returns false and sets `error` to one line naming
 * the file and the field or byte offset at fault. Only a regular file of at
 * most MaxDEMFileSize is read (MiniBayInputFile.h: never a FIFO or a device).
 */
bool ReadUSGSDEM(const std::string& fileName, USGSDEM& dem, std::string& error);
}

#endif
