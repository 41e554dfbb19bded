// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayFuzzUtilities.h
 * @brief What every fuzz target shares: the input as a file, VTK kept quiet.
 *
 * MiniBay's readers take file names (as users give them), so each input is
 * written to one temporary file per process and per suffix, reused from run
 * to run (no file system growth over millions of runs).
 */
#ifndef MiniBayFuzzUtilities_h
#define MiniBayFuzzUtilities_h

#include <cstddef>
#include <cstdint>
#include <string>

namespace minibay
{
namespace fuzz
{
/// Write the input to this process's temporary file ending in `suffix`; returns its path.
std::string WriteInput(const uint8_t* data, size_t size, const std::string& suffix);

/**
 * Write the input to `relative` inside this process's temporary folder
 * ending in `suffix` (created with the folders `relative` names); returns
 * the folder's path. For readers that take a folder (a tile pyramid).
 */
std::string WriteInputInFolder(
  const uint8_t* data, size_t size, const std::string& suffix, const std::string& relative);

/// Silence VTK's error output (errors are expected; crashes are what count).
void QuietVTK();
}
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

#endif
