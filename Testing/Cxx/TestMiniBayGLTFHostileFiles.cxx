// SPDX-License-Identifier: BSD-3-Clause
// Hostile files around a glTF model: a FIFO, a device or a huge sparse file
// as the model, as an external buffer and as an image, and a NUL in a name.
// Each is refused before it is opened or read: one error naming the file,
// no hang (an alarm ends the test should a check regress and block), no
// unbounded read.
#include "MiniBayGLTFTestFiles.h"

#include <csignal>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace
{
using namespace minibay_test;

std::string Fifo(const std::string& name)
{
  const std::string path = Temp(name);
  unlink(path.c_str());
  return mkfifo(path.c_str(), 0600) == 0 ? path : std::string();
}

/// A sparse file of `bytes` (no disk used), starting with `head`.
std::string Sparse(const std::string& name, off_t bytes, const std::string& head)
{
  const std::string path = Temp(name);
  WriteFile(path, head);
  return truncate(path.c_str(), bytes) == 0 ? path : std::string();
}
}

int TestMiniBayGLTFHostileFiles(int, char*[])
{
  // A regression that blocks on a FIFO ends here, quickly, as a failure.
  alarm(120);

  // FIFOs: the model, an external buffer, an image.
  const std::string fifo = Fifo("TestHostileModel.gltf");
  MINIBAY_CHECK(!fifo.empty());
  MINIBAY_CHECK(ReadFails(fifo, "is a FIFO, not a regular file"));
  const std::string fifoBin = Fifo("TestHostile.bin");
  MINIBAY_CHECK(!fifoBin.empty());
  MINIBAY_CHECK(GLTFFails("TestHostileFifoBuffer.gltf",
    TriangleGLTF("[{ \"mesh\": 0 }]", Triangle(), "", "TestHostile.bin"),
    "buffers[0].uri: external buffer 'TestHostile.bin' is a FIFO"));
  const std::string fifoPng = Fifo("TestHostile.png");
  MINIBAY_CHECK(!fifoPng.empty());
  MINIBAY_CHECK(GLTFFails("TestHostileFifoImage.gltf",
    TriangleGLTF(
      "[{ \"mesh\": 0 }]", Triangle(), ", \"images\": [ { \"uri\": \"TestHostile.png\" } ]"),
    "images[0] ('TestHostile.png'): is a FIFO"));

  // Devices that never end: the model, a buffer, an image.
  MINIBAY_CHECK(ReadFails("/dev/zero", "is a device, not a regular file"));
  MINIBAY_CHECK(GLTFFails("TestHostileZeroBuffer.gltf",
    TriangleGLTF("[{ \"mesh\": 0 }]", Triangle(), "", "/dev/zero"),
    "external buffer '/dev/zero' is a device"));
  MINIBAY_CHECK(GLTFFails("TestHostileRandomImage.gltf",
    TriangleGLTF(
      "[{ \"mesh\": 0 }]", Triangle(), ", \"images\": [ { \"uri\": \"/dev/urandom\" } ]"),
    "images[0] ('/dev/urandom'): is a device"));

  // 3 GiB sparse files: a .glb (its header claims the size), a buffer, an image.
  const off_t huge = off_t(3) << 30;
  std::string header("glTF\2\0\0\0\0\0\0\xC0", 12);
  const std::string glb = Sparse("TestHostileHuge.glb", huge, header);
  MINIBAY_CHECK(!glb.empty());
  MINIBAY_CHECK(ReadFails(glb, "is 3.0 GiB, more than the 1.0 GiB"));
  MINIBAY_CHECK(!Sparse("TestHostileHuge.bin", huge, FloatBytes(Triangle())).empty());
  MINIBAY_CHECK(GLTFFails("TestHostileHugeBuffer.gltf",
    TriangleGLTF("[{ \"mesh\": 0 }]", Triangle(), "", "TestHostileHuge.bin"),
    "external buffer 'TestHostileHuge.bin' is 3.0 GiB, more than the 1.0 GiB"));
  MINIBAY_CHECK(!Sparse("TestHostileHuge.png", huge, "\x89PNG\r\n\x1a\n").empty());
  MINIBAY_CHECK(GLTFFails("TestHostileHugeImage.gltf",
    TriangleGLTF(
      "[{ \"mesh\": 0 }]", Triangle(), ", \"images\": [ { \"uri\": \"TestHostileHuge.png\" } ]"),
    "images[0] ('TestHostileHuge.png'): is 3.0 GiB, more than the 256 MiB"));
  // A buffer declaring more than a buffer may hold (the file need not exist).
  MINIBAY_CHECK(GLTFFails("TestHostileBigBuffer.gltf",
    "{ \"asset\": { \"version\": \"2.0\" }, \"buffers\": [ { \"byteLength\": 2147483647, "
    "\"uri\": \"big.bin\" } ] }",
    "buffers[0].byteLength: 2147483647 is outside 0-1073741824"));

  // A NUL in a name: the part before it names a good file, which must not be read instead.
  const std::string good = Temp("TestHostileGood.gltf");
  WriteFile(good, TriangleGLTF());
  MINIBAY_CHECK(ReadSucceeds(good));
  std::string message;
  MINIBAY_CHECK(!vtkMiniBayGLTFModelReader::CheckFile(good + std::string("\0.x", 3), &message));
  MINIBAY_CHECK(message.find("NUL") != std::string::npos);
  WriteFile(Temp("TestHostileGood.bin"), FloatBytes(Triangle()));
  MINIBAY_CHECK(GLTFFails("TestHostileNulBuffer.gltf",
    TriangleGLTF("[{ \"mesh\": 0 }]", Triangle(), "", "TestHostileGood.bin\\u0000.x"),
    "NUL character"));
  for (const std::string& f : { fifo, fifoBin, fifoPng, glb })
  {
    unlink(f.c_str());
  }
  unlink(Temp("TestHostileHuge.bin").c_str());
  unlink(Temp("TestHostileHuge.png").c_str());
  return EXIT_SUCCESS;
}
