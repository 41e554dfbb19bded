"""The MiniBay plugin in pvpython: terrain reader and source, geolocate and its
inverse, a rendered terrain against its baseline, and a .pvsm state saved and
loaded back. Loading the plugin twice must be harmless."""
import os

from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403

import minibay_pvtesting as T

args = T.parse_args()
dem_files = T.dems(args)

T.load_plugin(args, globals())
T.load_plugin(args, globals())  # a second load must change nothing and report no error

# Every proxy of this piece exists.
for name in ("MiniBayUSGSDEMTerrain", "MiniBayTerrain", "MiniBayGeolocate",
             "MiniBayGeolocateInverse"):
    T.check(name in globals(), "proxy %s missing after LoadPlugin" % name)

# File > Open offers our reader for .dem files (its ReaderFactory hint; asking
# the factory itself would import every Python reader of this ParaView).
pxm = servermanager.vtkSMProxyManager.GetProxyManager().GetActiveSessionProxyManager()
prototype = pxm.GetPrototypeProxy("sources", "MiniBayTerrainReader")
hint = prototype.GetHints().FindNestedElementByName("ReaderFactory") if prototype.GetHints() else None
T.check(hint is not None and hint.GetAttribute("extensions") == "dem", "no .dem reader factory hint")

terrain = MiniBayUSGSDEMTerrain(FileNames=dem_files)
T.check(list(terrain.Origin) == [-122.4375, 37.75, 0.0], "Origin default %s" % list(terrain.Origin))
terrain.UpdatePipeline()
info = terrain.GetDataInformation()
T.check(info.GetNumberOfPoints() > 100000, "terrain has %d points" % info.GetNumberOfPoints())
for a in ("Elevation", "Water", "Normals"):
    T.check(terrain.PointData.GetArray(a) is not None, "terrain lacks point array %s" % a)
T.check(terrain.FieldData.GetArray("MiniBayFrameOrigin") is not None, "terrain lacks the frame")
lo, hi = terrain.PointData["Elevation"].GetRange()
T.check(0.0 <= lo < 5.0 and 300.0 < hi < 500.0, "Elevation range %g..%g m" % (lo, hi))
terrain.UpdatePropertyInformation()
T.check(terrain.SMProxy.GetProperty("SharedPosts").GetElement(0) >= 0, "SharedPosts not reported")

# The source proxy gives the same terrain.
source = MiniBayTerrain(FileNames=dem_files)
source.UpdatePipeline()
T.check(source.GetDataInformation().GetNumberOfPoints() == info.GetNumberOfPoints(),
        "source and reader disagree")
Delete(source)

# Geolocate and its inverse: a lon/lat line round-trips within 1e-9 degree and
# lands where vtkMiniBayFrame puts it.
line = Line(Point1=[-122.47, 37.70, 0.0], Point2=[-122.39, 37.80, 300.0], Resolution=8)
geo = MiniBayGeolocate(Input=line)
back = MiniBayGeolocateInverse(Input=geo)
lla = servermanager.Fetch(line)
xyz = servermanager.Fetch(geo)
out = servermanager.Fetch(back)
T.check(xyz.GetNumberOfPoints() == 9 and out.GetNumberOfPoints() == 9, "geolocate lost points")
T.check(xyz.GetFieldData().GetArray("MiniBayFrameOrigin") is not None, "geolocate output lacks the frame")
from minibay.MiniBayCore import vtkMiniBayFrame
origin = [-122.4375, 37.75, 0.0]
for i in range(9):
    p, q, r = lla.GetPoint(i), xyz.GetPoint(i), out.GetPoint(i)
    ref = [0.0, 0.0, 0.0]
    vtkMiniBayFrame.GeographicToScene(origin, p, ref)
    T.check(max(abs(a - b) for a, b in zip(q, ref)) < 1e-3, "point %d at %s, expected %s" % (i, q, ref))
    # the Line source's points are float: compare with their own float values
    T.check(max(abs(a - b) for a, b in zip(p[:2], r[:2])) < 1e-9 and abs(p[2] - r[2]) < 1e-6,
            "round trip of point %d: %s -> %s" % (i, p, r))

# Render: the terrain colored by elevation, the geolocated line above it.
view = T.terrain_view(terrain, geo)
png = os.path.join(args.temp, "TestPluginTerrain.png")
SaveScreenshot(png, view, ImageResolution=[400, 300])
_, _, pixels = T.png_stats(png)
sky = (abs(pixels[:, :, 0].astype(int) - 140) < 3).mean()
T.check(0.05 < sky < 0.9, "terrain covers an implausible part of the image (sky %.2f)" % sky)
T.check(T.compare_png(args, png, "TestPluginTerrain"), "terrain image differs from its baseline")

# The terrain under a cloud (Cloud Volume): the serial image that
# TestPluginParallelTerrain's 2-rank image must match.
cview = T.terrain_clouds_view(terrain, MiniBayCloud(**T.CLOUD_OVER_SF))
png3 = os.path.join(args.temp, "TestPluginTerrainClouds.png")
SaveScreenshot(png3, cview, ImageResolution=[400, 300])
_, _, cpixels = T.png_stats(png3)
# Only the cloud is bright in every channel (sky: min 140; terrain: darker).
bright = (cpixels.astype(int).min(axis=2) > 150).mean()  # measured: 0.020
T.check(bright > 0.01, "no cloud over the terrain (%.3f of the pixels bright)" % bright)
T.check(T.compare_png(args, png3, "TestPluginTerrainClouds"), "terrain and cloud image differs from its baseline")
Delete(cview)
del cview

# Save the state, reset, load it back: same pipeline, same image.
pvsm = os.path.join(args.temp, "TestPluginTerrain.pvsm")
SaveState(pvsm)
ResetSession()
T.load_plugin(args, globals())
LoadState(pvsm)
reloaded = [p for p in GetSources().values() if p.GetXMLName() == "MiniBayTerrainReader"]
T.check(len(reloaded) == 1, "the reader is not in the reloaded state: %s" % list(GetSources().keys()))
reloaded = reloaded[0]
T.check(list(reloaded.FileNames) == dem_files, "reloaded FileNames %s" % list(reloaded.FileNames))
view = GetActiveView() or GetRenderViews()[0]
view.ViewSize = [400, 300]
Render(view)
png2 = os.path.join(args.temp, "TestPluginTerrainState.png")
SaveScreenshot(png2, view, ImageResolution=[400, 300])
T.check(T.compare_png(args, png2, "TestPluginTerrain"), "reloaded state renders differently")
print("TestPluginTerrain passed")
