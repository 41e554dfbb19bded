// SPDX-License-Identifier: BSD-3-Clause
// vtkMiniBaySceneReader computes each object's data once per scene time: the
// description, the information pass, repeated updates and a second reader of
// the same file share it; a new time, or a new view size (another built
// scene), computes it again. A scene is released with its last reader.
#include "MiniBayTestUtilities.h"

#include "vtkDataObject.h"
#include "vtkImageData.h"
#include "vtkMiniBaySceneReader.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <iostream>
#include <string>

int TestMiniBaySceneReaderCache(int argc, char* argv[])
{
  using namespace minibay_test;
  const std::string file = Env("MINIBAY_TEST_INPUT_DIR") + "/clouds_single.json";
  MINIBAY_CHECK(vtkMiniBaySceneReader::GetNumberOfSharedScenes() == 0);
  auto reader = vtkSmartPointer<vtkMiniBaySceneReader>::New();
  reader->SetFileName(file.c_str());
  reader->SetDEMDirectory(DemDir(argc, argv).c_str());
  reader->SetObjectName("clouds");
  MINIBAY_CHECK(reader->GetNumberOfObjectBuilds() == 0);
  reader->UpdateInformation();
  // The description builds the surfaces, the information pass the cloud (its extent).
  const int prepared = reader->GetNumberOfObjectBuilds();
  std::cout << "objects built for the description and information: " << prepared << "\n";
  MINIBAY_CHECK(prepared >= 2);

  // Updates at the scene's start time: nothing computed again.
  reader->Update();
  vtkDataObject* cloud = reader->GetOutputDataObject(0);
  MINIBAY_CHECK(vtkImageData::SafeDownCast(cloud) && cloud->GetNumberOfElements(vtkDataObject::POINT) > 0);
  MINIBAY_CHECK(reader->GetNumberOfObjectBuilds() == prepared);
  const vtkMTimeType executed = cloud->GetMTime();
  reader->Modified();
  reader->Update();
  MINIBAY_CHECK(cloud->GetMTime() > executed); // the request did run
  MINIBAY_CHECK(reader->GetNumberOfObjectBuilds() == prepared);

  // A new time: the cloud (the object asked for) once, however often it is asked.
  reader->UpdateTimeStep(10.0);
  MINIBAY_CHECK(reader->GetNumberOfObjectBuilds() == prepared + 1);
  reader->Modified();
  reader->UpdateTimeStep(10.0);
  MINIBAY_CHECK(reader->GetNumberOfObjectBuilds() == prepared + 1);

  MINIBAY_CHECK(vtkMiniBaySceneReader::GetNumberOfSharedScenes() == 1);
  // A second reader of the same file and time shares the scene and its data.
  auto clouds = vtkSmartPointer<vtkMiniBaySceneReader>::New();
  clouds->SetFileName(file.c_str());
  clouds->SetDEMDirectory(DemDir(argc, argv).c_str());
  clouds->SetObjectName("clouds");
  clouds->UpdateTimeStep(10.0);
  MINIBAY_CHECK(clouds->GetNumberOfObjectBuilds() == prepared + 1);
  MINIBAY_CHECK(clouds->GetOutputDataObject(0)->GetNumberOfElements(vtkDataObject::POINT) ==
    cloud->GetNumberOfElements(vtkDataObject::POINT));

  // Another view size is another built scene: its own data.
  reader->SetViewSize(640, 360);
  reader->UpdateInformation();
  MINIBAY_CHECK(reader->GetNumberOfObjectBuilds() == prepared);
  MINIBAY_CHECK(vtkMiniBaySceneReader::GetNumberOfSharedScenes() == 2);

  // The 1280 x 720 scene goes with its last reader, the other with its own.
  clouds = nullptr;
  std::cout << "shared scenes once the second reader is gone: "
            << vtkMiniBaySceneReader::GetNumberOfSharedScenes() << "\n";
  MINIBAY_CHECK(vtkMiniBaySceneReader::GetNumberOfSharedScenes() == 1);
  reader = nullptr;
  MINIBAY_CHECK(vtkMiniBaySceneReader::GetNumberOfSharedScenes() == 0);
  std::cout << "TestMiniBaySceneReaderCache passed\n";
  return 0;
}
