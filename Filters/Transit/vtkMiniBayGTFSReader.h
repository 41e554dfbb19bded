// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMiniBayGTFSReader
 * @brief   a GTFS transit feed: its network, its stations and its trains at a time
 *
 * Reads a GTFS Schedule feed from a `.zip` or a folder (FileName) and runs
 * its timetable on a service date (ServiceDate, `YYYY-MM-DD` in the agency's
 * time zone). Pipeline time is seconds elapsed since local midnight of that
 * date (TimeReference LOCAL_MIDNIGHT, the scene clock's count, default) or
 * GTFS's own seconds since noon minus 12 h of it (SERVICE_DAY); the two
 * differ by an hour on the days clocks change (MiniBayGTFSServiceDay.h).
 * Trips of the previous date that pass 24:00:00 run after midnight. The reader
 * advertises TIME_RANGE (first departure to last arrival of the date) and
 * TIMESTEPS every TimeStep seconds, so ParaView's Animation View plays the day.
 *
 * Outputs, all polydata in the scene frame (vtkMiniBayFrame, stamped):
 * - 0 **Network**: one polyline per shape and route running on it (or per
 *   stop-to-stop line of the trips without a shape), cell data `RouteId`,
 *   `RouteName`, `ShapeId` (strings), `RouteColor` (unsigned char RGB) and
 *   `RouteSortOrder` (int, route_sort_order, -1 if none).
 * - 1 **Stations**: one vertex per stop served by a selected route, point
 *   data `StopId`, `StopName`.
 * - 2 **Trains**: one vertex per train running at the time (its middle, on
 *   its route's line: the track, or where SharedTrackSpacing moves it),
 *   point data `TripId`, `RouteId`, `NextStopId` (strings), `Heading`
 *   (degrees clockwise from north, along the track), `Speed` (m/s),
 *   `DistanceAlong` (m along its track), `RouteColor`, `RunIndex` (the
 *   trip's run of the day, stable while it runs).
 * - 3 **Cars**: one vertex per car of each running train, placed by
 *   MiniBayCarPlacement, vtkMiniBayTrainSource's bogie logic (front and rear
 *   bogies on the track), TrackOffset to the right of travel,
 *   point data `Orientation` (quaternion for a Z-up, +Y-forward model, as
 *   vtkMiniBayTrainCars and vtkGlyph3DMapper take it), `Heading`, `Pitch`,
 *   `Speed`, `TrainId` (row in Trains), `CarIndex`, `RouteColor`.
 *
 * Ground clamping: with a terrain on optional input 0 (vtkMiniBayTerrainSource's
 * output, same frame), every track and station point over the terrain sits
 * on it; elsewhere at sea level (z = 0).
 *
 * Motion and the service calendar are MiniBayGTFSSchedule's (plain C++);
 * parsing and validation MiniBayGTFSFeed's. A bad feed fails the request
 * with one error line naming the file, line and column; problems that leave
 * the feed drawable are warnings (GetWarnings()).
 *
 * Bad input: the feed must be a regular file or a folder of regular files
 * within minibay::gtfs::Limits (1 GiB a file, 2 GiB a feed and a quarter of
 * the memory, 10,000 zip entries, 1,000,000 trips from frequencies.txt),
 * and at most MaxRunningTrains trains may run at one time (their cars are
 * drawn each time step). Over a limit, the request fails with one line naming
 * the file and the limit. A non-finite time fails the request; any finite
 * time is valid (before or after the service nothing runs).
 *
 * The numeric parameters' defaults and ranges are one table,
 * MiniBayTransitParameters.h (GTFSReaderParameters), which the scene file's
 * `transit.trains` checks and the ParaView XML follow.
 *
 * @sa vtkMiniBayTrainSource, vtkMiniBayTrainCars, vtkMiniBayTerrainSource
 */
#ifndef vtkMiniBayGTFSReader_h
#define vtkMiniBayGTFSReader_h

#include "MiniBayTransitModule.h" // For export macro
#include "MiniBayTransitParameters.h" // For the parameters' defaults and ranges
#include "vtkPolyDataAlgorithm.h"

#include <cstddef> // For std::size_t
#include <memory> // For the implementation pointer
#include <string> // For route ids

class vtkMiniBayFrame;
class vtkPolyData;
class vtkStringArray;

class MINIBAYTRANSIT_EXPORT vtkMiniBayGTFSReader : public vtkPolyDataAlgorithm
{
public:
  static vtkMiniBayGTFSReader* New();
  vtkTypeMacro(vtkMiniBayGTFSReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Trains a time step may draw: 100,000 (Tokyo's whole network runs some
   * 3,000 at its peak), so one step's outputs stay within about 250 MB with
   * 20 cars a train. More fail the request.
   */
  static constexpr std::size_t MaxRunningTrains = 100000;

  enum OutputPorts
  {
    NETWORK = 0,
    STATIONS = 1,
    TRAINS = 2,
    CARS = 3
  };

  ///@{
  /// The feed: a GTFS `.zip` or a folder of its `.txt` files. Default none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * Service date, `YYYY-MM-DD` (or `YYYYMMDD`), in the agency's time zone.
   * Default empty: the first date of the feed's service. A date outside the
   * feed's service fails the request.
   */
  vtkSetStringMacro(ServiceDate);
  vtkGetStringMacro(ServiceDate);
  ///@}

  ///@{
  /**
   * The time zone service dates and the clock count in (IANA name). Default
   * empty: the agency's (GetTimeZone()). A name the tzdata lacks fails the request.
   */
  vtkSetStringMacro(ServiceTimeZone);
  vtkGetStringMacro(ServiceTimeZone);
  ///@}

  /// What pipeline time (and Time) counts.
  enum TimeReferences
  {
    LOCAL_MIDNIGHT = 0, ///< seconds elapsed since local midnight of ServiceDate (default)
    SERVICE_DAY = 1     ///< GTFS's seconds since noon minus 12 h of ServiceDate
  };

  ///@{
  /**
   * LOCAL_MIDNIGHT (default): time is seconds elapsed since local midnight of
   * the service date, as the scene's clock (and the sun's `fromTime`) counts
   * it; on 2019-03-10 in America/Los_Angeles the 08:00:00 trip leaves at
   * 7 h elapsed (08:00 PDT). SERVICE_DAY: time is GTFS's own, seconds since
   * noon minus 12 h of the date (the 08:00:00 trip leaves at 8 h). The same on
   * every day without a clock change.
   */
  vtkSetClampMacro(TimeReference, int, LOCAL_MIDNIGHT, SERVICE_DAY);
  vtkGetMacro(TimeReference, int);
  void SetTimeReferenceToLocalMidnight() { this->SetTimeReference(LOCAL_MIDNIGHT); }
  void SetTimeReferenceToServiceDay() { this->SetTimeReference(SERVICE_DAY); }
  ///@}

  ///@{
  /// Frame origin (lon, lat degrees; alt meters). Default vtkMiniBayFrame's.
  vtkSetVector3Macro(Origin, double);
  vtkGetVector3Macro(Origin, double);
  ///@}

  ///@{
  /**
   * Routes to run, by route_id. None added (default): every route.
   */
  void AddRoute(const char* routeId);
  void RemoveAllRoutes();
  ///@}

  ///@{
  /**
   * Cars per train: NumberOfCars for every route (default 10, 1..20: BART
   * runs up to 10), SetRouteNumberOfCars for one route.
   */
  vtkSetClampMacro(NumberOfCars, int, minibay::GTFSReaderParameters::NumberOfCars.IntMin(),
    minibay::GTFSReaderParameters::NumberOfCars.IntMax());
  vtkGetMacro(NumberOfCars, int);
  void SetRouteNumberOfCars(const char* routeId, int cars);
  void RemoveAllRouteNumberOfCars();
  ///@}

  ///@{
  /**
   * Car length (default 21.3 m, BART's B car), gap between cars (default
   * 1 m), bogie spacing (default 15 m).
   */
  vtkSetClampMacro(CarLength, double, minibay::GTFSReaderParameters::CarLength.Min,
    minibay::GTFSReaderParameters::CarLength.Max);
  vtkGetMacro(CarLength, double);
  vtkSetClampMacro(CarGap, double, minibay::GTFSReaderParameters::CarGap.Min,
    minibay::GTFSReaderParameters::CarGap.Max);
  vtkGetMacro(CarGap, double);
  vtkSetClampMacro(BogieSpacing, double, minibay::GTFSReaderParameters::BogieSpacing.Min,
    minibay::GTFSReaderParameters::BogieSpacing.Max);
  vtkGetMacro(BogieSpacing, double);
  ///@}

  ///@{
  /**
   * Sideways offset of the cars from the shape, meters to the right of the
   * direction of travel (GTFS shapes are one centerline for both tracks).
   * Default 2 (BART's tracks are about 4 m apart), -10..10. The Trains
   * output stays on the route's line.
   */
  vtkSetClampMacro(TrackOffset, double, minibay::GTFSReaderParameters::TrackOffset.Min,
    minibay::GTFSReaderParameters::TrackOffset.Max);
  vtkGetMacro(TrackOffset, double);
  ///@}

  ///@{
  /**
   * Where routes share track, their trains run side by side on the lines
   * vtkMiniBayTransitLines draws with the same SharedTrackSpacing and
   * SharedTrackTolerance (meters; MiniBayTransitSharedTrack.h, the one rule
   * for both, applied to the Network output): give both classes the same
   * values. Spacing default 0 (trains on the track), 0..1000; tolerance
   * default 5, 0.01..100.
   */
  vtkSetClampMacro(SharedTrackSpacing, double,
    minibay::GTFSReaderParameters::SharedTrackSpacing.Min,
    minibay::GTFSReaderParameters::SharedTrackSpacing.Max);
  vtkGetMacro(SharedTrackSpacing, double);
  vtkSetClampMacro(SharedTrackTolerance, double,
    minibay::GTFSReaderParameters::SharedTrackTolerance.Min,
    minibay::GTFSReaderParameters::SharedTrackTolerance.Max);
  vtkGetMacro(SharedTrackTolerance, double);
  ///@}

  ///@{
  /**
   * Acceleration and braking between stops, m/s^2. Default 1 (BART's
   * service rate is about 0.9); legs too short in time for it use more.
   */
  vtkSetClampMacro(Acceleration, double, minibay::GTFSReaderParameters::Acceleration.Min,
    minibay::GTFSReaderParameters::Acceleration.Max);
  vtkGetMacro(Acceleration, double);
  ///@}

  ///@{
  /**
   * Top speed between stops, m/s. A leg whose timetable would have the
   * train cruise faster (with Acceleration) cruises at MaxSpeed, reached
   * and left with the harder acceleration that still keeps the timetable;
   * a leg that averages more than MaxSpeed keeps its timetable's speed.
   * Default 150 (above any train in service: the timetable alone sets the
   * speeds), 0.1..150.
   */
  vtkSetClampMacro(MaxSpeed, double, minibay::GTFSReaderParameters::MaxSpeed.Min,
    minibay::GTFSReaderParameters::MaxSpeed.Max);
  vtkGetMacro(MaxSpeed, double);
  ///@}

  ///@{
  /**
   * Time (as TimeReference counts it) used when the pipeline requests none.
   * Default 8 h (08:00:00).
   */
  vtkSetMacro(Time, double);
  vtkGetMacro(Time, double);
  ///@}

  ///@{
  /// Spacing of the advertised time steps, seconds. Default 60, 1..3600.
  vtkSetClampMacro(TimeStep, double, minibay::GTFSReaderParameters::TimeStep.Min,
    minibay::GTFSReaderParameters::TimeStep.Max);
  vtkGetMacro(TimeStep, double);
  ///@}

  /// Warnings of the last feed load (one line each).
  void GetWarnings(vtkStringArray* warnings) const;
  /// Service span of the loaded feed as YYYY-MM-DD (empty if none loaded).
  std::string GetServiceStart() const;
  std::string GetServiceEnd() const;
  /// The agency time zone of the loaded feed (IANA name).
  std::string GetTimeZone() const;
  /// Time range of the service date after the last RequestInformation.
  vtkGetVector2Macro(TimeRange, double);
  /// Runs examined by the last time step (the time index's cost).
  vtkGetMacro(LastExamined, vtkIdType);
  /// Number of times the feed was parsed.
  vtkGetMacro(LoadCount, int);

protected:
  vtkMiniBayGTFSReader();
  ~vtkMiniBayGTFSReader() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  char* ServiceDate = nullptr;
  char* ServiceTimeZone = nullptr;
  int TimeReference = LOCAL_MIDNIGHT;
  double Origin[3];
  int NumberOfCars = minibay::GTFSReaderParameters::NumberOfCars.IntDefault();
  double CarLength = minibay::GTFSReaderParameters::CarLength.Default;
  double CarGap = minibay::GTFSReaderParameters::CarGap.Default;
  double BogieSpacing = minibay::GTFSReaderParameters::BogieSpacing.Default;
  double Acceleration = minibay::GTFSReaderParameters::Acceleration.Default;
  double MaxSpeed = minibay::GTFSReaderParameters::MaxSpeed.Default;
  double TrackOffset = minibay::GTFSReaderParameters::TrackOffset.Default;
  double SharedTrackSpacing = minibay::GTFSReaderParameters::SharedTrackSpacing.Default;
  double SharedTrackTolerance = minibay::GTFSReaderParameters::SharedTrackTolerance.Default;
  double Time = 8 * 3600.0;
  double TimeStep = minibay::GTFSReaderParameters::TimeStep.Default;
  double TimeRange[2] = { 0, 0 };
  vtkIdType LastExamined = 0;
  int LoadCount = 0;

private:
  vtkMiniBayGTFSReader(const vtkMiniBayGTFSReader&) = delete;
  void operator=(const vtkMiniBayGTFSReader&) = delete;

  ///@{
  /// RequestInformation's phases: the feed, the runs of the service date, the time steps.
  int LoadFeed();
  int SetUpServiceDate();
  void AdvertiseTime(vtkInformationVector* outputVector);
  ///@}

  /// Seconds to add to pipeline time for the schedule's (service-day) time.
  double ServiceTimeShift() const;

  ///@{
  /**
   * RequestData's phases: the tracks on the ground, the network and
   * stations (cached until they change), the running trains and their cars.
   */
  int UpdateTracks(vtkMiniBayFrame* frame, vtkPolyData* terrain);
  void UpdateNetworkAndStations(vtkMiniBayFrame* frame);
  int UpdateSharedTrack();
  void FillTrainsAndCars(vtkMiniBayFrame* frame, vtkPolyData* trainsOut, vtkPolyData* carsOut);
  ///@}

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
