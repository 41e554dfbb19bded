// SPDX-License-Identifier: BSD-3-Clause
// vtkMiniBayGTFSReader on BART's real feed (skipped when absent): trains
// running at several times of a weekday, a Saturday and a holiday compared
// with a count made here from the feed's files; a trip's position at its
// stops, between them and over its whole run; route colors, station names
// and the network's length against the shapes' own.
#include "MiniBayGTFSTestFeed.h"
#include "vtkMiniBayGTFSReader.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <ctime>
#include <set>

namespace
{
using minibay_test::SimpleTable;

double Seconds(const std::string& hms)
{
  int h, m, s;
  std::sscanf(hms.c_str(), "%d:%d:%d", &h, &m, &s);
  return h * 3600.0 + m * 60.0 + s;
}

/// YYYYMMDD of a date plus `delta` days, and its weekday (0 = Monday).
std::string Shift(const std::string& ymd, int delta, int* weekday = nullptr)
{
  std::tm tm{};
  tm.tm_year = std::stoi(ymd.substr(0, 4)) - 1900;
  tm.tm_mon = std::stoi(ymd.substr(4, 2)) - 1;
  tm.tm_mday = std::stoi(ymd.substr(6, 2)) + delta;
  tm.tm_hour = 12;
  const std::time_t t = timegm(&tm);
  std::tm out{};
  gmtime_r(&t, &out);
  char buf[16];
  std::strftime(buf, sizeof(buf), "%Y%m%d", &out);
  if (weekday)
  {
    *weekday = (out.tm_wday + 6) % 7;
  }
  return buf;
}

/// The feed as this test reads it: plain tables, nothing of the reader's.
struct Independent
{
  SimpleTable Calendar, Dates, Trips, StopTimes, Routes, Stops, Shapes;
  std::map<std::string, std::pair<double, double>> Span; // trip -> first departure, last arrival

  bool Runs(const std::string& service, const std::string& ymd) const
  {
    for (size_t r = 0; r < this->Dates.Rows.size(); ++r)
    {
      if (this->Dates(r, "service_id") == service && this->Dates(r, "date") == ymd)
      {
        return this->Dates(r, "exception_type") == "1";
      }
    }
    static const char* days[7] = { "monday", "tuesday", "wednesday", "thursday", "friday",
      "saturday", "sunday" };
    int wd;
    Shift(ymd, 0, &wd);
    for (size_t r = 0; r < this->Calendar.Rows.size(); ++r)
    {
      if (this->Calendar(r, "service_id") == service && this->Calendar(r, "start_date") <= ymd &&
        ymd <= this->Calendar(r, "end_date") && this->Calendar(r, days[wd]) == "1")
      {
        return true;
      }
    }
    return false;
  }

  int Count(const std::string& ymd, double t) const
  {
    int n = 0;
    for (int shift = -1; shift <= 0; ++shift)
    {
      const std::string day = Shift(ymd, shift);
      std::map<std::string, bool> runs;
      for (size_t r = 0; r < this->Trips.Rows.size(); ++r)
      {
        const std::string& s = this->Trips(r, "service_id");
        if (!runs.count(s))
        {
          runs[s] = this->Runs(s, day);
        }
        const auto& span = this->Span.at(this->Trips(r, "trip_id"));
        const double tt = t - shift * 86400.0;
        n += runs[s] && span.first <= tt && tt <= span.second ? 1 : 0;
      }
    }
    return n;
  }
};

double Haversine(double lat0, double lon0, double lat1, double lon1)
{
  const double k = M_PI / 180.0, R = 6371008.8;
  const double a = std::pow(std::sin((lat1 - lat0) * k / 2), 2) +
    std::cos(lat0 * k) * std::cos(lat1 * k) * std::pow(std::sin((lon1 - lon0) * k / 2), 2);
  return 2 * R * std::asin(std::sqrt(a));
}

/// Heading (degrees clockwise from north) of a polyline at arc length s.
double HeadingAt(const std::vector<std::array<double, 3>>& P, double s)
{
  double at = 0;
  for (size_t i = 0; i + 1 < P.size(); ++i)
  {
    const double dx = P[i + 1][0] - P[i][0], dy = P[i + 1][1] - P[i][1], dz = P[i + 1][2] - P[i][2];
    const double len = std::sqrt(dx * dx + dy * dy + dz * dz);
    if (len > 0 && (at + len >= s || i + 2 == P.size()))
    {
      const double h = std::atan2(dx, dy) * 180 / M_PI;
      return h < 0 ? h + 360 : h;
    }
    at += len;
  }
  return 0;
}

/// Points of the network polyline of a shape.
std::vector<std::array<double, 3>> Polyline(vtkPolyData* network, const std::string& shape)
{
  auto* ids = vtkStringArray::SafeDownCast(network->GetCellData()->GetAbstractArray("ShapeId"));
  vtkNew<vtkIdList> pts;
  std::vector<std::array<double, 3>> out;
  for (vtkIdType c = 0; c < network->GetNumberOfCells(); ++c)
  {
    if (ids->GetValue(c) == shape)
    {
      network->GetCellPoints(c, pts);
      for (vtkIdType i = 0; i < pts->GetNumberOfIds(); ++i)
      {
        std::array<double, 3> p;
        network->GetPoint(pts->GetId(i), p.data());
        out.push_back(p);
      }
    }
  }
  return out;
}

/// Arc length of the point of a polyline nearest (x, y), and the heading of that segment.
double Nearest(const std::vector<std::array<double, 3>>& P, double x, double y, double* heading,
  double* distance)
{
  double best = 1e300, bestS = 0, s = 0;
  for (size_t i = 0; i + 1 < P.size(); ++i)
  {
    const double dx = P[i + 1][0] - P[i][0], dy = P[i + 1][1] - P[i][1], dz = P[i + 1][2] - P[i][2];
    const double len = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double l2 = dx * dx + dy * dy;
    double f = l2 > 0 ? ((x - P[i][0]) * dx + (y - P[i][1]) * dy) / l2 : 0;
    f = std::max(0.0, std::min(1.0, f));
    const double d = std::hypot(P[i][0] + f * dx - x, P[i][1] + f * dy - y);
    if (d < best && len > 0)
    {
      best = d;
      bestS = s + f * len;
      *heading = std::atan2(dx, dy) * 180 / M_PI;
    }
    s += len;
  }
  *distance = best;
  return bestS;
}

int FindTrain(vtkPolyData* trains, const std::string& trip)
{
  auto* ids = vtkStringArray::SafeDownCast(trains->GetPointData()->GetAbstractArray("TripId"));
  for (vtkIdType i = 0; ids && i < ids->GetNumberOfValues(); ++i)
  {
    if (ids->GetValue(i) == trip)
    {
      return static_cast<int>(i);
    }
  }
  return -1;
}
}

int TestMiniBayGTFSReaderBART(int, char*[])
{
  using namespace minibay_test;
  const std::string path = BartFeed();
  if (path.empty())
  {
    return Skip;
  }
  Files files;
  MINIBAY_CHECK(ReadZip(path, files));
  Independent feed;
  feed.Calendar = Split(files["calendar.txt"]);
  feed.Dates = Split(files["calendar_dates.txt"]);
  feed.Trips = Split(files["trips.txt"]);
  feed.StopTimes = Split(files["stop_times.txt"]);
  feed.Routes = Split(files["routes.txt"]);
  feed.Stops = Split(files["stops.txt"]);
  feed.Shapes = Split(files["shapes.txt"]);
  for (const char* f : { "trips.txt", "stop_times.txt", "routes.txt", "stops.txt" })
  {
    MINIBAY_CHECK(files[f].find('"') == std::string::npos); // plain splitting is enough
  }
  MINIBAY_CHECK(Split(files["frequencies.txt"]).Rows.empty());
  for (size_t r = 0; r < feed.StopTimes.Rows.size(); ++r)
  {
    const std::string& trip = feed.StopTimes(r, "trip_id");
    const double a = Seconds(feed.StopTimes(r, "arrival_time")),
                 d = Seconds(feed.StopTimes(r, "departure_time"));
    auto it = feed.Span.find(trip);
    if (it == feed.Span.end())
    {
      feed.Span[trip] = { d, a };
    }
    else
    {
      it->second.first = std::min(it->second.first, d);
      it->second.second = std::max(it->second.second, a);
    }
  }

  vtkNew<vtkMiniBayGTFSReader> reader;
  reader->SetFileName(path.c_str());

  // Trains running: a weekday, a Saturday, a holiday (Thanksgiving runs Sunday service).
  struct When
  {
    const char* Date;
    double T;
  };
  const When whens[] = { { "20181121", 8 * 3600.0 }, { "20181121", 12.5 * 3600 },
    { "20181121", 17.5 * 3600 }, { "20181121", 0.5 * 3600 }, { "20181121", 23.5 * 3600 },
    { "20181124", 10 * 3600.0 }, { "20181124", 20 * 3600.0 }, { "20181122", 10 * 3600.0 },
    { "20181122", 0.25 * 3600 }, { "20181225", 15 * 3600.0 } };
  for (const auto& w : whens)
  {
    reader->SetServiceDate(w.Date);
    reader->SetTime(w.T);
    reader->Update(vtkMiniBayGTFSReader::TRAINS);
    const int got = static_cast<int>(reader->GetOutput(vtkMiniBayGTFSReader::TRAINS)->GetNumberOfPoints());
    const int expect = feed.Count(w.Date, w.T);
    std::cout << w.Date << " " << w.T / 3600 << " h: " << got << " trains (independent count "
              << expect << "), " << reader->GetLastExamined() << " runs examined\n";
    MINIBAY_CHECK(got == expect);
    MINIBAY_CHECK(reader->GetLastExamined() <= 4 * std::max(expect, 10));
  }
  MINIBAY_CHECK(feed.Count("20181121", 8 * 3600) > 40);
  MINIBAY_CHECK(reader->GetLoadCount() == 1);
  MINIBAY_CHECK(reader->GetTimeZone() == "America/Los_Angeles");
  MINIBAY_CHECK(reader->GetServiceStart() == "2018-09-10" && reader->GetServiceEnd() == "2019-09-10");

  // Network: one polyline per shape, route colors, length against the shapes'.
  reader->SetServiceDate("2018-11-21");
  reader->SetTime(8 * 3600);
  reader->Update(vtkMiniBayGTFSReader::NETWORK);
  vtkPolyData* network = reader->GetOutput(vtkMiniBayGTFSReader::NETWORK);
  std::map<std::string, std::string> color;
  for (size_t r = 0; r < feed.Routes.Rows.size(); ++r)
  {
    color[feed.Routes(r, "route_id")] = feed.Routes(r, "route_color");
  }
  std::map<std::string, std::string> tripShape, shapeRoute;
  for (size_t r = 0; r < feed.Trips.Rows.size(); ++r)
  {
    tripShape[feed.Trips(r, "trip_id")] = feed.Trips(r, "shape_id");
    shapeRoute.emplace(feed.Trips(r, "shape_id"), feed.Trips(r, "route_id"));
  }
  MINIBAY_CHECK(network->GetNumberOfLines() == static_cast<vtkIdType>(shapeRoute.size()));
  auto* routeIds = vtkStringArray::SafeDownCast(network->GetCellData()->GetAbstractArray("RouteId"));
  auto* shapeIds = vtkStringArray::SafeDownCast(network->GetCellData()->GetAbstractArray("ShapeId"));
  auto* routeNames = vtkStringArray::SafeDownCast(network->GetCellData()->GetAbstractArray("RouteName"));
  auto* colors = vtkUnsignedCharArray::SafeDownCast(network->GetCellData()->GetArray("RouteColor"));
  MINIBAY_CHECK(routeIds && shapeIds && routeNames && colors);
  std::map<std::string, double> shapeLength; // from shapes.txt, haversine
  {
    std::map<std::string, std::vector<std::pair<int, std::pair<double, double>>>> pts;
    for (size_t r = 0; r < feed.Shapes.Rows.size(); ++r)
    {
      pts[feed.Shapes(r, "shape_id")].push_back({ std::stoi(feed.Shapes(r, "shape_pt_sequence")),
        { std::stod(feed.Shapes(r, "shape_pt_lat")), std::stod(feed.Shapes(r, "shape_pt_lon")) } });
    }
    for (auto& s : pts)
    {
      std::sort(s.second.begin(), s.second.end());
      double L = 0;
      for (size_t i = 1; i < s.second.size(); ++i)
      {
        L += Haversine(s.second[i - 1].second.first, s.second[i - 1].second.second,
          s.second[i].second.first, s.second[i].second.second);
      }
      shapeLength[s.first] = L;
    }
  }
  double total = 0, totalShapes = 0;
  for (vtkIdType c = 0; c < network->GetNumberOfCells(); ++c)
  {
    const std::string route = routeIds->GetValue(c), shape = shapeIds->GetValue(c);
    MINIBAY_CHECK(shapeRoute.at(shape) == route);
    unsigned char rgb[3];
    colors->GetTypedTuple(c, rgb);
    char hex[8];
    std::snprintf(hex, sizeof(hex), "%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
    MINIBAY_CHECK(color.at(route) == hex);
    MINIBAY_CHECK(!routeNames->GetValue(c).empty());
    const auto P = Polyline(network, shape);
    double L = 0;
    for (size_t i = 1; i < P.size(); ++i)
    {
      L += std::hypot(P[i][0] - P[i - 1][0], P[i][1] - P[i - 1][1], P[i][2] - P[i - 1][2]);
    }
    // The scene frame is Web Mercator scaled at the origin's latitude: within
    // 0.5% of true length over BART's latitudes (37.5 to 38.05).
    std::cout << "shape " << shape << " (route " << route << ", " << hex << "): " << L
              << " m in the scene, " << shapeLength.at(shape) << " m on the ellipsoid\n";
    MINIBAY_CHECK(std::abs(L / shapeLength.at(shape) - 1.0) < 0.005);
    total += L;
    totalShapes += shapeLength.at(shape);
  }
  std::cout << "network: " << total / 1000 << " km (shapes: " << totalShapes / 1000 << " km)\n";
  MINIBAY_CHECK(std::abs(total / totalShapes - 1.0) < 0.005);

  // Stations: every stop served, with its name.
  vtkPolyData* stations = reader->GetOutput(vtkMiniBayGTFSReader::STATIONS);
  auto* stopIds = vtkStringArray::SafeDownCast(stations->GetPointData()->GetAbstractArray("StopId"));
  auto* stopNames = vtkStringArray::SafeDownCast(stations->GetPointData()->GetAbstractArray("StopName"));
  MINIBAY_CHECK(stopIds && stopNames);
  std::set<std::string> served;
  for (size_t r = 0; r < feed.StopTimes.Rows.size(); ++r)
  {
    served.insert(feed.StopTimes(r, "stop_id"));
  }
  MINIBAY_CHECK(stations->GetNumberOfPoints() == static_cast<vtkIdType>(served.size()));
  std::map<std::string, std::string> names;
  for (size_t r = 0; r < feed.Stops.Rows.size(); ++r)
  {
    names[feed.Stops(r, "stop_id")] = feed.Stops(r, "stop_name");
  }
  for (vtkIdType i = 0; i < stations->GetNumberOfPoints(); ++i)
  {
    MINIBAY_CHECK(names.at(stopIds->GetValue(i)) == stopNames->GetValue(i));
  }
  MINIBAY_CHECK(names.at("EMBR") == "Embarcadero");

  // One weekday trip: stands at each stop at its departure, strictly between
  // stops halfway in time, never moves back, heads along the track.
  std::string trip;
  for (size_t r = 0; r < feed.Trips.Rows.size() && trip.empty(); ++r)
  {
    if (feed.Trips(r, "service_id") == "WKDY" && feed.Trips(r, "route_id") == "01")
    {
      const auto& span = feed.Span.at(feed.Trips(r, "trip_id"));
      if (span.first > 7 * 3600 && span.second < 20 * 3600)
      {
        trip = feed.Trips(r, "trip_id");
      }
    }
  }
  MINIBAY_CHECK(!trip.empty());
  std::vector<std::pair<int, size_t>> rows;
  for (size_t r = 0; r < feed.StopTimes.Rows.size(); ++r)
  {
    if (feed.StopTimes(r, "trip_id") == trip)
    {
      rows.push_back({ std::stoi(feed.StopTimes(r, "stop_sequence")), r });
    }
  }
  std::sort(rows.begin(), rows.end());
  const auto P = Polyline(network, tripShape.at(trip));
  MINIBAY_CHECK(P.size() > 100);
  auto stateAt = [&](double t, double& along, double& heading, double xy[2]) {
    reader->SetTime(t);
    reader->Update(vtkMiniBayGTFSReader::TRAINS);
    vtkPolyData* trains = reader->GetOutput(vtkMiniBayGTFSReader::TRAINS);
    const int i = FindTrain(trains, trip);
    if (i < 0)
    {
      return false;
    }
    along = trains->GetPointData()->GetArray("DistanceAlong")->GetTuple1(i);
    heading = trains->GetPointData()->GetArray("Heading")->GetTuple1(i);
    double p[3];
    trains->GetPoint(i, p);
    xy[0] = p[0];
    xy[1] = p[1];
    return true;
  };
  // Stops as this test places them: the nearest point of the shape (the
  // reader's station output gives their scene position).
  std::map<std::string, std::array<double, 3>> stationXYZ;
  for (vtkIdType i = 0; i < stations->GetNumberOfPoints(); ++i)
  {
    std::array<double, 3> p;
    stations->GetPoint(i, p.data());
    stationXYZ[stopIds->GetValue(i)] = p;
  }
  std::vector<double> stopS;
  double worst = 0;
  for (const auto& row : rows)
  {
    const std::string stop = feed.StopTimes(row.second, "stop_id");
    const double depart = Seconds(feed.StopTimes(row.second, "departure_time"));
    double h, dist, along, heading, xy[2];
    const double s = Nearest(P, stationXYZ.at(stop)[0], stationXYZ.at(stop)[1], &h, &dist);
    MINIBAY_CHECK(dist < 200.0);
    MINIBAY_CHECK(stateAt(depart, along, heading, xy));
    worst = std::max(worst, std::abs(along - s));
    if (std::abs(along - s) > 1.0)
    {
      std::cerr << "trip " << trip << " at " << stop << " (departs " << depart << " s): "
                << along << " m along, the stop is at " << s << " m\n";
      return EXIT_FAILURE;
    }
    stopS.push_back(s);
  }
  std::cout << "trip " << trip << ": " << rows.size() << " stops, worst offset at departure "
            << worst << " m\n";
  for (size_t i = 0; i + 1 < rows.size(); ++i)
  {
    const double d = Seconds(feed.StopTimes(rows[i].second, "departure_time"));
    const double a = Seconds(feed.StopTimes(rows[i + 1].second, "arrival_time"));
    double along, heading, xy[2];
    MINIBAY_CHECK(stateAt(0.5 * (d + a), along, heading, xy));
    MINIBAY_CHECK(along > stopS[i] && along < stopS[i + 1]);
  }
  const auto& span = feed.Span.at(trip);
  double prev = -1, worstHeading = 0;
  for (double t = span.first; t <= span.second; t += 15.0)
  {
    double along, heading, xy[2], h, dist;
    MINIBAY_CHECK(stateAt(t, along, heading, xy));
    MINIBAY_CHECK(along >= prev);
    MINIBAY_CHECK(prev < 0 || along - prev <= 15.0 * 40.0); // never faster than 40 m/s
    prev = along;
    Nearest(P, xy[0], xy[1], &h, &dist);
    MINIBAY_CHECK(dist < 1.0); // on the track
    // Along the track where it is (the shape doubles back on itself at SFO).
    h = HeadingAt(P, along);
    double dh = std::fmod(std::abs(heading - h), 360.0);
    dh = std::min(dh, 360.0 - dh);
    worstHeading = std::max(worstHeading, dh);
  }
  std::cout << "heading within " << worstHeading << " degrees of the track\n";
  MINIBAY_CHECK(worstHeading < 20.0);

  // Cars: NumberOfCars per train, fewer on a route given its own count.
  reader->SetTime(8 * 3600);
  reader->SetRouteNumberOfCars("19", 3);
  reader->Update(vtkMiniBayGTFSReader::CARS);
  vtkPolyData* trains = reader->GetOutput(vtkMiniBayGTFSReader::TRAINS);
  vtkPolyData* cars = reader->GetOutput(vtkMiniBayGTFSReader::CARS);
  auto* trainRoutes = vtkStringArray::SafeDownCast(trains->GetPointData()->GetAbstractArray("RouteId"));
  vtkIdType expectCars = 0;
  for (vtkIdType i = 0; i < trains->GetNumberOfPoints(); ++i)
  {
    expectCars += trainRoutes->GetValue(i) == "19" ? 3 : 10;
  }
  MINIBAY_CHECK(cars->GetNumberOfPoints() == expectCars);
  MINIBAY_CHECK(cars->GetPointData()->GetArray("Orientation")->GetNumberOfComponents() == 4);

  // Route selection: one route only.
  reader->AddRoute("19");
  reader->Update(vtkMiniBayGTFSReader::NETWORK);
  MINIBAY_CHECK(reader->GetOutput(vtkMiniBayGTFSReader::NETWORK)->GetNumberOfLines() == 2);
  MINIBAY_CHECK(reader->GetOutput(vtkMiniBayGTFSReader::STATIONS)->GetNumberOfPoints() == 2);
  MINIBAY_CHECK(reader->GetLoadCount() == 1);
  return EXIT_SUCCESS;
}
