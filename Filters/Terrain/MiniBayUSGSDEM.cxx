// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayUSGSDEM.h"

#include <MiniBayInputFile.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

namespace minibay
{
namespace
{
constexpr std::size_t BlockSize = 1024;
constexpr double FeetToMeters = 0.3048;

class Cursor
{
public:
  Cursor(const std::string& data, const std::string& file)
    : Data(data)
    , File(file)
  {
  }

  // A fixed-width field [offset, offset + width) as trimmed text.
  bool Field(std::size_t offset, std::size_t width, std::string& out) const
  {
    if (offset + width > this->Data.size())
    {
      return false;
    }
    out.assign(this->Data, offset, width);
    const auto b = out.find_first_not_of(' ');
    if (b == std::string::npos)
    {
      out.clear();
      return true;
    }
    out = out.substr(b, out.find_last_not_of(' ') - b + 1);
    return true;
  }

  bool Int(std::size_t offset, std::size_t width, int& value, const char* what,
    std::string& error, bool blankIsZero = false) const
  {
    std::string s;
    if (!this->Field(offset, width, s))
    {
      error = this->Where(offset, what) + " lies past the end of the file (truncated)";
      return false;
    }
    if (s.empty() && blankIsZero)
    {
      value = 0;
      return true;
    }
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(s.c_str(), &end, 10);
    if (s.empty() || *end != '\0' || errno != 0)
    {
      error = this->Where(offset, what) + " is not an integer: '" + s + "'";
      return false;
    }
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    {
      error = this->Where(offset, what) + " is out of range: '" + s + "'";
      return false;
    }
    value = static_cast<int>(v);
    return true;
  }

  bool Real(std::size_t offset, std::size_t width, double& value, const char* what,
    std::string& error) const
  {
    std::string s;
    if (!this->Field(offset, width, s))
    {
      error = this->Where(offset, what) + " lies past the end of the file (truncated)";
      return false;
    }
    for (char& c : s)
    {
      if (c == 'D' || c == 'd')
      {
        c = 'E';
      }
    }
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || errno != 0 || !std::isfinite(v))
    {
      error = this->Where(offset, what) + " is not a number: '" + s + "'";
      return false;
    }
    value = v;
    return true;
  }

  std::string Where(std::size_t offset, const char* what) const
  {
    std::ostringstream s;
    s << this->File << ": " << what << " (byte " << offset + 1 << ")";
    return s.str();
  }

  const std::string& Data;
  const std::string& File;
};
}

const char* USGSDEM::DatumName() const
{
  switch (this->HorizontalDatum)
  {
    case 0:
    case 1:
      return "NAD27";
    case 2:
      return "WGS72";
    case 3:
      return "WGS84";
    case 4:
      return "NAD83";
    default:
      return "unknown";
  }
}

// Where a UTM coordinate may lie (northern hemisphere, meters): beyond
// these a file is corrupt, and the mosaic's post indices stay far from
// overflowing (|coordinate / MinSpacing| < 1e9).
constexpr double MaxEasting = 1.0e6;
constexpr double MaxNorthing = 1.0e7;
constexpr double MinSpacing = 0.01; // meters
constexpr double MaxSpacing = 1.0e5;

bool InRange(double v, double lo, double hi)
{
  return v >= lo && v <= hi;
}

namespace
{
/// Meters per elevation unit of the file.
double ElevationToMeters(const USGSDEM& dem)
{
  return dem.ElevationUnits == 1 ? FeetToMeters : 1.0;
}

/// Record A's codes: level, UTM zone, units, sides (only UTM in meters).
bool ReadRecordACodes(const Cursor& c, const std::string& fileName, USGSDEM& dem, std::string& error)
{
  int sides = 0;
  if (!c.Int(144, 6, dem.Level, "Record A DEM level code", error) ||
    !c.Int(156, 6, dem.GroundSystem, "Record A ground planimetric reference system", error) ||
    !c.Int(162, 6, dem.Zone, "Record A zone", error) ||
    !c.Int(528, 6, dem.PlanimetricUnits, "Record A planimetric units", error) ||
    !c.Int(534, 6, dem.ElevationUnits, "Record A elevation units", error) ||
    !c.Int(540, 6, sides, "Record A number of sides", error))
  {
    return false;
  }
  if (dem.GroundSystem != 1)
  {
    static const char* systems[] = { "geographic (arc-seconds)", "UTM", "State Plane" };
    const std::string sys = dem.GroundSystem >= 0 && dem.GroundSystem <= 2
      ? systems[dem.GroundSystem]
      : "code " + std::to_string(dem.GroundSystem);
    error = fileName + ": Record A ground planimetric reference system is " + sys +
      ": only UTM (code 1) is supported";
    return false;
  }
  if (dem.Zone < 1 || dem.Zone > 60)
  {
    error = fileName + ": Record A UTM zone " + std::to_string(dem.Zone) + " is outside 1-60";
    return false;
  }
  if (dem.PlanimetricUnits != 2)
  {
    error = fileName + ": Record A planimetric units code " +
      std::to_string(dem.PlanimetricUnits) + ": only meters (code 2) are supported for UTM";
    return false;
  }
  if (dem.ElevationUnits != 1 && dem.ElevationUnits != 2)
  {
    error = fileName + ": Record A elevation units code " + std::to_string(dem.ElevationUnits) +
      " is neither feet (1) nor meters (2)";
    return false;
  }
  if (sides != 4)
  {
    error = fileName + ": Record A has " + std::to_string(sides) + " sides, expected 4";
    return false;
  }
  return true;
}

/// Record A's geometry: corners, elevation range, resolution, profiles, datum.
bool ReadRecordAGeometry(const Cursor& c, const std::string& fileName, USGSDEM& dem, std::string& error)
{
  for (int k = 0; k < 4; ++k)
  {
    if (!c.Real(546 + 48 * k, 24, dem.Corners[k][0], "Record A corner easting", error) ||
      !c.Real(570 + 48 * k, 24, dem.Corners[k][1], "Record A corner northing", error))
    {
      return false;
    }
    if (!InRange(dem.Corners[k][0], 0.0, MaxEasting) ||
      !InRange(dem.Corners[k][1], 0.0, MaxNorthing))
    {
      std::ostringstream s;
      s << c.Where(546 + 48 * k, "Record A corner") << " (" << dem.Corners[k][0] << ", "
        << dem.Corners[k][1] << ") lies outside UTM's easting 0-" << MaxEasting
        << " m, northing 0-" << MaxNorthing << " m";
      error = s.str();
      return false;
    }
  }
  const double zToMeters = ElevationToMeters(dem);
  if (!c.Real(738, 24, dem.MinElevation, "Record A minimum elevation", error) ||
    !c.Real(762, 24, dem.MaxElevation, "Record A maximum elevation", error))
  {
    return false;
  }
  dem.MinElevation *= zToMeters;
  dem.MaxElevation *= zToMeters;
  for (int k = 0; k < 3; ++k)
  {
    if (!c.Real(816 + 12 * k, 12, dem.Resolution[k], "Record A spatial resolution", error))
    {
      return false;
    }
    if (!(dem.Resolution[k] > 0.0))
    {
      error = c.Where(816 + 12 * k, "Record A spatial resolution") + " must be positive";
      return false;
    }
    if (k < 2 && !InRange(dem.Resolution[k], MinSpacing, MaxSpacing))
    {
      std::ostringstream s;
      s << c.Where(816 + 12 * k, "Record A spatial resolution") << " " << dem.Resolution[k]
        << " m is outside " << MinSpacing << "-" << MaxSpacing << " m";
      error = s.str();
      return false;
    }
  }
  int rows = 0;
  if (!c.Int(852, 6, rows, "Record A number of rows", error) ||
    !c.Int(858, 6, dem.NumberOfProfiles, "Record A number of columns (profiles)", error))
  {
    return false;
  }
  if (dem.NumberOfProfiles < 2 || dem.NumberOfProfiles > 100000)
  {
    error = c.Where(858, "Record A number of profiles") + " is " +
      std::to_string(dem.NumberOfProfiles) + ": expected 2 to 100000";
    return false;
  }
  // Old-format headers leave the horizontal datum blank: NAD27 by default.
  if (!c.Int(890, 2, dem.HorizontalDatum, "Record A horizontal datum", error, true))
  {
    return false;
  }
  if (dem.HorizontalDatum < 0 || dem.HorizontalDatum > 4)
  {
    error = fileName + ": Record A horizontal datum code " +
      std::to_string(dem.HorizontalDatum) + " is not supported (NAD27, WGS72, WGS84, NAD83 are)";
    return false;
  }

  return true;
}

/// A Record B profile's header (at byte `base`), checked.
bool ReadProfileHeader(const Cursor& c, std::size_t base, const std::string& w, USGSDEMProfile& prof,
  int& m, double& datum, std::string& error)
{
  int n = 0;
  double pmin = 0.0, pmax = 0.0;
  if (!c.Int(base, 6, prof.Row, (w + " row").c_str(), error) ||
    !c.Int(base + 6, 6, prof.Column, (w + " column").c_str(), error) ||
    !c.Int(base + 12, 6, m, (w + " number of elevations").c_str(), error) ||
    !c.Int(base + 18, 6, n, (w + " number of columns").c_str(), error) ||
    !c.Real(base + 24, 24, prof.X, (w + " first-post easting").c_str(), error) ||
    !c.Real(base + 48, 24, prof.Y, (w + " first-post northing").c_str(), error) ||
    !c.Real(base + 72, 24, datum, (w + " local datum elevation").c_str(), error) ||
    !c.Real(base + 96, 24, pmin, (w + " minimum elevation").c_str(), error) ||
    !c.Real(base + 120, 24, pmax, (w + " maximum elevation").c_str(), error))
  {
    return false;
  }
  if (n != 1 || m < 1 || m > 100000)
  {
    error = c.Where(base + 12, w.c_str()) + ": " + std::to_string(m) + " x " +
      std::to_string(n) + " posts: expected a single column of 1 to 100000";
    return false;
  }
  if (!InRange(prof.X, 0.0, MaxEasting) || !InRange(prof.Y, 0.0, MaxNorthing))
  {
    std::ostringstream s;
    s << c.Where(base + 24, (w + " first post").c_str()) << " (" << prof.X << ", " << prof.Y
      << ") lies outside UTM's easting 0-" << MaxEasting << " m, northing 0-" << MaxNorthing
      << " m";
    error = s.str();
    return false;
  }
  return true;
}

/// Whether the m elevations of the profile starting in `block` lie inside
/// the file (146 values in the profile's first block, 170 in each further one).
bool ElevationsInFile(const Cursor& c, const std::string& data, std::size_t block, int m,
  const std::string& w, std::string& error)
{
  const std::size_t base = block * BlockSize;
  std::size_t lastEnd = base + 144 + 6 * static_cast<std::size_t>(std::min(m, 146));
  if (m > 146)
  {
    const std::size_t extra = static_cast<std::size_t>(m) - 146;
    const std::size_t more = (extra + 169) / 170;
    lastEnd = (block + more) * BlockSize + 6 * (extra - 170 * (more - 1));
  }
  if (lastEnd > data.size())
  {
    error = c.Where(base + 12, w.c_str()) + ": " + std::to_string(m) +
      " elevations need " + std::to_string(lastEnd) + " bytes, the file ends at byte " +
      std::to_string(data.size()) + " (truncated)";
    return false;
  }
  return true;
}

/// The m elevations of a profile from byte 144 of `block` on, continuing
/// into the next blocks (`block` is left at the profile's last block).
bool ReadElevations(const Cursor& c, std::size_t& block, int m, double datum, const std::string& w,
  USGSDEM& dem, USGSDEMProfile& prof, std::string& error)
{
  const double zToMeters = ElevationToMeters(dem);
  prof.Elevations.resize(m);
  std::size_t off = block * BlockSize + 144;
  std::size_t inBlock = 146; // values left in the current block
  for (int k = 0; k < m; ++k)
  {
    if (inBlock == 0)
    {
      ++block;
      off = block * BlockSize;
      inBlock = 170;
    }
    int raw = 0;
    if (!c.Int(off, 6, raw, (w + " elevation").c_str(), error))
    {
      return false;
    }
    if (raw <= -32767)
    {
      prof.Elevations[k] = std::numeric_limits<double>::quiet_NaN();
      ++dem.VoidPosts;
    }
    else
    {
      prof.Elevations[k] = (datum + raw * dem.Resolution[2]) * zToMeters;
    }
    off += 6;
    --inBlock;
  }
  return true;
}

/// Record B: each profile starts on a fresh 1024-byte block. Profiles are
/// allocated as they are read, so the file's own size bounds the memory.
bool ReadProfiles(const Cursor& c, const std::string& data, const std::string& fileName,
  USGSDEM& dem, std::string& error)
{
  std::size_t block = 1;
  dem.Profiles.reserve(std::min<std::size_t>(dem.NumberOfProfiles, data.size() / BlockSize));
  for (int p = 0; p < dem.NumberOfProfiles; ++p)
  {
    const std::size_t base = block * BlockSize;
    std::ostringstream what;
    what << "Record B profile " << p + 1 << " of " << dem.NumberOfProfiles;
    const std::string w = what.str();
    if (base + 144 > data.size())
    {
      error = fileName + ": " + w + " is missing: the file ends at byte " +
        std::to_string(data.size()) + " (truncated)";
      return false;
    }
    dem.Profiles.emplace_back();
    USGSDEMProfile& prof = dem.Profiles.back();
    int m = 0;
    double datum = 0.0;
    if (!ReadProfileHeader(c, base, w, prof, m, datum, error) ||
      !ElevationsInFile(c, data, block, m, w, error) ||
      !ReadElevations(c, block, m, datum, w, dem, prof, error))
    {
      return false;
    }
    ++block;
  }
  return true;
}
}

bool ReadUSGSDEM(const std::string& fileName, USGSDEM& dem, std::string& error)
{
  dem = USGSDEM();
  dem.FileName = fileName;
  // A regular file of at most MaxDEMFileSize, read whole (never a FIFO or a device).
  std::string data, why;
  if (!ReadInputFile(fileName, MaxDEMFileSize, data, why))
  {
    error = fileName + ": cannot open DEM file (" + why + ")";
    return false;
  }
  if (data.size() < BlockSize)
  {
    error = fileName + ": not a USGS DEM: " + std::to_string(data.size()) +
      " bytes, shorter than the 1024-byte Record A (truncated?)";
    return false;
  }
  if (data.find('\n') < BlockSize)
  {
    error = fileName + ": Record A contains a line break: only the fixed 1024-byte-block USGS DEM "
                       "layout is supported";
    return false;
  }
  Cursor c(data, fileName);
  std::string name;
  c.Field(0, 40, name);
  dem.Name = name;

  return ReadRecordACodes(c, fileName, dem, error) &&
    ReadRecordAGeometry(c, fileName, dem, error) && ReadProfiles(c, data, fileName, dem, error);
}
}
