// SPDX-License-Identifier: BSD-3-Clause
// One zoom-13 tile (13/1310/3165: the Financial District, SoMa, Nob Hill)
// against its four zoom-14 children: the children's buildings at least the
// parent's rule tall (its width / 64, about 60 m) are exactly the parent's
// (the same BuildingIds, each with the same height, base and face count:
// the same prism); no BuildingId is in two children (a building cut by
// their edge is two pieces, each with its own tile's id); the parent's rule
// equals AutomaticMinimumBuildingHeight and every parent building meets it.
#include "TestMiniBayCityTileCommon.h"

namespace
{
struct Prism
{
  double Height = 0, Base = 0;
  int Faces = 0;
};

std::map<vtkIdType, Prism> Prisms(vtkPolyData* pd, double minHeight)
{
  std::map<vtkIdType, Prism> out;
  vtkDataArray* ids = pd->GetCellData()->GetArray("BuildingId");
  vtkDataArray* h = pd->GetCellData()->GetArray("Height");
  vtkDataArray* b = pd->GetCellData()->GetArray("Base");
  for (vtkIdType c = 0; ids && c < ids->GetNumberOfTuples(); ++c)
  {
    if (h->GetTuple1(c) < minHeight)
    {
      continue;
    }
    Prism& p = out[static_cast<vtkIdType>(ids->GetTuple1(c))];
    p.Height = h->GetTuple1(c);
    p.Base = b->GetTuple1(c);
    ++p.Faces;
  }
  return out;
}
}

int TestMiniBayCityTileChildren(int, char*[])
{
  const std::string folder = minibay_test::TileFolder();
  if (folder.empty())
  {
    return minibay_test::Skip;
  }
  const int pz = 13, px = 1310, py = 3165;
  auto parent = minibay_test::BuildTile(folder, pz, px, py);
  const double rule = parent->GetUsedMinimumBuildingHeight();
  double box[4];
  minibay::TileBounds(px, py, pz, box);
  const double expected =
    2 * M_PI * 6371008.8 * std::cos(0.5 * (box[1] + box[3]) * M_PI / 180) / 8192 / 64;
  std::cout << "13/1310/3165: rule " << rule << " m, " << parent->GetNumberOfBuildings()
            << " buildings from " << parent->GetNumberOfDataTiles() << " data tiles\n";
  MINIBAY_CHECK_NEAR(rule, expected, 1e-6 * expected);
  MINIBAY_CHECK(parent->GetNumberOfDataTiles() == 4);
  const auto parentSet = Prisms(parent->GetOutput(vtkMiniBayCityTileSource::BuildingsPort), 0.0);
  MINIBAY_CHECK(parentSet.size() > 50);
  for (const auto& p : parentSet)
  {
    MINIBAY_CHECK(p.second.Height >= rule);
  }

  std::map<vtkIdType, Prism> children;
  for (int i = 0; i < 4; ++i)
  {
    const int kz = pz + 1, kx = 2 * px + (i & 1), ky = 2 * py + (i >> 1);
    auto child = minibay_test::BuildTile(folder, kz, kx, ky);
    MINIBAY_CHECK(child->GetUsedMinimumBuildingHeight() == 0.0);
    const auto set = Prisms(child->GetOutput(vtkMiniBayCityTileSource::BuildingsPort), rule);
    std::cout << "child " << kz << "/" << kx << "/" << ky << ": " << child->GetNumberOfBuildings()
              << " buildings, " << set.size() << " at least " << rule << " m\n";
    for (const auto& p : set)
    {
      MINIBAY_CHECK(children.count(p.first) == 0); // in no other child
      children[p.first] = p.second;
    }
  }
  MINIBAY_CHECK(children.size() == parentSet.size());
  for (const auto& c : children)
  {
    auto it = parentSet.find(c.first);
    MINIBAY_CHECK(it != parentSet.end());
    MINIBAY_CHECK_NEAR(it->second.Height, c.second.Height, 1e-6);
    MINIBAY_CHECK_NEAR(it->second.Base, c.second.Base, 1e-3);
    MINIBAY_CHECK(it->second.Faces == c.second.Faces);
  }
  return EXIT_SUCCESS;
}
