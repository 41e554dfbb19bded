// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayImageCheck.h"

#include <MiniBayMessage.h>

#include "vtk_jpeg.h"
#include <jerror.h> // JWRN_JPEG_EOF
#include "vtk_png.h"

#include <csetjmp>
#include <cstdio>
#include <cstring>

namespace minibay
{
namespace
{
/// The library's message, printable ASCII only (it may quote chunk names).
std::string Words(const char* message)
{
  return PrintableLine(message, 160);
}

std::uint32_t BigEndian32(const unsigned char* p)
{
  return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) |
    std::uint32_t(p[3]);
}

bool CheckSides(std::uint64_t width, std::uint64_t height, const char* type, std::string& error)
{
  if (width == 0 || height == 0 || width > MaxImageSide || height > MaxImageSide)
  {
    error = std::string(type) + " declares " + std::to_string(width) + " x " +
      std::to_string(height) + " pixels; textures must be 1-" + std::to_string(MaxImageSide) +
      " pixels per side";
    return false;
  }
  return true;
}

bool CheckDecoded(std::uint64_t bytes,
  std::uint64_t width,
  std::uint64_t height,
  const char* type,
  std::string& error)
{
  if (bytes > MaxImageBytes)
  {
    error = std::string(type) + " of " + std::to_string(width) + " x " + std::to_string(height) +
      " pixels decodes to " + std::to_string(bytes >> 20) + " MiB, more than the " +
      std::to_string(MaxImageBytes >> 20) + " MiB a texture may take";
    return false;
  }
  return true;
}

// libpng: errors jump back to CheckPNG; nothing with a destructor lives
// between its setjmp and the decoding calls.
struct PNGSource
{
  const unsigned char* Data = nullptr;
  std::size_t Size = 0;
  std::size_t At = 0;
  png_bytep Row = nullptr;
  char Message[200] = { 0 };
};

extern "C" void MiniBayPNGError(png_structp png, png_const_charp message)
{
  auto* src = static_cast<PNGSource*>(png_get_error_ptr(png));
  std::snprintf(src->Message, sizeof(src->Message), "%s", message ? message : "");
  png_longjmp(png, 1);
}

extern "C" void MiniBayPNGWarning(png_structp, png_const_charp) {}

extern "C" void MiniBayPNGRead(png_structp png, png_bytep out, png_size_t n)
{
  auto* src = static_cast<PNGSource*>(png_get_io_ptr(png));
  if (n > src->Size - src->At)
  {
    png_error(png, "the stream ends early (truncated)");
  }
  std::memcpy(out, src->Data + src->At, n);
  src->At += n;
}

/// Reads the info and every row; returns the decoded size (as VTK stores it).
std::uint64_t DecodePNG(png_structp png, png_infop info, PNGSource& src, std::string* error)
{
  png_read_info(png, info);
  // The transforms vtkPNGReader applies: palette to RGB, gray to 8 bits, tRNS to alpha.
  const int colorType = png_get_color_type(png, info);
  if (colorType == PNG_COLOR_TYPE_PALETTE)
  {
    png_set_palette_to_rgb(png);
  }
  if (colorType == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(png, info) < 8)
  {
    png_set_expand_gray_1_2_4_to_8(png);
  }
  if (png_get_valid(png, info, PNG_INFO_tRNS))
  {
    png_set_tRNS_to_alpha(png);
  }
  const int passes = png_set_interlace_handling(png);
  png_read_update_info(png, info);
  const std::uint64_t width = png_get_image_width(png, info);
  const std::uint64_t height = png_get_image_height(png, info);
  const std::uint64_t rowBytes = png_get_rowbytes(png, info);
  if (!CheckDecoded(rowBytes * height, width, height, "PNG", *error))
  {
    return 0;
  }
  src.Row = static_cast<png_bytep>(png_malloc(png, rowBytes));
  for (int pass = 0; pass < passes; ++pass)
  {
    for (std::uint64_t y = 0; y < height; ++y)
    {
      png_read_row(png, src.Row, nullptr);
    }
  }
  png_read_end(png, nullptr);
  return rowBytes * height;
}

bool CheckPNG(const unsigned char* data,
  std::size_t size,
  std::string& error,
  std::uint64_t* decodedBytes)
{
  // The IHDR chunk follows the 8-byte signature: its sides before libpng allocates.
  if (size < 33 || BigEndian32(data + 8) != 13 || std::memcmp(data + 12, "IHDR", 4) != 0)
  {
    error = "corrupt PNG: no IHDR chunk after the signature";
    return false;
  }
  if (!CheckSides(BigEndian32(data + 16), BigEndian32(data + 20), "PNG", error))
  {
    return false;
  }
  PNGSource src;
  src.Data = data;
  src.Size = size;
  png_structp png =
    png_create_read_struct(PNG_LIBPNG_VER_STRING, &src, MiniBayPNGError, MiniBayPNGWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info)
  {
    png_destroy_read_struct(&png, nullptr, nullptr);
    error = "out of memory while checking the PNG";
    return false;
  }
  std::uint64_t decoded = 0;
  error.clear();
  if (setjmp(png_jmpbuf(png)))
  {
    png_free(png, src.Row);
    png_destroy_read_struct(&png, &info, nullptr);
    error = "corrupt PNG: " + Words(src.Message);
    return false;
  }
  png_set_user_limits(png, MaxImageSide, MaxImageSide);
  png_set_read_fn(png, &src, MiniBayPNGRead);
  decoded = DecodePNG(png, info, src, &error);
  png_free(png, src.Row);
  png_destroy_read_struct(&png, &info, nullptr);
  if (decodedBytes)
  {
    *decodedBytes = decoded;
  }
  return error.empty();
}

// libjpeg: the same pattern, its error manager first in a struct of ours.
struct JPEGErrors
{
  jpeg_error_mgr Manager;
  std::jmp_buf Jump;
  char Message[JMSG_LENGTH_MAX] = { 0 };
  bool Truncated = false; ///< the data ended before the image did
};

extern "C" void MiniBayJPEGError(j_common_ptr cinfo)
{
  auto* errors = reinterpret_cast<JPEGErrors*>(cinfo->err);
  (*cinfo->err->format_message)(cinfo, errors->Message);
  std::longjmp(errors->Jump, 1);
}

// Warnings are tolerated, as vtkJPEGReader tolerates them, but one: data
// that end before the image does. libjpeg's memory source pads those with
// an end marker; vtkJPEGReader's own memory source (embedded glTF images)
// does not, and reads past the buffer (a crash found by the `image` fuzz
// target: a marker length pointing past the end).
extern "C" void MiniBayJPEGMessage(j_common_ptr cinfo, int level)
{
  if (level < 0 && cinfo->err->msg_code == JWRN_JPEG_EOF)
  {
    reinterpret_cast<JPEGErrors*>(cinfo->err)->Truncated = true;
  }
}

std::uint64_t DecodeJPEG(jpeg_decompress_struct& cinfo, std::string* error)
{
  jpeg_read_header(&cinfo, TRUE);
  if (!CheckSides(cinfo.image_width, cinfo.image_height, "JPEG", *error))
  {
    return 0;
  }
  jpeg_calc_output_dimensions(&cinfo);
  const std::uint64_t width = cinfo.output_width, height = cinfo.output_height;
  const std::uint64_t rowBytes = width * static_cast<std::uint64_t>(cinfo.output_components);
  if (!CheckDecoded(rowBytes * height, width, height, "JPEG", *error))
  {
    return 0;
  }
  jpeg_start_decompress(&cinfo);
  JSAMPARRAY row = (*cinfo.mem->alloc_sarray)(
    reinterpret_cast<j_common_ptr>(&cinfo), JPOOL_IMAGE, static_cast<JDIMENSION>(rowBytes), 1);
  while (cinfo.output_scanline < cinfo.output_height)
  {
    jpeg_read_scanlines(&cinfo, row, 1);
  }
  jpeg_finish_decompress(&cinfo);
  return rowBytes * height;
}

bool CheckJPEG(const unsigned char* data,
  std::size_t size,
  std::string& error,
  std::uint64_t* decodedBytes)
{
  jpeg_decompress_struct cinfo;
  JPEGErrors errors;
  cinfo.err = jpeg_std_error(&errors.Manager);
  errors.Manager.error_exit = MiniBayJPEGError;
  errors.Manager.emit_message = MiniBayJPEGMessage;
  std::uint64_t decoded = 0;
  error.clear();
  if (setjmp(errors.Jump))
  {
    jpeg_destroy_decompress(&cinfo);
    error = "corrupt JPEG: " + Words(errors.Message);
    return false;
  }
  jpeg_create_decompress(&cinfo);
  // A progressive image keeps its coefficients whole: bound them too.
  cinfo.mem->max_memory_to_use = static_cast<long>(2 * MaxImageBytes + (64 << 20));
  jpeg_mem_src(&cinfo, data, static_cast<unsigned long>(size));
  decoded = DecodeJPEG(cinfo, &error);
  jpeg_destroy_decompress(&cinfo);
  if (error.empty() && errors.Truncated)
  {
    error = "truncated JPEG: the data end before the image does";
  }
  if (decodedBytes)
  {
    *decodedBytes = decoded;
  }
  return error.empty();
}
}

ImageType DetectImageType(const unsigned char* data, std::size_t size)
{
  static const unsigned char png[8] = { 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n' };
  if (size >= 8 && std::memcmp(data, png, 8) == 0)
  {
    return ImageType::PNG;
  }
  if (size >= 3 && data[0] == 0xFF && data[1] == 0xD8 && data[2] == 0xFF)
  {
    return ImageType::JPEG;
  }
  return ImageType::Unknown;
}

bool CheckImage(const unsigned char* data,
  std::size_t size,
  std::string& error,
  std::uint64_t* decodedBytes)
{
  switch (DetectImageType(data, size))
  {
    case ImageType::PNG:
      return CheckPNG(data, size, error, decodedBytes);
    case ImageType::JPEG:
      return CheckJPEG(data, size, error, decodedBytes);
    default:
      error = "neither a PNG nor a JPEG image (no PNG or JPEG signature)";
      return false;
  }
}
}
