// SPDX-License-Identifier: BSD-3-Clause
// vtkMiniBayTimedTrainSource: it advertises TimeRange (and no time steps), so
// a pipeline re-executes it for a new time; a range that ends before it
// starts fails the request with one error naming it.
#include "MiniBayTestUtilities.h"

#include "vtkExecutive.h"
#include "vtkInformation.h"
#include "vtkMiniBayFrame.h"
#include "vtkMiniBayTimedTrainSource.h"
#include "vtkNew.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTestErrorObserver.h"

int TestMiniBayTimedTrainSource(int, char*[])
{
  vtkNew<vtkMiniBayTimedTrainSource> src;
  src->SetAltitudeMode(vtkMiniBayTrainSource::ABSOLUTE);
  vtkNew<vtkMiniBayFrame> frame;
  for (double x : { 0.0, 3000.0 })
  {
    const double xyz[3] = { x, 0.0, 0.0 };
    double lla[3];
    frame->SceneToGeographic(xyz, lla);
    src->AddRoutePoint(lla[0], lla[1], 0.0);
    src->AddStation(x == 0.0 ? "West" : "East", lla[0], lla[1]);
  }
  src->AddTrain(0.0, +1);
  MINIBAY_CHECK(src->GetTimeRange()[0] == 0.0 && src->GetTimeRange()[1] == 3600.0);
  src->SetTimeRange(10.0, 500.0);
  src->UpdateInformation();
  vtkInformation* info = src->GetOutputInformation(0);
  MINIBAY_CHECK(info->Has(vtkStreamingDemandDrivenPipeline::TIME_RANGE()));
  MINIBAY_CHECK(!info->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
  const double* range = info->Get(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  MINIBAY_CHECK(range[0] == 10.0 && range[1] == 500.0);

  // The requested time moves the train (the Time property is not used).
  src->UpdateTimeStep(10.0);
  const int executions = src->GetExecutionCount();
  double before[3], after[3];
  src->GetOutput()->GetPoint(0, before);
  src->UpdateTimeStep(100.0);
  MINIBAY_CHECK(src->GetExecutionCount() == executions + 1);
  src->GetOutput()->GetPoint(0, after);
  MINIBAY_CHECK(after[0] > before[0] + 10.0);

  // A range that ends before it starts.
  vtkNew<vtkTest::ErrorObserver> errors;
  src->AddObserver(vtkCommand::ErrorEvent, errors);
  src->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  src->SetTimeRange(500.0, 10.0);
  MINIBAY_CHECK(!src->GetExecutive()->Update());
  MINIBAY_CHECK(errors->GetErrorMessage().find("TimeRange: start 500 s is after end 10 s.") !=
    std::string::npos);
  return EXIT_SUCCESS;
}
