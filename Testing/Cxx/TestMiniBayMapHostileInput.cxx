// SPDX-License-Identifier: BSD-3-Clause
// vtkMiniBayMapLayerReader on hostile files: a FIFO, /dev/zero, a 3 GiB
// (sparse) file, a small .gz that inflates past the limit, a FIFO or
// gzip-bomb tile, a FIFO metadata.json, a box of millions of tiles. Each
// fails fast with one error line naming the file and the reason; GDAL's own
// reason comes in words. An alarm turns a regression (a read that blocks on
// a FIFO) into a failure instead of a hang.
#include "MiniBayMapTestUtilities.h"

#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkMiniBayMapLayerReader.h"
#include "vtkNew.h"
#include "vtkTestErrorObserver.h"

#include <vtk_zlib.h>

#include <chrono>
#include <cstdio>
#include <fcntl.h>
#include <functional>
#include <sys/stat.h>
#include <unistd.h>

namespace
{
/// Fails with one error (no executive dump) that holds every part of expect.
bool Fails(const std::function<void(vtkMiniBayMapLayerReader*)>& setup, const std::vector<std::string>& expect)
{
  vtkNew<vtkMiniBayMapLayerReader> reader;
  vtkNew<vtkTest::ErrorObserver> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  setup(reader);
  const auto start = std::chrono::steady_clock::now();
  const int ok = reader->GetExecutive()->Update();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // The reader's own error is the first one; its text is one line.
  std::string message = errors->GetErrorMessage();
  message = message.substr(message.find("): ") + 3);
  message = message.substr(0, message.find('\n'));
  std::cout << (ok ? "NOT FAILED: " : "ok: ") << message << " (" << seconds << " s)\n";
  if (ok)
  {
    return false;
  }
  for (const std::string& e : expect)
  {
    if (message.find(e) == std::string::npos)
    {
      std::cerr << "expected '" << e << "' in: " << message << "\n";
      return false;
    }
  }
  // No time limit here (a loaded machine is slow, not wrong): a read that
  // hangs is ended by the alarm in the test's main.
  return true;
}

/// A gzip member of `bytes` copies of c after a prefix (zlib, level 9).
std::string GzipMember(size_t bytes, char c = '\0', const std::string& prefix = std::string())
{
  const std::string path = minibay_test::Temp("map_zeros_member.gz");
  gzFile gz = gzopen(path.c_str(), "wb9");
  gzwrite(gz, prefix.data(), static_cast<unsigned>(prefix.size()));
  const std::string chunk(1 << 20, c);
  for (size_t left = bytes; left > 0;)
  {
    const size_t n = std::min(left, chunk.size());
    gzwrite(gz, chunk.data(), static_cast<unsigned>(n));
    left -= n;
  }
  gzclose(gz);
  std::ifstream in(path, std::ios::binary);
  std::string member((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::remove(path.c_str());
  return member;
}

void WriteBytes(const std::string& path, const std::string& bytes)
{
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::string Fifo(const std::string& name)
{
  const std::string path = minibay_test::Temp(name);
  std::remove(path.c_str());
  if (mkfifo(path.c_str(), 0600) != 0)
  {
    std::cerr << "cannot make FIFO " << path << "\n";
  }
  return path;
}

const char* const Box[] = { "-122.40", "37.78", "-122.39", "37.79" };
}

int TestMiniBayMapHostileInput(int, char*[])
{
  alarm(300); // a read blocked on a FIFO ends the test here, not at ctest's timeout

  // A FIFO as the layer: refused before GDAL opens it.
  const std::string fifo = Fifo("map_fifo.geojson");
  MINIBAY_CHECK(Fails([&](vtkMiniBayMapLayerReader* r) { r->SetFileName(fifo.c_str()); },
    { fifo + ": is a FIFO, not a regular file" }));
  // /dev/zero through a link named like a layer: never read.
  const std::string zero = minibay_test::Temp("map_zero.geojson.gz");
  std::remove(zero.c_str());
  MINIBAY_CHECK(symlink("/dev/zero", zero.c_str()) == 0);
  MINIBAY_CHECK(Fails([&](vtkMiniBayMapLayerReader* r) { r->SetFileName(zero.c_str()); },
    { zero + ": is a device, not a regular file" }));
  // A 3 GiB file (sparse: no disk used): refused from its size.
  const std::string huge = minibay_test::Temp("map_huge.geojson");
  {
    const int fd = open(huge.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    MINIBAY_CHECK(fd >= 0 && ftruncate(fd, off_t(3) << 30) == 0);
    close(fd);
  }
  MINIBAY_CHECK(Fails([&](vtkMiniBayMapLayerReader* r) { r->SetFileName(huge.c_str()); },
    { huge + ": is 3.0 GiB, more than the 2.0 GiB" }));
  std::remove(huge.c_str());
  // 2.2 MB of gzip that inflates to 2.1 GiB of GeoJSON (concatenated
  // members: a collection's start, then blanks).
  const std::string bomb = minibay_test::Temp("map_bomb.geojson.gz");
  WriteBytes(bomb, GzipMember(0, ' ', R"({"type":"FeatureCollection","features":[)"));
  {
    const std::string blanks = GzipMember(1 << 20, ' ');
    std::ofstream out(bomb, std::ios::binary | std::ios::app);
    for (int i = 0; i < 2100; ++i)
    {
      out.write(blanks.data(), static_cast<std::streamsize>(blanks.size()));
    }
  }
  MINIBAY_CHECK(Fails([&](vtkMiniBayMapLayerReader* r) { r->SetFileName(bomb.c_str()); },
    { bomb + ": inflates to more than 2.0 GiB" }));
  std::remove(bomb.c_str());
  // GDAL's reason, in one line.
  const std::string text = minibay_test::WriteTemp("map_not_json.geojson", "hello\nworld\n");
  MINIBAY_CHECK(Fails([&](vtkMiniBayMapLayerReader* r) { r->SetFileName(text.c_str()); },
    { text + ": cannot open as a map layer (GDAL: ", "not recognized" }));
  // A tile folder's hostile files: a FIFO metadata.json, a FIFO tile, a
  // tile that inflates past 64 MiB, a box of millions of tiles.
  const std::string tiles = minibay_test::Temp("map_hostile_tiles");
  mkdir(tiles.c_str(), 0700);
  mkdir((tiles + "/14").c_str(), 0700);
  mkdir((tiles + "/14/2621").c_str(), 0700);
  mkdir((tiles + "/24").c_str(), 0700);
  auto tileReader = [&](vtkMiniBayMapLayerReader* r) {
    r->SetFileName(tiles.c_str());
    r->SetLayerName("building");
    r->SetLonLatBox(std::stod(Box[0]), std::stod(Box[1]), std::stod(Box[2]), std::stod(Box[3]));
  };
  const std::string metadata = Fifo("map_hostile_tiles/metadata.json");
  MINIBAY_CHECK(Fails(tileReader, { metadata + ": is a FIFO, not a regular file" }));
  std::remove(metadata.c_str());
  minibay_test::WriteTemp("map_hostile_tiles/metadata.json", R"({"vector_layers":[{"id":"building"}]})");
  // The box's tiles are 14/2621/6331..6332.
  const std::string tile = Fifo("map_hostile_tiles/14/2621/6331.pbf");
  MINIBAY_CHECK(Fails(tileReader, { tile + ": is a FIFO, not a regular file" }));
  std::remove(tile.c_str());
  WriteBytes(tile, GzipMember(65 << 20));
  MINIBAY_CHECK(Fails(tileReader, { tile + ": not a gzip stream that inflates to at most 64 MiB" }));
  std::remove(tile.c_str());
  MINIBAY_CHECK(Fails(
    [&](vtkMiniBayMapLayerReader* r) {
      tileReader(r);
      r->SetLonLatBox(-179, -80, 179, 80);
    },
    { tiles + ": layer 'building': LonLatBox covers", "tiles at zoom 14, more than 4096" }));
  MINIBAY_CHECK(Fails(
    [&](vtkMiniBayMapLayerReader* r) {
      tileReader(r);
      r->SetZoom(24);
      r->SetLonLatBox(-179, -80, 179, 80);
    },
    { "tiles at zoom 24, more than 4096" }));
  std::remove(fifo.c_str());
  std::remove(zero.c_str());
  return EXIT_SUCCESS;
}
