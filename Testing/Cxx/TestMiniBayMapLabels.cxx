// SPDX-License-Identifier: BSD-3-Clause
// vtkMiniBayMapLabels on three small layers read from GeoJSON: each layer's
// priority rule (by its name), the points of interest kept to landmarks,
// the order by priority (ties in input order), the cap, the anchors' lift
// above the terrain, the output arrays and frame; a terrain of another
// frame fails the request.
#include "MiniBayMapTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkMiniBayFrame.h"
#include "vtkMiniBayMapLabels.h"
#include "vtkMiniBayMapLayerReader.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTestErrorObserver.h"

#include <string>
#include <vector>

namespace
{
/// A GeoJSON layer named `name` of points near the frame origin: (properties, lon offset).
std::string Layer(const std::string& name, const std::vector<std::string>& properties)
{
  std::string text = "{\"type\":\"FeatureCollection\",\"name\":\"" + name + "\",\"features\":[";
  for (size_t i = 0; i < properties.size(); ++i)
  {
    text += std::string(i ? "," : "") + "{\"type\":\"Feature\",\"properties\":{" + properties[i] +
      "},\"geometry\":{\"type\":\"Point\",\"coordinates\":[" + std::to_string(-122.44 + 0.001 * i) +
      ",37.75]}}";
  }
  return text + "]}";
}

vtkSmartPointer<vtkMiniBayMapLayerReader> Read(const std::string& name, const std::string& text)
{
  auto reader = vtkSmartPointer<vtkMiniBayMapLayerReader>::New();
  reader->SetFileName(minibay_test::WriteTemp("MapLabels_" + name + ".geojson", text).c_str());
  reader->Update();
  return reader;
}

/// A flat square terrain at z = 10 around the frame origin.
vtkSmartPointer<vtkPolyData> Terrain()
{
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(-5000, -5000, 10);
  points->InsertNextPoint(5000, -5000, 10);
  points->InsertNextPoint(5000, 5000, 10);
  points->InsertNextPoint(-5000, 5000, 10);
  vtkNew<vtkCellArray> polys;
  const vtkIdType a[3] = { 0, 1, 2 }, b[3] = { 0, 2, 3 };
  polys->InsertNextCell(3, a);
  polys->InsertNextCell(3, b);
  auto terrain = vtkSmartPointer<vtkPolyData>::New();
  terrain->SetPoints(points);
  terrain->SetPolys(polys);
  return terrain;
}

std::string Names(vtkPolyData* labels)
{
  auto* names = vtkStringArray::SafeDownCast(labels->GetPointData()->GetAbstractArray("Name"));
  std::string all;
  for (vtkIdType i = 0; names && i < names->GetNumberOfValues(); ++i)
  {
    all += (i ? " " : "") + names->GetValue(i);
  }
  return all;
}
}

int TestMiniBayMapLabels(int, char*[])
{
  auto places = Read("place",
    Layer("place", { R"("class":"hamlet","name:latin":"Hamlet")", R"("class":"city","name:latin":"City")",
                     R"("class":"neighbourhood","name:latin":"Hood")", R"("class":"town","name:latin":"")",
                     R"("class":"island","name:latin":"Isle")" }));
  auto peaks = Read("peaks",
    Layer("mountain_peak", { R"("class":"peak","name:latin":"Low","rank":5.0)",
                             R"("class":"peak","name:latin":"Unranked")" }));
  auto pois = Read("poi",
    Layer("poi", { R"("class":"cafe","name:latin":"Cafe","rank":1.0)",
                   R"("class":"tower","name:latin":"Tower")", R"("class":"museum","name:latin":"Museum","rank":3.0)" }));
  auto* layerName = vtkStringArray::SafeDownCast(
    peaks->GetOutput()->GetFieldData()->GetAbstractArray(vtkMiniBayMapLayerReader::LayerNameFieldName()));
  MINIBAY_CHECK(layerName && layerName->GetValue(0) == "mountain_peak");

  // Priorities: City 100, Isle 80, Hood 70, Low 55, Unranked 50, Museum 37,
  // Hamlet 30 and Tower 30 (input order); the cafe and the empty name give none.
  vtkNew<vtkMiniBayMapLabels> labels;
  labels->AddInputConnection(places->GetOutputPort());
  labels->AddInputConnection(peaks->GetOutputPort());
  labels->AddInputConnection(pois->GetOutputPort());
  labels->Update();
  vtkPolyData* out = labels->GetOutput();
  MINIBAY_CHECK(Names(out) == "City Isle Hood Low Unranked Museum Hamlet Tower");
  auto* priority = vtkIntArray::SafeDownCast(out->GetPointData()->GetArray("Priority"));
  auto* size = vtkIntArray::SafeDownCast(out->GetPointData()->GetArray("Size"));
  MINIBAY_CHECK(priority && priority->GetValue(0) == 100 && priority->GetValue(3) == 55 &&
    priority->GetValue(5) == 37 && priority->GetValue(7) == 30);
  MINIBAY_CHECK(size && size->GetValue(0) == 16 && out->GetNumberOfCells() == 0);
  MINIBAY_CHECK_NEAR(out->GetPoint(0)[2], 25.0, 1e-9); // no terrain: above 0

  // The terrain port, the cap, the font size, ties in the inputs' order.
  labels->RemoveAllInputConnections(0);
  labels->AddInputConnection(pois->GetOutputPort());
  labels->AddInputConnection(places->GetOutputPort());
  labels->SetInputData(1, Terrain());
  labels->SetMaximumNumberOfLabels(5);
  labels->SetFontSize(20);
  labels->SetLift(5.0);
  labels->Update();
  out = labels->GetOutput();
  MINIBAY_CHECK(Names(out) == "City Isle Hood Museum Tower");
  MINIBAY_CHECK_NEAR(out->GetPoint(4)[2], 15.0, 1e-6);
  size = vtkIntArray::SafeDownCast(out->GetPointData()->GetArray("Size"));
  MINIBAY_CHECK(size && size->GetValue(4) == 20);

  // The frame travels; a terrain of another frame fails the request with one error.
  double origin[3];
  MINIBAY_CHECK(vtkMiniBayFrame::ReadFieldData(out, origin));
  auto elsewhere = Terrain();
  const double far[3] = { -73.98, 40.75, 0.0 };
  vtkMiniBayFrame::StampFieldData(elsewhere, far);
  labels->SetInputData(1, elsewhere);
  vtkNew<vtkTest::ErrorObserver> errors;
  labels->AddObserver(vtkCommand::ErrorEvent, errors);
  labels->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  MINIBAY_CHECK(!labels->GetExecutive()->Update());
  MINIBAY_CHECK(errors->GetErrorMessage().find("layers and terrain:") != std::string::npos);

  // The table's clamps; the landmark classes.
  labels->SetMaximumNumberOfLabels(-1);
  labels->SetFontSize(1000);
  MINIBAY_CHECK(labels->GetMaximumNumberOfLabels() == 0 && labels->GetFontSize() == 512);
  MINIBAY_CHECK(vtkMiniBayMapLabels::GetNumberOfLandmarkClasses() == 7 &&
    std::string(vtkMiniBayMapLabels::GetLandmarkClass(0)) == "attraction" &&
    !vtkMiniBayMapLabels::GetLandmarkClass(7));
  return EXIT_SUCCESS;
}
