"""Transit through the plugin: MiniBay GTFS Feed on BART's feed (skipped when
absent) with its four outputs, the service date's time steps for the
Animation View, trains that move when the animation time changes, ground
clamping on the terrain (when the DEMs are there), and the network drawn in
its route colors. MiniBay Transit Lines' Shared Track Spacing sets the four
routes of the Transbay Tube side by side (neighbours the spacing apart,
within 5 %), and the feed's own moves its trains onto those lines; the
feed's Service Time Zone and Time Reference reach the reader."""
import os
import sys

import numpy as np

from paraview import servermanager as sm
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkIdList

import minibay_pvtesting as T

args = T.parse_args()
source_dir = os.environ.get("MINIBAY_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
gtfs_dir = os.environ.get("MINIBAY_GTFS_DIR", os.path.join(source_dir, "..", "shared", "data", "gtfs"))
feed_file = os.path.join(gtfs_dir, "bart-2018.zip")
if not os.path.isfile(feed_file):
    print("SKIP: BART feed not found: %s" % feed_file)
    sys.exit(125)
T.load_plugin(args, globals())

feed = MiniBayGTFSFeed(FileName=feed_file, ServiceDate="2018-11-21")
feed.NumberOfCars = 8
feed.UpdatePipelineInformation()
steps = list(feed.TimestepValues)
T.check(len(steps) > 1000, "only %d time steps" % len(steps))
T.check(steps[0] == 0.0 and steps[-1] > 24 * 3600, "time steps %s .. %s" % (steps[0], steps[-1]))
T.check(steps[1] - steps[0] <= 60.0, "time steps are not a minute apart")

# The Animation View plays the service date.
scene = GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
T.check(scene.EndTime >= 24 * 3600, "the animation ends at %s" % scene.EndTime)

feed.UpdatePipeline(8 * 3600.0)
network = feed.GetDataInformation(0)
T.check(network.GetNumberOfCells() == 12, "network has %d polylines, expected 12 shapes"
        % network.GetNumberOfCells())
T.check(feed.GetDataInformation(1).GetNumberOfPoints() == 48, "stations: %d"
        % feed.GetDataInformation(1).GetNumberOfPoints())
trains_8 = feed.GetDataInformation(2).GetNumberOfPoints()
T.check(trains_8 == 62, "%d trains at 08:00, the independent count (C++ test) is 62" % trains_8)
T.check(feed.GetDataInformation(3).GetNumberOfPoints() == 8 * trains_8, "cars: %d"
        % feed.GetDataInformation(3).GetNumberOfPoints())
for array in ("TripId", "RouteId", "Heading", "Speed", "NextStopId", "DistanceAlong"):
    T.check(feed.GetDataInformation(2).GetPointDataInformation().GetArrayInformation(array) is not None,
            "Trains lack %s" % array)

# Animation time moves the trains: DistanceAlong of the running trains changes.
def along(t):
    scene.AnimationTime = t
    feed.UpdatePipeline(t)
    rng = feed.GetDataInformation(2).GetPointDataInformation().GetArrayInformation("DistanceAlong")
    return feed.GetDataInformation(2).GetNumberOfPoints(), rng.GetComponentRange(0)


n1, r1 = along(8 * 3600.0)
n2, r2 = along(8 * 3600.0 + 90.0)
T.check(n1 > 40 and n2 > 40 and r1 != r2, "the trains do not move: %s %s" % (r1, r2))
feed.UpdatePipeline(3 * 3600.0)
T.check(feed.GetDataInformation(2).GetNumberOfPoints() == 0, "trains running at 03:00")

# One route (the Oakland Airport shuttle), with its own car count.
SetActiveSource(None)  # else paraview.simple connects the active source as its Terrain
shuttle = MiniBayGTFSFeed(FileName=feed_file, ServiceDate="2018-11-21")
shuttle.Routes = ["19"]
shuttle.RouteNumberOfCars = ["19", "3"]
shuttle.UpdatePipeline(8 * 3600.0)
T.check(shuttle.GetDataInformation(0).GetNumberOfCells() == 2, "the shuttle has %d shapes"
        % shuttle.GetDataInformation(0).GetNumberOfCells())
n_shuttle = shuttle.GetDataInformation(2).GetNumberOfPoints()
T.check(n_shuttle > 0 and shuttle.GetDataInformation(3).GetNumberOfPoints() == 3 * n_shuttle,
        "shuttle: %d trains, %d cars" % (n_shuttle, shuttle.GetDataInformation(3).GetNumberOfPoints()))

# The shuttle's cars as car geometry (MiniBay Train Cars on the Cars output).
car = MiniBayglTFModel(FileName=os.path.join(source_dir, "Data", "models", "bart_car.glb"))
car.UpdatePipeline()
car_cells = car.GetDataInformation().GetNumberOfCells()
train_cars = MiniBayTrainCars(Input=OutputPort(shuttle, 3), Model=car)
train_cars.UpdatePipeline(8 * 3600.0)
T.check(train_cars.GetDataInformation().GetNumberOfCells() == 3 * n_shuttle * car_cells,
        "train cars: %d cells, expected %d x %d" % (train_cars.GetDataInformation().GetNumberOfCells(),
                                                   3 * n_shuttle, car_cells))

# Ground clamping on the terrain where the DEMs cover the track.
dem_paths = [os.path.join(args.dem_dir, n) for n in ("sf_north.dem", "sf_south.dem")]
if all(os.path.isfile(p) for p in dem_paths):
    terrain = MiniBayUSGSDEMTerrain(FileNames=dem_paths)
    clamped = MiniBayGTFSFeed(FileName=feed_file, ServiceDate="2018-11-21", Terrain=terrain)
    clamped.UpdatePipeline(8 * 3600.0)
    zs = clamped.GetDataInformation(1).GetBounds()
    T.check(zs[5] > 20.0 and zs[4] >= -1.0, "station heights %.1f .. %.1f m" % (zs[4], zs[5]))
    T.check(feed.GetDataInformation(1).GetBounds()[5] == 0.0, "unclamped stations not at sea level")

# The network in its route colors.
view = T.plain_view((400, 300), background=(0.1, 0.1, 0.15))
display = Show(OutputPort(feed, 0), view)
ColorBy(display, ("CELLS", "RouteColor"))
display.MapScalars = 0
display.LineWidth = 3.0
display.SetScalarBarVisibility(view, False)
Render(view)
view.CameraPosition = [12000.0, -8000.0, 150000.0]
view.CameraFocalPoint = [12000.0, -8000.0, 0.0]
view.CameraViewUp = [0.0, 1.0, 0.0]
Render(view)
png = os.path.join(args.temp, "TestPluginTransit.png")
SaveScreenshot(png, view, ImageResolution=[400, 300])
_, _, pixels = T.png_stats(png)
px = pixels.astype(int)
def share(rgb):
    return (np.abs(px - np.array(rgb)).max(axis=2) < 40).mean()
yellow, red, blue = share((255, 255, 51)), share((255, 0, 0)), share((0, 153, 204))
print("route color pixel shares: yellow %.4f red %.4f blue %.4f" % (yellow, red, blue))
T.check(yellow > 0.001 and red > 0.0005 and blue > 0.0005, "the lines are not drawn in route colors")

# The network as the scene files draw it: ribbons split at the reversals, lifted.
ribbons = MiniBayTransitLines(Input=OutputPort(feed, 0), Width=120.0, Height=3.0)
ribbons.UpdatePipeline(8 * 3600.0)
info = ribbons.GetDataInformation()
T.check(info.GetNumberOfCells() > network.GetNumberOfCells(),
        "%d ribbons from %d lines: not split at the reversals" % (info.GetNumberOfCells(), network.GetNumberOfCells()))
T.check(abs(info.GetBounds()[4] - 3.0) < 1e-6, "ribbons not lifted 3 m (z from %.3f)" % info.GetBounds()[4])
T.check("RouteColor" in ribbons.CellData.keys(), "the ribbons lost RouteColor")

# Shared Track Spacing: the Transbay Tube's four routes side by side. A place in
# the tube: route 01's track nearest the point 40 % of the way from Embarcadero
# to West Oakland (the stations).
stations = sm.Fetch(feed, idx=1)
stop_names = stations.GetPointData().GetAbstractArray("StopName")
def station(prefix):
    for i in range(stop_names.GetNumberOfValues()):
        if stop_names.GetValue(i).startswith(prefix):
            return np.array(stations.GetPoint(i)[:2])
    T.check(False, "no station %s" % prefix)
guess = station("Embarcadero") + 0.4 * (station("West Oakland") - station("Embarcadero"))

def centerlines(spacing):
    """Each ribbon strip's centerline (its point pairs' midpoints, xy) and route, with this spacing."""
    ribbons.SharedTrackSpacing = spacing
    ribbons.UpdatePipeline(8 * 3600.0)
    data = sm.Fetch(ribbons)
    xy = vtk_to_numpy(data.GetPoints().GetData())[:, :2]
    ids, cell, lines = data.GetCellData().GetAbstractArray("RouteId"), vtkIdList(), []
    for c in range(data.GetNumberOfCells()):
        data.GetCellPoints(c, cell)
        p = xy[[cell.GetId(k) for k in range(cell.GetNumberOfIds())]]
        lines.append((ids.GetValue(c), 0.5 * (p[0:-1:2] + p[1::2])))
    return lines

def nearest(line, point):
    """The point of a polyline nearest `point` (as an offset from it), and its segment's direction."""
    a, b = line[:-1] - point, line[1:] - point
    d = b - a
    t = np.clip(-(a * d).sum(axis=1) / np.maximum((d * d).sum(axis=1), 1e-12), 0.0, 1.0)
    q = a + t[:, None] * d
    k = np.argmin(np.hypot(q[:, 0], q[:, 1]))
    return q[k], d[k] / np.hypot(*d[k])

def across(spacing, normal):
    """Each route's place across the track at the tube point (meters, + left), routes within 400 m."""
    nearest_of = {}
    for route, line in centerlines(spacing):
        q, _ = nearest(line, tube)
        if np.hypot(*q) < 400.0 and np.hypot(*q) < np.hypot(*nearest_of.get(route, (1e9, 0.0))):
            nearest_of[route] = q
    return {route: q @ normal for route, q in nearest_of.items()}

# The tube point and the track's direction there: route 01's unspread line.
q01, axis = min((nearest(l, guess) for r, l in centerlines(0.0) if r == "01"),
                key=lambda qa: np.hypot(*qa[0]))
T.check(np.hypot(*q01) < 2000.0, "route 01 passes %.0f m from the Transbay Tube" % np.hypot(*q01))
tube = guess + q01
normal = np.array([-axis[1], axis[0]])
spacing = 120.0
spread0, places = across(0.0, normal), across(spacing, normal)
print("Transbay Tube routes across the track (m), spacing 0:",
      {r: round(v, 1) for r, v in sorted(spread0.items())},
      "spacing %g:" % spacing, {r: round(v, 1) for r, v in sorted(places.items())})
T.check(sorted(places) == ["01", "05", "07", "11"], "routes in the tube: %s" % sorted(places))
T.check(np.ptp(list(spread0.values())) < 0.05 * spacing,
        "without a spacing the tube's routes are not on one track: %s" % spread0)
gaps = np.diff(sorted(places.values()))
T.check(np.all(np.abs(gaps - spacing) < 0.05 * spacing),
        "neighbouring routes %s m apart, not %g" % (np.round(gaps, 1), spacing))
T.check(abs(np.mean(list(places.values()))) < 0.05 * spacing,
        "the routes are not centered on the track: %s" % places)

# The feed's Shared Track Spacing runs its trains on those lines: off the track
# by at most half the spacing per neighbouring route, and moved where routes share.
SetActiveSource(None)
side_by_side = MiniBayGTFSFeed(FileName=feed_file, ServiceDate="2018-11-21",
                               SharedTrackSpacing=spacing, SharedTrackTolerance=5.0)
def trains(source):
    source.UpdatePipeline(8 * 3600.0)
    data = sm.Fetch(source, idx=2)
    trips = data.GetPointData().GetAbstractArray("TripId")
    return {trips.GetValue(i): np.array(data.GetPoint(i)[:2]) for i in range(data.GetNumberOfPoints())}
on_track, moved = trains(feed), trains(side_by_side)
T.check(sorted(on_track) == sorted(moved), "the spacing changed which trains run")
shift = np.array([np.hypot(*(moved[k] - on_track[k])) for k in on_track])
print("trains moved by the spacing: %d of %d, at most %.1f m"
      % ((shift > 0.4 * spacing).sum(), len(shift), shift.max()))
T.check(shift.max() <= 2.5 * spacing + 1.0, "a train %.1f m off its track" % shift.max())
T.check((shift > 0.4 * spacing).sum() >= len(shift) // 4,
        "only %d of %d trains moved onto their route's line" % ((shift > 0.4 * spacing).sum(), len(shift)))

# Service Time Zone and Time Reference reach the reader (its Python wrapping
# gives the client-side object its own methods).
import minibay.MiniBayTransit  # noqa: E402,F401
side_by_side.ServiceTimeZone = "America/Los_Angeles"
side_by_side.TimeReference = "Service Day"
side_by_side.UpdatePipeline(8 * 3600.0)
reader = side_by_side.GetClientSideObject()
T.check(reader.GetServiceTimeZone() == "America/Los_Angeles" and reader.GetTimeReference() == 1 and
        reader.GetSharedTrackSpacing() == spacing and reader.GetSharedTrackTolerance() == 5.0,
        "the feed's properties did not reach the reader")
# A day without a clock change: GTFS's count is the elapsed one, the same trains.
T.check(sorted(trains(side_by_side)) == sorted(on_track), "Service Day changed the trains of 08:00")
print("TestPluginTransit passed")
