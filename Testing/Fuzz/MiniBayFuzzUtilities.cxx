// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayFuzzUtilities.h"

#include <vtkObject.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sys/stat.h>
#include <unistd.h>

namespace minibay
{
namespace fuzz
{
std::string WriteInput(const uint8_t* data, size_t size, const std::string& suffix)
{
  static std::map<std::string, std::string> paths;
  std::string& path = paths[suffix];
  if (path.empty())
  {
    const char* dir = std::getenv("TMPDIR");
    path = std::string(dir && *dir ? dir : "/tmp") + "/minibay-fuzz-" +
      std::to_string(static_cast<long>(getpid())) + suffix;
  }
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out)
  {
    std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
  return path;
}

std::string WriteInputInFolder(
  const uint8_t* data, size_t size, const std::string& suffix, const std::string& relative)
{
  const char* dir = std::getenv("TMPDIR");
  const std::string folder = std::string(dir && *dir ? dir : "/tmp") + "/minibay-fuzz-" +
    std::to_string(static_cast<long>(getpid())) + suffix;
  // The folders on the way to the file, once each run (mkdir of an existing one is a no-op).
  for (std::string::size_type slash = 0; slash != std::string::npos;
       slash = relative.find('/', slash + 1))
  {
    mkdir((folder + "/" + relative.substr(0, slash)).c_str(), 0755);
  }
  const std::string path = folder + "/" + relative;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out)
  {
    std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
  return folder;
}

void QuietVTK()
{
  vtkObject::GlobalWarningDisplayOff();
}
}
}
