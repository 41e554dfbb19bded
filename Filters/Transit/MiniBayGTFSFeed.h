// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayGTFSFeed.h
 * @brief Plain-C++ core of vtkMiniBayGTFSReader: a GTFS Schedule feed read
 * from a .zip, a folder or in-memory file contents, parsed and validated.
 *
 * Files are CSV by RFC 4180 (libcsv): quoted fields with commas, quotes and
 * line breaks, CRLF or LF, an optional UTF-8 byte-order mark, columns in any
 * order, unknown columns and files ignored. Required: agency, routes, stops,
 * trips, stop_times and calendar and/or calendar_dates; optional: shapes,
 * frequencies, feed_info, transfers (transfers is read for its references
 * only). Times are `H:MM:SS` or `HH:MM:SS`, may pass 24:00:00 (a trip of the
 * previous service day), minutes and seconds below 60.
 *
 * Errors are one line, `<file>:<line>: column '<name>': <what>` (line 1 is
 * the header; a line is a CSV record). Problems that leave the rest of the
 * feed drawable are warnings instead: a trip whose shape is unknown or has
 * fewer than 2 points (it runs on the line through its stops), a trip with
 * one stop (dropped), a stop without coordinates used by no trip.
 *
 * Parse() works on file contents in memory, so it can be fuzzed directly.
 *
 * Only the files above are read. Each must be a regular file (a link to
 * one is followed; a FIFO, a device or a folder with a feed file's name is
 * an error, never read or skipped), and a feed is refused before the memory
 * is spent when it is over one of its Limits: sizes are known before
 * reading (a folder's files from the file system, a zip's from its central
 * directory, and the bytes a zip member actually inflates are counted, for
 * declared sizes can lie), parsed records are counted as they are stored,
 * and the trips frequencies.txt makes are counted before they are expanded.
 */
#ifndef MiniBayGTFSFeed_h
#define MiniBayGTFSFeed_h

#include "MiniBayInputFile.h" // for minibay::GiB

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace minibay
{
namespace gtfs
{
/// File name (e.g. "stops.txt") -> contents.
using FeedFiles = std::map<std::string, std::string>;

/**
 * What a feed may make the reader read, hold and expand. Each limit is a
 * requirement on the feed: a feed over one is refused with one line naming
 * the file and the limit, before the memory or the time is spent. The
 * defaults hold the largest national feeds (some 10 million stop times:
 * stop_times.txt under 1 GiB) on a machine with 8 GiB or more.
 */
struct Limits
{
  /// Bytes of one feed file, uncompressed: 1 GiB.
  std::uint64_t FileBytes = GiB;
  /**
   * Bytes of the feed's files together, uncompressed: 2 GiB, and at most a
   * quarter of Memory (the files are held while their records are parsed).
   * A .zip itself may be at most this large too.
   */
  std::uint64_t FeedBytes = 2 * GiB;
  /// Entries of a .zip: 10,000 (a feed has about 20 files).
  std::uint64_t ZipEntries = 10000;
  /**
   * Memory of one file's parsed records (fields and row tables, counted as
   * they are stored): 4 GiB, and at most half of Memory. About 200 bytes a
   * stop time: some 20 million stop times.
   */
  std::uint64_t TableBytes = 4 * GiB;
  /**
   * Trips frequencies.txt makes, summed over its rows (each row makes
   * (end_time - start_time) / headway_secs): 1,000,000, 30 times a large
   * city's day. headway_secs must be at least 1 s.
   */
  std::uint64_t FrequencyTrips = 1000000;
  /// The memory this process may use; 0 (default): minibay::MemoryLimit().
  std::uint64_t Memory = 0;
};

/**
 * Read the feed's files (the ones Parse() uses) from a .zip (libzip) or a
 * folder, within limits. False with a one-line message.
 */
bool ReadFeedFiles(const std::string& path, FeedFiles& files, std::string* message,
  const Limits& limits = Limits());

/// A civil date as days since 1970-01-01.
using Day = int;
/// Parse YYYYMMDD (GTFS) or YYYY-MM-DD; false if malformed or not a real date.
bool ParseDate(const std::string& text, Day& day);
/// YYYY-MM-DD of a day.
std::string FormatDate(Day day);
/// 0 = Monday .. 6 = Sunday.
int Weekday(Day day);
/// Parse H:MM:SS / HH:MM:SS (hours may exceed 23) to seconds; false if malformed.
bool ParseTime(const std::string& text, double& seconds);

struct Agency
{
  std::string Id, Name, TimeZone;
};

struct Route
{
  std::string Id, ShortName, LongName;
  std::array<double, 3> Color{ { 0.5, 0.5, 0.5 } }; ///< route_color in [0, 1] (default grey)
  bool HasColor = false;
  int Type = 1;
  int SortOrder = -1; ///< route_sort_order (-1 if absent: after the routes that give one)
  /// ShortName, else LongName, else Id.
  std::string DisplayName() const;
};

struct Stop
{
  std::string Id, Name;
  double Lat = 0, Lon = 0;
  bool HasPosition = false;
};

struct StopTime
{
  int Stop = -1; ///< index into Feed::Stops
  double Arrive = 0, Depart = 0; ///< seconds from the service day's start
  double Dist = -1;              ///< shape_dist_traveled, -1 if absent
  int Sequence = 0;
  int Line = 0; ///< stop_times.txt line, for messages
};

struct Trip
{
  std::string Id;
  int Route = -1;   ///< index into Feed::Routes
  int Service = -1; ///< index into Feed::Services
  int Shape = -1;   ///< index into Feed::Shapes, -1 for none (runs stop to stop)
  int Direction = 0;
  std::string Headsign;
  std::vector<StopTime> StopTimes; ///< by stop_sequence
};

struct ShapePoint
{
  double Lat, Lon, Dist; ///< Dist: shape_dist_traveled, -1 if absent
};

struct Shape
{
  std::string Id;
  std::vector<ShapePoint> Points; ///< by shape_pt_sequence
};

struct Service
{
  std::string Id;
  bool HasCalendar = false;
  std::array<bool, 7> Days{}; ///< Monday .. Sunday
  Day Start = 0, End = -1;
  std::map<Day, int> Exceptions; ///< date -> exception_type (1 added, 2 removed)
  /// Whether the service runs on a day.
  bool RunsOn(Day day) const;
};

struct Frequency
{
  int Trip = -1;
  double Start = 0, End = 0, Headway = 0;
  bool ExactTimes = false;
  /// The trips it makes: one every Headway from Start while before End.
  std::uint64_t Count() const;
};

struct Feed
{
  std::string Source; ///< path or name, for messages
  std::vector<Agency> Agencies;
  std::vector<Route> Routes;
  std::vector<Stop> Stops;
  std::vector<Trip> Trips;
  std::vector<Shape> Shapes;
  std::vector<Service> Services;
  std::vector<Frequency> Frequencies;
  Day FeedStart = 0, FeedEnd = -1; ///< feed_info's dates, else the calendar's span
  std::map<std::string, int> RouteIndex, StopIndex, TripIndex, ShapeIndex, ServiceIndex;

  /// The agency time zone (first agency's agency_timezone).
  std::string TimeZone() const { return this->Agencies.empty() ? "" : this->Agencies[0].TimeZone; }
  /// First and last day any service runs (from calendar and calendar_dates).
  void ServiceSpan(Day& first, Day& last) const;
};

/**
 * Parse and validate a feed. Returns false with a one-line error; warnings
 * (one line each) are appended to `warnings` when given.
 */
bool Parse(const FeedFiles& files, Feed& feed, std::vector<std::string>* warnings,
  std::string* message, const Limits& limits = Limits());

/// ReadFeedFiles then Parse; messages start with the path.
bool Load(const std::string& path, Feed& feed, std::vector<std::string>* warnings,
  std::string* message, const Limits& limits = Limits());
}
}

#endif
