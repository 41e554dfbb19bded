// SPDX-License-Identifier: BSD-3-Clause
// The stylized shading's, the haze's and the labels' parameter tables
// (MiniBayStylizedParameters.h, MiniBayAtmosphereParameters.h,
// MiniBayLabelsParameters.h; the MiniBay Labels representation: "Label" + the name) against the
// ParaView XML (the Stylized Surface representation of
// Plugin/MiniBayRepresentations.xml: "Style" + the name, PixelSize as is)
// and the classes: each property has the table's default and range domain,
// every one-value property with a range domain is in a table, and the
// shading and the atmosphere start at the defaults and clamp to the ranges.
#include "MiniBayParameterXMLCheck.h"
#include "MiniBayTestUtilities.h"

#include <MiniBayAtmosphereParameters.h>
#include <MiniBayLabelsParameters.h>
#include <MiniBayStylizedParameters.h>
#include <vtkMiniBayAtmosphere.h>
#include <vtkMiniBayLabels.h>
#include <vtkMiniBayStylizedShading.h>
#include <vtkNew.h>
#include <vtkTextProperty.h>

#include <cstdlib>
#include <vector>

int TestMiniBayStylizedParameters(int, char*[])
{
  using namespace minibay::test;
  namespace S = minibay::StylizedShadingParameters;
  namespace H = minibay::HazeParameters;
  auto xml = ReadPluginXML("MiniBayRepresentations.xml");
  MINIBAY_CHECK(xml);
  int errors = CheckTable("StylizedShadingParameters", S::All) + CheckTable("HazeParameters", H::All);
  std::vector<XMLProperty> properties = { { "StyleEdgeThreshold", &S::EdgeThreshold },
    { "StyleEdgeWidth", &S::EdgeWidth }, { "PixelSize", &S::PixelSize } };
  for (const XMLProperty& p : Properties(H::All, "Style"))
  {
    properties.push_back(p);
  }
  errors += CheckProxy(xml, "MiniBayStylizedRepresentation", properties);
  namespace L = minibay::LabelsParameters;
  errors += CheckTable("LabelsParameters", L::All);
  errors += CheckProxy(xml, "MiniBayLabelsRepresentation", Properties(L::All, "Label"));
  MINIBAY_CHECK(errors == 0);

  vtkNew<vtkMiniBayStylizedShading> s;
  MINIBAY_CHECK(s->GetEdgeThreshold() == S::EdgeThreshold.Default &&
    s->GetEdgeWidth() == S::EdgeWidth.IntDefault() && s->GetPixelSize() == S::PixelSize.IntDefault());
  s->SetEdgeThreshold(0.0);
  MINIBAY_CHECK(s->GetEdgeThreshold() == S::EdgeThreshold.Min);
  s->SetEdgeWidth(100);
  MINIBAY_CHECK(s->GetEdgeWidth() == S::EdgeWidth.IntMax());
  s->SetPixelSize(0);
  MINIBAY_CHECK(s->GetPixelSize() == S::PixelSize.IntMin());
  vtkNew<vtkMiniBayAtmosphere> air;
  MINIBAY_CHECK(air->GetHazeDensity() == H::HazeDensity.Default &&
    air->GetHazeHeightFalloff() == H::HazeHeightFalloff.Default);
  air->SetHazeDensity(1.0);
  MINIBAY_CHECK(air->GetHazeDensity() == H::HazeDensity.Max);
  air->SetHazeHeightFalloff(-1.0);
  MINIBAY_CHECK(air->GetHazeHeightFalloff() == H::HazeHeightFalloff.Min);
  // The labels' text starts at the table's defaults (the representation's
  // setters clamp to its ranges).
  vtkNew<vtkMiniBayLabels> labels;
  vtkTextProperty* tp = labels->GetTextProperty();
  MINIBAY_CHECK(tp->GetFontSize() == L::FontSize.IntDefault() && tp->GetOpacity() == L::Opacity.Default &&
    tp->GetBackgroundOpacity() == L::BackgroundOpacity.Default);
  return EXIT_SUCCESS;
}
