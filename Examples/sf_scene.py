"""The San Francisco scene of MiniBay, built in pvpython through the plugin,
saved as an animation (a numbered PNG sequence) and a state file.

    pvpython --force-offscreen-rendering Examples/sf_scene.py \\
        --plugin build/lib/paraview-5.11/plugins/MiniBay/MiniBay.so \\
        --dem-dir /work/shared/data/usgs --out /tmp/sf --frames 24

What it shows: the two USGS quads as one cel-shaded terrain colored by
elevation, the BART line from Embarcadero to Daly City with trains of the
project's BART car running both ways by timetable (3D glyphs oriented by
quaternion), station markers placed by longitude/latitude, and a bank of
clouds (a density grid drawn with the Cloud Volume representation) drifting
over the Bay as the animation runs. Camera, sun and time span are the
arguments below.
"""
import argparse
import json
import os
import sys

from paraview.simple import *  # noqa: F401,F403

here = os.path.dirname(os.path.abspath(__file__))
parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("--plugin", required=True, help="MiniBay.so")
parser.add_argument("--dem-dir", default=os.environ.get("MINIBAY_DEM_DIR", ""))
parser.add_argument("--scene", default=os.path.join(here, "..", "Data", "scenes", "bart.json"),
                    help="scene file whose trains section gives the BART line")
parser.add_argument("--out", default="sf_scene", help="output prefix (folder/name)")
parser.add_argument("--frames", type=int, default=24)
parser.add_argument("--start", type=float, default=900.0, help="scene time of the first frame, s")
parser.add_argument("--end", type=float, default=1020.0, help="scene time of the last frame, s")
parser.add_argument("--size", type=int, nargs=2, default=[960, 540])
parser.add_argument("--glyphs", action="store_true", help="draw each car as the car model")
args = parser.parse_args()

LoadPlugin(args.plugin, remote=False, ns=globals())

# --- Terrain -----------------------------------------------------------------
dems = [os.path.join(args.dem_dir, n) for n in ("sf_north.dem", "sf_south.dem")]
for d in dems:
    if not os.path.isfile(d):
        sys.exit("sf_scene.py: DEM not found: %s (give --dem-dir)" % d)
terrain = MiniBayUSGSDEMTerrain(FileNames=dems)

# --- BART line and trains, from the scene file --------------------------------
with open(args.scene) as f:
    scene = json.load(f)
line = scene["trains"]["lines"][0]
trains = MiniBayTrains(Input=terrain)
trains.RoutePoints = [v for p in line["route"] for v in (p["lon"], p["lat"], line.get("height", 0.3))]
trains.Stations = [str(v) for s in line["stations"] for v in (s["name"], s["lon"], s["lat"])]
trains.Trains = ["0", "1", "0", "-1", "300", "1", "300", "-1", "600", "1", "600", "-1"]
trains.NumberOfCars = int(line.get("cars", 8))
trains.DwellTime = float(line.get("dwell", 25))
trains.MaxSpeed = float(line.get("maxSpeed", 22))
trains.TimeRange = [args.start, args.end]

# the car: a Z-up, +Y-forward glyph at the frame origin
models_dir = os.path.join(os.path.dirname(os.path.abspath(args.scene)), "..", "models")
car = MiniBayglTFModel(FileName=os.path.join(models_dir, "bart_car.glb"))
car_at_origin = MiniBayModelPlacement(Input=car, Longitude=-122.4375, Latitude=37.75)
car_surface = ExtractSurface(Input=MergeBlocks(Input=car_at_origin))

# station markers, geolocated from longitude/latitude
stations = PolyPointSource()
stations.Points = [v for s in line["stations"] for v in (s["lon"], s["lat"], 0.0)]
station_points = MiniBayGeolocate(Input=stations)

# --- Clouds: a density grid over the Bay, drifting east with time -------------
grid = Wavelet(WholeExtent=[-40, 40, -40, 40, -8, 8])
clouds_local = Calculator(
    Input=grid, ResultArrayName="density",
    Function="max(0, 1 - ((coordsX / 40)^2 + (coordsY / 40)^2 + (coordsZ / 8)^2))"
             " * max(0, min(1, (RTData - 60) / 150))")
drift = Transform(registrationName="CloudDrift", Input=clouds_local)
drift.Transform.Scale = [40.0, 40.0, 40.0]
drift.Transform.Translate = [-1500.0, 9000.0, 900.0]
# (Transform makes a structured grid: resample it back to image data, which
# the Cloud Volume representation draws.)
clouds = ResampleToImage(Input=drift, SamplingDimensions=[81, 81, 17])

# --- View --------------------------------------------------------------------
view = CreateRenderView()
view.ViewSize = list(args.size)
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.62, 0.74, 0.9]
view.UseLight = 0
sun = AddLight(view=view)
sun.Coords = "Scene"
sun.Type = "Directional"
sun.Position = [-1.0, -0.6, 1.2]
sun.FocalPoint = [0.0, 0.0, 0.0]
sun.Intensity = 1.1

# The terrain in its own colors (its TerrainColors array: the hypsometric
# tint and water of `minibay render`), which Stylized Surface shows by default.
ground = Show(terrain, view)
ground.SetRepresentationType("Stylized Surface")
ground.SurfaceStyle = "Cel"
ground.SetScalarBarVisibility(view, False)

cars = Show(trains, view)
if args.glyphs:
    # each car as the BART car model, oriented by its quaternion
    cars.SetRepresentationType("3D Glyphs")
    cars.GlyphType = car_surface
    cars.OrientationMode = "Quaternion"
    cars.SelectOrientationVectors = "Orientation"
    cars.ScaleByArray = 0
    cars.ScaleFactor = 1.0
else:
    # at city scale a 21 m car is about a pixel: draw each car as a sphere
    cars.SetRepresentationType("Points")
    cars.RenderPointsAsSpheres = 1
    cars.PointSize = 7.0
cars.ColorArrayName = ["POINTS", ""]
cars.DiffuseColor = [1.0, 0.85, 0.2]

marks = Show(station_points, view)
marks.SetRepresentationType("Points")
marks.RenderPointsAsSpheres = 1
marks.PointSize = 8.0
marks.ColorArrayName = ["POINTS", ""]
marks.DiffuseColor = [0.9, 0.2, 0.1]

sky = Show(clouds, view)
sky.SetRepresentationType("Cloud Volume")
ColorBy(sky, ("POINTS", "density"))
sky.SetScalarBarVisibility(view, False)
sky.CloudLightingMode = "Physically Based"

Render(view)  # the first render resets the camera: set ours after it
view.CameraFocalPoint = [-500.0, 3000.0, 0.0]
view.CameraPosition = [5500.0, -8500.0, 5200.0]
view.CameraViewUp = [0.0, 0.0, 1.0]
view.CameraViewAngle = 35.0

# --- Animation: trains by timetable, clouds drifting --------------------------
animation = GetAnimationScene()
animation.PlayMode = "Sequence"
animation.StartTime = args.start
animation.EndTime = args.end
animation.NumberOfFrames = args.frames
# the clouds drift 3 km east over the animation (a Python cue moves them)
drift_cue = PythonAnimationCue()
drift_cue.Script = """
def start_cue(self):
    pass

def tick(self):
    from paraview.simple import FindSource
    f = self.GetAnimationTime()
    FindSource("CloudDrift").Transform.Translate = [-1500.0 + 3000.0 * f, 9000.0, 900.0]

def end_cue(self):
    pass
"""
animation.Cues.append(drift_cue)

out_dir = os.path.dirname(os.path.abspath(args.out))
os.makedirs(out_dir, exist_ok=True)
SaveAnimation(args.out + ".png", view, ImageResolution=list(args.size),
              FrameWindow=[0, args.frames - 1])
SaveState(args.out + ".pvsm")
print("sf_scene.py: wrote %d frames %s.NNNN.png and %s.pvsm" % (args.frames, args.out, args.out))
