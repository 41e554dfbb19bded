// SPDX-License-Identifier: BSD-3-Clause
// The GTFS reader's parameter table (MiniBayTransitParameters.h) against the
// ParaView XML (Plugin/MiniBayTransit.xml) and the reader: each property the
// table names has its default and range domain, every one-value property
// with a range domain is in the table, and the reader starts at the defaults
// and clamps to the ranges.
#include "MiniBayParameterXMLCheck.h"
#include "MiniBayTestUtilities.h"

#include <MiniBayTransitLinesParameters.h>
#include <MiniBayTransitParameters.h>
#include <vtkMiniBayGTFSReader.h>
#include <vtkNew.h>

#include <cstdlib>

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
  errors += CheckTable("TransitLinesParameters", minibay::TransitLinesParameters::All);
  errors += CheckProxy(xml, "MiniBayTransitLines", Properties(minibay::TransitLinesParameters::All));
  MINIBAY_CHECK(errors == 0);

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
  return EXIT_SUCCESS;
}
