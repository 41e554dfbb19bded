// SPDX-License-Identifier: BSD-3-Clause
// Helpers of the map (OpenStreetMap) tests.
#ifndef MiniBayMapTestUtilities_h
#define MiniBayMapTestUtilities_h

#include "MiniBayTestUtilities.h"

#include <fstream>
#include <string>
#include <sys/stat.h>

namespace minibay_test
{
/// The OSM data folder ($MINIBAY_OSM_DIR), or empty with a message when absent.
inline std::string OsmDir()
{
  const std::string dir = Env("MINIBAY_OSM_DIR");
  struct stat st;
  if (dir.empty() || stat((dir + "/sf/land.geojson").c_str(), &st) != 0)
  {
    std::cerr << "OSM data not found in '" << dir << "' (set MINIBAY_OSM_DIR); skipping\n";
    return std::string();
  }
  return dir;
}

/// How many times `what` occurs in `text` (e.g. warnings in an observer's log).
inline int Count(const std::string& text, const std::string& what)
{
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size()))
  {
    ++n;
  }
  return n;
}

/// Writes text to a scratch file and returns its path.
inline std::string WriteTemp(const std::string& name, const std::string& text)
{
  const std::string path = Temp(name);
  std::ofstream(path) << text;
  return path;
}
}

#endif
