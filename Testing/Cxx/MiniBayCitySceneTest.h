// SPDX-License-Identifier: BSD-3-Clause
// Shared by the city image tests: build a test scene with the OSM data,
// measure what each layer adds to the image (hide it, count the pixels that
// change), check the OpenStreetMap credit is drawn, compare with the baseline.
#ifndef MiniBayCitySceneTest_h
#define MiniBayCitySceneTest_h

#include "MiniBayBuildingsSection.h"
#include "MiniBayMapTestUtilities.h"
#include "MiniBayRenderTestUtilities.h"
#include "MiniBayScene.h"

#include <vtkActor.h>
#include <vtkActor2DCollection.h>
#include <vtkActorCollection.h>
#include <vtkImageData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRegressionTestImage.h>
#include <vtkRenderWindow.h>
#include <vtkTextActor.h>

#include <functional>

namespace minibay_test
{
struct CityImage
{
  vtkSmartPointer<vtkImageData> Full;
  int Pixels = 0;
  double BuildingsFraction = 0.0; ///< pixels that change when the buildings are hidden
  double RoadsFraction = 0.0;     ///< ... when the draped roads are hidden
  int CreditPixels = 0;           ///< ... when the credit is hidden
  /// Fraction of pixels for which pred(r, g, b) holds.
  double Fraction(const std::function<bool(int, int, int)>& pred) const
  {
    auto* a = vtkUnsignedCharArray::SafeDownCast(this->Full->GetPointData()->GetScalars());
    const int nc = a->GetNumberOfComponents();
    int n = 0;
    for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    {
      n += pred(a->GetValue(i * nc), a->GetValue(i * nc + 1), a->GetValue(i * nc + 2)) ? 1 : 0;
    }
    return static_cast<double>(n) / this->Pixels;
  }
};

/// Renders Testing/Data/Input/map/<file>, runs checks, then the image comparison.
inline int CityScene(int argc, char* argv[], const std::string& file,
  const std::function<bool(minibay::Scene&, const CityImage&)>& checks)
{
  if (Dem(argc, argv, "sf_north.dem").empty() || Dem(argc, argv, "sf_south.dem").empty() || OsmDir().empty())
  {
    return Skip;
  }
  minibay::Scene scene;
  try
  {
    scene.Load(Env("MINIBAY_TEST_INPUT_DIR") + "/map/" + file);
    scene.Build(480, 270, DemDir(argc, argv));
  }
  catch (const minibay::SceneError& e)
  {
    std::cerr << e.what() << "\n";
    return EXIT_FAILURE;
  }
  vtkRenderWindow* win = scene.GetRenderWindow();
  vtkRenderer* renderer = scene.GetRenderer();
  auto* buildings = scene.FindSection<minibay::BuildingsSection>();
  vtkActor* city = buildings ? buildings->GetActor() : nullptr;
  vtkActor* roads = nullptr;
  vtkActorCollection* actors = renderer->GetActors();
  actors->InitTraversal();
  while (vtkActor* a = actors->GetNextActor())
  {
    auto* m = vtkPolyDataMapper::SafeDownCast(a->GetMapper());
    if (a != city && m && m->GetArrayName() && std::string(m->GetArrayName()) == "Colors")
    {
      roads = a;
    }
  }
  vtkTextActor* credit = nullptr;
  vtkActor2DCollection* actors2d = renderer->GetActors2D();
  actors2d->InitTraversal();
  while (vtkActor2D* a = actors2d->GetNextActor2D())
  {
    auto* t = vtkTextActor::SafeDownCast(a);
    if (t && t->GetInput() && std::string(t->GetInput()) == "\xC2\xA9 OpenStreetMap contributors")
    {
      credit = t;
    }
  }
  if (!city || !roads || !credit)
  {
    std::cerr << "missing: " << (city ? "" : "buildings ") << (roads ? "" : "roads ")
              << (credit ? "" : "OpenStreetMap credit") << "\n";
    return EXIT_FAILURE;
  }
  CityImage image;
  image.Full = GrabWindow(win);
  image.Pixels = static_cast<int>(image.Full->GetNumberOfPoints());
  auto without = [&](vtkProp* prop) {
    prop->VisibilityOff();
    auto img = GrabWindow(win);
    prop->VisibilityOn();
    return CountDifferentPixels(image.Full, img, 24);
  };
  image.BuildingsFraction = static_cast<double>(without(city)) / image.Pixels;
  image.RoadsFraction = static_cast<double>(without(roads)) / image.Pixels;
  image.CreditPixels = without(credit);
  std::cout << file << ": buildings change " << 100.0 * image.BuildingsFraction << " % of the pixels, roads "
            << 100.0 * image.RoadsFraction << " %, the credit " << image.CreditPixels << " pixels\n";
  if (image.CreditPixels < 100 || !checks(scene, image))
  {
    std::cerr << file << ": a check failed\n";
    return EXIT_FAILURE;
  }
  win->Render();
  const int retVal = vtkRegressionTestImageThreshold(win, 0.05);
  return !retVal;
}
}

#endif
