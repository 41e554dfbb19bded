// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayGTFSReader.h"

#include "MiniBayCarPlacement.h"
#include "MiniBayGTFSFeed.h"
#include "MiniBayGTFSSchedule.h"
#include "MiniBayTerrainProbe.h"
#include "MiniBayTransitSharedTrack.h"
#include "vtkMiniBayFrame.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkGenericCell.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>
#include <sys/stat.h>

vtkStandardNewMacro(vtkMiniBayGTFSReader);

namespace gtfs = minibay::gtfs;

struct vtkMiniBayGTFSReader::Internals
{
  gtfs::Feed Feed;
  std::vector<std::string> Warnings;
  std::string FeedKey;
  bool FeedValid = false;
  gtfs::Schedule Schedule;
  std::string DateKey;
  bool DateValid = false;
  std::string GeometryKey;
  bool GeometryValid = false;
  std::set<std::string> Routes;
  std::map<std::string, int> RouteCars;
  std::shared_ptr<const minibay::TerrainProbe> Probe; // the ground, MiniBayTerrainProbe
  std::vector<gtfs::Schedule::Train> Running;
  // Network and stations do not change with time: built once per geometry and route choice.
  std::string StaticKey;
  vtkSmartPointer<vtkPolyData> Network, Stations;
  std::vector<std::pair<int, int>> NetworkCells; // track and route of each Network cell
  // Each (track, route)'s line where routes share track (none: on the track), per static key and spacing.
  std::string SharedKey;
  std::map<std::pair<int, int>, minibay::transit::OffsetLine> TrackLines;
};

//------------------------------------------------------------------------------
vtkMiniBayGTFSReader::vtkMiniBayGTFSReader()
  : Impl(new Internals)
{
  vtkMiniBayFrame::GetDefaultOrigin(this->Origin);
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(4);
}

vtkMiniBayGTFSReader::~vtkMiniBayGTFSReader()
{
  this->SetFileName(nullptr);
  this->SetServiceDate(nullptr);
  this->SetServiceTimeZone(nullptr);
}

double vtkMiniBayGTFSReader::ServiceTimeShift() const
{
  return this->TimeReference == LOCAL_MIDNIGHT ? this->Impl->Schedule.DayTimes().MidnightTime()
                                               : 0.0;
}

int vtkMiniBayGTFSReader::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

void vtkMiniBayGTFSReader::AddRoute(const char* routeId)
{
  if (routeId && this->Impl->Routes.insert(routeId).second)
  {
    this->Modified();
  }
}

void vtkMiniBayGTFSReader::RemoveAllRoutes()
{
  if (!this->Impl->Routes.empty())
  {
    this->Impl->Routes.clear();
    this->Modified();
  }
}

void vtkMiniBayGTFSReader::SetRouteNumberOfCars(const char* routeId, int cars)
{
  if (routeId)
  {
    this->Impl->RouteCars[routeId] = std::clamp(cars, 1, 20);
    this->Modified();
  }
}

void vtkMiniBayGTFSReader::RemoveAllRouteNumberOfCars()
{
  this->Impl->RouteCars.clear();
  this->Modified();
}

void vtkMiniBayGTFSReader::GetWarnings(vtkStringArray* warnings) const
{
  warnings->Initialize();
  for (const auto& w : this->Impl->Warnings)
  {
    warnings->InsertNextValue(w);
  }
}

std::string vtkMiniBayGTFSReader::GetServiceStart() const
{
  gtfs::Day a, b;
  this->Impl->Feed.ServiceSpan(a, b);
  return this->Impl->FeedValid ? gtfs::FormatDate(a) : "";
}

std::string vtkMiniBayGTFSReader::GetServiceEnd() const
{
  gtfs::Day a, b;
  this->Impl->Feed.ServiceSpan(a, b);
  return this->Impl->FeedValid ? gtfs::FormatDate(b) : "";
}

std::string vtkMiniBayGTFSReader::GetTimeZone() const
{
  return this->Impl->FeedValid ? this->Impl->Feed.TimeZone() : "";
}

//------------------------------------------------------------------------------
int vtkMiniBayGTFSReader::LoadFeed()
{
  Internals& impl = *this->Impl;
  // The feed, reparsed only when the file name or the file changes.
  std::ostringstream key;
  struct stat st;
  const std::string path = this->FileName ? this->FileName : "";
  key << path;
  if (!path.empty() && stat(path.c_str(), &st) == 0)
  {
    key << " " << st.st_size << " " << st.st_mtime;
  }
  if (impl.FeedValid && impl.FeedKey == key.str())
  {
    return 1;
  }
  impl.FeedValid = impl.DateValid = impl.GeometryValid = false;
  impl.Warnings.clear();
  std::string message;
  ++this->LoadCount;
  if (!gtfs::Load(path, impl.Feed, &impl.Warnings, &message))
  {
    vtkErrorMacro(<< message);
    return 0;
  }
  size_t shown = 0;
  for (const auto& w : impl.Warnings)
  {
    if (++shown <= 10)
    {
      vtkWarningMacro(<< w);
    }
  }
  if (shown > 10)
  {
    vtkWarningMacro(<< path << ": " << shown - 10 << " more warnings (GetWarnings())");
  }
  impl.Schedule.SetFeed(impl.Feed);
  impl.FeedKey = key.str();
  impl.FeedValid = true;
  return 1;
}

//------------------------------------------------------------------------------
int vtkMiniBayGTFSReader::SetUpServiceDate()
{
  Internals& impl = *this->Impl;
  // The runs of the service date, recomputed only when the date or the routes change.
  std::ostringstream dkey;
  const std::string zone = this->ServiceTimeZone ? this->ServiceTimeZone : "";
  dkey << (this->ServiceDate ? this->ServiceDate : "") << "|" << zone << "|";
  for (const auto& r : impl.Routes)
  {
    dkey << r << ",";
  }
  if (impl.DateValid && impl.DateKey == dkey.str())
  {
    return 1;
  }
  impl.DateValid = false;
  const std::string path = this->FileName ? this->FileName : "";
  gtfs::Day day, last;
  impl.Feed.ServiceSpan(day, last);
  if (this->ServiceDate && *this->ServiceDate && !gtfs::ParseDate(this->ServiceDate, day))
  {
    vtkErrorMacro("ServiceDate: '" << this->ServiceDate << "' is not a date (YYYY-MM-DD).");
    return 0;
  }
  std::vector<bool> routes;
  if (!impl.Routes.empty())
  {
    routes.assign(impl.Feed.Routes.size(), false);
    for (const auto& r : impl.Routes)
    {
      const auto it = impl.Feed.RouteIndex.find(r);
      if (it == impl.Feed.RouteIndex.end())
      {
        vtkErrorMacro("Routes: " << path << " has no route_id '" << r << "'.");
        return 0;
      }
      routes[it->second] = true;
    }
  }
  std::string message;
  impl.Schedule.SetTimeZone(zone);
  if (!impl.Schedule.SetServiceDate(day, routes, &message))
  {
    vtkErrorMacro(<< path << ": " << message << ".");
    return 0;
  }
  impl.DateKey = dkey.str();
  impl.DateValid = true;
  return 1;
}

//------------------------------------------------------------------------------
void vtkMiniBayGTFSReader::AdvertiseTime(vtkInformationVector* outputVector)
{
  const gtfs::Schedule& schedule = this->Impl->Schedule;
  const double shift = this->ServiceTimeShift();
  this->TimeRange[0] = schedule.StartTime() - shift;
  this->TimeRange[1] = std::max(schedule.EndTime() - shift, this->TimeRange[0]);
  std::vector<double> steps;
  for (double t = std::floor(this->TimeRange[0] / this->TimeStep) * this->TimeStep;
       t <= this->TimeRange[1]; t += this->TimeStep)
  {
    steps.push_back(std::max(t, this->TimeRange[0]));
  }
  if (steps.empty())
  {
    steps.push_back(this->TimeRange[0]);
  }
  for (int p = 0; p < this->GetNumberOfOutputPorts(); ++p)
  {
    vtkInformation* info = outputVector->GetInformationObject(p);
    info->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), this->TimeRange, 2);
    info->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), steps.data(),
      static_cast<int>(steps.size()));
  }
}

//------------------------------------------------------------------------------
int vtkMiniBayGTFSReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  if (!this->LoadFeed() || !this->SetUpServiceDate())
  {
    return 0;
  }
  this->AdvertiseTime(outputVector);
  return 1;
}

namespace
{
vtkSmartPointer<vtkStringArray> StringArray(const char* name)
{
  auto a = vtkSmartPointer<vtkStringArray>::New();
  a->SetName(name);
  return a;
}

vtkSmartPointer<vtkUnsignedCharArray> ColorArray()
{
  auto a = vtkSmartPointer<vtkUnsignedCharArray>::New();
  a->SetName("RouteColor");
  a->SetNumberOfComponents(3);
  return a;
}

void InsertColor(vtkUnsignedCharArray* a, const std::array<double, 3>& c)
{
  a->InsertNextTuple3(std::lround(c[0] * 255), std::lround(c[1] * 255), std::lround(c[2] * 255));
}

/// H:MM:SS of a time of the service date (finite, within the feed's times).
std::string ClockTime(double t)
{
  const long long v = std::llround(std::clamp(t, -1e7, 1e7));
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%s%02lld:%02lld:%02lld", v < 0 ? "-" : "", std::llabs(v) / 3600,
    (std::llabs(v) / 60) % 60, std::llabs(v) % 60);
  return buf;
}

void Verts(vtkPolyData* pd)
{
  vtkNew<vtkCellArray> verts;
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
  {
    verts->InsertNextCell(1, &i);
  }
  pd->SetVerts(verts);
}

/// The scene point at (lon, lat) on the ground: on the terrain where `probe` covers it, else z = 0.
std::array<double, 3> OnGround(vtkMiniBayFrame* frame, const minibay::TerrainProbe* probe,
  vtkGenericCell* cell, double lon, double lat)
{
  std::array<double, 3> p{ { 0, 0, 0 } };
  const double lla[3] = { lon, lat, 0.0 };
  frame->GeographicToScene(lla, p.data());
  double z;
  if (probe && probe->Height(p[0], p[1], z, cell))
  {
    p[2] = z;
  }
  return p;
}

/// The selected routes running on each track, in the order of their first trips.
std::vector<std::vector<int>> TrackRoutes(
  const gtfs::Feed& feed, const gtfs::Schedule& schedule, const std::vector<bool>& routeOn)
{
  std::vector<std::vector<int>> trackRoutes(schedule.Tracks().size());
  for (size_t ti = 0; ti < feed.Trips.size(); ++ti)
  {
    const int r = feed.Trips[ti].Route;
    auto& on = trackRoutes[schedule.PatternOf(static_cast<int>(ti)).Track];
    if (routeOn[r] && std::find(on.begin(), on.end(), r) == on.end())
    {
      on.push_back(r);
    }
  }
  return trackRoutes;
}

/// Network: one polyline per track and selected route on it (`cells`: each one's track and route).
vtkSmartPointer<vtkPolyData> NetworkOf(const gtfs::Feed& feed, const gtfs::Schedule& schedule,
  const std::vector<bool>& routeOn, vtkMiniBayFrame* frame, std::vector<std::pair<int, int>>& cells)
{
  cells.clear();
  const auto& tracks = schedule.Tracks();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  auto routeId = StringArray("RouteId"), routeName = StringArray("RouteName"),
       shapeId = StringArray("ShapeId");
  auto color = ColorArray();
  vtkNew<vtkIntArray> sortOrder;
  sortOrder->SetName("RouteSortOrder");
  const auto trackRoutes = TrackRoutes(feed, schedule, routeOn);
  for (size_t k = 0; k < tracks.size(); ++k)
  {
    for (const int r : trackRoutes[k])
    {
      const auto& P = tracks[k].Geometry.Points();
      lines->InsertNextCell(static_cast<int>(P.size()));
      for (const auto& p : P)
      {
        lines->InsertCellPoint(pts->InsertNextPoint(p.data()));
      }
      const auto& route = feed.Routes[r];
      cells.emplace_back(static_cast<int>(k), r);
      sortOrder->InsertNextValue(route.SortOrder);
      routeId->InsertNextValue(route.Id);
      routeName->InsertNextValue(route.DisplayName());
      shapeId->InsertNextValue(tracks[k].Shape >= 0 ? feed.Shapes[tracks[k].Shape].Id : "");
      InsertColor(color, route.Color);
    }
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(pts);
  out->SetLines(lines);
  for (vtkAbstractArray* a :
    std::initializer_list<vtkAbstractArray*>{ routeId, routeName, shapeId, color, sortOrder })
  {
    out->GetCellData()->AddArray(a);
  }
  frame->StampFieldData(out);
  return out;
}

/// Stations: the stops served by the selected routes, on the ground.
vtkSmartPointer<vtkPolyData> StationsOf(const gtfs::Feed& feed, const std::vector<bool>& routeOn,
  const gtfs::Schedule::Projection& project, vtkMiniBayFrame* frame)
{
  std::vector<bool> served(feed.Stops.size(), false);
  for (const auto& trip : feed.Trips)
  {
    if (routeOn[trip.Route])
    {
      for (const auto& st : trip.StopTimes)
      {
        served[st.Stop] = true;
      }
    }
  }
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  auto id = StringArray("StopId"), name = StringArray("StopName");
  for (size_t s = 0; s < feed.Stops.size(); ++s)
  {
    if (served[s])
    {
      pts->InsertNextPoint(project(feed.Stops[s].Lon, feed.Stops[s].Lat).data());
      id->InsertNextValue(feed.Stops[s].Id);
      name->InsertNextValue(feed.Stops[s].Name);
    }
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(pts);
  Verts(out);
  out->GetPointData()->AddArray(id);
  out->GetPointData()->AddArray(name);
  frame->StampFieldData(out);
  return out;
}

/// The time the pipeline requests (the first output's UPDATE_TIME_STEP), else `fallback`.
double RequestedTime(vtkInformationVector* outputVector, double fallback)
{
  for (int p = 0; p < outputVector->GetNumberOfInformationObjects(); ++p)
  {
    vtkInformation* info = outputVector->GetInformationObject(p);
    if (info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
    {
      return info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
    }
  }
  return fallback;
}
}

//------------------------------------------------------------------------------
int vtkMiniBayGTFSReader::UpdateTracks(vtkMiniBayFrame* frame, vtkPolyData* terrain)
{
  Internals& impl = *this->Impl;
  // Tracks and stop positions, rebuilt only when the frame or terrain changes.
  std::ostringstream gkey;
  gkey.precision(17);
  gkey << impl.FeedKey << " " << this->Origin[0] << " " << this->Origin[1] << " "
       << this->Origin[2] << " " << terrain << " " << (terrain ? terrain->GetMTime() : 0);
  if (impl.GeometryValid && impl.GeometryKey == gkey.str())
  {
    return 1;
  }
  impl.GeometryValid = false;
  impl.Probe = minibay::TerrainProbe::For(terrain);
  vtkNew<vtkGenericCell> cell;
  const minibay::TerrainProbe* probe = impl.Probe.get();
  auto project = [&](double lon, double lat) { return OnGround(frame, probe, cell, lon, lat); };
  const gtfs::Feed& feed = impl.Feed;
  std::vector<std::string> warnings;
  std::string message;
  if (!impl.Schedule.Build(project, &warnings, &message))
  {
    vtkErrorMacro(<< feed.Source << ": " << message << ".");
    return 0;
  }
  for (const auto& w : warnings)
  {
    vtkWarningMacro(<< feed.Source << ": " << w);
    impl.Warnings.push_back(feed.Source + ": " + w);
  }
  impl.GeometryKey = gkey.str();
  impl.GeometryValid = true;
  return 1;
}

//------------------------------------------------------------------------------
void vtkMiniBayGTFSReader::UpdateNetworkAndStations(vtkMiniBayFrame* frame)
{
  Internals& impl = *this->Impl;
  // They do not change with time: rebuilt only with the geometry or the route choice.
  const std::string staticKey = impl.GeometryKey + "|" + impl.DateKey;
  if (impl.Network && impl.StaticKey == staticKey)
  {
    return;
  }
  const gtfs::Feed& feed = impl.Feed;
  std::vector<bool> routeOn(feed.Routes.size(), impl.Routes.empty());
  for (const auto& r : impl.Routes)
  {
    routeOn[feed.RouteIndex.at(r)] = true;
  }
  vtkNew<vtkGenericCell> cell;
  const minibay::TerrainProbe* probe = impl.Probe.get();
  impl.Network = NetworkOf(feed, impl.Schedule, routeOn, frame, impl.NetworkCells);
  impl.Stations = StationsOf(
    feed, routeOn,
    [&](double lon, double lat) { return OnGround(frame, probe, cell, lon, lat); }, frame);
  impl.StaticKey = staticKey;
}

//------------------------------------------------------------------------------
int vtkMiniBayGTFSReader::UpdateSharedTrack()
{
  Internals& impl = *this->Impl;
  // The Network's lines moved side by side: the same function, on the same polylines, as the ribbons.
  std::ostringstream key;
  key.precision(17);
  key << impl.StaticKey << "|" << this->SharedTrackSpacing << "|" << this->SharedTrackTolerance;
  if (impl.SharedKey == key.str())
  {
    return 1;
  }
  impl.SharedKey.clear();
  impl.TrackLines.clear();
  if (!(this->SharedTrackSpacing == 0))
  {
    try
    {
      auto lines = minibay::transit::OffsetNetwork(
        impl.Network, { this->SharedTrackSpacing, this->SharedTrackTolerance });
      for (size_t c = 0; c < lines.size(); ++c)
      {
        impl.TrackLines[impl.NetworkCells[c]] = std::move(lines[c]);
      }
    }
    catch (const std::exception& e)
    {
      vtkErrorMacro(<< impl.Feed.Source << ": Network " << e.what() << ".");
      return 0;
    }
  }
  impl.SharedKey = key.str();
  return 1;
}

//------------------------------------------------------------------------------
void vtkMiniBayGTFSReader::FillTrainsAndCars(
  vtkMiniBayFrame* frame, vtkPolyData* trainsOut, vtkPolyData* carsOut)
{
  Internals& impl = *this->Impl;
  const gtfs::Feed& feed = impl.Feed;
  const auto& tracks = impl.Schedule.Tracks();
  vtkNew<vtkPoints> tpts, cpts;
  tpts->SetDataTypeToDouble();
  cpts->SetDataTypeToDouble();
  auto tripId = StringArray("TripId"), routeId = StringArray("RouteId"),
       nextStop = StringArray("NextStopId");
  auto tcolor = ColorArray(), ccolor = ColorArray();
  vtkNew<vtkDoubleArray> heading, speed, along, cq, cheading, cpitch, cspeed;
  heading->SetName("Heading");
  speed->SetName("Speed");
  along->SetName("DistanceAlong");
  cq->SetName("Orientation");
  cq->SetNumberOfComponents(4);
  cheading->SetName("Heading");
  cpitch->SetName("Pitch");
  cspeed->SetName("Speed");
  vtkNew<vtkIntArray> runIndex, trainId, carIndex;
  runIndex->SetName("RunIndex");
  trainId->SetName("TrainId");
  carIndex->SetName("CarIndex");
  const minibay::train::CarGeometry geometry{ this->CarLength, this->CarGap, this->BogieSpacing };
  std::vector<minibay::train::CarPose> poses;
  for (const auto& train : impl.Running)
  {
    const gtfs::Trip& trip = feed.Trips[train.Trip];
    const gtfs::Route& route = feed.Routes[trip.Route];
    const int ti = impl.Schedule.PatternOf(train.Trip).Track;
    const auto& track = tracks[ti].Geometry;
    const auto found = impl.TrackLines.find({ ti, trip.Route });
    const minibay::transit::OffsetLine* line =
      found == impl.TrackLines.end() ? nullptr : &found->second;
    auto at = [&track, line](double s, double q[3]) { line ? line->At(s, q) : track.At(s, q); };
    double p[3], a[3], b[3], f[3], h, pi;
    at(train.Distance, p);
    at(train.Distance + this->BogieSpacing / 2, a);
    at(train.Distance - this->BogieSpacing / 2, b);
    for (int k = 0; k < 3; ++k)
    {
      f[k] = a[k] - b[k];
    }
    minibay::train::HeadingPitch(f, h, pi);
    const vtkIdType row = tpts->InsertNextPoint(p);
    tripId->InsertNextValue(trip.Id);
    routeId->InsertNextValue(route.Id);
    nextStop->InsertNextValue(feed.Stops[trip.StopTimes[train.NextStop].Stop].Id);
    heading->InsertNextValue(h);
    speed->InsertNextValue(train.Speed);
    along->InsertNextValue(train.Distance);
    InsertColor(tcolor, route.Color);
    runIndex->InsertNextValue(train.Run);

    const auto cars = impl.RouteCars.find(route.Id);
    const int n = cars != impl.RouteCars.end() ? cars->second : this->NumberOfCars;
    minibay::train::PlaceCars(at, train.Distance, n, geometry, poses);
    for (int c = 0; c < n; ++c)
    {
      minibay::train::CarPose& pose = poses[c];
      minibay::train::OffsetSideways(this->TrackOffset, pose);
      cpts->InsertNextPoint(pose.Center.data());
      cq->InsertNextTuple(pose.Orientation.data());
      cheading->InsertNextValue(pose.Heading);
      cpitch->InsertNextValue(pose.Pitch);
      cspeed->InsertNextValue(train.Speed);
      trainId->InsertNextValue(static_cast<int>(row));
      carIndex->InsertNextValue(c);
      InsertColor(ccolor, route.Color);
    }
  }
  trainsOut->SetPoints(tpts);
  Verts(trainsOut);
  for (vtkAbstractArray* arr : std::initializer_list<vtkAbstractArray*>{ tripId, routeId, nextStop,
         heading, speed, along, tcolor, runIndex })
  {
    trainsOut->GetPointData()->AddArray(arr);
  }
  frame->StampFieldData(trainsOut);
  carsOut->SetPoints(cpts);
  Verts(carsOut);
  for (vtkAbstractArray* arr : std::initializer_list<vtkAbstractArray*>{ cq, cheading, cpitch,
         cspeed, trainId, carIndex, ccolor })
  {
    carsOut->GetPointData()->AddArray(arr);
  }
  frame->StampFieldData(carsOut);
}

//------------------------------------------------------------------------------
int vtkMiniBayGTFSReader::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  Internals& impl = *this->Impl;
  if (!impl.FeedValid || !impl.DateValid)
  {
    vtkErrorMacro("No feed loaded" << (this->FileName ? std::string(" from ") + this->FileName : "")
                                   << ".");
    return 0;
  }
  vtkPolyData* terrain = vtkPolyData::GetData(inputVector[0]);
  std::string originError;
  vtkNew<vtkMiniBayFrame> frame;
  if (!frame->SetCheckedOrigin(this->Origin, terrain, &originError))
  {
    vtkErrorMacro(<< originError);
    return 0;
  }
  if (terrain)
  {
    if (terrain->GetNumberOfCells() == 0)
    {
      terrain = nullptr;
    }
    else if (terrain->GetNumberOfPolys() + terrain->GetNumberOfStrips() == 0)
    {
      vtkErrorMacro("terrain: the input has no polygons (" << terrain->GetNumberOfCells()
                                                        << " other cells); connect a terrain "
                                                           "surface (vtkMiniBayTerrainSource).");
      return 0;
    }
  }
  if (!this->UpdateTracks(frame, terrain))
  {
    return 0;
  }
  this->UpdateNetworkAndStations(frame);
  if (!this->UpdateSharedTrack())
  {
    return 0;
  }
  vtkPolyData::GetData(outputVector, NETWORK)->ShallowCopy(impl.Network);
  vtkPolyData::GetData(outputVector, STATIONS)->ShallowCopy(impl.Stations);

  // The trains running at the time.
  const double t = RequestedTime(outputVector, this->Time);
  if (!std::isfinite(t))
  {
    vtkErrorMacro("Time: " << t
                           << " is not a time (seconds since the start of the service date; must be "
                              "finite).");
    return 0;
  }
  impl.Schedule.SetProfile({ this->MaxSpeed, this->Acceleration });
  impl.Schedule.Running(t + this->ServiceTimeShift(), impl.Running);
  this->LastExamined = static_cast<vtkIdType>(impl.Schedule.LastExamined());
  if (impl.Running.size() > MaxRunningTrains)
  {
    vtkErrorMacro(<< impl.Feed.Source << ": " << impl.Running.size() << " trains running at "
                  << ClockTime(t) << ", more than the " << MaxRunningTrains
                  << " this reader draws at once.");
    impl.Running.clear();
    return 0;
  }
  this->FillTrainsAndCars(
    frame, vtkPolyData::GetData(outputVector, TRAINS), vtkPolyData::GetData(outputVector, CARS));
  for (int p = 0; p < this->GetNumberOfOutputPorts(); ++p)
  {
    vtkDataObject* out = vtkDataObject::GetData(outputVector, p);
    out->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), t);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkMiniBayGTFSReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "ServiceDate: " << (this->ServiceDate ? this->ServiceDate : "(first)") << "\n";
  os << indent << "ServiceTimeZone: "
     << (this->ServiceTimeZone && *this->ServiceTimeZone ? this->ServiceTimeZone : "(agency's)")
     << ", TimeReference: " << (this->TimeReference == SERVICE_DAY ? "SERVICE_DAY" : "LOCAL_MIDNIGHT")
     << "\n";
  os << indent << "Origin: (" << this->Origin[0] << ", " << this->Origin[1] << ", "
     << this->Origin[2] << ")\n";
  os << indent << "Routes: " << this->Impl->Routes.size() << " selected (0: all)\n";
  os << indent << "NumberOfCars: " << this->NumberOfCars << ", CarLength: " << this->CarLength
     << " m, CarGap: " << this->CarGap << " m, BogieSpacing: " << this->BogieSpacing << " m\n";
  os << indent << "Acceleration: " << this->Acceleration << " m/s^2, MaxSpeed: " << this->MaxSpeed
     << " m/s, TrackOffset: " << this->TrackOffset << " m\n";
  os << indent << "SharedTrackSpacing: " << this->SharedTrackSpacing
     << " m, SharedTrackTolerance: " << this->SharedTrackTolerance << " m\n";
  os << indent << "Time: " << this->Time << " s, TimeStep: " << this->TimeStep << " s\n";
}
