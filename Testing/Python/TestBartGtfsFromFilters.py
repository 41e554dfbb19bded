"""bart-gtfs.json from the filter menu: the picture of Data/scenes/bart-gtfs.json
built from the plugin's sources, filters and representations alone (no scene
file in ParaView, no MiniBay Scene reader), compared with `minibay render`.

Each key of the scene file is mapped by hand onto a proxy property, as a user
would type it into the panels: MiniBay Terrain (terrain.*, origin), MiniBay
glTF Model (models), MiniBay GTFS Feed (transit.feed, time.date, transit.trains.*),
MiniBay Transit Lines (transit.lines.*), MiniBay Train Cars (the cars),
MiniBay Geolocate (the camera's eye and look-at points into the scene frame),
Stylized Surface (the style, haze and materials), MiniBay Labels (the station
names), and the view's light, camera and background. What the plugin has no
proxy for is built with ParaView's own sources and filters (Plane: the water
plane; Cylinder glyphs: the station markers; Transform: the lifts) or is
missing: the keys with no proxy property are listed in NO_PROXY, printed as
FROM-FILTERS-MISSING lines, and a key of the file that the test neither maps
nor lists fails it (so the list stays the scene's).

The screenshot is compared with `minibay render --size` by the metric of
TestSceneSameness.py (minibay_pvtesting.compare_doors): --threshold (VTK's
image metric), --max-differing (percent of pixels whose largest channel
difference exceeds 8/255), --max-mean (mean absolute difference in 1/255).
With --against-openscene the picture is also compared with the same file
through minibay.scene.OpenScene (in a view of its own, after the filter-menu
screenshot) and the limits apply to that comparison: the filter menu against
the scene section's door in ParaView. With --report-only the figures are printed and only errors fail (a broken
pipeline, an empty picture, a key of the file not accounted for). A second
FROM-FILTERS line gives the figures without the station labels (both doors
without them), for the rest of the picture alone.
"""
import json
import math
import os
import sys

import minibay_pvtesting as t

extra = sys.argv[1:]


def opt(name, default):
    return extra[extra.index(name) + 1] if name in extra else default


args = t.parse_args()
scene_file = os.path.abspath(opt("--scene", ""))
minibay = opt("--minibay", "")
width, height = [int(v) for v in opt("--size", "480x270").split("x")]
max_differing = float(opt("--max-differing", "1.0"))
max_mean = float(opt("--max-mean", "1.0"))
report_only = "--report-only" in extra
t.dems(args)
# Each mode its own folder: the two registered tests may run at once.
args.temp = os.path.join(args.temp, "from-filters-openscene" if "--against-openscene" in extra
                         else "from-filters")
os.makedirs(args.temp, exist_ok=True)
scene_dir = os.path.dirname(scene_file)
with open(scene_file) as f:
    scene = json.load(f)

# Every key of the file: where it goes. MAPPED: the proxy property (or view
# property) it is typed into. NO_PROXY: what no proxy property does (the
# report's finding); the test builds the closest picture without it.
MAPPED = {
    "description": "(free text)",
    "origin.lon": "Origin[0] of MiniBay Terrain, GTFS Feed, Geolocate",
    "origin.lat": "Origin[1] of MiniBay Terrain, GTFS Feed, Geolocate",
    "origin.alt": "Origin[2] of MiniBay Terrain, GTFS Feed, Geolocate",
    "terrain.dems": "MiniBay Terrain FileNames",
    "terrain.seaLevel": "MiniBay Terrain SeaLevel",
    "sun.color": "the view's light DiffuseColor",
    "sun.intensity": "the view's light Intensity",
    "camera.eye": "MiniBay Geolocate of the point, then the view's CameraPosition",
    "camera.lookAt": "MiniBay Geolocate of the point, then the view's CameraFocalPoint",
    "camera.fov": "the view's CameraViewAngle",
    "background.top": "the view's Background2 (BackgroundColorMode Gradient)",
    "background.bottom": "the view's Background (BackgroundColorMode Gradient)",
    "time.start": "the animation time / ViewTime (seconds since midnight of time.date)",
    "time.end": "the animation's EndTime",
    "time.date": "MiniBay GTFS Feed ServiceDate",
    "models.id": "(the proxy's name)",
    "models.file": "MiniBay glTF Model FileName",
    "models.show": "not shown (no Show of the glTF model)",
    "transit.feed": "MiniBay GTFS Feed FileName",
    "transit.idPrefix": "(catalog ids only: not drawn)",
    "transit.lines.style": "MiniBay Transit Lines Style",
    "transit.lines.width": "MiniBay Transit Lines Width",
    "transit.lines.height": "MiniBay Transit Lines Height",
    "transit.stations.labelSize": "MiniBay Labels LabelFontSize",
    "transit.trains.model": "MiniBay Train Cars Model",
    "transit.trains.cars": "MiniBay GTFS Feed NumberOfCars",
    "transit.trains.carsPerRoute": "MiniBay GTFS Feed RouteNumberOfCars",
}
NO_PROXY = {
    "sun.fromTime": "no proxy puts a light where the sun is at a date and time: the direction "
                    "is computed here with vtkMiniBaySun.ComputeSolarPosition (Python) and "
                    "typed into the light's Position",
    "time.timeZone": "no proxy converts the scene clock to UTC for the sun: done here with "
                     "Python's zoneinfo",
    "sun.ambient": "the renderer's ambient light has no view property (the scene sets "
                   "vtkRenderer::SetAmbient)",
    "terrain.waterPlane": "(default true) no MiniBay proxy draws the sea beyond the DEMs: "
                          "ParaView's Plane source, 0.5 m below sea level, 400 km across, "
                          "water color typed by hand",
    "transit.stations.size": "no MiniBay proxy draws the station markers: ParaView's Glyph "
                             "filter (Cylinder, radius size/2, height max(size/6, 2 height + 1), "
                             "turned upright)",
    "transit.stations.labelHeight": "no label property lifts the anchors: ParaView's "
                                    "Transform filter on the Stations output",
    "transit.stations.labelSpacing": "no proxy property declutters the station names by "
                                     "ground distance: every station is labelled (48, not 40)",
    "transit.trains.tint": "MiniBay Train Cars has no tint toward the route color: the cars "
                           "keep the model's colors",
    "transit.trains.scale": "no proxy property scales the cars: the products, clamped to the "
                            "reader's ranges, are typed into the feed's CarLength, CarGap, "
                            "BogieSpacing, TrackOffset and Train Cars' Scale by hand",
    "transit.lines.height (cars)": "the cars ride lines.height above the track: no reader "
                                   "or Train Cars property lifts them: ParaView's Transform",
}


def leaves(node, prefix=""):
    if isinstance(node, dict):
        for k, v in node.items():
            key = prefix + "." + k if prefix else k
            if key in MAPPED or key in NO_PROXY:
                yield key
            else:
                yield from leaves(v, key)
    elif isinstance(node, list) and node and isinstance(node[0], dict):
        for v in node:
            yield from leaves(v, prefix)
    else:
        yield prefix


unaccounted = sorted(set(k for k in leaves(scene) if k not in MAPPED and k not in NO_PROXY))
t.check(not unaccounted, "%s: keys neither mapped to a proxy property nor listed as missing: %s"
        % (scene_file, ", ".join(unaccounted)))

# The command line's pictures: the scene, and a copy without its station labels.
cli_png = os.path.join(args.temp, "from_filters_cli.png")
rc, out = t.render_cli(minibay, scene_file, (width, height), cli_png, args.dem_dir)
t.check(rc == 0, "minibay render %s failed: %s" % (scene_file, out))
no_labels = t.scene_without_labels(scene_file, os.path.join(args.temp, "from-filters-no-labels"))
cli_nl_png = os.path.join(args.temp, "from_filters_cli_no_labels.png")
rc, out = t.render_cli(minibay, no_labels, (width, height), cli_nl_png, args.dem_dir)
t.check(rc == 0, "minibay render %s failed: %s" % (no_labels, out))

from paraview import simple, servermanager  # noqa: E402
t.load_plugin(args, globals())

origin = [scene["origin"]["lon"], scene["origin"]["lat"], scene["origin"].get("alt", 0.0)]
terrain_cfg = scene["terrain"]
transit = scene["transit"]
lines_cfg = transit["lines"]
stations_cfg = transit["stations"]
trains_cfg = transit["trains"]
time_cfg = scene["time"]


def clock(value):
    if isinstance(value, (int, float)):
        return float(value)
    parts = [int(p) for p in value.split(":")] + [0]
    return parts[0] * 3600.0 + parts[1] * 60.0 + parts[2]


start = clock(time_cfg["start"])
# The frame's altitude scale at the origin (vtkMiniBayFrame::AltitudeScale): 1.
k = 1.0

# In the paraview GUI (TestBartGtfsFromFiltersGui.py) the GUI's own view.
gui = bool(os.environ.get("MINIBAY_GUI_MARKER"))
view = simple.GetActiveViewOrCreate("RenderView") if gui else simple.CreateRenderView()
view.ViewSize = [width, height]
view.OrientationAxesVisibility = 0
view.DepthPeeling = 0  # the command line blends the labels' text in draw order
view.UseFXAA = 0  # nor does it antialias (FXAA blurs the coast and drops lines under a pixel)

# Haze: the scene has no "haze" key, so the defaults (enabled; Stylized
# Surface's Haze defaults are the scene's).
HAZE = dict(StyleHaze=1, StyleHazeDensity=2e-5, StyleHazeColor=[0.78, 0.84, 0.91],
            StyleHazeHeightFalloff=5e-4)


def stylized(source, **props):
    """Shown as Stylized Surface, style Stock (the scene has no style), hazy."""
    d = simple.Show(source, view)
    d.SetRepresentationType("Stylized Surface")
    d.SurfaceStyle = "Stock"
    for key, value in dict(HAZE, **props).items():
        setattr(d, key, value)
    return d


# terrain: MiniBay Terrain, in its TerrainColors (Stylized Surface's default).
dems = [os.path.join(args.dem_dir, n) for n in terrain_cfg["dems"]]
terrain = MiniBayTerrain(registrationName="terrain", FileNames=dems, Origin=origin,  # noqa: F821
                         SeaLevel=terrain_cfg["seaLevel"], TargetTriangleCount=0)
# Ambient 1 and diffuse 0.72: the scene's terrain material (MiniBayTerrainSection).
stylized(terrain, Ambient=1.0, Diffuse=0.72, Specular=0.0)

# terrain.waterPlane (default): ParaView's Plane, 0.5 m below sea level, 400 km.
half = 400000.0 / 2.0
z = (terrain_cfg["seaLevel"] - 0.5) * k
water = simple.Plane(registrationName="water", Origin=[-half, -half, z],
                     Point1=[half, -half, z], Point2=[-half, half, z])
water_color = [0.17, 0.39, 0.58]  # MiniBay Terrain's water (GenerateTerrainColors' documentation)
d = stylized(water, Ambient=1.0, Diffuse=0.72, Specular=0.0, DiffuseColor=water_color,
             AmbientColor=water_color)
d.ColorArrayName = ["POINTS", ""]

# models: the car, not shown.
model = scene["models"][0]
car = MiniBayglTFModel(registrationName=model["id"],  # noqa: F821
                       FileName=os.path.normpath(os.path.join(scene_dir, model["file"])))

# transit: the GTFS feed on the terrain, at the scene's date.
feed_path = os.path.normpath(os.path.join(scene_dir, transit["feed"]))
if not os.path.exists(feed_path) and os.environ.get("MINIBAY_GTFS_DIR"):
    feed_path = os.path.join(os.environ["MINIBAY_GTFS_DIR"], os.path.basename(transit["feed"]))
if not os.path.exists(feed_path):
    print("SKIP: GTFS feed not found: %s" % feed_path)
    sys.exit(125)
scale = trains_cfg.get("scale", 1.0)
# transit.trains.scale: the products typed by hand, clamped to the proxy's ranges
# (as the reader clamps them).
car_length = min(21.3 * scale, 100.0)
feed = MiniBayGTFSFeed(registrationName="transit", FileName=feed_path,  # noqa: F821
                       ServiceDate=time_cfg["date"], Terrain=terrain, Origin=origin,
                       NumberOfCars=trains_cfg["cars"],
                       RouteNumberOfCars=[v for r, c in trains_cfg.get("carsPerRoute", {}).items()
                                          for v in (r, str(c))],
                       CarLength=car_length, CarGap=min(1.0 * scale, 10.0),
                       BogieSpacing=min(15.0 * scale, 100.0),
                       TrackOffset=max(-10.0, min(2.0 * scale, 10.0)))

# transit.lines: MiniBay Transit Lines in their route colors, in front of the ground.
lines = MiniBayTransitLines(registrationName="lines", Input=simple.OutputPort(feed, 0),  # noqa: F821
                            Style="Ribbon" if lines_cfg["style"] == "ribbon" else "Tube",
                            Width=lines_cfg["width"], Height=lines_cfg["height"] * k)
d = stylized(lines, Ambient=0.7, Diffuse=0.5, Specular=0.0, StyleCoincidentOffset=[-1.0, -8.0])
simple.ColorBy(d, ("CELLS", "RouteColor"))
d.MapScalars = 0

# The stock lighting of the scene's markers and cars (ModelsSection::ApplyStockLighting).
STOCK = dict(Ambient=0.6, Diffuse=0.8, Specular=0.2, SpecularPower=20.0)

# transit.stations.size: a white disc per station (ParaView's Glyph of a Cylinder).
stations = simple.OutputPort(feed, 1)
size = stations_cfg["size"]
markers = simple.Glyph(registrationName="stations", Input=stations, GlyphType="Cylinder")
markers.GlyphType.Radius = size / 2.0
markers.GlyphType.Height = max(size / 6.0, 2.0 * lines_cfg["height"] * k + 1.0)
markers.GlyphType.Resolution = 24
markers.GlyphTransform.Rotate = [90.0, 0.0, 0.0]
markers.OrientationArray = ["POINTS", "No orientation array"]
markers.ScaleArray = ["POINTS", "No scale array"]
markers.ScaleFactor = 1.0
markers.GlyphMode = "All Points"
white = [0.97, 0.97, 0.97]
d = stylized(markers, DiffuseColor=white, AmbientColor=white, SpecularColor=white, **STOCK)
d.ColorArrayName = ["POINTS", ""]

# transit.stations: each name on a billboard labelHeight above its station.
anchors = simple.Transform(registrationName="station-names", Input=stations)
anchors.Transform = "Transform"
anchors.Transform.Translate = [0.0, 0.0, stations_cfg["labelHeight"] * k]
names = simple.Show(anchors, view, "MiniBayLabelsRepresentation")
names.LabelMode = "Billboard"
names.LabelArray = "StopName"
names.FontSize = stations_cfg["labelSize"]
names.Color = stations_cfg.get("labelColor", [1.0, 1.0, 1.0])
names.Bold = 1
names.Shadow = 1
names.Justification = "Center"
names.VerticalJustification = "Bottom"
# transit.stations.labelSpacing: MiniBay Labels' Declutter Distance, where the
# plugin has it (feed order decides, as in the scene: no priority array).
if names.SMProxy.GetProperty("LabelDeclutterDistance") is not None:
    names.DeclutterDistance = stations_cfg.get("labelSpacing", 0.0)
    MAPPED["transit.stations.labelSpacing"] = "MiniBay Labels LabelDeclutterDistance"
    del NO_PROXY["transit.stations.labelSpacing"]
# A transit scene's station names also declutter on the screen (the scene
# section turns the labels' Screen Declutter on).
if names.SMProxy.GetProperty("LabelScreenDeclutter") is not None:
    names.ScreenDeclutter = 1

# transit.trains: the car model at every car, lifted onto the lines.
lifted = simple.Transform(registrationName="cars-lifted", Input=simple.OutputPort(feed, 3))
lifted.Transform = "Transform"
lifted.Transform.Translate = [0.0, 0.0, lines_cfg["height"] * k]
cars = MiniBayTrainCars(registrationName="cars", Input=lifted, Model=car,  # noqa: F821
                        Scale=k * car_length / 21.3)
d = stylized(cars, StyleCoincidentOffset=[-2.0, -24.0], **STOCK)
simple.ColorBy(d, ("POINTS", "Colors"))
d.MapScalars = 0

# The sun: sun.fromTime at time.date + time.start in time.timeZone over the origin.
from datetime import datetime, timezone, timedelta  # noqa: E402
from zoneinfo import ZoneInfo  # noqa: E402
from minibay.MiniBayRendering import vtkMiniBaySun  # noqa: E402
year, month, day = [int(v) for v in time_cfg["date"].split("-")]
local = datetime(year, month, day, tzinfo=ZoneInfo(time_cfg.get("timeZone", "UTC"))) \
    + timedelta(seconds=start)
utc = local.astimezone(timezone.utc)
sun_light = vtkMiniBaySun()
sun_light.SetDateTime(utc.year, utc.month, utc.day,
                      utc.hour * 3600.0 + utc.minute * 60.0 + utc.second, origin[0], origin[1])
direction = [0.0, 0.0, 0.0]
sun_light.GetDirectionToSun(direction)
sun_cfg = scene["sun"]
view.UseLight = 0
view.KeyLightIntensity = 0.0
light = simple.AddLight(view=view)
light.Coords = "Scene"
light.Type = "Directional"
light.Position = direction
light.FocalPoint = [0.0, 0.0, 0.0]
light.DiffuseColor = sun_cfg["color"]
light.Intensity = sun_cfg["intensity"]

# The background gradient.
view.UseColorPaletteForBackground = 0
view.BackgroundColorMode = "Gradient"
view.Background = scene["background"]["bottom"]
view.Background2 = scene["background"]["top"]

# The camera: eye and look-at through MiniBay Geolocate.
cam = scene["camera"]
eye_lla = [cam["eye"]["lon"], cam["eye"]["lat"], cam["eye"].get("alt", 0.0)]
look_lla = [cam["lookAt"]["lon"], cam["lookAt"]["lat"], cam["lookAt"].get("alt", 0.0)]
points = simple.Line(registrationName="camera-points", Point1=eye_lla, Point2=look_lla, Resolution=1)
located = MiniBayGeolocate(registrationName="camera-scene", Input=points, Origin=origin)  # noqa: F821
located.UpdatePipeline()
xyz = servermanager.Fetch(located)
t.check(xyz.GetNumberOfPoints() == 2, "MiniBay Geolocate gave %d camera points" % xyz.GetNumberOfPoints())
eye, look = list(xyz.GetPoint(0)), list(xyz.GetPoint(1))
simple.Delete(located)
simple.Delete(points)

# The time: seconds since midnight of time.date (the reader's service-day clock).
anim = simple.GetAnimationScene()
anim.UpdateAnimationUsingDataTimeSteps()
anim.AnimationTime = start
view.ViewTime = start

simple.Render(view)  # paraview.simple resets the camera at the first render
view.CameraPosition = eye
view.CameraFocalPoint = look
view.CameraViewUp = [0.0, 0.0, 1.0]
view.CameraViewAngle = cam["fov"]
view.CameraParallelProjection = 1 if cam.get("parallel", False) else 0
simple.Render(view)

# The pipeline did what the scene asks for.
simple.SetActiveSource(None)
trains_now = servermanager.Fetch(feed, idx=2)
names_now = servermanager.Fetch(anchors)
lines_now = servermanager.Fetch(lines)
t.check(trains_now.GetNumberOfPoints() > 0, "no train runs at %s" % time_cfg["start"])
t.check(lines_now.GetNumberOfCells() > 0, "MiniBay Transit Lines made no ribbon")
t.check(names_now.GetNumberOfPoints() > 0, "no station to label")

pv_png = os.path.join(args.temp, "from_filters_pvpython.png")
simple.SaveScreenshot(pv_png, view, ImageResolution=[width, height], TransparentBackground=0)
names.Visibility = 0
pv_nl_png = os.path.join(args.temp, "from_filters_pvpython_no_labels.png")
simple.SaveScreenshot(pv_nl_png, view, ImageResolution=[width, height], TransparentBackground=0)

for key in sorted(NO_PROXY):
    print("FROM-FILTERS-MISSING %s: %s" % (key, NO_PROXY[key]))

passed, differing, mean = t.compare_doors(cli_png, pv_png, args.threshold, args.temp)
_, nl_differing, nl_mean = t.compare_doors(cli_nl_png, pv_nl_png, args.threshold, args.temp)
print("FROM-FILTERS scene=%s size=%dx%d trains=%d stations=%d vtk=%s differing=%.3f%% mean=%.3f/255"
      % (os.path.basename(scene_file), width, height, trains_now.GetNumberOfPoints(),
         names_now.GetNumberOfPoints(), "pass" if passed else "FAIL", differing, mean))
print("FROM-FILTERS scene=%s (no labels) differing=%.3f%% mean=%.3f/255"
      % (os.path.basename(scene_file), nl_differing, nl_mean))

# An empty or black picture is an error even in report-only mode.
_, _, pixels = t.png_stats(pv_png)
t.check(float(pixels.std()) > 5.0, "the picture is flat (std %.2f)" % float(pixels.std()))
if "--against-openscene" in extra:
    # The same file through minibay.scene.OpenScene (the scene reader's
    # door), in a view of its own: what the filter menu lacks against what
    # the scene section gives ParaView. Enforced at the limits given.
    from minibay.scene import OpenScene  # noqa: E402
    os_view = simple.CreateRenderView()
    os_view.ViewSize = [width, height]
    OpenScene(scene_file, view=os_view, demDirectory=args.dem_dir, size=[width, height])
    simple.Render(os_view)
    os_png = os.path.join(args.temp, "from_filters_openscene.png")
    simple.SaveScreenshot(os_png, os_view, ImageResolution=[width, height], TransparentBackground=0)
    passed, differing, mean = t.compare_doors(os_png, pv_png, args.threshold, args.temp)
    print("FROM-FILTERS-VS-OPENSCENE scene=%s vtk=%s differing=%.3f%% mean=%.3f/255"
          % (os.path.basename(scene_file), "pass" if passed else "FAIL", differing, mean))
    report_only = False
    what = "OpenScene's"
else:
    what = "minibay render's"
if report_only:
    print("FROM-FILTERS report only: limits VTK %g, %g%% of pixels, mean %g/255 not enforced"
          % (args.threshold, max_differing, max_mean))
    sys.stdout.flush()
    if gui:
        sys.exit(0)  # the GUI wrapper writes its marker and quits
    os._exit(0)
t.check(passed, "%s: the image differs from %s beyond VTK's threshold %g"
        % (scene_file, what, args.threshold))
t.check(differing <= max_differing, "%s: %.3f%% of pixels differ by more than 8/255 (limit %g%%)"
        % (scene_file, differing, max_differing))
t.check(mean <= max_mean, "%s: mean difference %.3f/255 (limit %g)" % (scene_file, mean, max_mean))
sys.stdout.flush()
if gui:
    sys.exit(0)
os._exit(0)
