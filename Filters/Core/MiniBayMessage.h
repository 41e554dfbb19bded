// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayMessage.h
 * @brief Text from files and libraries made fit for a one-line error message.
 *
 * Plain C++, shared by every MiniBay error that quotes what it did not
 * write itself: a scene file's keys and values, a glTF URI, GDAL's,
 * libpng's or libjpeg's reasons. Messages stay one printable line of a
 * bounded length: a 10 MB unknown key is not echoed whole, and a newline,
 * a NUL or an escape sequence in a file never reaches the terminal.
 */
#ifndef MiniBayMessage_h
#define MiniBayMessage_h

#include "MiniBayCoreModule.h" // for the export macro

#include <cstddef>
#include <string>

namespace minibay
{
/**
 * text as one printable line: every control byte (below 0x20, and 0x7f)
 * becomes `replacement`, and text longer than maxLength bytes is cut there
 * and marked "... (N bytes)". Bytes from 0x80 up are kept (UTF-8 names).
 */
MINIBAYCORE_EXPORT std::string PrintableLine(
  const std::string& text, std::size_t maxLength = 4096, char replacement = '?');
}

#endif
