// SPDX-License-Identifier: BSD-3-Clause
// vtkMiniBayVDBReader on bad files: a one-line error naming the file, a failed
// request, never a crash.
#include "MiniBayCloudTestUtilities.h"
#include "MiniBayTestUtilities.h"

#include <vtkImageData.h>
#include <vtkMiniBayCloudSource.h>
#include <vtkMiniBayVDBReader.h>
#include <vtkMiniBayVDBWriter.h>
#include <vtkNew.h>

#include <openvdb/io/File.h>

#include <cstdio>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace
{
int ExpectFailure(const std::string& file, const char* grid, double budget, const char* word)
{
  vtkNew<vtkMiniBayVDBReader> reader;
  reader->SetFileName(file.c_str());
  reader->SetGridName(grid);
  reader->SetMemoryBudget(budget);
  std::string error;
  if (minibay_test::UpdateCapturing(reader, error))
  {
    std::cerr << file << ": read succeeded, expected an error about '" << word << "'\n";
    return EXIT_FAILURE;
  }
  std::cout << "expected error: " << error << "\n";
  if (!minibay_test::Mentions(error, file) || !minibay_test::Mentions(error, word))
  {
    std::cerr << "the error does not name the file and '" << word << "': " << error << "\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
}

int TestMiniBayVDBReaderBadInput(int, char*[])
{
  // A good file to damage.
  vtkNew<vtkMiniBayCloudSource> source;
  source->SetRadius(400.0);
  source->SetVoxelSize(20.0);
  vtkNew<vtkMiniBayVDBWriter> writer;
  writer->SetInputConnection(source->GetOutputPort());
  const std::string good = minibay_test::Temp("TestMiniBayVDBBad_good.vdb");
  writer->SetFileName(good.c_str());
  MINIBAY_CHECK(writer->Write() == 1);
  const std::string bytes = minibay_test::ReadAll(good);
  MINIBAY_CHECK(bytes.size() > 4096);

  int rc = EXIT_SUCCESS;
  auto check = [&rc](int r) { rc = r == EXIT_SUCCESS ? rc : r; };

  // Missing.
  check(ExpectFailure(minibay_test::Temp("TestMiniBayVDBBad_missing.vdb"), "density", 4096, "no such file"));

  // Not regular files, refused before they are opened: a FIFO (without a
  // writer: opening it would block; the alarm ends a regression), a device
  // that never ends, a folder. CanReadFile says no without blocking either.
  {
    const std::string fifo = minibay_test::Temp("TestMiniBayVDBBad_fifo.vdb");
    std::remove(fifo.c_str());
    MINIBAY_CHECK(mkfifo(fifo.c_str(), 0600) == 0);
    alarm(60);
    MINIBAY_CHECK(!vtkMiniBayVDBReader::CanReadFile(fifo.c_str()));
    check(ExpectFailure(fifo, "density", 4096, "is a FIFO, not a regular file"));
    alarm(0);
    std::remove(fifo.c_str());
    check(ExpectFailure("/dev/zero", "density", 4096, "is a device"));
    check(ExpectFailure(minibay_test::Temp(""), "density", 4096, "is a folder"));
  }

  // A 3 GiB sparse file with a valid header: refused from its size against
  // the budget, before a byte is read (no disk used).
  {
    const std::string p = minibay_test::Temp("TestMiniBayVDBBad_huge.vdb");
    minibay_test::WriteAll(p, bytes.substr(0, 400));
    MINIBAY_CHECK(truncate(p.c_str(), 3LL << 30) == 0);
    check(ExpectFailure(p, "density", 1024, "the MemoryBudget of 1024 MiB"));
    std::remove(p.c_str());
  }

  // Active voxels at the ends of OpenVDB's index range (+-2^31): the extent
  // arithmetic would overflow 32 bits; refused by name.
  {
    const std::string p = minibay_test::Temp("TestMiniBayVDBBad_farindex.vdb");
    openvdb::FloatGrid::Ptr g = openvdb::FloatGrid::create(0.0f);
    g->setName("density");
    g->tree().setValue(openvdb::Coord(-2147483647 - 1, 0, 0), 1.0f);
    g->tree().setValue(openvdb::Coord(2147483647, 5, 0), 1.0f);
    openvdb::io::File(p).write({ g });
    check(ExpectFailure(p, "density", 4096, "outside +-2^30"));
    openvdb::FloatGrid::Ptr h = openvdb::FloatGrid::create(0.0f);
    h->setName("density");
    h->tree().setValue(openvdb::Coord(0, 0, 2147483000), 1.0f);
    openvdb::io::File(p).write({ h });
    check(ExpectFailure(p, "density", 4096, "outside +-2^30"));
  }

  // A dense image within the largest budget (1e7 MiB) but past any
  // machine's memory: two voxels 10,000 apart on each axis are 3.6 TiB dense.
  {
    const std::string p = minibay_test::Temp("TestMiniBayVDBBad_wide.vdb");
    openvdb::FloatGrid::Ptr g = openvdb::FloatGrid::create(0.0f);
    g->setName("density");
    g->tree().setValue(openvdb::Coord(0, 0, 0), 1.0f);
    g->tree().setValue(openvdb::Coord(10000, 10000, 10000), 1.0f);
    openvdb::io::File(p).write({ g });
    check(ExpectFailure(p, "density", 1e7, "this process's memory"));
  }

  // Truncated at several places: header, metadata, voxel data.
  for (const size_t cut : { size_t(6), size_t(100), size_t(400), bytes.size() / 2, bytes.size() - 10 })
  {
    const std::string p = minibay_test::Temp("TestMiniBayVDBBad_truncated.vdb");
    minibay_test::WriteAll(p, bytes.substr(0, cut));
    check(ExpectFailure(p, "density", 4096, "TestMiniBayVDBBad_truncated.vdb"));
  }

  // Corrupt: not a VDB at all, and a VDB with garbage after the header.
  {
    const std::string p = minibay_test::Temp("TestMiniBayVDBBad_text.vdb");
    minibay_test::WriteAll(p, "this is not an OpenVDB file\n");
    check(ExpectFailure(p, "density", 4096, "not an OpenVDB file"));
    const std::string q = minibay_test::Temp("TestMiniBayVDBBad_garbage.vdb");
    std::string damaged = bytes;
    for (size_t i = 200; i < damaged.size(); i += 7)
    {
      damaged[i] = static_cast<char>(damaged[i] ^ 0x5a);
    }
    minibay_test::WriteAll(q, damaged);
    check(ExpectFailure(q, "density", 4096, "TestMiniBayVDBBad_garbage.vdb"));
  }

  // No float grid: only a vec3s and an int32 grid.
  {
    const std::string p = minibay_test::Temp("TestMiniBayVDBBad_nofloat.vdb");
    openvdb::Vec3SGrid::Ptr v = openvdb::Vec3SGrid::create();
    v->setName("velocity");
    v->tree().setValue(openvdb::Coord(1, 2, 3), openvdb::Vec3s(1, 0, 0));
    openvdb::Int32Grid::Ptr i = openvdb::Int32Grid::create();
    i->setName("density");
    i->tree().setValue(openvdb::Coord(0, 0, 0), 3);
    openvdb::io::File(p).write({ v, i });
    check(ExpectFailure(p, "", 4096, "no float grid"));
    check(ExpectFailure(p, "density", 4096, "not float"));
  }

  // No grid of the requested name: the error lists what there is.
  check(ExpectFailure(good, "temperature", 4096, "no grid named 'temperature'"));
  check(ExpectFailure(good, "temperature", 4096, "'density' (float)"));

  // Over the voxel budget.
  check(ExpectFailure(good, "density", 0.01, "MemoryBudget"));

  // And the good file still reads.
  vtkNew<vtkMiniBayVDBReader> reader;
  reader->SetFileName(good.c_str());
  std::string error;
  MINIBAY_CHECK(minibay_test::UpdateCapturing(reader, error));
  MINIBAY_CHECK(reader->GetOutput()->GetNumberOfPoints() > 1000);
  return rc;
}
