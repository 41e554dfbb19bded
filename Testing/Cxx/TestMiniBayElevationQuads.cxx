// SPDX-License-Identifier: BSD-3-Clause
// The USGS San Francisco quads through minibay::ElevationModel give the
// heights of vtkMiniBayTerrainSource's mesh at its posts: within 5 cm, a
// hundredth of the mosaic's 0.35 m RMS accuracy budget
// (TestMiniBayTerrainAccuracy), so the model keeps the quads' accuracy.
// The model samples the same posts bilinearly; at a post it returns that
// post, and the only differences left are the round trip of the post's
// position (UTM -> WGS84 -> scene -> WGS84 -> UTM, below a millimetre) and
// the float heights. The two quads form one mosaic source (no feather
// along their shared edge), checked at every third post over both quads.
// Then, with the SRTM tile N37W123 loaded too, posts more than 2 km inside
// the quads (beyond the 1 km feather) must keep the same heights: the finer
// source wins.
#include "MiniBayTestUtilities.h"

#include "MiniBayElevationModel.h"
#include "vtkDataArray.h"
#include "vtkMiniBayFrame.h"
#include "vtkMiniBayTerrainSource.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <cmath>
#include <memory>

namespace
{
/// Largest |model - mesh| over every `stride`-th land post; `margin` (degrees) keeps to the interior.
double Compare(vtkPolyData* mesh, const double origin[3], const minibay::ElevationModel& model,
  int stride, double margin, const double box[4], vtkIdType& checked, vtkIdType& missing)
{
  vtkDataArray* elevation = mesh->GetPointData()->GetArray("Elevation");
  vtkDataArray* water = mesh->GetPointData()->GetArray("Water");
  double worst = 0.0;
  checked = missing = 0;
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); i += stride)
  {
    if (water->GetTuple1(i) > 0)
    {
      continue;
    }
    double p[3], lla[3];
    mesh->GetPoint(i, p);
    vtkMiniBayFrame::SceneToGeographic(origin, p, lla);
    if (lla[0] < box[0] + margin || lla[0] > box[2] - margin || lla[1] < box[1] + margin ||
      lla[1] > box[3] - margin)
    {
      continue;
    }
    double h;
    if (!model.Height(lla[0], lla[1], h))
    {
      ++missing;
      continue;
    }
    worst = std::max(worst, std::abs(h - elevation->GetTuple1(i)));
    ++checked;
  }
  return worst;
}
}

int TestMiniBayElevationQuads(int argc, char* argv[])
{
  const std::string north = minibay_test::Dem(argc, argv, "sf_north.dem");
  const std::string south = minibay_test::Dem(argc, argv, "sf_south.dem");
  if (north.empty() || south.empty())
  {
    return minibay_test::Skip;
  }
  vtkNew<vtkMiniBayTerrainSource> terrain;
  terrain->AddFileName(north.c_str());
  terrain->AddFileName(south.c_str());
  terrain->Update();
  vtkPolyData* mesh = terrain->GetOutput();
  MINIBAY_CHECK(mesh->GetNumberOfPoints() > 100000);

  minibay::ElevationModel quads;
  quads.AddFile(north);
  quads.AddFile(south);
  MINIBAY_CHECK(quads.GetNumberOfSources() == 1); // one mosaic: the shared edge is not feathered
  MINIBAY_CHECK_NEAR(quads.GetSourceSpacing(0), 30.0, 1e-6);
  double box[4];
  quads.GetBox(box);
  std::cout << "quads box " << box[0] << " " << box[1] << " " << box[2] << " " << box[3]
            << ", memory " << quads.GetMemorySize() / 1e6 << " MB\n";
  MINIBAY_CHECK(box[0] < -122.49 && box[2] > -122.38 && box[1] < 37.63 && box[3] > 37.87);

  const double tolerance = 0.05; // meters (see the file's description)
  vtkIdType checked = 0, missing = 0;
  const double everywhere[4] = { -180, -90, 180, 90 };
  const double worst = Compare(mesh, terrain->GetOrigin(), quads, 3, 0.0, everywhere, checked, missing);
  std::cout << "quads alone: " << checked << " posts, largest |model - mesh| " << worst << " m, "
            << missing << " without a height\n";
  MINIBAY_CHECK(checked > 20000);
  MINIBAY_CHECK(missing == 0);
  MINIBAY_CHECK(worst <= tolerance);

  const std::string srtm = minibay_test::Env("MINIBAY_SRTM_DIR") + "/N37W123.hgt";
  if (!minibay_test::FileExists(srtm))
  {
    std::cerr << "SRTM tile not found: " << srtm << " (set MINIBAY_SRTM_DIR); blended part skipped\n";
    return EXIT_SUCCESS;
  }
  minibay::ElevationModel both;
  both.AddFile(srtm);
  both.AddFile(north);
  both.AddFile(south);
  MINIBAY_CHECK(both.GetNumberOfSources() == 2);
  MINIBAY_CHECK_NEAR(both.GetSourceSpacing(0), 30.0, 1e-6); // finest first
  const double margin = 2000.0 / 111195.0 / std::cos(37.75 * 3.14159265358979 / 180.0);
  const double inner = Compare(mesh, terrain->GetOrigin(), both, 3, margin, box, checked, missing);
  std::cout << "with SRTM, 2 km inside the quads: " << checked << " posts, largest |model - mesh| "
            << inner << " m\n";
  MINIBAY_CHECK(checked > 10000);
  MINIBAY_CHECK(missing == 0);
  MINIBAY_CHECK(inner <= tolerance);
  MINIBAY_CHECK_NEAR(both.Resolution(-122.4477, 37.7516), 30.0, 1e-6);
  return EXIT_SUCCESS;
}
