// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayTrainSource
 * @brief   trains running on a route by timetable: one point per car, oriented along the track
 *
 * A route is a polyline of longitude/latitude points, with altitudes
 * (ABSOLUTE) or ground clamped (RELATIVE_TO_TERRAIN: the route is resampled
 * every ClampSpacing meters and each sample set on the terrain of optional
 * input 0, plus its altitude; the terrain height comes from
 * MiniBayTerrainProbe, shared with every other ground clamp of the
 * terrain). Stations are longitude/latitude points snapped to the route;
 * they must come in route order.
 *
 * Each train runs in one direction (+1: route order, -1: reverse) with a
 * timetable: either generated from a departure time, DwellTime and the speed
 * profile (MaxSpeed, Acceleration), or given stop by stop (AddTrainStop). A
 * stopped train is centered on its station. At Time t each car is placed by
 * arc length: its front and rear bogies (BogieSpacing apart) sit on the
 * track, the car's center is between them and it points from the rear bogie
 * to the front one, so cars follow curves rather than a straight line
 * (MiniBayCarPlacement, shared with vtkMiniBayGTFSReader).
 *
 * The output is one vertex per visible car, train-major, in the scene frame
 * (stamped), with point data `Orientation` (quaternion w, x, y, z of the
 * rotation Rz(-heading) * Rx(pitch) for a Z-up, +Y-forward model; feed
 * vtkGlyph3DMapper in QUATERNION mode), `Heading` (degrees clockwise from
 * north), `Pitch` (degrees), `Speed` (m/s), `TrainId` and `CarIndex`.
 * A train shows from one dwell before its first departure to one dwell after
 * its last arrival.
 *
 * Time comes from SetTime() or, when the pipeline requests one, from
 * UPDATE_TIME_STEP. Only this source re-executes when time changes.
 *
 * Bad input (route < 2 points, station far from the route or out of order,
 * timetable out of order, non-finite values) fails the request with one
 * error naming the parameter.
 *
 * The numeric parameters' defaults and ranges are one table,
 * MiniBayModelsParameters.h (TrainSourceParameters), which the scene file's
 * `trains` checks and the ParaView XML follow.
 *
 * @sa vtkMiniBayModelPlacement, vtkGlyph3DMapper
 */
#ifndef vtkMiniBayTrainSource_h
#define vtkMiniBayTrainSource_h

#include "MiniBayModelsModule.h" // For export macro
#include "MiniBayModelsParameters.h" // For the parameters' defaults and ranges
#include "vtkPolyDataAlgorithm.h"

#include <array>  // For the track's points
#include <memory> // For the implementation pointer
#include <vector> // For the track's points

class vtkMiniBayFrame;
class vtkPolyData;
namespace minibay
{
namespace train
{
struct Profile;
}
}

class MINIBAYMODELS_EXPORT vtkMiniBayTrainSource : public vtkPolyDataAlgorithm
{
public:
  static vtkMiniBayTrainSource* New();
  vtkTypeMacro(vtkMiniBayTrainSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum AltitudeModes
  {
    ABSOLUTE = 0,
    RELATIVE_TO_TERRAIN = 1
  };

  ///@{
  /**
   * Frame origin (lon, lat degrees; alt meters). Default vtkMiniBayFrame's.
   */
  vtkSetVector3Macro(Origin, double);
  vtkGetVector3Macro(Origin, double);
  ///@}

  ///@{
  /**
   * The route: longitude, latitude (degrees), altitude (meters, above sea
   * level or above the terrain).
   */
  void AddRoutePoint(double lon, double lat, double alt);
  void RemoveAllRoutePoints();
  int GetNumberOfRoutePoints() const;
  ///@}

  ///@{
  /**
   * ABSOLUTE or RELATIVE_TO_TERRAIN (ground clamped, default).
   */
  vtkSetClampMacro(AltitudeMode, int, ABSOLUTE, RELATIVE_TO_TERRAIN);
  vtkGetMacro(AltitudeMode, int);
  ///@}

  ///@{
  /**
   * Resampling step of a ground-clamped route, meters. Default 10.
   */
  vtkSetClampMacro(ClampSpacing, double, minibay::TrainSourceParameters::ClampSpacing.Min,
    minibay::TrainSourceParameters::ClampSpacing.Max);
  vtkGetMacro(ClampSpacing, double);
  ///@}

  ///@{
  /**
   * Stations, in route order: name, longitude, latitude (degrees).
   */
  void AddStation(const char* name, double lon, double lat);
  void RemoveAllStations();
  int GetNumberOfStations() const;
  ///@}

  ///@{
  /**
   * Largest distance from a station to the route, meters. Default 150.
   */
  vtkSetClampMacro(StationTolerance, double, minibay::TrainSourceParameters::StationTolerance.Min,
    minibay::TrainSourceParameters::StationTolerance.Max);
  vtkGetMacro(StationTolerance, double);
  ///@}

  ///@{
  /**
   * Trains. AddTrain returns the train's index; direction +1 runs in route
   * order, -1 in reverse. Without stops of its own a train's timetable is
   * generated from its departure (seconds of scene time) from its first
   * station. AddTrainStop adds the next stop (arrival, departure in seconds)
   * in travel order; a train with stops needs one per station.
   */
  int AddTrain(double departure, int direction);
  void AddTrainStop(int train, double arrive, double depart);
  void RemoveAllTrains();
  int GetNumberOfTrains() const;
  ///@}

  ///@{
  /**
   * Cars per train (default 8, 1..20), car length (default 21.3 m, BART's
   * B car), gap between cars (default 1 m), bogie spacing (default 15 m).
   */
  vtkSetClampMacro(NumberOfCars, int, minibay::TrainSourceParameters::NumberOfCars.IntMin(),
    minibay::TrainSourceParameters::NumberOfCars.IntMax());
  vtkGetMacro(NumberOfCars, int);
  vtkSetClampMacro(CarLength, double, minibay::TrainSourceParameters::CarLength.Min,
    minibay::TrainSourceParameters::CarLength.Max);
  vtkGetMacro(CarLength, double);
  vtkSetClampMacro(CarGap, double, minibay::TrainSourceParameters::CarGap.Min,
    minibay::TrainSourceParameters::CarGap.Max);
  vtkGetMacro(CarGap, double);
  vtkSetClampMacro(BogieSpacing, double, minibay::TrainSourceParameters::BogieSpacing.Min,
    minibay::TrainSourceParameters::BogieSpacing.Max);
  vtkGetMacro(BogieSpacing, double);
  ///@}

  ///@{
  /**
   * Speed profile: top speed (default 22 m/s), acceleration and braking
   * (default 1 m/s^2), dwell at each station (default 30 s). Generated
   * timetables cruise at MaxSpeed; a leg of a stop-by-stop timetable that
   * would cruise faster cruises at MaxSpeed with the harder acceleration
   * that keeps its times (unless it averages more than MaxSpeed).
   */
  vtkSetClampMacro(MaxSpeed, double, minibay::TrainSourceParameters::MaxSpeed.Min,
    minibay::TrainSourceParameters::MaxSpeed.Max);
  vtkGetMacro(MaxSpeed, double);
  vtkSetClampMacro(Acceleration, double, minibay::TrainSourceParameters::Acceleration.Min,
    minibay::TrainSourceParameters::Acceleration.Max);
  vtkGetMacro(Acceleration, double);
  vtkSetClampMacro(DwellTime, double, minibay::TrainSourceParameters::DwellTime.Min,
    minibay::TrainSourceParameters::DwellTime.Max);
  vtkGetMacro(DwellTime, double);
  ///@}

  ///@{
  /**
   * Scene time, seconds. Default 0. A non-finite time fails the request.
   */
  vtkSetMacro(Time, double);
  vtkGetMacro(Time, double);
  ///@}

  /// Route length after the last execution, scene meters.
  double GetRouteLength() const;
  /// Arc length of a station along the route after the last execution (-1 if unknown).
  double GetStationArcLength(int station) const;
  /// A train's stop times after the last execution (false if unknown).
  bool GetStopTimes(int train, int stop, double& arrive, double& depart) const;

  /// Number of times RequestData ran.
  vtkGetMacro(ExecutionCount, int);

protected:
  vtkMiniBayTrainSource();
  ~vtkMiniBayTrainSource() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Origin[3];
  int AltitudeMode = RELATIVE_TO_TERRAIN;
  double ClampSpacing = minibay::TrainSourceParameters::ClampSpacing.Default;
  double StationTolerance = minibay::TrainSourceParameters::StationTolerance.Default;
  int NumberOfCars = minibay::TrainSourceParameters::NumberOfCars.IntDefault();
  double CarLength = minibay::TrainSourceParameters::CarLength.Default;
  double CarGap = minibay::TrainSourceParameters::CarGap.Default;
  double BogieSpacing = minibay::TrainSourceParameters::BogieSpacing.Default;
  double MaxSpeed = minibay::TrainSourceParameters::MaxSpeed.Default;
  double Acceleration = minibay::TrainSourceParameters::Acceleration.Default;
  double DwellTime = minibay::TrainSourceParameters::DwellTime.Default;
  double Time = 0.0;
  int ExecutionCount = 0;

private:
  vtkMiniBayTrainSource(const vtkMiniBayTrainSource&) = delete;
  void operator=(const vtkMiniBayTrainSource&) = delete;

  ///@{
  /**
   * RequestData's phases: the track (the route in scene coordinates,
   * resampled and set on the ground when ground clamped, and the stations
   * along it; cached across time steps), each train's timetable, the cars.
   */
  int UpdateTrack(vtkMiniBayFrame* frame, vtkPolyData* terrain);
  int RouteInScene(vtkMiniBayFrame* frame, std::vector<std::array<double, 3>>& xyz);
  int ClampToGround(
    vtkMiniBayFrame* frame, vtkPolyData* terrain, std::vector<std::array<double, 3>>& xyz);
  int SnapStations(vtkMiniBayFrame* frame);
  int UpdateTimetable(
    int train, const std::vector<double>& u, const minibay::train::Profile& profile);
  int PlaceTrains(double t, vtkMiniBayFrame* frame, vtkPolyData* output);
  ///@}

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
