// SPDX-License-Identifier: BSD-3-Clause
// The city's parameter table (MiniBayMapParameters.h) against the ParaView
// XML (Plugin/MiniBayMap.xml) and the classes: each property the table
// names has its default and range domain, every one-value property with a
// range domain is in the table, and the classes start at the defaults and
// clamp to the ranges. (The level of detail and the ground map's lift have
// no ParaView property.)
#include "MiniBayParameterXMLCheck.h"
#include "MiniBayTestUtilities.h"

#include <MiniBayLabelsParameters.h>
#include <MiniBayMapParameters.h>
#include <vtkMiniBayBuildings.h>
#include <vtkMiniBayBuildingsLOD.h>
#include <vtkMiniBayDrape.h>
#include <vtkMiniBayGroundMap.h>
#include <vtkMiniBayMapLabels.h>
#include <vtkMiniBayMapLayerReader.h>
#include <vtkMiniBayRoadsLOD.h>
#include <vtkNew.h>

#include <cstdlib>

int TestMiniBayMapParameters(int, char*[])
{
  using namespace minibay::test;
  namespace B = minibay::BuildingsParameters;
  namespace L = minibay::BuildingsLODParameters;
  namespace D = minibay::DrapeParameters;
  namespace G = minibay::GroundMapParameters;
  namespace R = minibay::MapLayerParameters;
  namespace M = minibay::MapLabelsParameters;
  namespace W = minibay::RoadsLODParameters;
  auto xml = ReadPluginXML("MiniBayMap.xml");
  MINIBAY_CHECK(xml);
  int errors = CheckTable("BuildingsParameters", B::All) +
    CheckTable("BuildingsLODParameters", L::All) + CheckTable("DrapeParameters", D::All) +
    CheckTable("GroundMapParameters", G::All) + CheckTable("MapLayerParameters", R::All) +
    CheckTable("MapLabelsParameters", M::All) + CheckTable("RoadsLODParameters", W::All);
  errors += CheckProxy(xml, "MiniBayMapLabels", Properties(M::All));
  errors += CheckProxy(xml, "MiniBayRoadsLOD", Properties(W::All));
  // The map labels' font size has the labels' own range.
  MINIBAY_CHECK(M::FontSize.Min == minibay::LabelsParameters::FontSize.Min &&
    M::FontSize.Max == minibay::LabelsParameters::FontSize.Max);
  errors += CheckProxy(xml, "MiniBayMapLayer", Properties(R::All));
  errors += CheckProxy(xml, "MiniBayBuildings", Properties(B::All));
  errors += CheckProxy(xml, "MiniBayDrape", Properties(D::All));
  errors += CheckProxy(xml, "MiniBayGroundMap", {});
  MINIBAY_CHECK(errors == 0);

  vtkNew<vtkMiniBayMapLayerReader> layer;
  MINIBAY_CHECK(layer->GetZoom() == R::Zoom.IntDefault());
  layer->SetZoom(30);
  MINIBAY_CHECK(layer->GetZoom() == R::Zoom.IntMax());
  vtkNew<vtkMiniBayBuildings> buildings;
  MINIBAY_CHECK(buildings->GetDefaultHeight() == B::DefaultHeight.Default &&
    buildings->GetSampleSpacing() == B::SampleSpacing.Default);
  buildings->SetSampleSpacing(0.0);
  MINIBAY_CHECK(buildings->GetSampleSpacing() == B::SampleSpacing.Min);
  vtkNew<vtkMiniBayBuildingsLOD> lod;
  MINIBAY_CHECK(lod->GetViewAngle() == L::ViewAngle.Default &&
    lod->GetViewHeight() == L::ViewHeight.IntDefault() &&
    lod->GetMinPixels() == L::MinPixels.Default);
  lod->SetViewAngle(180.0);
  MINIBAY_CHECK(lod->GetViewAngle() == L::ViewAngle.Max);
  vtkNew<vtkMiniBayDrape> drape;
  MINIBAY_CHECK(drape->GetLift() == D::Lift.Default &&
    drape->GetSampleSpacing() == D::SampleSpacing.Default &&
    drape->GetWidthScale() == D::WidthScale.Default);
  drape->SetWidthScale(0.0);
  MINIBAY_CHECK(drape->GetWidthScale() == D::WidthScale.Min);
  vtkNew<vtkMiniBayGroundMap> ground;
  MINIBAY_CHECK(ground->GetLandLift() == G::LandLift.Default);
  ground->SetLandLift(1e3);
  MINIBAY_CHECK(ground->GetLandLift() == G::LandLift.Max);
  vtkNew<vtkMiniBayMapLabels> labels;
  MINIBAY_CHECK(labels->GetMaximumNumberOfLabels() == M::MaximumNumberOfLabels.IntDefault() &&
    labels->GetLift() == M::Lift.Default && labels->GetFontSize() == M::FontSize.IntDefault());
  labels->SetLift(-1.0);
  MINIBAY_CHECK(labels->GetLift() == M::Lift.Min);
  vtkNew<vtkMiniBayRoadsLOD> roads;
  MINIBAY_CHECK(roads->GetMinimumWidth() == W::MinimumWidth.Default);
  roads->SetMinimumWidth(-1.0);
  MINIBAY_CHECK(roads->GetMinimumWidth() == W::MinimumWidth.Min);
  return EXIT_SUCCESS;
}
