// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayInputFile.h
 * @brief One rule for every file MiniBay reads: a regular file of a size known before reading.
 *
 * Plain C++ (POSIX), shared by every MiniBay reader (scene files, DEMs,
 * glTF and its buffers, map layers, OpenVDB grids, GTFS feeds, event
 * files). A FIFO, a device, a socket or a folder is refused before it is
 * opened for reading (so nothing blocks on a FIFO and nothing reads
 * /dev/zero until memory runs out), a name with an embedded NUL is refused
 * (it would open a different file), and a file larger than the caller's
 * limit is refused from its size alone. Reading opens with O_NONBLOCK and
 * checks the opened descriptor again, so a file swapped for a FIFO between
 * the check and the open does not block either.
 *
 * Every path that passes is remembered (device and inode) for
 * IsInputFile(), so a command can refuse to write its output over one of
 * its own inputs.
 *
 * Error texts are one line without the file name, for the caller's prefix
 * ("scene.json: " + error).
 */
#ifndef MiniBayInputFile_h
#define MiniBayInputFile_h

#include "MiniBayCoreModule.h" // for the export macro

#include <cstdint>
#include <string>

namespace minibay
{
/// Byte sizes for limits.
constexpr std::uint64_t MiB = std::uint64_t(1) << 20;
constexpr std::uint64_t GiB = std::uint64_t(1) << 30;

/// The size limit for a text file read whole (scene files, event files): 64 MiB.
constexpr std::uint64_t TextFileLimit = 64 * MiB;

/**
 * Whether path names a regular file of at most maxBytes (symbolic links
 * followed). On false, error says why in one line: no such file, not a
 * regular file (a FIFO, a device, a socket, a folder), a NUL in the name,
 * or larger than the limit. On true, size holds the file's size when given.
 */
MINIBAYCORE_EXPORT bool CheckInputFile(
  const std::string& path, std::uint64_t maxBytes, std::string& error, std::uint64_t* size = nullptr);

/**
 * Reads the whole regular file at path (at most maxBytes) into content.
 * Returns false with error set for anything CheckInputFile refuses, a read
 * error, or a file that grew past the limit while it was read.
 */
MINIBAYCORE_EXPORT bool ReadInputFile(
  const std::string& path, std::uint64_t maxBytes, std::string& content, std::string& error);

/**
 * Whether path is (the same device and inode as) a file that passed
 * CheckInputFile or ReadInputFile in this process.
 */
MINIBAYCORE_EXPORT bool IsInputFile(const std::string& path);

/// A byte count in words for messages ("3.0 GiB", "512 MiB", "300 bytes").
MINIBAYCORE_EXPORT std::string FormatBytes(std::uint64_t bytes);

/**
 * The memory this process may use, in bytes: the machine's physical memory,
 * or the address-space or data-segment limit (ulimit -v, -d) when lower.
 * Allocation checks compare a request's size against it before allocating.
 */
MINIBAYCORE_EXPORT std::uint64_t MemoryLimit();
}

#endif
