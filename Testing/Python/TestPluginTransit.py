"""Transit through the plugin: MiniBay GTFS Feed on BART's feed (skipped when
absent) with its four outputs, the service date's time steps for the
Animation View, trains that move when the animation time changes, ground
clamping on the terrain (when the DEMs are there), and the network drawn in
its route colors."""
import os
import sys

import numpy as np

from paraview.simple import *  # noqa: F401,F403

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
print("TestPluginTransit passed")
