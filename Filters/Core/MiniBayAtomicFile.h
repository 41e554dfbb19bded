// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayAtomicFile.h
 * @brief Atomic file output: write a temporary file beside the target, flush it, rename it.
 *
 * Plain C++ (POSIX), shared by every MiniBay writer (PNG images, glTF
 * models, OpenVDB grids). A reader of the target sees the old file or the
 * whole new one, never half of it: the content goes to a temporary name in
 * the target's folder (so the rename stays on one file system), is flushed
 * to disk (fsync), then renamed over the target. On any failure the
 * temporary is removed and an existing target is left as it was.
 *
 * Error texts are one line without the file name, for the caller's prefix
 * ("out.png: output image: " + error).
 */
#ifndef MiniBayAtomicFile_h
#define MiniBayAtomicFile_h

#include "MiniBayCoreModule.h" // for the export macro

#include <cstddef>
#include <functional>
#include <string>

namespace minibay
{
/**
 * Whether fileName can be created: its folder exists and is writable, and
 * fileName is not a folder, a FIFO, a device or a socket (the rename would
 * replace it with a regular file) and holds no NUL. On false, error says which.
 */
MINIBAYCORE_EXPORT bool CheckWritableFile(const std::string& fileName, std::string& error);

/**
 * Writes the file through `write`, which must put the whole content at the
 * temporary path it is given and return true; on failure it returns false
 * (and may set its error argument) or throws a std::exception. Then the
 * temporary is flushed and renamed over fileName. Returns false with error
 * set when the folder is not writable, `write` fails, or the flush or the
 * rename fails; no temporary and no new fileName are left behind then.
 */
MINIBAYCORE_EXPORT bool WriteFileAtomically(const std::string& fileName,
  const std::function<bool(const std::string& tempName, std::string& error)>& write,
  std::string& error);

/// WriteFileAtomically with the given bytes as the content.
MINIBAYCORE_EXPORT bool WriteBytesAtomically(
  const std::string& fileName, const void* data, std::size_t size, std::string& error);
}

#endif
