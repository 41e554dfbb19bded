// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayTimedTrainSource.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkStreamingDemandDrivenPipeline.h>

vtkStandardNewMacro(vtkMiniBayTimedTrainSource);

int vtkMiniBayTimedTrainSource::RequestInformation(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->Superclass::RequestInformation(request, inputVector, outputVector))
  {
    return 0;
  }
  if (!(this->TimeRange[0] <= this->TimeRange[1]))
  {
    vtkErrorMacro("TimeRange: start " << this->TimeRange[0] << " s is after end "
                                      << this->TimeRange[1] << " s.");
    return 0;
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  // Time is ours, not the terrain's (which has none).
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), this->TimeRange, 2);
  return 1;
}

void vtkMiniBayTimedTrainSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TimeRange: " << this->TimeRange[0] << ", " << this->TimeRange[1] << "\n";
}
