// SPDX-License-Identifier: BSD-3-Clause
// The models' parameter table (MiniBayModelsParameters.h) against the
// ParaView XML (Plugin/MiniBayModels.xml) and the classes: each property the
// table names has its default and range domain, every one-value property
// with a range domain is in the table, the classes start at the defaults,
// clamp to the ranges (the train source) or reject what is outside them
// (the placement, the cars' scale).
#include "MiniBayParameterXMLCheck.h"
#include "MiniBayTestUtilities.h"

#include <MiniBayModelsParameters.h>
#include <vtkMiniBayModelPlacement.h>
#include <vtkMiniBayTrainCars.h>
#include <vtkMiniBayTrainSource.h>
#include <vtkNew.h>

#include <cstdlib>
#include <limits>
#include <string>

int TestMiniBayModelsParameters(int, char*[])
{
  using namespace minibay::test;
  namespace M = minibay::ModelPlacementParameters;
  namespace T = minibay::TrainSourceParameters;
  namespace C = minibay::TrainCarsParameters;
  auto xml = ReadPluginXML("MiniBayModels.xml");
  MINIBAY_CHECK(xml);
  int errors = CheckTable("ModelPlacementParameters", M::All) +
    CheckTable("TrainParameters", minibay::TrainParameters::All) +
    CheckTable("TrainSourceParameters", T::All) + CheckTable("TrainCarsParameters", C::All);
  errors += CheckProxy(xml, "MiniBayModelPlacement", Properties(M::All));
  errors += CheckProxy(xml, "MiniBayTrainSource", Properties(T::All));
  errors += CheckProxy(xml, "MiniBayTrainCars", Properties(C::All));
  MINIBAY_CHECK(errors == 0);

  vtkNew<vtkMiniBayModelPlacement> placement;
  MINIBAY_CHECK(placement->GetLongitude() == M::Longitude.Default &&
    placement->GetLatitude() == M::Latitude.Default &&
    placement->GetAltitude() == M::Altitude.Default && placement->GetPitch() == M::Pitch.Default &&
    placement->GetScale() == M::Scale.Default);
  std::string message;
  MINIBAY_CHECK(vtkMiniBayModelPlacement::CheckPlacement(M::Longitude.Max, M::Latitude.Min,
    M::Altitude.Max, 0.0, M::Pitch.Min, 0.0, M::Scale.Max, &message));
  MINIBAY_CHECK(!vtkMiniBayModelPlacement::CheckPlacement(
    M::Longitude.Max + 1e-9, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, &message));
  MINIBAY_CHECK(message == "Longitude = 180: outside [-180, 180] degrees");
  MINIBAY_CHECK(!vtkMiniBayModelPlacement::CheckPlacement(
    0.0, 0.0, 2e6, 0.0, 0.0, 0.0, 1.0, &message));
  MINIBAY_CHECK(message.find("Altitude = 2e+06: outside [-1e+06, 1e+06] meters") == 0);
  MINIBAY_CHECK(!vtkMiniBayModelPlacement::CheckPlacement(
    0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, &message));
  MINIBAY_CHECK(message == "Scale = 0: must be > 0 and <= 1e+06 meters per model unit");

  vtkNew<vtkMiniBayTrainSource> train;
  MINIBAY_CHECK(train->GetNumberOfCars() == T::NumberOfCars.IntDefault() &&
    train->GetCarLength() == T::CarLength.Default && train->GetDwellTime() == T::DwellTime.Default &&
    train->GetClampSpacing() == T::ClampSpacing.Default &&
    train->GetStationTolerance() == T::StationTolerance.Default &&
    train->GetMaxSpeed() == T::MaxSpeed.Default);
  train->SetNumberOfCars(99);
  MINIBAY_CHECK(train->GetNumberOfCars() == T::NumberOfCars.IntMax());
  train->SetBogieSpacing(0.0);
  MINIBAY_CHECK(train->GetBogieSpacing() == T::BogieSpacing.Min);
  train->SetAcceleration(1e9);
  MINIBAY_CHECK(train->GetAcceleration() == T::Acceleration.Max);

  vtkNew<vtkMiniBayTrainCars> cars;
  MINIBAY_CHECK(cars->GetScale() == C::Scale.Default);
  MINIBAY_CHECK(!C::Scale.Accepts(0.0) && !C::Scale.Accepts(std::numeric_limits<double>::infinity()));
  return EXIT_SUCCESS;
}
