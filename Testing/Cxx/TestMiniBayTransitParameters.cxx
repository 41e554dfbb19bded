// SPDX-License-Identifier: BSD-3-Clause
// The GTFS reader's parameter table (MiniBayTransitParameters.h) against the
// ParaView XML (Plugin/MiniBayTransit.xml) and the reader: each property the
// table names has its default and range domain, every one-value property
// with a range domain is in the table, and the reader starts at the defaults
// and clamps to the ranges. The shared-track spacing and tolerance are one
// entry for the reader and vtkMiniBayTransitLines; the reader's
// TimeReference enumeration and ServiceTimeZone are in the XML too.
#include "MiniBayParameterXMLCheck.h"
#include "MiniBayTestUtilities.h"

#include <MiniBayTransitLinesParameters.h>
#include <MiniBayTransitParameters.h>
#include <vtkMiniBayGTFSReader.h>
#include <vtkMiniBayTransitLines.h>
#include <vtkNew.h>

#include <cstdlib>
#include <string>

namespace
{
/// The proxy's property `name` (any *VectorProperty), or null.
vtkXMLDataElement* FindProperty(vtkXMLDataElement* proxy, const std::string& name)
{
  for (int i = 0; proxy && i < proxy->GetNumberOfNestedElements(); ++i)
  {
    vtkXMLDataElement* p = proxy->GetNestedElement(i);
    const char* n = p->GetAttribute("name");
    if (n && name == n && std::string(p->GetName()).find("VectorProperty") != std::string::npos)
    {
      return p;
    }
  }
  return nullptr;
}

/// TimeReference: an enumeration of the reader's two values, default LOCAL_MIDNIGHT.
bool CheckTimeReference(vtkXMLDataElement* proxy)
{
  using minibay::test::Attribute;
  vtkXMLDataElement* p = FindProperty(proxy, "TimeReference");
  vtkXMLDataElement* e = p ? p->FindNestedElementWithName("EnumerationDomain") : nullptr;
  const bool ok = e && std::string(p->GetName()) == "IntVectorProperty" &&
    e->GetNumberOfNestedElements() == 2 &&
    Attribute(p, "default_values") == vtkMiniBayGTFSReader::LOCAL_MIDNIGHT &&
    Attribute(e->GetNestedElement(0), "value") == vtkMiniBayGTFSReader::LOCAL_MIDNIGHT &&
    Attribute(e->GetNestedElement(1), "value") == vtkMiniBayGTFSReader::SERVICE_DAY;
  if (!ok)
  {
    std::cerr << "MiniBayGTFSFeed.TimeReference: not an enumeration of LOCAL_MIDNIGHT "
                 "(default) and SERVICE_DAY\n";
  }
  return ok;
}
}

int TestMiniBayTransitParameters(int, char*[])
{
  using namespace minibay::test;
  namespace G = minibay::GTFSReaderParameters;
  auto xml = ReadPluginXML("MiniBayTransit.xml");
  MINIBAY_CHECK(xml);
  int errors = CheckTable("GTFSReaderParameters", G::All);
  // The cars' dimensions and the acceleration are the train source's entries.
  namespace S = minibay::TrainSourceParameters;
  MINIBAY_CHECK(&G::CarLength == &S::CarLength && &G::CarGap == &S::CarGap &&
    &G::BogieSpacing == &S::BogieSpacing && &G::Acceleration == &S::Acceleration);
  errors += CheckProxy(xml, "MiniBayGTFSFeed", Properties(G::All));
  namespace L = minibay::TransitLinesParameters;
  errors += CheckTable("TransitLinesParameters", L::All);
  errors += CheckProxy(xml, "MiniBayTransitLines", Properties(L::All));
  MINIBAY_CHECK(errors == 0);
  // Trains and ribbons agree only with the same values: one entry for both.
  MINIBAY_CHECK(&G::SharedTrackSpacing == &L::SharedTrackSpacing &&
    &G::SharedTrackTolerance == &L::SharedTrackTolerance);
  vtkXMLDataElement* feedProxy = FindProxy(xml, "MiniBayGTFSFeed");
  MINIBAY_CHECK(CheckTimeReference(feedProxy));
  vtkXMLDataElement* zone = FindProperty(feedProxy, "ServiceTimeZone");
  MINIBAY_CHECK(zone && zone->GetAttribute("command") &&
    std::string(zone->GetAttribute("command")) == "SetServiceTimeZone");

  vtkNew<vtkMiniBayGTFSReader> r;
  MINIBAY_CHECK(r->GetNumberOfCars() == G::NumberOfCars.IntDefault() &&
    r->GetCarLength() == G::CarLength.Default && r->GetCarGap() == G::CarGap.Default &&
    r->GetBogieSpacing() == G::BogieSpacing.Default &&
    r->GetTrackOffset() == G::TrackOffset.Default &&
    r->GetAcceleration() == G::Acceleration.Default && r->GetTimeStep() == G::TimeStep.Default);
  r->SetNumberOfCars(0);
  MINIBAY_CHECK(r->GetNumberOfCars() == G::NumberOfCars.IntMin());
  r->SetTrackOffset(-99.0);
  MINIBAY_CHECK(r->GetTrackOffset() == G::TrackOffset.Min);
  r->SetTimeStep(1e9);
  MINIBAY_CHECK(r->GetTimeStep() == G::TimeStep.Max);
  MINIBAY_CHECK(r->GetSharedTrackSpacing() == G::SharedTrackSpacing.Default &&
    r->GetSharedTrackTolerance() == G::SharedTrackTolerance.Default &&
    r->GetTimeReference() == vtkMiniBayGTFSReader::LOCAL_MIDNIGHT);
  r->SetSharedTrackSpacing(1e6);
  r->SetSharedTrackTolerance(0.0);
  r->SetTimeReference(7);
  MINIBAY_CHECK(r->GetSharedTrackSpacing() == G::SharedTrackSpacing.Max &&
    r->GetSharedTrackTolerance() == G::SharedTrackTolerance.Min &&
    r->GetTimeReference() == vtkMiniBayGTFSReader::SERVICE_DAY);

  vtkNew<vtkMiniBayTransitLines> lines;
  MINIBAY_CHECK(lines->GetWidth() == L::Width.Default && lines->GetHeight() == L::Height.Default &&
    lines->GetSharedTrackSpacing() == L::SharedTrackSpacing.Default &&
    lines->GetSharedTrackTolerance() == L::SharedTrackTolerance.Default);
  lines->SetSharedTrackSpacing(-1.0);
  lines->SetSharedTrackTolerance(1e3);
  MINIBAY_CHECK(lines->GetSharedTrackSpacing() == L::SharedTrackSpacing.Min &&
    lines->GetSharedTrackTolerance() == L::SharedTrackTolerance.Max);
  return EXIT_SUCCESS;
}
