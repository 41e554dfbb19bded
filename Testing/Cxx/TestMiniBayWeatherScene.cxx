// SPDX-License-Identifier: BSD-3-Clause
// A scene file's clouds.weather: the NBM's marine layer over San Francisco,
// 50 to 220 m, seen from above the Pacific. The layer whitens a good part
// of the view (the sea and the low city under it) while the hills that
// stand above its top stay terrain; then the regression image.
#include "MiniBayCloudsSection.h"
#include "MiniBayScene.h"
#include "MiniBayTestUtilities.h"
#include "vtkMiniBayFrame.h"
#include "vtkMiniBayWeatherCloudSource.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkRegressionTestImage.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <cmath>
#include <vector>

namespace
{
std::vector<unsigned char> Grab(vtkRenderWindow* win)
{
  win->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(win);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  auto* px = vtkUnsignedCharArray::SafeDownCast(grab->GetOutput()->GetPointData()->GetScalars());
  return std::vector<unsigned char>(px->GetPointer(0), px->GetPointer(0) + px->GetNumberOfValues());
}
}

int TestMiniBayWeatherScene(int argc, char* argv[])
{
  const std::string weather = minibay_test::Env("MINIBAY_WEATHER_DIR") + "/nbm-multilevel-tcdc.grib2";
  if (!minibay_test::FileExists(weather) || minibay_test::Dem(argc, argv, "sf_north.dem").empty())
  {
    std::cerr << "no weather file or DEMs; skipping\n";
    return minibay_test::Skip;
  }
  const std::string file = minibay_test::Env("MINIBAY_TEST_INPUT_DIR") + "/weather/marine_layer.json";
  minibay::Scene scene;
  try
  {
    scene.Load(file);
    scene.Build(400, 300, minibay_test::DemDir(argc, argv));
    auto* clouds = scene.FindSection<minibay::CloudsSection>();
    MINIBAY_CHECK(clouds && clouds->GetVolume());
    auto* layer = vtkMiniBayWeatherCloudSource::SafeDownCast(clouds->GetSource());
    MINIBAY_CHECK(layer && layer->GetTopAltitude() == 220.0 && layer->GetVoxelSize() == 80.0);
    MINIBAY_CHECK(layer->GetCloudyVoxelCount() > 0);
    // Twin Peaks (282 m) stands above the 220 m top: no cloud in its column.
    vtkImageData* density = layer->GetOutput();
    const double peak[3] = { -122.4475, 37.7523, 0.0 };
    double origin[3], xyz[3];
    vtkMiniBayFrame::GetDefaultOrigin(origin);
    vtkMiniBayFrame::GeographicToScene(origin, peak, xyz);
    const int* e = density->GetExtent();
    double column = 0.0;
    for (int k = e[4]; k <= e[5]; ++k)
    {
      int ijk[3] = { int(std::lround(xyz[0] / 80.0)), int(std::lround(xyz[1] / 80.0)), k };
      column += density->GetPointData()->GetScalars()->GetComponent(density->ComputePointId(ijk), 0);
    }
    std::cout << "density over Twin Peaks " << column << "\n";
    MINIBAY_CHECK(column == 0.0);

    // Pixels the layer changes: whiter by more than 40 of 255 (min channel).
    clouds->GetVolume()->VisibilityOff();
    const std::vector<unsigned char> without = Grab(scene.GetRenderWindow());
    clouds->GetVolume()->VisibilityOn();
    const std::vector<unsigned char> with = Grab(scene.GetRenderWindow());
    size_t whiter = 0;
    const size_t pixels = with.size() / 3;
    for (size_t p = 0; p < pixels; ++p)
    {
      int a = 255, b = 255;
      for (int c = 0; c < 3; ++c)
      {
        a = std::min<int>(a, with[3 * p + c]);
        b = std::min<int>(b, without[3 * p + c]);
      }
      whiter += a > b + 40 ? 1 : 0;
    }
    const double fraction = double(whiter) / double(pixels);
    std::cout << "fraction of the view whitened by the layer " << fraction << "\n";
    // The view is mostly sea and city under a layer of 60-100 % cover; the
    // sky above the horizon and the hills above 220 m stay as they were.
    MINIBAY_CHECK(fraction > 0.25 && fraction < 0.9);

    // The 3-D form: GFS cloud water on levels becomes a cloud field with
    // height (the lattice spans the levels' altitudes, not a layer).
    minibay::Scene gfs;
    gfs.Load(minibay_test::Env("MINIBAY_TEST_INPUT_DIR") + "/weather/gfs_condensate.json");
    gfs.Build(200, 150, minibay_test::DemDir(argc, argv));
    auto* field = vtkMiniBayWeatherCloudSource::SafeDownCast(
      gfs.FindSection<minibay::CloudsSection>()->GetSource());
    MINIBAY_CHECK(field);
    const int* ge = field->GetOutput()->GetExtent();
    std::cout << "GFS condensate: z extent " << ge[4] << "-" << ge[5] << ", "
              << field->GetCloudyVoxelCount() << " cloudy voxels\n";
    MINIBAY_CHECK(ge[4] == 0 && ge[5] >= 39 && ge[5] <= 40 && field->GetCloudyVoxelCount() > 100);
  }
  catch (const minibay::SceneError& e)
  {
    std::cerr << e.what() << "\n";
    return EXIT_FAILURE;
  }
  scene.GetRenderWindow()->Render();
  const int retVal = vtkRegressionTestImageThreshold(scene.GetRenderWindow(), 0.05);
  return !retVal;
}
