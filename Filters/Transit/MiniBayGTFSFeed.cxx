// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayGTFSFeed.h"

#include <MiniBayTime.h>

#include <csv.h>
#include <date/date.h>
#include <date/tz.h>
#include <zip.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <memory>
#include <new>
#include <sstream>
#include <stdexcept>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace minibay
{
namespace gtfs
{
namespace
{
/// A parse failure: the one-line message.
struct Failure : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

bool IsFeedFile(const std::string& name)
{
  return name.size() > 4 && name.compare(name.size() - 4, 4, ".txt") == 0;
}

/// The files Parse() reads; ReadFeedFiles reads no others.
const char* const UsedFiles[] = { "agency.txt", "routes.txt", "stops.txt", "trips.txt",
  "stop_times.txt", "calendar.txt", "calendar_dates.txt", "shapes.txt", "frequencies.txt",
  "feed_info.txt", "transfers.txt" };

bool IsUsedFile(const std::string& name)
{
  return std::find_if(std::begin(UsedFiles), std::end(UsedFiles),
           [&](const char* n) { return name == n; }) != std::end(UsedFiles);
}

std::string BaseName(const std::string& name)
{
  const auto slash = name.find_last_of('/');
  return slash == std::string::npos ? name : name.substr(slash + 1);
}

std::uint64_t MemoryOf(const Limits& limits)
{
  return limits.Memory ? limits.Memory : MemoryLimit();
}

/**
 * The lower of a fixed limit and a share of the memory, and its words for
 * messages: "the 2.0 GiB a feed may be", "the 1.0 GiB (a quarter of the
 * 4.0 GiB this process may use)".
 */
std::uint64_t Cap(std::uint64_t fixed, const char* what, std::uint64_t memory, unsigned share,
  const char* shareName, std::string& words)
{
  const std::uint64_t part = memory / share;
  if (memory > 0 && part < fixed)
  {
    words = "the " + FormatBytes(part) + " (" + shareName + " of the " + FormatBytes(memory) +
      " this process may use)";
    return part;
  }
  words = "the " + FormatBytes(fixed) + " " + what;
  return fixed;
}

std::uint64_t FeedCap(const Limits& limits, std::string& words)
{
  return Cap(limits.FeedBytes, "a feed may be", MemoryOf(limits), 4, "a quarter", words);
}

std::uint64_t SaturatingAdd(std::uint64_t a, std::uint64_t b)
{
  return a > UINT64_MAX - b ? UINT64_MAX : a + b;
}

/// A zip member's data, inflated in chunks: the bytes counted as they come, never the declared size trusted.
bool ReadMember(zip_t* za, zip_uint64_t index, zip_uint64_t declared, std::uint64_t& total,
  std::uint64_t totalCap, const std::string& totalWords, const Limits& limits, std::string& data,
  std::string& error)
{
  zip_file_t* zf = zip_fopen_index(za, index, 0);
  if (!zf)
  {
    error = std::string("cannot open the zip entry (") + zip_strerror(za) + ")";
    return false;
  }
  std::unique_ptr<zip_file_t, int (*)(zip_file_t*)> guard(zf, zip_fclose);
  data.clear();
  data.reserve(static_cast<size_t>(std::min<zip_uint64_t>(declared, 64 * MiB)));
  std::vector<char> chunk(MiB);
  for (;;)
  {
    const zip_int64_t got = zip_fread(zf, chunk.data(), chunk.size());
    if (got < 0)
    {
      error = std::string("corrupt zip entry (") + zip_file_strerror(zf) + ")";
      return false;
    }
    if (got == 0)
    {
      break;
    }
    const auto n = static_cast<std::uint64_t>(got);
    if (data.size() + n > limits.FileBytes)
    {
      error = "inflates to more than the " + FormatBytes(limits.FileBytes) + " a feed file may be";
      return false;
    }
    if (total + n > totalCap)
    {
      error = "the feed's files inflate to more than " + totalWords;
      return false;
    }
    data.append(chunk.data(), static_cast<size_t>(n));
    total += n;
  }
  if (data.size() != declared)
  {
    error = "corrupt zip entry (" + FormatBytes(data.size()) + " inflated, " +
      FormatBytes(declared) + " declared)";
    return false;
  }
  return true;
}

/// Little-endian integers of a zip record.
std::uint64_t LittleEndian(const std::string& b, size_t at, int bytes)
{
  std::uint64_t v = 0;
  for (int k = bytes - 1; k >= 0; --k)
  {
    v = (v << 8) | static_cast<unsigned char>(b[at + static_cast<size_t>(k)]);
  }
  return v;
}

/**
 * The entry count a zip's end-of-central-directory record declares (its
 * zip64 record's where there is one), read before libzip allocates its
 * directory. False where there is no such record: libzip then says why.
 */
bool DeclaredEntries(const std::string& path, std::uint64_t size, std::uint64_t& entries)
{
  const int fd = open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0)
  {
    return false;
  }
  auto readAt = [&](std::uint64_t at, size_t n, std::string& out) {
    out.assign(n, '\0');
    return at + n <= size && pread(fd, &out[0], n, static_cast<off_t>(at)) == static_cast<ssize_t>(n);
  };
  // The record (22 bytes) ends the file, after a comment of at most 65,535 bytes.
  const size_t tail = static_cast<size_t>(std::min<std::uint64_t>(size, 22 + 65535));
  std::string b, z;
  bool found = false;
  if (tail >= 22 && readAt(size - tail, tail, b))
  {
    for (size_t at = tail - 22 + 1; at-- > 0;)
    {
      if (b.compare(at, 4, "PK\x05\x06") == 0)
      {
        entries = LittleEndian(b, at + 10, 2);
        found = true;
        // zip64: the locator just before points at the zip64 record.
        if (entries == 0xFFFF && at >= 20 && b.compare(at - 20, 4, "PK\x06\x07") == 0 &&
          readAt(LittleEndian(b, at - 20 + 8, 8), 56, z) && z.compare(0, 4, "PK\x06\x06") == 0)
        {
          entries = LittleEndian(z, 32, 8);
        }
        break;
      }
    }
  }
  close(fd);
  return found;
}

bool ReadZip(const std::string& path, FeedFiles& files, std::string* message, const Limits& limits)
{
  std::string error;
  std::uint64_t size = 0, entries = 0;
  if (!CheckInputFile(path, limits.FeedBytes, error, &size))
  {
    *message = path + ": " + error;
    return false;
  }
  auto tooMany = [&](std::uint64_t count) {
    *message = path + ": " + std::to_string(count) + " entries, more than the " +
      std::to_string(limits.ZipEntries) + " a feed's zip may hold";
    return false;
  };
  if (DeclaredEntries(path, size, entries) && entries > limits.ZipEntries)
  {
    return tooMany(entries);
  }
  int err = 0;
  zip_t* za = zip_open(path.c_str(), ZIP_RDONLY, &err);
  if (!za)
  {
    zip_error_t ze;
    zip_error_init_with_code(&ze, err);
    *message = path + ": cannot open as a zip archive: " + zip_error_strerror(&ze);
    zip_error_fini(&ze);
    return false;
  }
  std::unique_ptr<zip_t, int (*)(zip_t*)> guard(za, zip_close);
  const zip_int64_t n = zip_get_num_entries(za, 0);
  if (n < 0 || static_cast<std::uint64_t>(n) > limits.ZipEntries)
  {
    return tooMany(static_cast<std::uint64_t>(std::max<zip_int64_t>(n, 0)));
  }
  // The feed's files and their declared sizes, summed before anything is inflated.
  struct Member
  {
    zip_uint64_t Index;
    std::string Name;
    zip_uint64_t Size;
  };
  std::vector<Member> members;
  std::uint64_t declared = 0;
  for (zip_int64_t i = 0; i < n; ++i)
  {
    zip_stat_t st;
    zip_stat_init(&st);
    if (zip_stat_index(za, static_cast<zip_uint64_t>(i), 0, &st) != 0 || !(st.valid & ZIP_STAT_NAME))
    {
      continue;
    }
    const std::string name = BaseName(st.name);
    if (!IsUsedFile(name))
    {
      continue;
    }
    const zip_uint64_t size = (st.valid & ZIP_STAT_SIZE) ? st.size : 0;
    members.push_back({ static_cast<zip_uint64_t>(i), name, size });
    declared = SaturatingAdd(declared, size);
  }
  std::string words;
  const std::uint64_t cap = FeedCap(limits, words);
  if (declared > cap)
  {
    *message = path + ": the feed's files are " + FormatBytes(declared) +
      " uncompressed, more than " + words;
    return false;
  }
  for (const auto& m : members)
  {
    if (m.Size > limits.FileBytes)
    {
      *message = path + ": " + m.Name + ": " + FormatBytes(m.Size) + " uncompressed, more than the " +
        FormatBytes(limits.FileBytes) + " a feed file may be";
      return false;
    }
  }
  std::uint64_t total = 0;
  for (const auto& m : members)
  {
    std::string data;
    if (!ReadMember(za, m.Index, m.Size, total, cap, words, limits, data, error))
    {
      *message = path + ": " + m.Name + ": " + error;
      return false;
    }
    files[m.Name] = std::move(data);
  }
  return true;
}

bool ReadFolder(const std::string& path, FeedFiles& files, std::string* message, const Limits& limits)
{
  // The feed's files by name (links followed), each checked and all sizes
  // summed before any is read.
  std::vector<std::pair<std::string, std::uint64_t>> found;
  std::uint64_t total = 0;
  for (const char* name : UsedFiles)
  {
    const std::string file = path + "/" + name;
    struct stat ls;
    if (lstat(file.c_str(), &ls) != 0 && errno == ENOENT)
    {
      continue; // absent: Parse says whether it is required
    }
    std::string error;
    std::uint64_t size = 0;
    if (!CheckInputFile(file, limits.FileBytes, error, &size))
    {
      *message = file + ": " + error;
      return false;
    }
    found.emplace_back(name, size);
    total = SaturatingAdd(total, size);
  }
  std::string words;
  const std::uint64_t cap = FeedCap(limits, words);
  if (total > cap)
  {
    *message = path + ": the feed's files are " + FormatBytes(total) + ", more than " + words;
    return false;
  }
  std::uint64_t read = 0;
  for (const auto& f : found)
  {
    const std::string file = path + "/" + f.first;
    std::string content, error;
    if (!ReadInputFile(file, limits.FileBytes, content, error))
    {
      *message = file + ": " + error;
      return false;
    }
    read += content.size();
    if (read > cap)
    {
      *message = path + ": the feed's files grew past " + words + " while they were read";
      return false;
    }
    files[f.first] = std::move(content);
  }
  return true;
}

/// One CSV file as rows of fields, with its header.
struct Table
{
  std::string File;
  std::vector<std::string> Header;
  std::vector<std::vector<std::string>> Rows;
  std::vector<int> Lines; ///< line of each row (header is 1)

  int Column(const std::string& name) const
  {
    const auto it = std::find(this->Header.begin(), this->Header.end(), name);
    return it == this->Header.end() ? -1 : static_cast<int>(it - this->Header.begin());
  }
  int Require(const std::string& name) const
  {
    const int c = this->Column(name);
    if (c < 0)
    {
      throw Failure(this->File + ":1: missing required column '" + name + "'");
    }
    return c;
  }
  const std::string& Get(size_t row, int col) const
  {
    static const std::string empty;
    const auto& r = this->Rows[row];
    return col < 0 || col >= static_cast<int>(r.size()) ? empty : r[col];
  }
  [[noreturn]] void Fail(size_t row, int col, const std::string& what) const
  {
    std::ostringstream os;
    os << this->File << ":" << this->Lines[row] << ": ";
    if (col >= 0 && col < static_cast<int>(this->Header.size()))
    {
      os << "column '" << this->Header[col] << "': ";
    }
    os << what;
    throw Failure(os.str());
  }
  std::string Where(size_t row, int col) const
  {
    std::ostringstream os;
    os << this->File << ":" << this->Lines[row] << ": ";
    if (col >= 0 && col < static_cast<int>(this->Header.size()))
    {
      os << "column '" << this->Header[col] << "': ";
    }
    return os.str();
  }
};

/// libcsv's callbacks' state: the table, the row being read, the memory its records take.
struct CsvState
{
  Table* T;
  std::vector<std::string> Row;
  bool First = true;
  std::uint64_t Bytes = 0; ///< fields' and rows' memory so far
  std::uint64_t Cap = 0;   ///< stop storing (and fail) past this
  bool Over = false;
};

/// Heap bytes of a field beyond its std::string (short strings live inside it).
std::uint64_t FieldHeap(size_t len)
{
  return len < sizeof(std::string) / 2 ? 0 : len + 1;
}

void OnField(void* s, size_t len, void* data)
{
  auto* st = static_cast<CsvState*>(data);
  if (st->Over)
  {
    return;
  }
  st->Bytes += FieldHeap(s ? len : 0);
  st->Row.emplace_back(s ? static_cast<const char*>(s) : "", s ? len : 0);
}

void OnRow(int, void* data)
{
  auto* st = static_cast<CsvState*>(data);
  if (st->Over)
  {
    return;
  }
  // The row's fields, and its places in Rows and Lines (twice: vectors grow by doubling).
  st->Bytes += st->Row.capacity() * sizeof(std::string) + 2 * (sizeof(st->Row) + sizeof(int));
  if (st->Bytes > st->Cap)
  {
    st->Over = true;
    st->Row.clear();
    return;
  }
  if (st->First)
  {
    st->T->Header = std::move(st->Row);
    st->First = false;
  }
  else
  {
    st->T->Lines.push_back(static_cast<int>(st->T->Rows.size()) + 2);
    st->T->Rows.push_back(std::move(st->Row));
  }
  st->Row = {};
  st->Row.reserve(st->T->Header.size());
}

/**
 * Parse a CSV file's text into a table whose records may take at most
 * limits.TableBytes (and half the memory); the text is fed to libcsv in
 * chunks so that a table over its budget stops at once.
 */
Table ParseCsv(const std::string& file, const std::string& text, const Limits& limits)
{
  Table t;
  t.File = file;
  size_t start = 0;
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0)
  {
    start = 3; // UTF-8 byte-order mark
  }
  csv_parser p;
  if (csv_init(&p, CSV_STRICT | CSV_STRICT_FINI) != 0)
  {
    throw Failure(file + ": cannot start the CSV parser");
  }
  std::string words;
  CsvState st{ &t, {}, true };
  st.Cap = Cap(limits.TableBytes, "a file's records may take", MemoryOf(limits), 2, "half", words);
  bool ok = true;
  for (size_t at = start; ok && at < text.size() && !st.Over;)
  {
    const size_t n = std::min<size_t>(text.size() - at, MiB);
    ok = csv_parse(&p, text.data() + at, n, OnField, OnRow, &st) == n;
    at += n;
  }
  ok = ok && (st.Over || csv_fini(&p, OnField, OnRow, &st) == 0);
  const int err = csv_error(&p);
  csv_free(&p);
  if (st.Over)
  {
    std::ostringstream os;
    os << file << ":" << t.Rows.size() + 2 << ": the file's records need more memory than "
       << words;
    throw Failure(os.str());
  }
  if (!ok)
  {
    std::ostringstream os;
    os << file << ":" << t.Rows.size() + (t.Header.empty() ? 1 : 2) << ": malformed CSV ("
       << csv_strerror(err) << ")";
    throw Failure(os.str());
  }
  if (t.Header.empty())
  {
    throw Failure(file + ":1: empty file (no header line)");
  }
  for (auto& h : t.Header)
  {
    // Trim spaces some producers leave around names.
    h.erase(0, h.find_first_not_of(" \t"));
    h.erase(h.find_last_not_of(" \t") + 1);
  }
  return t;
}

bool ToDouble(const std::string& s, double& v)
{
  if (s.empty())
  {
    return false;
  }
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end && *end == '\0' && std::isfinite(v);
}

bool ToInt(const std::string& s, int& v)
{
  if (s.empty())
  {
    return false;
  }
  char* end = nullptr;
  const long l = std::strtol(s.c_str(), &end, 10);
  if (!end || *end != '\0' || l < -2147483647L || l > 2147483647L)
  {
    return false;
  }
  v = static_cast<int>(l);
  return true;
}

double Coordinate(const Table& t, size_t r, int c, double lo, double hi)
{
  double v;
  if (!ToDouble(t.Get(r, c), v) || v < lo || v > hi)
  {
    t.Fail(r, c, "'" + t.Get(r, c) + "' is not a number in [" + std::to_string(int(lo)) + ", " +
        std::to_string(int(hi)) + "]");
  }
  return v;
}

int Lookup(const std::map<std::string, int>& index, const Table& t, size_t r, int c,
  const char* what)
{
  const auto it = index.find(t.Get(r, c));
  if (it == index.end())
  {
    t.Fail(r, c, std::string("unknown ") + what + " '" + t.Get(r, c) + "'");
  }
  return it->second;
}

std::string FormatTime(double s)
{
  char buf[32];
  const long v = std::lround(s);
  std::snprintf(buf, sizeof(buf), "%02ld:%02ld:%02ld", v / 3600, (v / 60) % 60, v % 60);
  return buf;
}

using Warnings = std::vector<std::string>;

/// A feed file's table; nullptr when an optional file is absent.
std::unique_ptr<Table> LoadTable(
  const FeedFiles& files, const char* name, bool required, const Limits& limits)
{
  const auto it = files.find(name);
  if (it == files.end())
  {
    if (required)
    {
      throw Failure(std::string(name) + ": required file missing from the feed");
    }
    return nullptr;
  }
  auto t = std::make_unique<Table>(ParseCsv(name, it->second, limits));
  if (required && t->Rows.empty())
  {
    throw Failure(std::string(name) + ":2: no records (empty file)");
  }
  return t;
}

Day DateField(const Table& t, size_t r, int c)
{
  Day d;
  if (!ParseDate(t.Get(r, c), d))
  {
    t.Fail(r, c, "malformed date '" + t.Get(r, c) + "' (expected YYYYMMDD)");
  }
  return d;
}

/// The service of an id, added when new.
Service& ServiceOf(Feed& feed, const std::string& id)
{
  const auto it = feed.ServiceIndex.find(id);
  if (it != feed.ServiceIndex.end())
  {
    return feed.Services[it->second];
  }
  feed.ServiceIndex[id] = static_cast<int>(feed.Services.size());
  feed.Services.push_back(Service{});
  feed.Services.back().Id = id;
  return feed.Services.back();
}

void ReadAgencies(const Table& t, Feed& feed)
{
  const int cid = t.Column("agency_id"), cname = t.Require("agency_name"),
            ctz = t.Require("agency_timezone");
  for (size_t r = 0; r < t.Rows.size(); ++r)
  {
    Agency a{ t.Get(r, cid), t.Get(r, cname), t.Get(r, ctz) };
    try
    {
      (void)date::locate_zone(a.TimeZone);
    }
    catch (const std::exception&)
    {
      t.Fail(r, ctz, "unknown time zone '" + a.TimeZone + "'");
    }
    feed.Agencies.push_back(a);
  }
}

/// route_color into a route; a warning (and grey) when it is not 6 hex digits.
void RouteColor(const Table& t, size_t r, int ccolor, Route& route, Warnings& warnings)
{
  const std::string& color = t.Get(r, ccolor);
  if (color.empty())
  {
    return;
  }
  if (color.size() != 6 || color.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos)
  {
    warnings.push_back(
      t.Where(r, ccolor) + "'" + color + "' is not a 6-digit hex color; the route is drawn grey");
    return;
  }
  const long v = std::strtol(color.c_str(), nullptr, 16);
  route.Color = { ((v >> 16) & 255) / 255.0, ((v >> 8) & 255) / 255.0, (v & 255) / 255.0 };
  route.HasColor = true;
}

void ReadRoutes(const Table& t, Feed& feed, Warnings& warnings)
{
  const int cid = t.Require("route_id"), cshort = t.Column("route_short_name"),
            clong = t.Column("route_long_name"), ctype = t.Column("route_type"),
            ccolor = t.Column("route_color"), csort = t.Column("route_sort_order");
  for (size_t r = 0; r < t.Rows.size(); ++r)
  {
    Route route;
    if (!t.Get(r, csort).empty() && (!ToInt(t.Get(r, csort), route.SortOrder) || route.SortOrder < 0))
    {
      t.Fail(r, csort, "'" + t.Get(r, csort) + "' is not a non-negative integer");
    }
    route.Id = t.Get(r, cid);
    if (route.Id.empty())
    {
      t.Fail(r, cid, "empty route_id");
    }
    route.ShortName = t.Get(r, cshort);
    route.LongName = t.Get(r, clong);
    if (!t.Get(r, ctype).empty() && !ToInt(t.Get(r, ctype), route.Type))
    {
      t.Fail(r, ctype, "'" + t.Get(r, ctype) + "' is not an integer");
    }
    RouteColor(t, r, ccolor, route, warnings);
    if (!feed.RouteIndex.emplace(route.Id, static_cast<int>(feed.Routes.size())).second)
    {
      t.Fail(r, cid, "duplicate route_id '" + route.Id + "'");
    }
    feed.Routes.push_back(route);
  }
}

void ReadStops(const Table& t, Feed& feed)
{
  const int cid = t.Require("stop_id"), cname = t.Column("stop_name"),
            clat = t.Column("stop_lat"), clon = t.Column("stop_lon");
  for (size_t r = 0; r < t.Rows.size(); ++r)
  {
    Stop s;
    s.Id = t.Get(r, cid);
    if (s.Id.empty())
    {
      t.Fail(r, cid, "empty stop_id");
    }
    s.Name = t.Get(r, cname);
    if (!t.Get(r, clat).empty() || !t.Get(r, clon).empty())
    {
      s.Lat = Coordinate(t, r, clat, -90, 90);
      s.Lon = Coordinate(t, r, clon, -180, 180);
      s.HasPosition = true;
    }
    if (!feed.StopIndex.emplace(s.Id, static_cast<int>(feed.Stops.size())).second)
    {
      t.Fail(r, cid, "duplicate stop_id '" + s.Id + "'");
    }
    feed.Stops.push_back(s);
  }
}

void ReadCalendar(const Table& t, Feed& feed)
{
  const int cid = t.Require("service_id");
  static const char* days[7] = { "monday", "tuesday", "wednesday", "thursday", "friday",
    "saturday", "sunday" };
  int cday[7];
  for (int k = 0; k < 7; ++k)
  {
    cday[k] = t.Require(days[k]);
  }
  const int cstart = t.Require("start_date"), cend = t.Require("end_date");
  for (size_t r = 0; r < t.Rows.size(); ++r)
  {
    Service& s = ServiceOf(feed, t.Get(r, cid));
    if (s.HasCalendar)
    {
      t.Fail(r, cid, "duplicate service_id '" + s.Id + "'");
    }
    s.HasCalendar = true;
    for (int k = 0; k < 7; ++k)
    {
      const std::string& v = t.Get(r, cday[k]);
      if (v != "0" && v != "1")
      {
        t.Fail(r, cday[k], "'" + v + "' is not 0 or 1");
      }
      s.Days[k] = v == "1";
    }
    s.Start = DateField(t, r, cstart);
    s.End = DateField(t, r, cend);
    if (s.End < s.Start)
    {
      t.Fail(r, cend, "end_date is before start_date");
    }
  }
}

void ReadCalendarDates(const Table& t, Feed& feed)
{
  const int cid = t.Require("service_id"), cdate = t.Require("date"),
            ctype = t.Require("exception_type");
  for (size_t r = 0; r < t.Rows.size(); ++r)
  {
    const std::string& type = t.Get(r, ctype);
    if (type != "1" && type != "2")
    {
      t.Fail(r, ctype, "'" + type + "' is not 1 (added) or 2 (removed)");
    }
    const Day d = DateField(t, r, cdate);
    ServiceOf(feed, t.Get(r, cid)).Exceptions[d] = type == "1" ? 1 : 2;
  }
}

/// feed_info.txt's dates, over the calendar's span.
void ReadFeedInfo(const Table& t, Feed& feed)
{
  const int cs = t.Column("feed_start_date"), ce = t.Column("feed_end_date");
  if (t.Rows.empty())
  {
    return;
  }
  if (!t.Get(0, cs).empty())
  {
    feed.FeedStart = DateField(t, 0, cs);
  }
  if (!t.Get(0, ce).empty())
  {
    feed.FeedEnd = DateField(t, 0, ce);
  }
}

void ReadShapes(const Table& t, Feed& feed, Warnings& warnings)
{
  const int cid = t.Require("shape_id"), clat = t.Require("shape_pt_lat"),
            clon = t.Require("shape_pt_lon"), cseq = t.Require("shape_pt_sequence"),
            cdist = t.Column("shape_dist_traveled");
  std::vector<std::vector<std::pair<int, ShapePoint>>> pts;
  for (size_t r = 0; r < t.Rows.size(); ++r)
  {
    const std::string& id = t.Get(r, cid);
    auto it = feed.ShapeIndex.find(id);
    if (it == feed.ShapeIndex.end())
    {
      it = feed.ShapeIndex.emplace(id, static_cast<int>(feed.Shapes.size())).first;
      feed.Shapes.push_back(Shape{ id, {} });
      pts.emplace_back();
    }
    int seq;
    if (!ToInt(t.Get(r, cseq), seq) || seq < 0)
    {
      t.Fail(r, cseq, "'" + t.Get(r, cseq) + "' is not a non-negative integer");
    }
    ShapePoint p{ Coordinate(t, r, clat, -90, 90), Coordinate(t, r, clon, -180, 180), -1 };
    if (!t.Get(r, cdist).empty() && !ToDouble(t.Get(r, cdist), p.Dist))
    {
      t.Fail(r, cdist, "'" + t.Get(r, cdist) + "' is not a number");
    }
    pts[it->second].push_back({ seq, p });
  }
  for (size_t s = 0; s < feed.Shapes.size(); ++s)
  {
    auto& v = pts[s];
    std::stable_sort(
      v.begin(), v.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& p : v)
    {
      feed.Shapes[s].Points.push_back(p.second);
    }
    if (feed.Shapes[s].Points.size() < 2)
    {
      warnings.push_back("shapes.txt: shape '" + feed.Shapes[s].Id + "' has " +
        std::to_string(feed.Shapes[s].Points.size()) +
        " point; its trips run on the line through their stops");
    }
  }
}

/// A trip's shape_id: its shape when that has 2 or more points; a warning when unknown.
void TripShape(const Table& t, size_t r, int cshape, const Feed& feed, Trip& trip,
  Warnings& warnings)
{
  const std::string& shape = t.Get(r, cshape);
  if (shape.empty())
  {
    return;
  }
  const auto it = feed.ShapeIndex.find(shape);
  if (it == feed.ShapeIndex.end())
  {
    warnings.push_back(t.Where(r, cshape) + "unknown shape_id '" + shape + "'; trip '" +
      trip.Id + "' runs on the line through its stops");
  }
  else if (feed.Shapes[it->second].Points.size() >= 2)
  {
    trip.Shape = it->second;
  }
}

void ReadTrips(const Table& t, Feed& feed, Warnings& warnings)
{
  const int croute = t.Require("route_id"), cservice = t.Require("service_id"),
            cid = t.Require("trip_id"), cshape = t.Column("shape_id"),
            cdir = t.Column("direction_id"), chead = t.Column("trip_headsign");
  for (size_t r = 0; r < t.Rows.size(); ++r)
  {
    Trip trip;
    trip.Id = t.Get(r, cid);
    if (trip.Id.empty())
    {
      t.Fail(r, cid, "empty trip_id");
    }
    trip.Route = Lookup(feed.RouteIndex, t, r, croute, "route_id");
    trip.Service = Lookup(feed.ServiceIndex, t, r, cservice, "service_id");
    trip.Headsign = t.Get(r, chead);
    ToInt(t.Get(r, cdir), trip.Direction);
    TripShape(t, r, cshape, feed, trip, warnings);
    if (!feed.TripIndex.emplace(trip.Id, static_cast<int>(feed.Trips.size())).second)
    {
      t.Fail(r, cid, "duplicate trip_id '" + trip.Id + "'");
    }
    feed.Trips.push_back(std::move(trip));
  }
}

/// The columns of stop_times.txt.
struct StopTimeColumns
{
  int Trip, Arrive, Depart, Stop, Sequence, Dist;
};

/// One stop_times.txt row; an absent time is -1 (interpolated later), one of two copies the other.
StopTime ReadStopTime(const Table& t, size_t r, const StopTimeColumns& c, const Feed& feed)
{
  StopTime st;
  st.Stop = Lookup(feed.StopIndex, t, r, c.Stop, "stop_id");
  if (!feed.Stops[st.Stop].HasPosition)
  {
    t.Fail(r, c.Stop, "stop '" + feed.Stops[st.Stop].Id + "' has no stop_lat/stop_lon");
  }
  if (!ToInt(t.Get(r, c.Sequence), st.Sequence) || st.Sequence < 0)
  {
    t.Fail(r, c.Sequence, "'" + t.Get(r, c.Sequence) + "' is not a non-negative integer");
  }
  const std::string& a = t.Get(r, c.Arrive);
  const std::string& d = t.Get(r, c.Depart);
  st.Arrive = st.Depart = -1; // to interpolate
  if (!a.empty() && !ParseTime(a, st.Arrive))
  {
    t.Fail(r, c.Arrive, "malformed time '" + a + "' (expected HH:MM:SS)");
  }
  if (!d.empty() && !ParseTime(d, st.Depart))
  {
    t.Fail(r, c.Depart, "malformed time '" + d + "' (expected HH:MM:SS)");
  }
  if (a.empty() != d.empty())
  {
    (a.empty() ? st.Arrive : st.Depart) = a.empty() ? st.Depart : st.Arrive;
  }
  if (!t.Get(r, c.Dist).empty() && (!ToDouble(t.Get(r, c.Dist), st.Dist) || st.Dist < 0))
  {
    t.Fail(r, c.Dist, "'" + t.Get(r, c.Dist) + "' is not a non-negative number");
  }
  st.Line = t.Lines[r];
  return st;
}

/// Untimed stops between timed ones: linear in stop index.
void InterpolateTimes(std::vector<StopTime>& v)
{
  size_t prev = 0;
  for (size_t i = 1; i < v.size(); ++i)
  {
    if (v[i].Arrive < 0)
    {
      continue;
    }
    for (size_t k = prev + 1; k < i; ++k)
    {
      const double f = double(k - prev) / double(i - prev);
      v[k].Arrive = v[k].Depart = v[prev].Depart + f * (v[i].Arrive - v[prev].Depart);
    }
    prev = i;
  }
}

/// Each stop departs after it arrives, and arrives after the previous one departs.
void CheckTimeOrder(const Trip& trip)
{
  const auto& v = trip.StopTimes;
  for (size_t i = 0; i < v.size(); ++i)
  {
    if (v[i].Depart < v[i].Arrive)
    {
      throw Failure("stop_times.txt:" + std::to_string(v[i].Line) +
        ": column 'departure_time': departs (" + FormatTime(v[i].Depart) + ") before it arrives (" +
        FormatTime(v[i].Arrive) + ") in trip '" + trip.Id + "'");
    }
    if (i > 0 && v[i].Arrive < v[i - 1].Depart)
    {
      throw Failure("stop_times.txt:" + std::to_string(v[i].Line) +
        ": column 'arrival_time': stop times out of order in trip '" + trip.Id + "' (arrives " +
        FormatTime(v[i].Arrive) + " before the previous stop departs " +
        FormatTime(v[i - 1].Depart) + ")");
    }
  }
}

/// Order, check and complete a trip's stop times.
void CompleteStopTimes(Trip& trip)
{
  auto& v = trip.StopTimes;
  std::stable_sort(v.begin(), v.end(),
    [](const StopTime& x, const StopTime& y) { return x.Sequence < y.Sequence; });
  for (size_t i = 1; i < v.size(); ++i)
  {
    if (v[i].Sequence == v[i - 1].Sequence)
    {
      throw Failure("stop_times.txt:" + std::to_string(v[i].Line) +
        ": column 'stop_sequence': duplicate stop_sequence " + std::to_string(v[i].Sequence) +
        " in trip '" + trip.Id + "'");
    }
  }
  if (v.size() < 2)
  {
    return; // dropped later
  }
  if (v.front().Depart < 0 || v.back().Arrive < 0)
  {
    const StopTime& bad = v.front().Depart < 0 ? v.front() : v.back();
    throw Failure("stop_times.txt:" + std::to_string(bad.Line) +
      ": column 'arrival_time': the first and last stops of trip '" + trip.Id + "' need times");
  }
  InterpolateTimes(v);
  CheckTimeOrder(trip);
}

void ReadStopTimes(const Table& t, Feed& feed)
{
  const StopTimeColumns c{ t.Require("trip_id"), t.Require("arrival_time"),
    t.Require("departure_time"), t.Require("stop_id"), t.Require("stop_sequence"),
    t.Column("shape_dist_traveled") };
  for (size_t r = 0; r < t.Rows.size(); ++r)
  {
    const int trip = Lookup(feed.TripIndex, t, r, c.Trip, "trip_id");
    feed.Trips[trip].StopTimes.push_back(ReadStopTime(t, r, c, feed));
  }
  for (auto& trip : feed.Trips)
  {
    CompleteStopTimes(trip);
  }
}

/// Drop trips that cannot run (fewer than 2 stops), then reindex.
void DropShortTrips(Feed& feed, Warnings& warnings)
{
  std::vector<Trip> kept;
  size_t empty = 0;
  for (auto& trip : feed.Trips)
  {
    if (trip.StopTimes.size() == 1)
    {
      warnings.push_back("stop_times.txt:" + std::to_string(trip.StopTimes[0].Line) + ": trip '" +
        trip.Id + "' has one stop; it is not drawn");
    }
    else if (trip.StopTimes.empty())
    {
      ++empty;
    }
    else
    {
      kept.push_back(std::move(trip));
    }
  }
  if (empty)
  {
    warnings.push_back("trips.txt: " + std::to_string(empty) +
      " trip(s) have no stop times; they are not drawn");
  }
  feed.Trips = std::move(kept);
  feed.TripIndex.clear();
  for (size_t i = 0; i < feed.Trips.size(); ++i)
  {
    feed.TripIndex[feed.Trips[i].Id] = static_cast<int>(i);
  }
  if (feed.Trips.empty())
  {
    throw Failure("stop_times.txt: no trip has two or more stop times (empty feed)");
  }
}

/// frequencies.txt; the trips its rows make are counted, against the limit, before any is made.
void ReadFrequencies(const Table& t, Feed& feed, const Limits& limits)
{
  const int ctrip = t.Require("trip_id"), cs = t.Require("start_time"),
            ce = t.Require("end_time"), ch = t.Require("headway_secs"),
            cx = t.Column("exact_times");
  std::uint64_t trips = 0;
  for (size_t r = 0; r < t.Rows.size(); ++r)
  {
    Frequency f;
    f.Trip = Lookup(feed.TripIndex, t, r, ctrip, "trip_id");
    if (!ParseTime(t.Get(r, cs), f.Start))
    {
      t.Fail(r, cs, "malformed time '" + t.Get(r, cs) + "' (expected HH:MM:SS)");
    }
    if (!ParseTime(t.Get(r, ce), f.End))
    {
      t.Fail(r, ce, "malformed time '" + t.Get(r, ce) + "' (expected HH:MM:SS)");
    }
    if (!ToDouble(t.Get(r, ch), f.Headway) || f.Headway < 1)
    {
      t.Fail(r, ch, "'" + t.Get(r, ch) + "' is not a positive number of seconds (1 or more)");
    }
    if (f.End < f.Start)
    {
      t.Fail(r, ce, "end_time is before start_time");
    }
    trips += f.Count();
    if (trips > limits.FrequencyTrips)
    {
      t.Fail(r, ch, "the feed's frequencies make more than " +
          std::to_string(limits.FrequencyTrips) + " trips (" + std::to_string(trips) +
          " with this row's " + std::to_string(f.Count()) + ")");
    }
    // GTFS's enum: 0 or empty frequency-based, 1 schedule-based; anything else is not a choice.
    const std::string exact = t.Get(r, cx);
    if (!exact.empty() && exact != "0" && exact != "1")
    {
      t.Fail(r, cx, "'" + exact + "' is not 0 or 1 (0 or empty: frequency-based, 1: exact times)");
    }
    f.ExactTimes = exact == "1";
    feed.Frequencies.push_back(f);
  }
}

/// transfers.txt: references only.
void CheckTransfers(const Table& t, const Feed& feed, Warnings& warnings)
{
  const int cf = t.Column("from_stop_id"), ct = t.Column("to_stop_id");
  for (size_t r = 0; r < t.Rows.size(); ++r)
  {
    for (int c : { cf, ct })
    {
      if (c >= 0 && !t.Get(r, c).empty() && !feed.StopIndex.count(t.Get(r, c)))
      {
        warnings.push_back(
          t.Where(r, c) + "unknown stop_id '" + t.Get(r, c) + "'; the transfer is ignored");
      }
    }
  }
}

void WarnShapeless(const Feed& feed, Warnings& warnings)
{
  size_t noShape = 0;
  for (const auto& trip : feed.Trips)
  {
    noShape += trip.Shape < 0 ? 1 : 0;
  }
  if (noShape)
  {
    warnings.push_back("trips.txt: " + std::to_string(noShape) +
      " trip(s) have no usable shape; they run on the line through their stops");
  }
}

/// calendar.txt and/or calendar_dates.txt, both parsed before either is read.
void ReadServices(const FeedFiles& files, Feed& feed, const Limits& limits)
{
  auto calendar = LoadTable(files, "calendar.txt", false, limits);
  auto calendarDates = LoadTable(files, "calendar_dates.txt", false, limits);
  if (!calendar && !calendarDates)
  {
    throw Failure("calendar.txt: required file missing from the feed (and no calendar_dates.txt)");
  }
  if (calendar)
  {
    ReadCalendar(*calendar, feed);
  }
  if (calendarDates)
  {
    ReadCalendarDates(*calendarDates, feed);
  }
}

/// The files in the order they refer to each other, then the checks across them.
void ParseFeed(const FeedFiles& files, Feed& feed, Warnings& warnings, const Limits& limits)
{
  if (std::none_of(files.begin(), files.end(), [](const auto& f) { return IsFeedFile(f.first); }))
  {
    throw Failure("empty feed: no GTFS .txt files");
  }
  const auto required = [&](const char* name) { return LoadTable(files, name, true, limits); };
  const auto optional = [&](const char* name) { return LoadTable(files, name, false, limits); };
  ReadAgencies(*required("agency.txt"), feed);
  ReadRoutes(*required("routes.txt"), feed, warnings);
  ReadStops(*required("stops.txt"), feed);
  ReadServices(files, feed, limits);
  feed.ServiceSpan(feed.FeedStart, feed.FeedEnd);
  if (auto t = optional("feed_info.txt"))
  {
    ReadFeedInfo(*t, feed);
  }
  if (auto t = optional("shapes.txt"))
  {
    ReadShapes(*t, feed, warnings);
  }
  ReadTrips(*required("trips.txt"), feed, warnings);
  ReadStopTimes(*required("stop_times.txt"), feed);
  DropShortTrips(feed, warnings);
  if (auto t = optional("frequencies.txt"))
  {
    ReadFrequencies(*t, feed, limits);
  }
  if (auto t = optional("transfers.txt"))
  {
    CheckTransfers(*t, feed, warnings);
  }
  WarnShapeless(feed, warnings);
}
}

//------------------------------------------------------------------------------
bool ReadFeedFiles(
  const std::string& path, FeedFiles& files, std::string* message, const Limits& limits)
{
  std::string m;
  files.clear();
  struct stat st;
  if (path.find('\0') != std::string::npos)
  {
    m = path.substr(0, path.find('\0')) + ": the file name holds a NUL character";
  }
  else if (path.empty())
  {
    m = "no feed file name given";
  }
  else if (stat(path.c_str(), &st) != 0)
  {
    m = path + (errno == ENOENT ? std::string(": no such file or folder")
                                : std::string(": cannot open (") + std::strerror(errno) + ")");
  }
  else if (S_ISDIR(st.st_mode) ? ReadFolder(path, files, &m, limits)
                               : ReadZip(path, files, &m, limits))
  {
    return true;
  }
  files.clear();
  if (message)
  {
    *message = m;
  }
  return false;
}

std::uint64_t Frequency::Count() const
{
  // Parse() checks the times (below 1000 h) and Headway (>= 1 s); NaN or huge counts are clamped all the same.
  const double n = std::ceil((this->End - this->Start) / this->Headway);
  return !(n > 0) ? 0 : n >= 1e18 ? std::uint64_t(1e18) : static_cast<std::uint64_t>(n);
}

bool ParseDate(const std::string& text, Day& day)
{
  int y, mo, d;
  if (!ParseCalendarDate(text, y, mo, d, /*allowCompact=*/true))
  {
    return false;
  }
  const date::year_month_day ymd{ date::year(y), date::month(static_cast<unsigned>(mo)),
    date::day(static_cast<unsigned>(d)) };
  day = static_cast<Day>(date::sys_days(ymd).time_since_epoch().count());
  return true;
}

std::string FormatDate(Day day)
{
  const date::year_month_day ymd{ date::sys_days(date::days(day)) };
  char buf[16];
  std::snprintf(buf, sizeof(buf), "%04d-%02u-%02u", static_cast<int>(ymd.year()),
    static_cast<unsigned>(ymd.month()), static_cast<unsigned>(ymd.day()));
  return buf;
}

int Weekday(Day day)
{
  const unsigned c = date::weekday(date::sys_days(date::days(day))).c_encoding(); // 0 = Sunday
  return static_cast<int>((c + 6) % 7);
}

bool ParseTime(const std::string& text, double& seconds)
{
  ClockFormat format;
  format.MaxHours = 999;
  format.RequireSeconds = true;
  return ParseClockTime(text, seconds, format);
}

std::string Route::DisplayName() const
{
  return !this->ShortName.empty() ? this->ShortName
                                  : (!this->LongName.empty() ? this->LongName : this->Id);
}

bool Service::RunsOn(Day day) const
{
  const auto it = this->Exceptions.find(day);
  if (it != this->Exceptions.end())
  {
    return it->second == 1;
  }
  return this->HasCalendar && day >= this->Start && day <= this->End &&
    this->Days[static_cast<size_t>(Weekday(day))];
}

void Feed::ServiceSpan(Day& first, Day& last) const
{
  first = 0;
  last = -1;
  bool any = false;
  auto add = [&](Day a, Day b) {
    first = any ? std::min(first, a) : a;
    last = any ? std::max(last, b) : b;
    any = true;
  };
  for (const auto& s : this->Services)
  {
    if (s.HasCalendar)
    {
      add(s.Start, s.End);
    }
    for (const auto& e : s.Exceptions)
    {
      if (e.second == 1)
      {
        add(e.first, e.first);
      }
    }
  }
}

bool Parse(const FeedFiles& files, Feed& feed, std::vector<std::string>* warnings,
  std::string* message, const Limits& limits)
{
  std::vector<std::string> w;
  const std::string source = feed.Source;
  feed = Feed{};
  feed.Source = source;
  try
  {
    ParseFeed(files, feed, w, limits);
  }
  catch (const Failure& f)
  {
    if (message)
    {
      // One line, even when a quoted field holds a line break.
      message->clear();
      for (const char* c = f.what(); *c; ++c)
      {
        *message += *c == '\n' ? std::string("\\n") : *c == '\r' ? std::string("\\r") : std::string(1, *c);
      }
    }
    feed = Feed{};
    feed.Source = source;
    return false;
  }
  catch (const std::bad_alloc&)
  {
    if (message)
    {
      *message = "cannot parse the feed: out of memory";
    }
    feed = Feed{};
    feed.Source = source;
    return false;
  }
  catch (const std::exception&)
  {
    if (message)
    {
      *message = "cannot parse the feed: an unexpected library error";
    }
    feed = Feed{};
    feed.Source = source;
    return false;
  }
  if (warnings)
  {
    for (auto& line : w)
    {
      std::string one;
      for (char c : line)
      {
        one += c == '\n' ? std::string("\\n") : c == '\r' ? std::string("\\r") : std::string(1, c);
      }
      warnings->push_back(one);
    }
  }
  return true;
}

bool Load(const std::string& path, Feed& feed, std::vector<std::string>* warnings,
  std::string* message, const Limits& limits)
{
  FeedFiles files;
  bool read;
  try
  {
    read = ReadFeedFiles(path, files, message, limits);
  }
  catch (const std::bad_alloc&)
  {
    files.clear();
    read = false;
    if (message)
    {
      *message = path + ": out of memory while reading the feed";
    }
  }
  if (!read)
  {
    return false;
  }
  feed.Source = path;
  std::vector<std::string> w;
  if (!Parse(files, feed, &w, message, limits))
  {
    if (message)
    {
      *message = path + ": " + *message;
    }
    return false;
  }
  if (warnings)
  {
    for (auto& s : w)
    {
      warnings->push_back(path + ": " + s);
    }
  }
  return true;
}
}
}
