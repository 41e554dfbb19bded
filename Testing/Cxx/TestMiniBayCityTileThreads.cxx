// SPDX-License-Identifier: BSD-3-Clause
// Several vtkMiniBayCityTileSource instances building different tiles on
// four threads at once (as the world's workers do) give exactly what each
// gives alone: the same building faces, road triangles and ground points,
// tile by tile.
#include "TestMiniBayCityTileCommon.h"

#include <array>
#include <thread>
#include <vector>

namespace
{
using Counts = std::array<vtkIdType, 4>;

Counts Build(const std::string& folder, int z, int x, int y)
{
  auto city = minibay_test::BuildTile(folder, z, x, y, 60.0);
  return { city->GetOutput(0)->GetNumberOfPoints(), city->GetOutput(1)->GetNumberOfCells(),
    city->GetOutput(2)->GetNumberOfCells(), city->GetNumberOfBuildings() };
}
}

int TestMiniBayCityTileThreads(int, char*[])
{
  const std::string folder = minibay_test::TileFolder();
  if (folder.empty())
  {
    return minibay_test::Skip;
  }
  const int keys[][3] = { { 14, 2620, 6330 }, { 14, 2621, 6331 }, { 14, 2621, 6332 }, { 13, 1310, 3166 },
    { 15, 5242, 12662 }, { 12, 655, 1582 } };
  const size_t n = sizeof(keys) / sizeof(keys[0]);
  std::vector<Counts> alone(n), together(n);
  for (size_t i = 0; i < n; ++i)
  {
    alone[i] = Build(folder, keys[i][0], keys[i][1], keys[i][2]);
  }
  std::vector<std::thread> threads;
  for (size_t t = 0; t < 4; ++t)
  {
    threads.emplace_back([&, t]() {
      for (size_t i = t; i < n; i += 4)
      {
        together[i] = Build(folder, keys[i][0], keys[i][1], keys[i][2]);
      }
    });
  }
  for (std::thread& t : threads)
  {
    t.join();
  }
  for (size_t i = 0; i < n; ++i)
  {
    std::cout << keys[i][0] << "/" << keys[i][1] << "/" << keys[i][2] << ": " << alone[i][3] << " buildings, "
              << alone[i][1] << " faces, " << alone[i][2] << " road triangles alone; " << together[i][1]
              << " faces, " << together[i][2] << " road triangles on threads\n";
    MINIBAY_CHECK(alone[i] == together[i]);
  }
  MINIBAY_CHECK(alone[1][3] > 1000);
  return EXIT_SUCCESS;
}
