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
namespace
{
/// This process's temporary name ending in suffix.
std::string ProcessPath(const std::string& suffix)
{
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir && *dir ? dir : "/tmp") + "/minibay-fuzz-" +
    std::to_string(static_cast<long>(getpid())) + suffix;
}

void Write(const std::string& path, const uint8_t* data, size_t size)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out)
  {
    std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
}
}

std::string WriteInput(const uint8_t* data, size_t size, const std::string& suffix)
{
  static std::map<std::string, std::string> paths;
  std::string& path = paths[suffix];
  if (path.empty())
  {
    path = ProcessPath(suffix);
  }
  Write(path, data, size);
  return path;
}

std::string WriteInputInFolder(
  const uint8_t* data, size_t size, const std::string& suffix, const std::string& relative)
{
  const std::string folder = ProcessPath(suffix);
  // The folders on the way to the file, once each run (mkdir of an existing one is a no-op).
  for (std::string::size_type slash = 0; slash != std::string::npos;
       slash = relative.find('/', slash + 1))
  {
    mkdir((folder + "/" + relative.substr(0, slash)).c_str(), 0755);
  }
  Write(folder + "/" + relative, data, size);
  return folder;
}

void QuietVTK()
{
  vtkObject::GlobalWarningDisplayOff();
}
}
}
