// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMiniBayTrainSource.h"

#include "MiniBayCarPlacement.h"
#include "MiniBayTerrainProbe.h"
#include "MiniBayTrainMotion.h"
#include "vtkMiniBayFrame.h"
#include "vtkMiniBayModelPlacement.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkGenericCell.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMiniBayTrainSource);

struct vtkMiniBayTrainSource::Internals
{
  struct RoutePoint
  {
    double Lon, Lat, Alt;
  };
  struct Station
  {
    std::string Name;
    double Lon, Lat;
  };
  struct Train
  {
    double Departure;
    int Direction;
    std::vector<minibay::train::Stop> Stops; // explicit, travel order
    std::vector<minibay::train::Stop> Used;  // last execution's
  };
  std::vector<RoutePoint> Route;
  std::vector<Station> Stations;
  std::vector<Train> Trains;

  // The track, rebuilt only when what it depends on changes (not the time).
  minibay::train::Track Track;
  std::vector<double> StationS;
  bool TrackValid = false;
  std::string TrackKey;
  std::shared_ptr<const minibay::TerrainProbe> Probe; // the ground, MiniBayTerrainProbe
  vtkDataObject* ProbeData = nullptr;
  vtkMTimeType ProbeTime = 0;
};

//------------------------------------------------------------------------------
vtkMiniBayTrainSource::vtkMiniBayTrainSource()
  : Impl(new Internals)
{
  vtkMiniBayFrame::GetDefaultOrigin(this->Origin);
  this->SetNumberOfInputPorts(1);
}

//------------------------------------------------------------------------------
vtkMiniBayTrainSource::~vtkMiniBayTrainSource() = default;

//------------------------------------------------------------------------------
int vtkMiniBayTrainSource::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMiniBayTrainSource::AddRoutePoint(double lon, double lat, double alt)
{
  this->Impl->Route.push_back({ lon, lat, alt });
  this->Impl->TrackValid = false;
  this->Modified();
}

void vtkMiniBayTrainSource::RemoveAllRoutePoints()
{
  this->Impl->Route.clear();
  this->Impl->TrackValid = false;
  this->Modified();
}

int vtkMiniBayTrainSource::GetNumberOfRoutePoints() const
{
  return static_cast<int>(this->Impl->Route.size());
}

void vtkMiniBayTrainSource::AddStation(const char* name, double lon, double lat)
{
  this->Impl->Stations.push_back({ name ? name : "", lon, lat });
  this->Impl->TrackValid = false;
  this->Modified();
}

void vtkMiniBayTrainSource::RemoveAllStations()
{
  this->Impl->Stations.clear();
  this->Impl->TrackValid = false;
  this->Modified();
}

int vtkMiniBayTrainSource::GetNumberOfStations() const
{
  return static_cast<int>(this->Impl->Stations.size());
}

int vtkMiniBayTrainSource::AddTrain(double departure, int direction)
{
  this->Impl->Trains.push_back({ departure, direction >= 0 ? 1 : -1, {}, {} });
  this->Modified();
  return static_cast<int>(this->Impl->Trains.size()) - 1;
}

void vtkMiniBayTrainSource::AddTrainStop(int train, double arrive, double depart)
{
  if (train < 0 || train >= static_cast<int>(this->Impl->Trains.size()))
  {
    vtkErrorMacro("AddTrainStop: no train " << train);
    return;
  }
  this->Impl->Trains[train].Stops.push_back({ arrive, depart });
  this->Modified();
}

void vtkMiniBayTrainSource::RemoveAllTrains()
{
  this->Impl->Trains.clear();
  this->Modified();
}

int vtkMiniBayTrainSource::GetNumberOfTrains() const
{
  return static_cast<int>(this->Impl->Trains.size());
}

double vtkMiniBayTrainSource::GetRouteLength() const
{
  return this->Impl->TrackValid ? this->Impl->Track.Length() : 0.0;
}

double vtkMiniBayTrainSource::GetStationArcLength(int station) const
{
  if (!this->Impl->TrackValid || station < 0 ||
    station >= static_cast<int>(this->Impl->StationS.size()))
  {
    return -1.0;
  }
  return this->Impl->StationS[station];
}

bool vtkMiniBayTrainSource::GetStopTimes(int train, int stop, double& arrive, double& depart) const
{
  if (train < 0 || train >= static_cast<int>(this->Impl->Trains.size()))
  {
    return false;
  }
  const auto& used = this->Impl->Trains[train].Used;
  if (stop < 0 || stop >= static_cast<int>(used.size()))
  {
    return false;
  }
  arrive = used[stop].Arrive;
  depart = used[stop].Depart;
  return true;
}

//------------------------------------------------------------------------------
int vtkMiniBayTrainSource::RouteInScene(
  vtkMiniBayFrame* frame, std::vector<std::array<double, 3>>& xyz)
{
  Internals& impl = *this->Impl;
  if (impl.Route.size() < 2)
  {
    vtkErrorMacro("route: needs at least 2 points, got " << impl.Route.size() << ".");
    return 0;
  }
  for (size_t i = 0; i < impl.Route.size(); ++i)
  {
    const auto& r = impl.Route[i];
    std::string message;
    if (!vtkMiniBayModelPlacement::CheckPlacement(r.Lon, r.Lat, r.Alt, 0, 0, 0, 1, &message))
    {
      vtkErrorMacro("route point " << i << ": " << message);
      return 0;
    }
    const double lla[3] = { r.Lon, r.Lat, this->AltitudeMode == ABSOLUTE ? r.Alt : 0.0 };
    std::array<double, 3> p;
    frame->GeographicToScene(lla, p.data());
    if (this->AltitudeMode == RELATIVE_TO_TERRAIN && !xyz.empty())
    {
      // Resample so the clamped track follows the ground between points.
      const auto q = xyz.back();
      const double alt0 = impl.Route[i - 1].Alt, alt1 = r.Alt;
      const double d = std::hypot(p[0] - q[0], p[1] - q[1]);
      const int n = std::max(1, static_cast<int>(std::ceil(d / this->ClampSpacing)));
      xyz.back()[2] = alt0; // altitude above ground, resolved below
      for (int k = 1; k <= n; ++k)
      {
        const double f = static_cast<double>(k) / n;
        xyz.push_back({ q[0] + f * (p[0] - q[0]), q[1] + f * (p[1] - q[1]),
          alt0 + f * (alt1 - alt0) });
      }
    }
    else
    {
      if (this->AltitudeMode == RELATIVE_TO_TERRAIN)
      {
        p[2] = r.Alt;
      }
      xyz.push_back(p);
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkMiniBayTrainSource::ClampToGround(
  vtkMiniBayFrame* frame, vtkPolyData* terrain, std::vector<std::array<double, 3>>& xyz)
{
  Internals& impl = *this->Impl;
  if (!terrain || terrain->GetNumberOfCells() == 0)
  {
    vtkErrorMacro("AltitudeMode: a ground-clamped route needs a terrain on input port 0.");
    return 0;
  }
  if (!impl.Probe || impl.ProbeData != terrain || impl.ProbeTime != terrain->GetMTime())
  {
    impl.Probe = minibay::TerrainProbe::For(terrain);
    impl.ProbeData = terrain;
    impl.ProbeTime = terrain->GetMTime();
  }
  if (!impl.Probe)
  {
    vtkErrorMacro("AltitudeMode: a ground-clamped route needs a terrain surface (polygons) "
                  "on input port 0.");
    return 0;
  }
  const double k = frame->AltitudeScale(this->Origin[1]);
  vtkNew<vtkGenericCell> cell;
  for (auto& p : xyz)
  {
    double ground;
    if (!impl.Probe->Height(p[0], p[1], ground, cell))
    {
      double s[3] = { p[0], p[1], 0 }, lla[3];
      frame->SceneToGeographic(s, lla);
      vtkErrorMacro("route: (" << lla[0] << ", " << lla[1]
                               << ") is outside the terrain, cannot ground clamp.");
      return 0;
    }
    p[2] = ground + p[2] * k;
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkMiniBayTrainSource::SnapStations(vtkMiniBayFrame* frame)
{
  Internals& impl = *this->Impl;
  impl.StationS.clear();
  for (size_t i = 0; i < impl.Stations.size(); ++i)
  {
    const auto& st = impl.Stations[i];
    std::string m;
    if (!vtkMiniBayModelPlacement::CheckPlacement(st.Lon, st.Lat, 0, 0, 0, 0, 1, &m))
    {
      vtkErrorMacro("station " << i << " '" << st.Name << "': " << m);
      return 0;
    }
    const double lla[3] = { st.Lon, st.Lat, 0.0 };
    double p[3], dist;
    frame->GeographicToScene(lla, p);
    const double s = impl.Track.Project(p[0], p[1], &dist);
    if (dist > this->StationTolerance)
    {
      vtkErrorMacro("station " << i << " '" << st.Name << "': " << dist
                               << " m from the route (StationTolerance " << this->StationTolerance
                               << " m).");
      return 0;
    }
    if (!impl.StationS.empty() && s <= impl.StationS.back())
    {
      vtkErrorMacro("station " << i << " '" << st.Name
                               << "': not after the previous station along the route; list "
                                  "stations in route order.");
      return 0;
    }
    impl.StationS.push_back(s);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkMiniBayTrainSource::UpdateTrack(vtkMiniBayFrame* frame, vtkPolyData* terrain)
{
  Internals& impl = *this->Impl;
  // The track (route in scene coordinates), cached across time steps.
  std::ostringstream key;
  key.precision(17);
  key << this->AltitudeMode << " " << this->ClampSpacing << " " << this->StationTolerance << " "
      << this->Origin[0] << " " << this->Origin[1] << " " << this->Origin[2] << " " << terrain
      << " " << (terrain ? terrain->GetMTime() : 0);
  if (impl.TrackValid && impl.TrackKey == key.str())
  {
    return 1;
  }
  impl.TrackValid = false;
  std::vector<std::array<double, 3>> xyz;
  if (!this->RouteInScene(frame, xyz) ||
    (this->AltitudeMode == RELATIVE_TO_TERRAIN && !this->ClampToGround(frame, terrain, xyz)))
  {
    return 0;
  }
  std::string message;
  if (!impl.Track.Build(xyz, &message))
  {
    vtkErrorMacro(<< message << ".");
    return 0;
  }
  if (!this->SnapStations(frame))
  {
    return 0;
  }
  impl.TrackKey = key.str();
  impl.TrackValid = true;
  return 1;
}

//------------------------------------------------------------------------------
int vtkMiniBayTrainSource::UpdateTimetable(
  int ti, const std::vector<double>& u, const minibay::train::Profile& profile)
{
  auto& train = this->Impl->Trains[ti];
  if (train.Stops.empty())
  {
    train.Used = minibay::train::MakeTimetable(u, train.Departure, this->DwellTime, profile);
    return 1;
  }
  if (train.Stops.size() != u.size())
  {
    vtkErrorMacro("train " << ti << ": timetable has " << train.Stops.size()
                           << " stops, the route has " << u.size() << " stations.");
    return 0;
  }
  std::string message;
  if (!minibay::train::CheckTimetable(train.Stops, &message))
  {
    vtkErrorMacro("train " << ti << ": timetable " << message << ".");
    return 0;
  }
  train.Used = train.Stops;
  return 1;
}

//------------------------------------------------------------------------------
int vtkMiniBayTrainSource::PlaceTrains(double t, vtkMiniBayFrame* frame, vtkPolyData* output)
{
  Internals& impl = *this->Impl;
  const double L = impl.Track.Length();
  const minibay::train::CarGeometry geometry{ this->CarLength, this->CarGap, this->BogieSpacing };
  std::vector<minibay::train::CarPose> poses;
  minibay::train::Profile profile;
  profile.MaxSpeed = this->MaxSpeed;
  profile.Acceleration = this->Acceleration;

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> orientation, heading, pitch, speed;
  orientation->SetName("Orientation");
  orientation->SetNumberOfComponents(4);
  heading->SetName("Heading");
  pitch->SetName("Pitch");
  speed->SetName("Speed");
  vtkNew<vtkIntArray> trainId, carIndex;
  trainId->SetName("TrainId");
  carIndex->SetName("CarIndex");

  for (size_t ti = 0; ti < impl.Trains.size(); ++ti)
  {
    auto& train = impl.Trains[ti];
    if (!std::isfinite(train.Departure))
    {
      vtkErrorMacro("train " << ti << ": departure time must be finite.");
      return 0;
    }
    // Stations in travel coordinates.
    std::vector<double> u(impl.StationS);
    if (train.Direction < 0)
    {
      for (double& s : u)
      {
        s = L - s;
      }
      std::reverse(u.begin(), u.end());
    }
    if (!this->UpdateTimetable(static_cast<int>(ti), u, profile))
    {
      return 0;
    }
    if (t < train.Used.front().Depart - this->DwellTime ||
      t > train.Used.back().Arrive + this->DwellTime)
    {
      continue;
    }
    double v = 0.0;
    const double mid = minibay::train::PositionAt(u, train.Used, profile, t, &v);
    auto at = [&](double uu, double p[3]) { impl.Track.At(train.Direction > 0 ? uu : L - uu, p); };
    minibay::train::PlaceCars(at, mid, this->NumberOfCars, geometry, poses);
    for (int c = 0; c < this->NumberOfCars; ++c)
    {
      const minibay::train::CarPose& pose = poses[c];
      points->InsertNextPoint(pose.Center.data());
      orientation->InsertNextTuple(pose.Orientation.data());
      heading->InsertNextValue(pose.Heading);
      pitch->InsertNextValue(pose.Pitch);
      speed->InsertNextValue(v);
      trainId->InsertNextValue(static_cast<int>(ti));
      carIndex->InsertNextValue(c);
    }
  }

  vtkNew<vtkCellArray> verts;
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    verts->InsertNextCell(1, &i);
  }
  output->SetPoints(points);
  output->SetVerts(verts);
  output->GetPointData()->AddArray(orientation);
  output->GetPointData()->AddArray(heading);
  output->GetPointData()->AddArray(pitch);
  output->GetPointData()->AddArray(speed);
  output->GetPointData()->AddArray(trainId);
  output->GetPointData()->AddArray(carIndex);
  frame->StampFieldData(output);
  return 1;
}

//------------------------------------------------------------------------------
int vtkMiniBayTrainSource::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  ++this->ExecutionCount;
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  vtkPolyData* terrain = vtkPolyData::GetData(inputVector[0]);

  double t = this->Time;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    t = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  }
  if (!std::isfinite(t))
  {
    vtkErrorMacro("Time: scene time must be finite.");
    return 0;
  }
  std::string originError;
  vtkNew<vtkMiniBayFrame> frame;
  if (!frame->SetCheckedOrigin(this->Origin, terrain, &originError))
  {
    vtkErrorMacro(<< originError);
    return 0;
  }
  if (!this->UpdateTrack(frame, terrain))
  {
    return 0;
  }
  if (!this->Impl->Trains.empty() && this->Impl->StationS.size() < 2)
  {
    vtkErrorMacro(
      "stations: trains need at least 2 stations, got " << this->Impl->StationS.size() << ".");
    return 0;
  }
  return this->PlaceTrains(t, frame, output);
}

//------------------------------------------------------------------------------
void vtkMiniBayTrainSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Origin: (" << this->Origin[0] << ", " << this->Origin[1] << ", "
     << this->Origin[2] << ")\n";
  os << indent << "RoutePoints: " << this->Impl->Route.size() << "\n";
  os << indent << "Stations: " << this->Impl->Stations.size() << "\n";
  os << indent << "Trains: " << this->Impl->Trains.size() << "\n";
  os << indent << "AltitudeMode: " << this->AltitudeMode << "\n";
  os << indent << "NumberOfCars: " << this->NumberOfCars << ", CarLength: " << this->CarLength
     << " m, CarGap: " << this->CarGap << " m, BogieSpacing: " << this->BogieSpacing << " m\n";
  os << indent << "MaxSpeed: " << this->MaxSpeed << " m/s, Acceleration: " << this->Acceleration
     << " m/s^2, DwellTime: " << this->DwellTime << " s\n";
  os << indent << "Time: " << this->Time << " s\n";
}
