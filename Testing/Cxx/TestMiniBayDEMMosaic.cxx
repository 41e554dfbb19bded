// SPDX-License-Identifier: BSD-3-Clause
// The DEM mosaic core on small in-memory quads: shared posts kept once, a
// seam gap closed, voids filled from their neighbours (or left when they
// cannot be), and each kind of grid mismatch reported on one line.
#include "MiniBayDEMMosaic.h"
#include "MiniBayTestUtilities.h"

#include <cmath>
#include <limits>

namespace
{
const double NaN = std::numeric_limits<double>::quiet_NaN();

minibay::USGSDEM Quad(const char* name)
{
  minibay::USGSDEM d;
  d.FileName = name;
  d.Zone = 10;
  d.HorizontalDatum = 3; // WGS84
  d.Resolution[0] = d.Resolution[1] = 10.0;
  return d;
}

void AddProfile(minibay::USGSDEM& d, double x, double y, std::vector<double> z)
{
  minibay::USGSDEMProfile p;
  p.Column = static_cast<int>(d.Profiles.size()) + 1;
  p.X = x;
  p.Y = y;
  p.Elevations = std::move(z);
  d.Profiles.push_back(p);
}

bool Near(double a, double b)
{
  return std::abs(a - b) < 1e-5;
}
}

int TestMiniBayDEMMosaic(int, char*[])
{
  // Quad A: columns x = 1000..1020 (one void inside) and one post at
  // (1040, 5030); quad B: columns 1020 (shared with A, 0.5 m higher) .. 1040.
  minibay::USGSDEM a = Quad("a.dem"), b = Quad("b.dem");
  AddProfile(a, 1000, 5000, { 10, 11, 12, 13 });
  AddProfile(a, 1010, 5000, { 20, NaN, 22, 23 });
  AddProfile(a, 1020, 5000, { 30, 31, 32, 33 });
  AddProfile(a, 1040, 5030, { 53 });
  AddProfile(b, 1020, 5000, { 30.5, 31, 32, 33 });
  AddProfile(b, 1030, 5000, { 40, 41, 42, 43 });
  AddProfile(b, 1040, 5000, { 50, 51 });

  minibay::DEMMosaic m;
  std::string error;
  MINIBAY_CHECK(minibay::BuildDEMMosaic({ &a, &b }, m, error));
  MINIBAY_CHECK(m.NX == 5 && m.NY == 4 && m.IMin == 100 && m.JMin == 500);
  MINIBAY_CHECK(m.Zone == 10 && m.Datum == minibay::geodesy::Datum::WGS84);
  MINIBAY_CHECK(Near(m.Easting(2), 1020.0) && Near(m.Northing(3), 5030.0));
  MINIBAY_CHECK(m.SharedPosts == 4 && Near(m.SharedPostMaxDifference, 0.5));
  // The first file's copy of a shared post is kept.
  MINIBAY_CHECK(Near(m.Elevation[m.Index(2, 0)], 30.0));
  MINIBAY_CHECK(m.State[m.Index(1, 1)] == minibay::DEMMosaic::VOID_POST);
  MINIBAY_CHECK(m.State[m.Index(4, 2)] == minibay::DEMMosaic::NO_POST);

  minibay::FillSeamGaps(m);
  MINIBAY_CHECK(m.SeamGapPosts == 1 && m.State[m.Index(4, 2)] == minibay::DEMMosaic::VOID_POST);
  minibay::FillVoids(m);
  MINIBAY_CHECK(m.FilledVoidPosts == 2);
  for (unsigned char s : m.State)
  {
    MINIBAY_CHECK(s == minibay::DEMMosaic::VALID_POST);
  }
  // The void's 8 neighbours: 10 11 12, 20 22, 30 31 32.
  MINIBAY_CHECK(Near(m.Elevation[m.Index(1, 1)], (10 + 11 + 12 + 20 + 22 + 30 + 31 + 32) / 8.0));
  // The seam post's: 41 42 43, 51 53.
  MINIBAY_CHECK(Near(m.Elevation[m.Index(4, 2)], (41 + 42 + 43 + 51 + 53) / 5.0));

  // A void with fewer than 3 valid neighbours stays a hole.
  minibay::USGSDEM lone = Quad("lone.dem");
  AddProfile(lone, 0, 0, { 1, NaN, NaN, NaN });
  MINIBAY_CHECK(minibay::BuildDEMMosaic({ &lone }, m, error));
  minibay::FillSeamGaps(m);
  minibay::FillVoids(m);
  MINIBAY_CHECK(m.SeamGapPosts == 0 && m.FilledVoidPosts == 0);
  MINIBAY_CHECK(m.State[1] == minibay::DEMMosaic::VOID_POST);

  // Mismatches fail with one line naming the file and the field.
  auto fails = [&](std::vector<const minibay::USGSDEM*> dems, const char* expect) {
    std::string e;
    minibay::DEMMosaic out;
    const bool ok = minibay::BuildDEMMosaic(dems, out, e);
    std::cout << (e.empty() ? "(no error)" : e) << "\n";
    return !ok && e.find(expect) != std::string::npos && e.find('\n') == std::string::npos;
  };
  minibay::USGSDEM coarse = Quad("coarse.dem");
  coarse.Resolution[0] = coarse.Resolution[1] = 30.0;
  AddProfile(coarse, 990, 5000, { 1, 2 });
  MINIBAY_CHECK(fails({ &a, &coarse }, "coarse.dem: zone 10, datum WGS84, spacing 30 m differ"));
  minibay::USGSDEM wgs72 = Quad("wgs72.dem");
  wgs72.HorizontalDatum = 2;
  AddProfile(wgs72, 1000, 5000, { 1 });
  MINIBAY_CHECK(fails({ &wgs72 }, "wgs72.dem: Record A horizontal datum WGS72 is not supported"));
  minibay::USGSDEM offGrid = Quad("offgrid.dem");
  AddProfile(offGrid, 1005, 5000, { 1 });
  MINIBAY_CHECK(fails({ &offGrid }, "offgrid.dem: Record B profile 1 first post (1005, 5000)"));
  minibay::USGSDEM scattered = Quad("scattered.dem");
  AddProfile(scattered, 0, 0, { 1, 2 });
  AddProfile(scattered, 900000, 4000000, { 1, 2 });
  MINIBAY_CHECK(fails({ &scattered }, "scattered.dem: Record B profile positions span a mosaic"));
  MINIBAY_CHECK(fails({}, "no DEM file given"));

  // From files: a missing one is reported by the parser.
  MINIBAY_CHECK(!minibay::ReadDEMMosaic({ minibay_test::Temp("no-such.dem") }, m, error));
  MINIBAY_CHECK(error.find("no-such.dem") != std::string::npos);
  return EXIT_SUCCESS;
}
