"""The MiniBay terrain's own colors in pvpython: the TerrainColors array on
the source's output (water blue on a water post, the tint on land), shown by
default when the terrain is drawn as "Stylized Surface" (not the Elevation
colormap that Show picks), against its baseline; Terrain Colors off gives
the Color By coloring back, and Generate Terrain Colors off drops the array."""
import os

import numpy as np
from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403

import minibay_pvtesting as T

args = T.parse_args()
dem_files = T.dems(args)
T.load_plugin(args, globals())

terrain = MiniBayTerrain(FileNames=dem_files)
terrain.UpdatePipeline()
T.check(terrain.GenerateTerrainColors == 1, "GenerateTerrainColors default %s" % terrain.GenerateTerrainColors)
info = terrain.PointData.GetArray("TerrainColors")
T.check(info is not None and info.GetNumberOfComponents() == 3, "terrain lacks an RGB TerrainColors array")

# The colors at a water post and at the highest land post.
mesh = servermanager.Fetch(terrain)
from vtkmodules.util.numpy_support import vtk_to_numpy
colors = vtk_to_numpy(mesh.GetPointData().GetArray("TerrainColors"))
water = vtk_to_numpy(mesh.GetPointData().GetArray("Water"))
elevation = vtk_to_numpy(mesh.GetPointData().GetArray("Elevation"))
w = int(np.argmax(water > 0))
T.check(water[w] > 0 and list(colors[w]) == [43, 99, 148], "water post color %s" % list(colors[w]))
top = int(np.argmax(np.where(water > 0, -1.0, elevation)))
T.check(elevation[top] >= 400.0 and list(colors[top]) == [173, 163, 148],
        "highest post (%.1f m) color %s" % (elevation[top], list(colors[top])))


def stylized_view():
    view = T.plain_view((400, 300))
    display = Show(terrain, view)
    display.SetRepresentationType("Stylized Surface")
    view.CameraFocalPoint = [-92.3, 2.0, 0.0]
    view.CameraPosition = [-92.3 + 17000.0, 2.0 - 9000.0, 11000.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraViewAngle = 30.0
    Render(view)
    return view, display


def grab(view, name):
    Render(view)
    png = os.path.join(args.temp, name + ".png")
    SaveScreenshot(png, view, ImageResolution=[400, 300])
    _, _, pixels = T.png_stats(png)
    return png, pixels.astype(int)


# Stylized Surface: the tint by default, whatever Show picked for Color By.
view, display = stylized_view()
T.check(display.UseTerrainColors == 1, "Terrain Colors default %s" % display.UseTerrainColors)
T.check(display.ColorArrayName[1] == "Elevation", "Show colored by %s" % list(display.ColorArrayName))
png, tinted = grab(view, "TestPluginTerrainStylized")
sky = np.array([int(round(255 * c)) for c in (0.55, 0.7, 0.9)])
ground = np.abs(tinted - sky).sum(axis=2) > 12
r, g, b = tinted[:, :, 0], tinted[:, :, 1], tinted[:, :, 2]
# the land tint is green over tan; the bay blue, darker than the sky
green = ((g > r) & (g > b) & ground).sum() / max(ground.sum(), 1)
bay = ((b > g + 20) & ground).sum() / max(ground.sum(), 1)
print("ground %.3f of the image: %.3f green, %.3f bay" % (ground.mean(), green, bay))
T.check(ground.mean() > 0.1, "the terrain covers %.3f of the image" % ground.mean())
T.check(green > 0.4, "too little of the land tint (%.3f of the terrain green)" % green)
T.check(bay > 0.1, "no water color (%.3f of the terrain)" % bay)
T.check(T.compare_png(args, png, "TestPluginTerrainStylized"), "stylized terrain differs from its baseline")

# Terrain Colors off: Color By (Elevation, the default colormap) again.
display.UseTerrainColors = 0
_, mapped = grab(view, "TestPluginTerrainStylizedMapped")
diff = np.abs(mapped - tinted)[ground].mean()
print("Terrain Colors off: mean difference %.1f on the terrain" % diff)
T.check(diff > 20.0, "Terrain Colors off changed little (mean difference %.1f)" % diff)
mb = mapped[:, :, 2][ground].mean()
T.check(mb > tinted[:, :, 2][ground].mean() + 20, "Color By's blue colormap not back (blue %.0f)" % mb)

# Generate Terrain Colors off: no array, nothing to show but Color By.
terrain.GenerateTerrainColors = 0
terrain.UpdatePipeline()
T.check(terrain.PointData.GetArray("TerrainColors") is None, "TerrainColors still made when off")
print("TestPluginTerrainColors passed")
