// SPDX-License-Identifier: BSD-3-Clause
// Fuzz target: the GTFS reader (vtkMiniBayGTFSReader: libzip, the CSV rules,
// the feed's validation, the service calendar, the schedule and the trains
// at a few times of the day). An input starting with a zip signature is the
// feed as a .zip; otherwise it is a feed folder written as text, each file
// introduced by a line "@@ <name>" (MakeFuzzSeeds.py writes both kinds).
#include "MiniBayFuzzUtilities.h"

#include <vtkMiniBayGTFSReader.h>
#include <vtkNew.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

namespace
{
/// A folder of this process, emptied of the previous input's files.
std::string FeedFolder()
{
  static std::string dir;
  if (dir.empty())
  {
    const char* tmp = std::getenv("TMPDIR");
    dir = std::string(tmp && *tmp ? tmp : "/tmp") + "/minibay-fuzz-gtfs-" +
      std::to_string(static_cast<long>(getpid()));
  }
  static const char* names[] = { "agency.txt", "routes.txt", "stops.txt", "trips.txt",
    "stop_times.txt", "calendar.txt", "calendar_dates.txt", "shapes.txt", "frequencies.txt",
    "feed_info.txt", "transfers.txt" };
  ::mkdir(dir.c_str(), 0700);
  for (const char* n : names)
  {
    std::remove((dir + "/" + n).c_str());
  }
  return dir;
}

/// Split "@@ name\n<content>" blocks into files of the folder (unknown names are skipped).
void WriteFolder(const std::string& text, const std::string& dir)
{
  size_t at = text.find("@@ ");
  while (at != std::string::npos)
  {
    const size_t eol = text.find('\n', at);
    if (eol == std::string::npos)
    {
      return;
    }
    const std::string name = text.substr(at + 3, eol - at - 3);
    size_t next = text.find("\n@@ ", eol);
    const std::string body =
      text.substr(eol + 1, next == std::string::npos ? std::string::npos : next - eol);
    if (name.size() < 40 && name.find('/') == std::string::npos && name.find(".txt") != std::string::npos)
    {
      std::ofstream(dir + "/" + name, std::ios::binary) << body;
    }
    at = next == std::string::npos ? next : next + 1;
  }
}
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const bool quiet = (minibay::fuzz::QuietVTK(), true);
  (void)quiet;
  std::string path;
  if (size >= 4 && data[0] == 'P' && data[1] == 'K' && data[2] == 3 && data[3] == 4)
  {
    path = minibay::fuzz::WriteInput(data, size, ".zip");
  }
  else
  {
    path = FeedFolder();
    WriteFolder(std::string(reinterpret_cast<const char*>(data), size), path);
  }
  vtkNew<vtkMiniBayGTFSReader> reader;
  reader->SetFileName(path.c_str());
  reader->SetServiceDate("2024-03-05");
  for (double t : { 0.0, 8.0 * 3600 + 150.0, 25.0 * 3600 })
  {
    reader->SetTime(t);
    reader->Update();
  }
  return 0;
}
