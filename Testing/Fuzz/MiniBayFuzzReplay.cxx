// SPDX-License-Identifier: BSD-3-Clause
// Replays a fuzz target over files (or every file of folders), in name order:
// the regression test of a corpus in the normal build. A crash, a sanitizer
// report or a hang fails the test; the target's own result is ignored, as
// libFuzzer does.
#include "MiniBayFuzzUtilities.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

int main(int argc, char* argv[])
{
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (int i = 1; i < argc; ++i)
  {
    const fs::path arg(argv[i]);
    std::error_code ec;
    if (fs::is_directory(arg, ec))
    {
      for (const auto& entry : fs::recursive_directory_iterator(arg))
      {
        if (entry.is_regular_file())
        {
          files.push_back(entry.path());
        }
      }
    }
    else if (fs::is_regular_file(arg, ec))
    {
      files.push_back(arg);
    }
    else
    {
      std::fprintf(stderr, "replay: %s: no such file or folder\n", argv[i]);
      return 1;
    }
  }
  if (files.empty())
  {
    std::fprintf(stderr, "replay: no input files\n");
    return 1;
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& f : files)
  {
    std::ifstream in(f, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::fprintf(stderr, "replay: %s (%zu bytes)\n", f.c_str(), bytes.size());
    LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
  }
  std::fprintf(stderr, "replay: %zu inputs, no crash\n", files.size());
  return 0;
}
