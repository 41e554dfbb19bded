// SPDX-License-Identifier: BSD-3-Clause
// A small synthetic GTFS feed for the transit tests, and helpers to write
// feeds as folders or zips and to read a feed's files independently of the
// project's parser (plain comma splitting: fine for feeds without quotes).
#ifndef MiniBayGTFSTestFeed_h
#define MiniBayGTFSTestFeed_h

#include "MiniBayTestUtilities.h"

#include <zip.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace minibay_test
{
using Files = std::map<std::string, std::string>;

/**
 * Two stations 2 km apart on a straight east-west shape near the origin,
 * one route (red), weekday service 2024-01-01..2024-12-31 with 2024-07-04
 * removed and Saturday 2024-07-06 added, one trip at 08:00 (A 08:00:00 ->
 * B 08:04:00 -> C 08:08:00) and one that passes midnight (23:58 -> 24:06).
 */
inline Files TinyFeed()
{
  Files f;
  f["agency.txt"] = "agency_id,agency_name,agency_url,agency_timezone\n"
                    "T,Tiny Transit,http://example.org,America/Los_Angeles\n";
  f["routes.txt"] = "route_id,route_short_name,route_long_name,route_type,route_color\n"
                    "R1,Red,Red Line,1,ff0000\n";
  // Stops along latitude 37.75: about 1,000 m apart (0.011364 deg of longitude).
  f["stops.txt"] = "stop_id,stop_name,stop_lat,stop_lon\n"
                   "A,Alpha,37.75,-122.45\n"
                   "B,Beta,37.75,-122.438636\n"
                   "C,Gamma,37.75,-122.427272\n";
  f["calendar.txt"] =
    "service_id,monday,tuesday,wednesday,thursday,friday,saturday,sunday,start_date,end_date\n"
    "WK,1,1,1,1,1,0,0,20240101,20241231\n";
  f["calendar_dates.txt"] = "service_id,date,exception_type\nWK,20240704,2\nWK,20240706,1\n";
  f["shapes.txt"] = "shape_id,shape_pt_lat,shape_pt_lon,shape_pt_sequence\n"
                    "S1,37.75,-122.451,0\nS1,37.75,-122.44,1\nS1,37.75,-122.426,2\n";
  f["trips.txt"] = "route_id,service_id,trip_id,shape_id\nR1,WK,T1,S1\nR1,WK,T2,S1\n";
  f["stop_times.txt"] = "trip_id,arrival_time,departure_time,stop_id,stop_sequence\n"
                        "T1,08:00:00,08:00:00,A,1\nT1,08:04:00,08:04:30,B,2\nT1,08:08:00,08:08:00,C,3\n"
                        "T2,23:58:00,23:58:00,A,1\nT2,24:02:00,24:02:30,B,2\nT2,24:06:00,24:06:00,C,3\n";
  return f;
}

/// Write files into a fresh folder.
inline void WriteFolder(const std::string& dir, const Files& files)
{
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  for (const auto& f : files)
  {
    std::ofstream(dir + "/" + f.first, std::ios::binary) << f.second;
  }
}

/// Write files into a zip (libzip).
inline bool WriteZip(const std::string& path, const Files& files)
{
  std::filesystem::remove(path);
  int err = 0;
  zip_t* za = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &err);
  if (!za)
  {
    return false;
  }
  for (const auto& f : files)
  {
    zip_source_t* src = zip_source_buffer(za, f.second.data(), f.second.size(), 0);
    if (!src || zip_file_add(za, f.first.c_str(), src, ZIP_FL_OVERWRITE) < 0)
    {
      zip_source_free(src);
      zip_discard(za);
      return false;
    }
  }
  return zip_close(za) == 0;
}

/// Every .txt of a zip, read with libzip directly.
inline bool ReadZip(const std::string& path, Files& files)
{
  int err = 0;
  zip_t* za = zip_open(path.c_str(), ZIP_RDONLY, &err);
  if (!za)
  {
    return false;
  }
  for (zip_int64_t i = 0; i < zip_get_num_entries(za, 0); ++i)
  {
    zip_stat_t st;
    zip_stat_index(za, i, 0, &st);
    std::string name = st.name;
    name = name.substr(name.find_last_of('/') + 1);
    zip_file_t* zf = zip_fopen_index(za, i, 0);
    std::string data(st.size, '\0');
    zip_fread(zf, data.data(), data.size());
    zip_fclose(zf);
    files[name] = data;
  }
  zip_close(za);
  return true;
}

/// A CSV without quotes as a header -> column map and rows (CR and BOM stripped).
struct SimpleTable
{
  std::map<std::string, size_t> Col;
  std::vector<std::vector<std::string>> Rows;
  const std::string& operator()(size_t r, const std::string& c) const { return Rows[r].at(Col.at(c)); }
};

inline SimpleTable Split(std::string text)
{
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0)
  {
    text = text.substr(3);
  }
  SimpleTable t;
  std::istringstream in(text);
  std::string line;
  bool header = true;
  while (std::getline(in, line))
  {
    if (!line.empty() && line.back() == '\r')
    {
      line.pop_back();
    }
    if (line.empty())
    {
      continue;
    }
    std::vector<std::string> fields;
    std::string field;
    std::istringstream ls(line);
    while (std::getline(ls, field, ','))
    {
      fields.push_back(field);
    }
    if (line.back() == ',')
    {
      fields.emplace_back();
    }
    if (header)
    {
      for (size_t i = 0; i < fields.size(); ++i)
      {
        t.Col[fields[i]] = i;
      }
      header = false;
    }
    else
    {
      fields.resize(t.Col.size());
      t.Rows.push_back(fields);
    }
  }
  return t;
}

/// The BART feed, or empty (with a message) if absent.
inline std::string BartFeed()
{
  std::string path = Env("MINIBAY_GTFS_DIR", "") + "/bart-2018.zip";
  if (!FileExists(path))
  {
    path = Env("MINIBAY_SOURCE_DIR", ".") + "/../shared/data/gtfs/bart-2018.zip";
  }
  if (!FileExists(path))
  {
    std::cerr << "BART feed not found (../shared/data/gtfs/bart-2018.zip or $MINIBAY_GTFS_DIR); skipping\n";
    return std::string();
  }
  return path;
}
}

#endif
