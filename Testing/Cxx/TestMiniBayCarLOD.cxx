// SPDX-License-Identifier: BSD-3-Clause
// vtkMiniBayCarLOD: a car at a known distance from the camera is drawn at the
// level its length on screen asks for (the model from ModelPixels, the box
// down to CullPixels, nothing below unless highlighted); the screen-size floor
// MinPixels makes a far train's cars at least that long on screen, in order
// from its head and never overlapping, and leaves a near train true size; the
// clamps; the transit section's trains.minPixels and trains.modelPixels keys
// and their errors.
#include "MiniBayScene.h"
#include "MiniBayTestUtilities.h"
#include "MiniBayTransitSection.h"

#include <vtkCamera.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkMath.h>
#include <vtkMiniBayCarLOD.h>
#include <vtkMiniBayGTFSReader.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <string>

namespace
{
using namespace minibay_test;
constexpr double CarLength = 21.3;
constexpr double Pitch = 22.3; // car length plus a 1 m gap
constexpr double ViewAngle = 30.0;
constexpr int Height = 720;

/// A train of `cars` cars heading +Y, its head car centred at the origin, the others behind it.
vtkSmartPointer<vtkPolyData> Train(int cars, bool highlighted = false)
{
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> turn;
  turn->SetName("Orientation");
  turn->SetNumberOfComponents(4);
  vtkNew<vtkIntArray> train, index, lit;
  train->SetName("TrainId");
  index->SetName("CarIndex");
  lit->SetName("Highlight");
  for (int k = 0; k < cars; ++k)
  {
    points->InsertNextPoint(0.0, -k * Pitch, 0.0);
    turn->InsertNextTuple4(1.0, 0.0, 0.0, 0.0); // identity: the model's +Y forward
    train->InsertNextValue(0);
    index->InsertNextValue(k);
    lit->InsertNextValue(highlighted ? 1 : 0);
  }
  data->SetPoints(points);
  for (vtkDataArray* a : { static_cast<vtkDataArray*>(turn), static_cast<vtkDataArray*>(train),
         static_cast<vtkDataArray*>(index), static_cast<vtkDataArray*>(lit) })
  {
    data->GetPointData()->AddArray(a);
  }
  return data;
}

/// The camera `d` metres above the origin looking down, 30 degrees vertical view angle.
void LookFrom(vtkRenderer* ren, double d)
{
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetPosition(0.0, 0.0, d);
  cam->SetFocalPoint(0.0, 0.0, 0.0);
  cam->SetViewUp(0.0, 1.0, 0.0);
  cam->SetViewAngle(ViewAngle);
  cam->SetClippingRange(d * 0.1, d * 10.0);
}

/// The distance at which a car is `pixels` long on screen (the view's pixels per metre).
double DistanceFor(double pixels)
{
  return CarLength * Height / (2.0 * pixels * std::tan(vtkMath::RadiansFromDegrees(ViewAngle / 2)));
}

/// The on-screen distance between two world points.
double ScreenDistance(vtkRenderer* ren, const double a[3], const double b[3])
{
  double da[3], db[3];
  ren->SetWorldPoint(a[0], a[1], a[2], 1.0);
  ren->WorldToDisplay();
  ren->GetDisplayPoint(da);
  ren->SetWorldPoint(b[0], b[1], b[2], 1.0);
  ren->WorldToDisplay();
  ren->GetDisplayPoint(db);
  return std::hypot(da[0] - db[0], da[1] - db[1]);
}

/// The level the single car of `train` is drawn at, -1 for none.
int LevelOf(vtkMiniBayCarLOD* lod, vtkRenderer* ren)
{
  lod->Update(ren);
  const vtkIdType model = lod->GetLevel(vtkMiniBayCarLOD::MODEL)->GetNumberOfPoints();
  const vtkIdType box = lod->GetLevel(vtkMiniBayCarLOD::BOX)->GetNumberOfPoints();
  const vtkIdType line = lod->GetLevel(vtkMiniBayCarLOD::LINE)->GetNumberOfCells();
  if (model + box + line != 1)
  {
    return model + box + line == 0 ? -1 : -2;
  }
  return model ? vtkMiniBayCarLOD::MODEL : (box ? vtkMiniBayCarLOD::BOX : vtkMiniBayCarLOD::LINE);
}

int CheckLevels(vtkRenderer* ren)
{
  vtkNew<vtkMiniBayCarLOD> lod;
  lod->SetCarLength(CarLength);
  lod->SetInputData(Train(1));
  // The measure is the car's true length on screen: its two ends, projected.
  LookFrom(ren, DistanceFor(40.0));
  const double front[3] = { 0.0, CarLength / 2, 0.0 }, rear[3] = { 0.0, -CarLength / 2, 0.0 };
  const double measured = ScreenDistance(ren, front, rear);
  std::cout << "a car at " << DistanceFor(40.0) << " m: " << measured << " px on screen\n";
  MINIBAY_CHECK(std::abs(measured - 40.0) < 0.5);
  const double origin[3] = { 0.0, 0.0, 0.0 };
  MINIBAY_CHECK(std::abs(CarLength * vtkMiniBayCarLOD::PixelsPerMeter(ren, origin) - 40.0) < 0.5);
  MINIBAY_CHECK(LevelOf(lod, ren) == vtkMiniBayCarLOD::MODEL);
  LookFrom(ren, DistanceFor(21.0)); // just over ModelPixels (20)
  MINIBAY_CHECK(LevelOf(lod, ren) == vtkMiniBayCarLOD::MODEL);
  LookFrom(ren, DistanceFor(19.0));
  MINIBAY_CHECK(LevelOf(lod, ren) == vtkMiniBayCarLOD::BOX);
  LookFrom(ren, DistanceFor(1.5));
  MINIBAY_CHECK(LevelOf(lod, ren) == vtkMiniBayCarLOD::BOX);
  LookFrom(ren, DistanceFor(0.5)); // under a pixel: not drawn...
  MINIBAY_CHECK(LevelOf(lod, ren) == -1);
  lod->SetInputData(Train(1, true)); // ...unless its train is highlighted
  MINIBAY_CHECK(LevelOf(lod, ren) == vtkMiniBayCarLOD::BOX);
  // Behind the camera: nothing.
  lod->SetInputData(Train(1));
  LookFrom(ren, -DistanceFor(40.0));
  ren->GetActiveCamera()->SetFocalPoint(0.0, 0.0, -2.0 * DistanceFor(40.0));
  MINIBAY_CHECK(LevelOf(lod, ren) == -1);
  // LinePixels 6: a car 4 px long is a line, rear to front, 4 px long on screen.
  lod->SetLinePixels(6.0);
  LookFrom(ren, DistanceFor(4.0));
  MINIBAY_CHECK(LevelOf(lod, ren) == vtkMiniBayCarLOD::LINE);
  vtkPolyData* lines = lod->GetLevel(vtkMiniBayCarLOD::LINE);
  MINIBAY_CHECK(lines->GetNumberOfPoints() == 2);
  double lineRear[3], lineFront[3];
  lines->GetPoint(0, lineRear);
  lines->GetPoint(1, lineFront);
  MINIBAY_CHECK(std::abs(ScreenDistance(ren, lineRear, lineFront) - 4.0) < 0.1);
  MINIBAY_CHECK(std::abs(lineRear[2] - 1.8) < 1e-9 && lineFront[1] > lineRear[1]); // LineHeight up, rear to front
  LookFrom(ren, DistanceFor(7.0));
  MINIBAY_CHECK(LevelOf(lod, ren) == vtkMiniBayCarLOD::BOX);
  lod->SetLinePixels(0.0);
  // ModelPixels 0: every drawn car is the model.
  lod->SetModelPixels(0.0);
  LookFrom(ren, DistanceFor(5.0));
  MINIBAY_CHECK(LevelOf(lod, ren) == vtkMiniBayCarLOD::MODEL);
  return EXIT_SUCCESS;
}

/// A far train under the floor: every car at least MinPixels long, in order, apart.
int CheckFloor(vtkRenderer* ren)
{
  vtkNew<vtkMiniBayCarLOD> lod;
  lod->SetCarLength(CarLength);
  lod->SetMinPixels(8.0);
  lod->SetInputData(Train(10));
  LookFrom(ren, DistanceFor(0.5)); // true size: half a pixel a car
  lod->Update(ren);
  vtkPolyData* cars = lod->GetLevel(vtkMiniBayCarLOD::BOX);
  MINIBAY_CHECK(cars->GetNumberOfPoints() == 10);
  MINIBAY_CHECK(lod->GetLevel(vtkMiniBayCarLOD::MODEL)->GetNumberOfPoints() == 0);
  vtkDataArray* scale = cars->GetPointData()->GetArray("Scale");
  vtkDataArray* index = cars->GetPointData()->GetArray("CarIndex");
  MINIBAY_CHECK(scale && index);
  for (vtkIdType i = 0; i < 10; ++i)
  {
    const double s = scale->GetTuple1(i);
    MINIBAY_CHECK(std::abs(s - 16.0) < 1e-4);
    double c[3];
    cars->GetPoint(i, c);
    const double front[3] = { c[0], c[1] + s * CarLength / 2, c[2] };
    const double rear[3] = { c[0], c[1] - s * CarLength / 2, c[2] };
    if (ScreenDistance(ren, front, rear) < 8.0 - 1e-3)
    {
      std::cerr << "car " << i << " is " << ScreenDistance(ren, front, rear) << " px long\n";
      return EXIT_FAILURE;
    }
    if (i == 0)
    {
      MINIBAY_CHECK(std::abs(c[1]) < 1e-9); // lengthened from its head, which stays
      continue;
    }
    double b[3];
    cars->GetPoint(i - 1, b);
    MINIBAY_CHECK(index->GetTuple1(i) == index->GetTuple1(i - 1) + 1);
    // In order behind the car ahead, at least a scaled car length apart: no overlap.
    MINIBAY_CHECK(c[1] < b[1]);
    if (std::sqrt(vtkMath::Distance2BetweenPoints(b, c)) < s * CarLength)
    {
      std::cerr << "cars " << i - 1 << " and " << i << " overlap\n";
      return EXIT_FAILURE;
    }
  }
  std::cout << "far train: 10 cars at scale " << scale->GetTuple1(0) << ", 8 px each\n";
  // Close up: true size, where the reader put the cars.
  LookFrom(ren, DistanceFor(40.0));
  lod->Update(ren);
  cars = lod->GetLevel(vtkMiniBayCarLOD::MODEL);
  MINIBAY_CHECK(cars->GetNumberOfPoints() == 10);
  for (vtkIdType i = 0; i < 10; ++i)
  {
    double c[3];
    cars->GetPoint(i, c);
    MINIBAY_CHECK(cars->GetPointData()->GetArray("Scale")->GetTuple1(i) == 1.0);
    double given[3];
    lod->GetInput()->GetPoint(i, given);
    MINIBAY_CHECK(c[0] == given[0] && c[1] == given[1] && c[2] == given[2]);
  }
  return EXIT_SUCCESS;
}

int CheckClamps()
{
  vtkNew<vtkMiniBayCarLOD> lod;
  lod->SetMinPixels(-5.0);
  MINIBAY_CHECK(lod->GetMinPixels() == 0.0);
  lod->SetMinPixels(1e9);
  MINIBAY_CHECK(lod->GetMinPixels() == 100.0);
  lod->SetModelPixels(-1.0);
  MINIBAY_CHECK(lod->GetModelPixels() == 0.0);
  lod->SetCarLength(0.0);
  MINIBAY_CHECK(lod->GetCarLength() == 0.1);
  vtkNew<vtkRenderer> noWindow;
  lod->Update(nullptr); // no renderer, no input: nothing, no crash
  lod->Update(noWindow);
  MINIBAY_CHECK(lod->GetLevel(vtkMiniBayCarLOD::BOX)->GetNumberOfPoints() == 0);
  // A renderer in no window has no screen: every car the model, true size.
  lod->SetInputData(Train(3));
  lod->SetMinPixels(8.0);
  LookFrom(noWindow, DistanceFor(0.5));
  lod->Update(noWindow);
  MINIBAY_CHECK(lod->GetLevel(vtkMiniBayCarLOD::MODEL)->GetNumberOfPoints() == 3);
  MINIBAY_CHECK(lod->GetLevel(vtkMiniBayCarLOD::MODEL)->GetPointData()->GetArray("Scale")->GetTuple1(2) == 1.0);
  MINIBAY_CHECK(lod->GetLevel(vtkMiniBayCarLOD::NUMBER_OF_LEVELS) == nullptr && lod->GetLevel(-1) == nullptr);
  return EXIT_SUCCESS;
}

/// A scene on the project's tiny feed with `trains` as its transit.trains section.
std::string WriteScene(const std::string& name, const std::string& trains)
{
  const std::string path = Temp(name + ".json");
  std::ofstream(path) << R"({"origin": {"lon": -122.4375, "lat": 37.75, "alt": 0},
  "camera": {"eye": {"lon": -122.44, "lat": 37.735, "alt": 1500}, "lookAt": {"lon": -122.44, "lat": 37.75, "alt": 0}},
  "time": {"start": "08:04:15", "date": "2024-07-03", "timeZone": "America/Los_Angeles"},
  "transit": {"feed": ")"
                      << Env("MINIBAY_TEST_INPUT_DIR") << R"(/gtfs/tiny", "altitude": "sea", "trains": )"
                      << trains << "}}\n";
  return path;
}

/// Whether loading `path` fails with one line naming `key` and ending with `expect`.
bool LoadFails(const std::string& path, const std::string& key, const std::string& expect)
{
  try
  {
    minibay::Scene scene;
    scene.Load(path);
  }
  catch (const minibay::SceneError& e)
  {
    std::cout << "refused: " << e.what() << "\n";
    const std::string what = e.what();
    return what.find(key + ": ") != std::string::npos && what.find(expect) != std::string::npos &&
      what.find('\n') == std::string::npos;
  }
  std::cerr << path << " loaded; expected '" << expect << "'\n";
  return false;
}

int CheckSceneKeys()
{
  const std::string key = "transit.trains.minPixels";
  MINIBAY_CHECK(LoadFails(WriteScene("CarLODNegative", R"({"minPixels": -1})"), key, "outside [0, 100]"));
  MINIBAY_CHECK(LoadFails(WriteScene("CarLODAbsurd", R"({"minPixels": 1e9})"), key, "outside [0, 100]"));
  MINIBAY_CHECK(LoadFails(WriteScene("CarLODModelNegative", R"({"modelPixels": -3})"),
    "transit.trains.modelPixels", "outside [0, 10000]"));
  MINIBAY_CHECK(LoadFails(WriteScene("CarLODString", R"({"minPixels": "many"})"), key, ""));
  // The keys reach the levels.
  minibay::Scene scene;
  scene.Load(WriteScene("CarLODKeys", R"({"minPixels": 6, "modelPixels": 30})"));
  scene.BuildObjects();
  auto* transit = scene.FindSection<minibay::TransitSection>();
  MINIBAY_CHECK(transit && transit->GetCarLOD());
  MINIBAY_CHECK(transit->GetCarLOD()->GetMinPixels() == 6.0);
  MINIBAY_CHECK(transit->GetCarLOD()->GetModelPixels() == 30.0);
  // Built without a window (as for ParaView): the cars are whole in the model level before any render.
  scene.SetTime(8 * 3600.0 + 255.0);
  const vtkIdType cars = transit->GetReader()->GetOutput(vtkMiniBayGTFSReader::CARS)->GetNumberOfPoints();
  MINIBAY_CHECK(cars > 0 && transit->GetCarLOD()->GetLevel(vtkMiniBayCarLOD::MODEL)->GetNumberOfPoints() == cars);
  return EXIT_SUCCESS;
}
}

int TestMiniBayCarLOD(int, char*[])
{
  vtkNew<vtkRenderWindow> win;
  win->SetSize(1280, Height);
  vtkNew<vtkRenderer> ren;
  win->AddRenderer(ren);
  for (auto check : { CheckLevels, CheckFloor })
  {
    if (check(ren) != EXIT_SUCCESS)
    {
      return EXIT_FAILURE;
    }
  }
  if (CheckClamps() != EXIT_SUCCESS || CheckSceneKeys() != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
