"""Models through the plugin: the glTF reader (the project's BART car), model
placement (absolute: its origin lands on the scene position of its lon/lat/alt
within 1 mm; relative to the terrain: its base sits on the terrain), trains
on the BART line moving with the animation time, and a rendered scene (cel
terrain, trains drawn as 3D glyphs of the car) against its baseline."""
import os

import numpy as np

from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403

import minibay_pvtesting as T

args = T.parse_args()
dem_files = T.dems(args)
T.load_plugin(args, globals())
source_dir = os.environ.get("MINIBAY_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
car_file = os.path.join(source_dir, "Data", "models", "bart_car.glb")
T.check(os.path.isfile(car_file), "no %s" % car_file)

car = MiniBayglTFModel(FileName=car_file)
car.UpdatePipeline()
info = car.GetDataInformation()
T.check(info.GetNumberOfPoints() > 0, "the car has no points")
T.check(car.PointData.GetArray("Colors") is not None, "the car has no Colors")
b = info.GetBounds()
length = max(b[1] - b[0], b[3] - b[2], b[5] - b[4])
T.check(15.0 < length < 30.0, "car length %.1f m" % length)

terrain = MiniBayUSGSDEMTerrain(FileNames=dem_files)

# Absolute placement: the origin of the model lands on the frame position.
from minibay.MiniBayCore import vtkMiniBayFrame
lon, lat, alt = -122.4194, 37.7793, 50.0
placed = MiniBayModelPlacement(Input=car, Longitude=lon, Latitude=lat, Altitude=alt,
                               Heading=90.0)
placed.UpdatePipeline()
matrix = servermanager.Fetch(placed).GetFieldData().GetArray("MiniBayPlacementMatrix")
T.check(matrix is not None and matrix.GetNumberOfTuples() * matrix.GetNumberOfComponents() == 16,
        "no placement matrix")
m = [matrix.GetValue(i) for i in range(16)]
ref = [0.0, 0.0, 0.0]
vtkMiniBayFrame.GeographicToScene([-122.4375, 37.75, 0.0], [lon, lat, alt], ref)
got = (m[3], m[7], m[11])
T.check(max(abs(a - r) for a, r in zip(got, ref)) < 1e-3, "model origin at %s, expected %s" % (got, ref))
pb = placed.GetDataInformation().GetBounds()
T.check(pb[1] - pb[0] > pb[3] - pb[2], "heading 90 does not face east: bounds %s" % (pb,))

# Ground clamped: the lowest point sits on the terrain (within 0.5 m).
clamped = MiniBayModelPlacement(Input=car, Terrain=terrain, Longitude=lon, Latitude=lat,
                                Altitude=0.0, AltitudeMode="Relative To Terrain")
clamped.UpdatePipeline()
cb = clamped.GetDataInformation().GetBounds()
cm = servermanager.Fetch(clamped).GetFieldData().GetArray("MiniBayPlacementMatrix")
x, y = cm.GetValue(3), cm.GetValue(7)
from vtkmodules.vtkCommonDataModel import vtkStaticCellLocator
from vtkmodules.vtkCommonCore import mutable
ground_mesh = servermanager.Fetch(terrain)
locator = vtkStaticCellLocator()
locator.SetDataSet(ground_mesh)
locator.BuildLocator()
t, hit, pc, sub = mutable(0.0), [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], mutable(0)
T.check(locator.IntersectWithLine([x, y, 5000.0], [x, y, -500.0], 1e-6, t, hit, pc, sub) != 0,
        "no terrain under the clamped model")
T.check(abs(cb[4] - hit[2]) < 0.5, "clamped base at %.2f m, terrain under it at %.2f m"
        % (cb[4], hit[2]))

# Trains on the BART line between Embarcadero and 16th Street Mission.
route = [(-122.39722, 37.79306), (-122.401942, 37.789355), (-122.408, 37.784),
         (-122.413498, 37.779861), (-122.4165, 37.7773), (-122.4185, 37.7748),
         (-122.4195, 37.772), (-122.4198, 37.769), (-122.420042, 37.764847)]
stations = ["Embarcadero", -122.39722, 37.79306, "Montgomery Street", -122.401942, 37.789355,
            "Powell Street", -122.408, 37.784, "Civic Center", -122.413498, 37.779861,
            "16th Street Mission", -122.420042, 37.764847]
trains = MiniBayTrains(Input=terrain)
trains.RoutePoints = [v for lon_lat in route for v in (lon_lat[0], lon_lat[1], 0.3)]
trains.Stations = [str(v) for v in stations]
trains.Trains = ["0", "1", "60", "-1"]
trains.NumberOfCars = 4
trains.UpdatePipeline(100.0)
n = trains.GetDataInformation().GetNumberOfPoints()
T.check(n == 8, "expected 2 trains x 4 cars, got %d points" % n)
T.check(trains.PointData.GetArray("Orientation") is not None, "trains lack Orientation")
b100 = trains.GetDataInformation().GetBounds()
trains.UpdatePipeline(160.0)
b160 = trains.GetDataInformation().GetBounds()
# (Fetch would update without the time: compare the bounds of both updates.)
moved = max(abs(a - b) for a, b in zip(b100, b160))
T.check(50.0 < moved < 22.0 * 60.0 + 1.0, "the trains moved %.1f m in 60 s" % moved)

# Render: the cars on the cel-shaded terrain at t = 160 s.
scene = GetAnimationScene()
scene.AnimationTime = 160.0
view = CreateRenderView()
view.ViewSize = [400, 300]
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.55, 0.7, 0.9]
view.ViewTime = 160.0
ground_display = Show(terrain, view)
ground_display.ColorArrayName = ["POINTS", ""]
ground_display.SetRepresentationType("Stylized Surface")
ground_display.SurfaceStyle = "Cel"
ground_display.DiffuseColor = [0.55, 0.75, 0.45]
# each car as a sphere point on the track
train_display = Show(trains, view)
train_display.SetRepresentationType("Points")
train_display.RenderPointsAsSpheres = 1
train_display.PointSize = 9.0
train_display.ColorArrayName = ["POINTS", ""]
train_display.DiffuseColor = [0.85, 0.1, 0.1]
train_display.AmbientColor = [0.85, 0.1, 0.1]
Render(view)  # the first render resets the camera: set ours after it
trains.UpdatePipeline(160.0)
tb = trains.GetDataInformation().GetBounds()
c = [0.5 * (tb[0] + tb[1]), 0.5 * (tb[2] + tb[3]), 0.5 * (tb[4] + tb[5])]
view.CameraFocalPoint = [c[0], c[1], c[2]]
view.CameraPosition = [c[0] + 500.0, c[1] - 900.0, c[2] + 700.0]
view.CameraViewUp = [0.0, 0.0, 1.0]
view.CameraViewAngle = 30.0
Render(view)
png = os.path.join(args.temp, "TestPluginModels.png")
SaveScreenshot(png, view, ImageResolution=[400, 300])
T.check(T.compare_png(args, png, "TestPluginModels"), "trains image differs from its baseline")

# The same trains as car geometry (MiniBay Train Cars): one copy of the car
# per car point, turned like it, with the car's colors, drawn cel shaded.
cars = MiniBayTrainCars(Input=trains, Model=car)
cars.UpdatePipeline(160.0)
car_cells = car.GetDataInformation().GetNumberOfCells()
cinfo = cars.GetDataInformation()
T.check(cinfo.GetNumberOfCells() == 8 * car_cells,
        "train cars: %d cells, expected 8 x %d" % (cinfo.GetNumberOfCells(), car_cells))
T.check(cars.PointData.GetArray("Colors") is not None and cars.CellData.GetArray("TrainId") is not None,
        "train cars lack Colors or TrainId")
cb = cinfo.GetBounds()
T.check(all(abs(a - b) < 40.0 for a, b in zip(cb, tb)),
        "train cars %s far from the car points %s" % (cb, tb))
cars.UpdatePipeline(170.0)
T.check(cars.GetDataInformation().GetBounds() != cb, "the train cars do not move with time")
Hide(trains, view)
cars_display = Show(cars, view)
cars_display.SetRepresentationType("Stylized Surface")
cars_display.SurfaceStyle = "Cel"
ColorBy(cars_display, ("POINTS", "Colors"))
cars_display.MapScalars = 0
# Close to the first train's four cars.
trains.UpdatePipeline(160.0)
pts = servermanager.Fetch(trains).GetPoints()
mid = [sum(pts.GetPoint(i)[k] for i in range(4)) / 4.0 for k in range(3)]
view.CameraFocalPoint = mid
view.CameraPosition = [mid[0] + 20.0, mid[1] - 50.0, mid[2] + 18.0]
view.CameraViewUp = [0.0, 0.0, 1.0]
Render(view)
png = os.path.join(args.temp, "TestPluginTrainCars.png")
SaveScreenshot(png, view, ImageResolution=[400, 300])
_, _, pixels = T.png_stats(png)
body = ((np.abs(pixels.astype(int) - pixels.astype(int).mean(axis=2, keepdims=True)).max(axis=2) < 12)
        & (pixels.mean(axis=2) > 120)).mean()  # the cars' grey-silver body
T.check(body > 0.04, "the train cars are not drawn (%.3f of the pixels silver)" % body)
T.check(T.compare_png(args, png, "TestPluginTrainCars"), "train cars image differs from its baseline")
print("TestPluginModels passed")
