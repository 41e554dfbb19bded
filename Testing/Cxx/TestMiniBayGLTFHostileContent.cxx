// SPDX-License-Identifier: BSD-3-Clause
// Hostile glTF content: node hierarchies and counts that exhaust the stack
// or the memory, PNG/JPEG textures that crash the image libraries, and
// values that draw nothing (NaN vertices, 1e300 transforms). Each is one
// error naming the file and the field; nothing is allocated for them.
#include "MiniBayGLTFTestFiles.h"

#include "vtkImageData.h"
#include "vtkJPEGWriter.h"
#include "vtkPNGWriter.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <unistd.h>

namespace
{
using namespace minibay_test;

/// A w x h RGB gradient, encoded by VTK's writer of type W.
template<typename W>
std::string Encoded(int w, int h)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(w, h, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* p = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int i = 0; i < w * h * 3; ++i)
  {
    p[i] = static_cast<unsigned char>(i * 7);
  }
  vtkNew<W> writer;
  writer->SetInputData(image);
  writer->WriteToMemoryOn();
  writer->Write();
  vtkUnsignedCharArray* out = writer->GetResult();
  return std::string(reinterpret_cast<const char*>(out->GetPointer(0)),
    static_cast<std::size_t>(out->GetNumberOfValues()));
}

uint32_t Crc32(const std::string& bytes, std::size_t from, std::size_t n)
{
  uint32_t crc = 0xFFFFFFFFu;
  for (std::size_t i = from; i < from + n; ++i)
  {
    crc ^= static_cast<unsigned char>(bytes[i]);
    for (int k = 0; k < 8; ++k)
    {
      crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
  }
  return ~crc;
}

void PutBig32(std::string& bytes, std::size_t at, uint32_t v)
{
  for (int i = 0; i < 4; ++i)
  {
    bytes[at + i] = static_cast<char>((v >> (24 - 8 * i)) & 0xFF);
  }
}

/// The PNG with its IHDR sides replaced (and its CRC made right again).
std::string PNGSides(std::string png, uint32_t w, uint32_t h)
{
  PutBig32(png, 16, w);
  PutBig32(png, 20, h);
  PutBig32(png, 29, Crc32(png, 12, 17));
  return png;
}

/// The JPEG with its frame header's sides replaced (SOF2: VTK writes progressive JPEGs).
std::string JPEGSides(std::string jpeg, uint16_t w, uint16_t h)
{
  auto sof = jpeg.find("\xFF\xC2");
  sof = sof == std::string::npos ? jpeg.find("\xFF\xC0") : sof;
  jpeg[sof + 5] = static_cast<char>(h >> 8);
  jpeg[sof + 6] = static_cast<char>(h & 0xFF);
  jpeg[sof + 7] = static_cast<char>(w >> 8);
  jpeg[sof + 8] = static_cast<char>(w & 0xFF);
  return jpeg;
}

/// The triangle with one texture: `image` is the images[0] JSON object.
std::string Textured(const std::string& image)
{
  return TriangleGLTF("[{ \"mesh\": 0 }]",
    Triangle(),
    ", \"images\": [ " + image + " ], \"textures\": [ { \"source\": 0 } ]");
}

/// The triangle with an image in a buffer view of a second (data URI) buffer.
std::string InBufferView(const std::string& bytes, const std::string& mime)
{
  std::string gltf = TriangleGLTF("[{ \"mesh\": 0 }]",
    Triangle(),
    ", \"images\": [ { \"bufferView\": 1, \"mimeType\": \"" + mime + "\" } ]");
  // A second view and buffer, spliced into the arrays.
  const std::string view =
    "{ \"buffer\": 1, \"byteLength\": " + std::to_string(bytes.size()) + " }";
  const std::string buffer =
    "{ \"byteLength\": " + std::to_string(bytes.size()) + ", \"uri\": \"" + DataURI(bytes) + "\" }";
  gltf.insert(gltf.find(" ], \"buffers\""), ", " + view);
  gltf.insert(gltf.find(" ]", gltf.find("\"buffers\"")), ", " + buffer);
  return gltf;
}

/// `n` nodes, each the parent of the next; the last draws mesh 0.
std::string Chain(int n, const std::string& each = "")
{
  std::ostringstream s;
  s << "[";
  for (int i = 0; i < n; ++i)
  {
    s << (i ? ", " : "") << "{ " << each << (each.empty() ? "" : ", ");
    s << (i + 1 < n ? "\"children\": [" + std::to_string(i + 1) + "]" : "\"mesh\": 0") << " }";
  }
  s << "]";
  return s.str();
}

int Counts()
{
  // A chain 100,000 deep (VTK's loader recursed through it until the stack overflowed).
  MINIBAY_CHECK(GLTFFails("TestHostileDeep.gltf",
    TriangleGLTF(Chain(100000)),
    "lies 257 levels deep, more than the 256"));
  // A million nodes (std::bad_alloc inside VTK's loader).
  std::string million = "[";
  for (int i = 0; i < 1000000; ++i)
  {
    million += i ? ", {}" : "{ \"mesh\": 0 }";
  }
  MINIBAY_CHECK(GLTFFails("TestHostileMillion.gltf",
    TriangleGLTF(million + "]"),
    "nodes: 1000000 entries, more than the 100000"));
  // 1,001 roots drawing a mesh of 100 primitives: 100,100 drawn primitives.
  std::string prims = "[", roots = "[", nodes = "[";
  for (int i = 0; i < 100; ++i)
  {
    prims += std::string(i ? ", " : "") + "{ \"attributes\": { \"POSITION\": 0 } }";
  }
  for (int i = 0; i < 1001; ++i)
  {
    roots += (i ? ", " : "") + std::to_string(i);
    nodes += std::string(i ? ", " : "") + "{ \"mesh\": 0 }";
  }
  std::string wide = TriangleGLTF(nodes + "]");
  const std::string one = "[ { \"attributes\": { \"POSITION\": 0 } } ]";
  wide.replace(wide.find(one), one.size(), prims + "]");
  wide.replace(wide.find("\"nodes\": [0]"), 12, "\"nodes\": " + roots + "]");
  MINIBAY_CHECK(GLTFFails("TestHostileWide.gltf", wide, "the drawn scene has 100100 primitives"));
  // 65 morph targets.
  std::string targets = "[";
  for (int i = 0; i < 65; ++i)
  {
    targets += std::string(i ? ", " : "") + "{ \"POSITION\": 0 }";
  }
  std::string morph = TriangleGLTF();
  morph.insert(morph.find("\"attributes\""), "\"targets\": " + targets + "], ");
  MINIBAY_CHECK(GLTFFails("TestHostileMorph.gltf", morph, "65 morph targets, more than the 64"));
  // 4,000,001 values in the JSON (each a parsed object, twice).
  std::string values = ", \"extras\": [0";
  for (int i = 0; i < 4000000; ++i)
  {
    values += ",0";
  }
  MINIBAY_CHECK(GLTFFails("TestHostileValues.gltf",
    TriangleGLTF("[{ \"mesh\": 0 }]", Triangle(), values + "]"),
    "more than 4000000 values"));
  // 89 million vertices in a 1 GiB sparse buffer: about 6 GiB to load and draw.
  const std::string bin = Temp("TestHostileGiB.bin");
  WriteFile(bin, "");
  MINIBAY_CHECK(truncate(bin.c_str(), 1073741820) == 0);
  std::string big = TriangleGLTF("[{ \"mesh\": 0 }]", Triangle(), "", "TestHostileGiB.bin");
  for (const std::string& n : { std::string("\"count\": 3"),
         std::string("\"byteLength\": 36"),
         std::string("\"byteLength\": 36") })
  {
    const std::string to = n[1] == 'c' ? "\"count\": 89478485" : "\"byteLength\": 1073741820";
    big.replace(big.find(n), n.size(), to);
  }
  MINIBAY_CHECK(GLTFFails("TestHostileGiB.gltf", big, "budget for one model"));
  unlink(bin.c_str());
  // Scenes list roots, once each.
  MINIBAY_CHECK(GLTFFails("TestHostileTwice.gltf",
    TriangleGLTF("[{ \"mesh\": 0 }]")
      .replace(TriangleGLTF().find("\"nodes\": [0]"), 12, "\"nodes\": [0, 0]"),
    "scenes[0].nodes[1]: node 0 is listed twice"));
  return EXIT_SUCCESS;
}

int Images()
{
  const std::string png = Encoded<vtkPNGWriter>(4, 4);
  const std::string jpeg = Encoded<vtkJPEGWriter>(16, 16);
  MINIBAY_CHECK(png.size() > 33 && jpeg.size() > 20);
  // Good textures read: a file, a data URI, a buffer view.
  WriteFile(Temp("TestHostileGood.png"), png);
  WriteFile(Temp("TestHostileGood.jpg"), jpeg);
  for (const std::string& gltf : { Textured("{ \"uri\": \"TestHostileGood.png\" }"),
         Textured("{ \"uri\": \"TestHostileGood.jpg\" }"),
         Textured("{ \"uri\": \"data:image/png;base64," + Base64(png) + "\" }"),
         InBufferView(png, "image/png"),
         InBufferView(jpeg, "image/jpeg") })
  {
    WriteFile(Temp("TestHostileTextured.gltf"), gltf);
    MINIBAY_CHECK(ReadSucceeds(Temp("TestHostileTextured.gltf")));
  }
  // Sides a decoder cannot allocate, or libpng refuses with an abort.
  MINIBAY_CHECK(GLTFFails("TestHostilePNG65535.gltf",
    InBufferView(PNGSides(png, 65535, 65535), "image/png"),
    "images[0] (bufferViews[1]): PNG declares 65535 x 65535 pixels; textures must be 1-16384"));
  WriteFile(Temp("TestHostileWide.png"), PNGSides(png, 2147483647u, 1));
  MINIBAY_CHECK(GLTFFails("TestHostilePNGWide.gltf",
    Textured("{ \"uri\": \"TestHostileWide.png\" }"),
    "images[0] ('TestHostileWide.png'): PNG declares 2147483647 x 1 pixels"));
  MINIBAY_CHECK(GLTFFails("TestHostilePNGBudget.gltf",
    InBufferView(PNGSides(png, 16384, 16384), "image/png"),
    "more than the 256 MiB a texture may take"));
  // Corrupt after the signature: a damaged chunk, a cut stream.
  std::string damaged = png;
  const std::size_t idat = png.find("IDAT") + 4;
  for (std::size_t i = idat; i < idat + 8 && i < png.size(); ++i)
  {
    damaged[i] = static_cast<char>(damaged[i] ^ 0x5A);
  }
  MINIBAY_CHECK(GLTFFails("TestHostilePNGDamaged.gltf",
    Textured("{ \"uri\": \"data:image/png;base64," + Base64(damaged) + "\" }"),
    "corrupt PNG: "));
  MINIBAY_CHECK(GLTFFails(
    "TestHostilePNGCut.gltf", InBufferView(png.substr(0, 40), "image/png"), "corrupt PNG: "));
  // JPEG: huge sides, a cut stream, garbage after the header.
  MINIBAY_CHECK(GLTFFails("TestHostileJPEGHuge.gltf",
    InBufferView(JPEGSides(jpeg, 30000, 30000), "image/jpeg"),
    "JPEG declares 30000 x 30000 pixels"));
  MINIBAY_CHECK(GLTFFails(
    "TestHostileJPEGCut.gltf", InBufferView(jpeg.substr(0, 100), "image/jpeg"), "corrupt JPEG: "));
  // Neither PNG nor JPEG (VTK would pick any of its readers), or not the declared type.
  MINIBAY_CHECK(GLTFFails("TestHostileBMP.gltf",
    InBufferView("BM" + std::string(60, '\0'), "image/png"),
    "neither a PNG nor a JPEG"));
  MINIBAY_CHECK(GLTFFails("TestHostileMime.gltf",
    InBufferView(jpeg, "image/png"),
    "mimeType image/png but the image is a JPEG"));
  return EXIT_SUCCESS;
}

int Values()
{
  const float nan = std::numeric_limits<float>::quiet_NaN();
  MINIBAY_CHECK(GLTFFails("TestHostileNaN.gltf",
    TriangleGLTF("[{ \"mesh\": 0 }]", { 0, 0, 0, nan, 0, 0, 0, 1, 0 }),
    "mesh 0 POSITION holds a NaN, infinite or out-of-range value (vertex 1)"));
  MINIBAY_CHECK(GLTFFails("TestHostileFar.gltf",
    TriangleGLTF("[{ \"mesh\": 0 }]", { 0, 0, 0, 1e30f, 0, 0, 0, 1, 0 }),
    "POSITION holds"));
  MINIBAY_CHECK(GLTFFails("TestHostileTranslation.gltf",
    TriangleGLTF("[{ \"mesh\": 0, \"translation\": [1e300, 0, 0] }]"),
    "nodes[0].translation[0]: 1e+300 is beyond the 10000000.0 a node translation may be"));
  MINIBAY_CHECK(GLTFFails("TestHostileScale.gltf",
    TriangleGLTF("[{ \"mesh\": 0, \"scale\": [1, 1e300, 1] }]"),
    "nodes[0].scale[1]"));
  MINIBAY_CHECK(GLTFFails("TestHostileMatrix.gltf",
    TriangleGLTF("[{ \"mesh\": 0, \"matrix\": [1e300,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1] }]"),
    "nodes[0].matrix[0]"));
  MINIBAY_CHECK(GLTFFails("TestHostileProjective.gltf",
    TriangleGLTF("[{ \"mesh\": 0, \"matrix\": [1,0,0,0, 0,1,0,0, 0,0,1,1, 0,0,0,0] }]"),
    "the bottom row must be 0 0 0 1"));
  MINIBAY_CHECK(GLTFFails("TestHostileRotation.gltf",
    TriangleGLTF("[{ \"mesh\": 0, \"rotation\": [0, 0, 0, 1e-30] }]"),
    "not a unit quaternion"));
  // Each scale allowed, their product (1e50) is not.
  MINIBAY_CHECK(GLTFFails("TestHostileScales.gltf",
    TriangleGLTF(Chain(10, "\"scale\": [100000, 100000, 100000]")),
    "beyond the 1e+07 model units"));
  // Sane transforms still read.
  WriteFile(Temp("TestHostileSane.gltf"),
    TriangleGLTF("[{ \"mesh\": 0, \"translation\": [1000, 2, 3], \"rotation\": [0, 0.7071068, 0, "
                 "0.7071068], \"scale\": [2, 2, 2] }]"));
  MINIBAY_CHECK(ReadSucceeds(Temp("TestHostileSane.gltf")));
  return EXIT_SUCCESS;
}
}

int TestMiniBayGLTFHostileContent(int, char*[])
{
  return Counts() == EXIT_SUCCESS && Images() == EXIT_SUCCESS && Values() == EXIT_SUCCESS
    ? EXIT_SUCCESS
    : EXIT_FAILURE;
}
