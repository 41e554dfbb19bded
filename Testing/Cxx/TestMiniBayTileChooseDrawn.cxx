// SPDX-License-Identifier: BSD-3-Clause
// ChooseDrawn: what to draw of a selection while some of its tiles load. A
// tile not ready is stood in for by its nearest ready ancestor, which then
// replaces all its selected descendants; without a ready ancestor only the
// ready tiles are drawn. Hand-made cases with their exact answers, then
// random selections and ready sets checked for the rule's guarantees: every
// drawn key ready, none inside another, every selected tile covered wherever
// it or an ancestor is ready. WithAncestors: each key once, coarsest first.
#include "MiniBayTestUtilities.h"

#include <MiniBayTileSelection.h>

#include <algorithm>
#include <iostream>
#include <random>
#include <set>

namespace
{
using minibay::TileKey;
using Keys = std::vector<TileKey>;

Keys Drawn(const Keys& selected, const std::set<TileKey>& ready)
{
  Keys drawn = minibay::ChooseDrawn(selected, [&](const TileKey& k) { return ready.count(k) > 0; });
  std::sort(drawn.begin(), drawn.end());
  return drawn;
}

Keys Sorted(Keys keys)
{
  std::sort(keys.begin(), keys.end());
  return keys;
}

bool Covered(const TileKey& key, const Keys& drawn)
{
  return std::any_of(drawn.begin(), drawn.end(), [&](const TileKey& d) { return key.IsWithin(d); });
}

/// The rule's guarantees for any selection and ready set.
int CheckGuarantees(const Keys& selected, const std::set<TileKey>& ready)
{
  const Keys drawn = Drawn(selected, ready);
  for (std::size_t i = 0; i < drawn.size(); ++i)
  {
    MINIBAY_CHECK(ready.count(drawn[i]));
    for (std::size_t j = 0; j < drawn.size(); ++j)
    {
      MINIBAY_CHECK(i == j || !drawn[i].IsWithin(drawn[j]));
    }
  }
  for (const TileKey& key : selected)
  {
    bool standIn = false;
    for (TileKey a = key; a.Z >= 0 && !standIn; a = a.Parent())
    {
      standIn = ready.count(a) > 0;
    }
    MINIBAY_CHECK(Covered(key, drawn) == standIn);
  }
  // Every drawn tile is a selected tile or an ancestor of one.
  for (const TileKey& d : drawn)
  {
    MINIBAY_CHECK(std::any_of(selected.begin(), selected.end(), [&](const TileKey& k) { return k.IsWithin(d); }));
  }
  return EXIT_SUCCESS;
}

/// A random selection under `root`: each tile split with probability 1/2 down to `depth` levels.
void RandomSelection(const TileKey& root, int depth, std::mt19937& rng, Keys& out)
{
  if (depth > 0 && rng() % 2 == 0)
  {
    for (int i = 0; i < 4; ++i)
    {
      RandomSelection(root.Child(i), depth - 1, rng, out);
    }
    return;
  }
  out.push_back(root);
}

int CheckHandMade()
{
  const TileKey p{ 10, 100, 200 };
  const TileKey c[4] = { p.Child(0), p.Child(1), p.Child(2), p.Child(3) };
  const TileKey g[4] = { c[0].Child(0), c[0].Child(1), c[0].Child(2), c[0].Child(3) };
  const Keys children(c, c + 4);
  // The parent drawn until its children are all ready, then the children.
  MINIBAY_CHECK(Drawn(children, { p, c[0], c[1] }) == Keys{ p });
  MINIBAY_CHECK(Drawn(children, { p, c[0], c[1], c[2], c[3] }) == Sorted(children));
  MINIBAY_CHECK(Drawn(children, { c[0], c[1], c[2], c[3] }) == Sorted(children));
  // Nothing ready: nothing drawn; no ready ancestor: the ready tiles only.
  MINIBAY_CHECK(Drawn(children, {}).empty());
  MINIBAY_CHECK(Drawn(children, { c[0], c[1] }) == Sorted({ c[0], c[1] }));
  // A ready grandparent stands in when the parent is not ready.
  MINIBAY_CHECK(Drawn(children, { p.Parent().Parent(), c[3] }) == Keys{ p.Parent().Parent() });
  // Mixed levels: g0..g3 inside c0, then c1..c3.
  const Keys mixed = { g[0], g[1], g[2], g[3], c[1], c[2], c[3] };
  MINIBAY_CHECK(Drawn(mixed, { p, g[0], g[1], g[2], g[3], c[1] }) == Keys{ p });
  // c0 stands in for its grandchildren g2, g3 (nearest ready), p is not needed.
  MINIBAY_CHECK(Drawn(mixed, { p, c[0], g[0], g[1], c[1], c[2], c[3] }) ==
    Sorted({ c[0], c[1], c[2], c[3] }));
  MINIBAY_CHECK(Drawn(mixed, { g[0], g[1], g[2], g[3], c[1] }) == Sorted({ g[0], g[1], g[2], g[3], c[1] }));
  MINIBAY_CHECK(Drawn(mixed, { p, g[0], g[1], g[2], g[3], c[1], c[2], c[3] }) == Sorted(mixed));
  // Order: by the first selected tile each drawn key covers (the selection is nearest first).
  const Keys order = minibay::ChooseDrawn({ c[3], c[0], c[1] }, [&](const TileKey& k) { return k != c[0]; });
  MINIBAY_CHECK(order == Keys{ p });
  const Keys order2 = minibay::ChooseDrawn({ c[3], g[0], c[1] }, [](const TileKey&) { return true; });
  MINIBAY_CHECK(order2 == (Keys{ c[3], g[0], c[1] }));
  return EXIT_SUCCESS;
}

int CheckWithAncestors()
{
  const TileKey a{ 12, 655, 1582 }, b{ 13, 1311, 3165 };
  const Keys all = minibay::WithAncestors({ a, b }, 10);
  // a, b, their parents to zoom 10, each once, coarsest first.
  std::set<TileKey> expected;
  for (TileKey k : { a, b })
  {
    for (; k.Z >= 10; k = k.Parent())
    {
      expected.insert(k);
    }
  }
  MINIBAY_CHECK(all.size() == expected.size());
  MINIBAY_CHECK(std::set<TileKey>(all.begin(), all.end()) == expected);
  for (std::size_t i = 1; i < all.size(); ++i)
  {
    MINIBAY_CHECK(all[i - 1].Z <= all[i].Z);
  }
  MINIBAY_CHECK(all.front().Z == 10);
  return EXIT_SUCCESS;
}
}

int TestMiniBayTileChooseDrawn(int, char*[])
{
  MINIBAY_CHECK(CheckHandMade() == EXIT_SUCCESS);
  MINIBAY_CHECK(CheckWithAncestors() == EXIT_SUCCESS);
  std::mt19937 rng(20261222);
  std::size_t drawnTotal = 0;
  for (int trial = 0; trial < 300; ++trial)
  {
    Keys selected;
    RandomSelection(TileKey{ 8, 40, 98 }, 4, rng, selected);
    RandomSelection(TileKey{ 8, 41, 98 }, 4, rng, selected);
    // Ready: each selected tile and each ancestor with probability 1/2.
    std::set<TileKey> ready;
    for (const TileKey& key : minibay::WithAncestors(selected, 6))
    {
      if (rng() % 2 == 0)
      {
        ready.insert(key);
      }
    }
    MINIBAY_CHECK(CheckGuarantees(selected, ready) == EXIT_SUCCESS);
    drawnTotal += Drawn(selected, ready).size();
  }
  MINIBAY_CHECK(drawnTotal > 0);
  return EXIT_SUCCESS;
}
