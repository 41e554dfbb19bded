// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MiniBayImageCheck.h
 * @brief Validation of a PNG or JPEG texture before VTK's image readers decode it.
 *
 * vtkPNGReader and vtkJPEGReader allocate the image their header declares
 * and hand libpng/libjpeg errors to handlers that may abort the process (a
 * 2^31-1 pixel wide PNG, a stream corrupt after the signature). Here the
 * whole stream is decoded first, one row at a time, with the libraries'
 * errors caught (setjmp), so a texture that passes decodes in VTK too.
 *
 * Requirements, with their reasons:
 * - a PNG or JPEG signature (the only image types of glTF 2.0; VTK would
 *   otherwise pick any of its readers from the bytes);
 * - width and height at most MaxImageSide (16384, the largest texture
 *   OpenGL implementations commonly accept);
 * - width x height x channels x bytes per channel, as VTK stores the
 *   decoded image, at most MaxImageBytes (256 MiB), so one texture cannot
 *   take the memory of the whole scene;
 * - the stream decodes to its last row without a library error (CRC of a
 *   critical chunk, bad compressed data, truncation);
 * - a JPEG's data do not end before the image does (libjpeg only warns,
 *   but vtkJPEGReader's memory source, used for embedded images, then
 *   reads past the buffer).
 *
 * Errors are one line, without the image's name (the caller's prefix).
 */
#ifndef MiniBayImageCheck_h
#define MiniBayImageCheck_h

#include <cstddef>
#include <cstdint>
#include <string>

namespace minibay
{
/// Widest and tallest texture accepted, in pixels.
constexpr std::uint32_t MaxImageSide = 16384;
/// Largest decoded texture accepted, in bytes.
constexpr std::uint64_t MaxImageBytes = std::uint64_t(256) << 20;

/// Which of the two glTF image types the bytes start with.
enum class ImageType
{
  Unknown,
  PNG,
  JPEG
};

/// The type by signature (Unknown for anything but PNG and JPEG).
ImageType DetectImageType(const unsigned char* data, std::size_t size);

/**
 * Decode a PNG or JPEG held in memory and check it against the limits
 * above. On success `decodedBytes` (when given) is the size VTK's reader
 * will allocate. On failure `error` says why in one line.
 */
bool CheckImage(const unsigned char* data,
  std::size_t size,
  std::string& error,
  std::uint64_t* decodedBytes = nullptr);
}

#endif
