// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayFuzzUtilities.h"

#include <vtkObject.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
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

void QuietVTK()
{
  vtkObject::GlobalWarningDisplayOff();
}
}
}
