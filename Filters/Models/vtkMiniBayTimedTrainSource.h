// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayTimedTrainSource
 * @brief   vtkMiniBayTrainSource that advertises a time range, so ParaView animates it
 *
 * vtkMiniBayTrainSource places its cars at UPDATE_TIME_STEP, but a pipeline
 * re-executes for a new time only when the source reports time information.
 * This subclass reports TIME_RANGE (TimeRange, seconds of scene time), so
 * ParaView's Animation View and every view time change move the trains,
 * and the animation scene picks up the range.
 *
 * @sa vtkMiniBayTrainSource
 */
#ifndef vtkMiniBayTimedTrainSource_h
#define vtkMiniBayTimedTrainSource_h

#include "MiniBayModelsModule.h" // For export macro
#include "vtkMiniBayTrainSource.h"

class MINIBAYMODELS_EXPORT vtkMiniBayTimedTrainSource : public vtkMiniBayTrainSource
{
public:
  static vtkMiniBayTimedTrainSource* New();
  vtkTypeMacro(vtkMiniBayTimedTrainSource, vtkMiniBayTrainSource);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The advertised time range, seconds of scene time. Default (0, 3600).
  vtkSetVector2Macro(TimeRange, double);
  vtkGetVector2Macro(TimeRange, double);
  ///@}

protected:
  vtkMiniBayTimedTrainSource() = default;
  ~vtkMiniBayTimedTrainSource() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double TimeRange[2] = { 0.0, 3600.0 };

private:
  vtkMiniBayTimedTrainSource(const vtkMiniBayTimedTrainSource&) = delete;
  void operator=(const vtkMiniBayTimedTrainSource&) = delete;
};

#endif
