"""MiniBay World in pvpython: the whole-Bay world's tiles chosen for one
camera (SRTM N37W123 and the two USGS quads of San Francisco, a small box
around the city, 320x180 pixels). From 20 km up the output has a Ground
block inside the box (its TerrainColors kept) and empty Buildings and Roads
(no tile folder); a camera 5x closer draws deeper tiles; a missing terrain
file, no terrain file and an empty view size fail with one line naming
them. Skips (125) without the data."""
import os

from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403

import minibay_pvtesting as T

args = T.parse_args()
srtm = os.path.join(os.environ.get("MINIBAY_SRTM_DIR", ""), "N37W123.hgt")
if not os.path.isfile(srtm):
    print("SKIP: SRTM tile not found: %s (set MINIBAY_SRTM_DIR)" % srtm)
    raise SystemExit(125)
dem_files = T.dems(args)

T.load_plugin(args, globals())
T.check("MiniBayWorld" in globals(), "proxy MiniBayWorld missing after LoadPlugin")

BOX = [-122.52, 37.70, -122.35, 37.83]   # west, south, east, north
ORIGIN = [-122.4375, 37.75, 0.0]
world = MiniBayWorld(TerrainFiles=[srtm] + dem_files, LonLatBox=BOX, ViewSize=[320, 180],
                     NumberOfThreads=2)
T.check(world.MaxScreenError == 2.0, "MaxScreenError default %g" % world.MaxScreenError)
T.check(list(world.Origin) == ORIGIN, "Origin default %s" % list(world.Origin))
world.CameraPosition = [0.0, 0.0, 20000.0]   # 20 km above the city, looking down, north up
world.CameraFocalPoint = [0.0, 0.0, 0.0]
world.CameraViewUp = [0.0, 1.0, 0.0]


def snapshot():
    world.UpdatePipeline()
    world.UpdatePropertyInformation()
    blocks = servermanager.Fetch(world)
    return (blocks, world.SMProxy.GetProperty("NumberOfDrawnTiles").GetElement(0),
            world.SMProxy.GetProperty("DeepestDrawnZoom").GetElement(0))


blocks, far_tiles, far_zoom = snapshot()
T.check(blocks is not None and blocks.GetNumberOfBlocks() == 3, "the output is not three blocks")
names = [blocks.GetMetaData(i).Get(blocks.NAME()) for i in range(3)]
T.check(names == ["Ground", "Buildings", "Roads"], "block names %s" % names)
ground = blocks.GetBlock(0)
T.check(ground.GetNumberOfCells() > 1000, "Ground has %d cells" % ground.GetNumberOfCells())
T.check(ground.GetPointData().GetArray("TerrainColors") is not None, "Ground lacks TerrainColors")
T.check(ground.GetFieldData().GetArray("MiniBayFrameOrigin") is not None, "Ground lacks the frame")
T.check(blocks.GetBlock(1).GetNumberOfCells() == 0 and blocks.GetBlock(2).GetNumberOfCells() == 0,
        "Buildings or Roads drawn without a tile folder")

# Within the box: the world's tiles are the Web Mercator tiles over it, the
# roots those of the deepest zoom at which at most 4 x 4 cover it
# (MiniBayWorldLayout); the ground spans the box and stays inside the roots'
# union, to 200 m (the scene frame's tangent plane against Mercator lines).
import math
from minibay.MiniBayCore import vtkMiniBayFrame


def tile_x(lon, z):
    return int(math.floor((lon + 180.0) / 360.0 * 2 ** z))


def tile_y(lat, z):
    s = math.log(math.tan(math.radians(lat)) + 1.0 / math.cos(math.radians(lat)))
    return int(math.floor((1.0 - s / math.pi) / 2.0 * 2 ** z))


def tile_lon(x, z):
    return x / 2.0 ** z * 360.0 - 180.0


def tile_lat(y, z):
    return math.degrees(math.atan(math.sinh(math.pi * (1.0 - 2.0 * y / 2.0 ** z))))


def scene_extent(west, south, east, north):
    xs, ys = [], []
    for lon in (west, east):
        for lat in (south, north):
            xyz = [0.0] * 3
            vtkMiniBayFrame.GeographicToScene(ORIGIN, [lon, lat, 0.0], xyz)
            xs.append(xyz[0])
            ys.append(xyz[1])
    return min(xs), max(xs), min(ys), max(ys)


root = max(z for z in range(0, 17)
           if tile_x(BOX[2], z) - tile_x(BOX[0], z) < 4 and tile_y(BOX[1], z) - tile_y(BOX[3], z) < 4)
roots = (tile_lon(tile_x(BOX[0], root), root), tile_lat(tile_y(BOX[1], root) + 1, root),
         tile_lon(tile_x(BOX[2], root) + 1, root), tile_lat(tile_y(BOX[3], root), root))
inner = scene_extent(*BOX)
outer = scene_extent(*roots)
b = ground.GetBounds()
TOL = 200.0
T.check(b[0] > outer[0] - TOL and b[1] < outer[1] + TOL and b[2] > outer[2] - TOL and b[3] < outer[3] + TOL,
        "Ground bounds %s outside the root tiles over the box %s (z%d) by more than %g m"
        % (b[:4], outer, root, TOL))
T.check(b[0] < inner[0] + TOL and b[1] > inner[1] - TOL and b[2] < inner[2] + TOL and b[3] > inner[3] - TOL,
        "Ground bounds %s do not span the box %s" % (b[:4], inner))
print("far: %d tiles, deepest z%d, %d ground cells, bounds %s" % (far_tiles, far_zoom,
      ground.GetNumberOfCells(), [round(v) for v in b]))



def density(data):
    """Ground cells per square kilometre of the ground's footprint."""
    d = data.GetBounds()
    return data.GetNumberOfCells() / max((d[1] - d[0]) * (d[3] - d[2]) * 1e-6, 1e-9)


# 5x closer: deeper tiles under the camera (fewer of them: the view covers
# 1/25 of the ground). One level deeper is 4x the cells per area; at least
# 2x the far view's density is asked.
far_density = density(ground)
world.CameraPosition = [0.0, 0.0, 4000.0]
blocks, near_tiles, near_zoom = snapshot()
near_density = density(blocks.GetBlock(0))
print("near: %d tiles, deepest z%d, %d ground cells; %.0f against %.0f cells per km2" % (
      near_tiles, near_zoom, blocks.GetBlock(0).GetNumberOfCells(), near_density, far_density))
T.check(near_zoom > far_zoom, "5x closer: deepest zoom z%d, not deeper than z%d" % (near_zoom, far_zoom))
T.check(near_density > 2.0 * far_density, "5x closer: %.0f ground cells per km2, not 2x the far view's %.0f"
        % (near_density, far_density))
# Back to the far view: the same tiles again (from the tile cache).
world.CameraPosition = [0.0, 0.0, 20000.0]
again, again_tiles, again_zoom = snapshot()
T.check((again_tiles, again_zoom, again.GetBlock(0).GetNumberOfCells()) ==
        (far_tiles, far_zoom, ground.GetNumberOfCells()), "the far view again differs")

# Errors: one line naming what is wrong, no data, the session goes on.
missing = os.path.join(args.temp, "world_missing_N99W999.hgt")
if os.path.exists(missing):
    os.remove(missing)
cases = [("missing file", dict(TerrainFiles=[missing]), os.path.basename(missing)),
         ("no terrain file", dict(), "TerrainFiles"),
         ("empty view size", dict(TerrainFiles=[srtm], ViewSize=[0, 180]), "ViewSize")]
for what, props, named in cases:
    bad = MiniBayWorld(LonLatBox=BOX, **props)
    with T.CapturedStderr(os.path.join(args.temp, "plugin_world_%s.txt" % what.replace(" ", "_"))) as err:
        bad.UpdatePipeline()
    own = [l for l in err.text.splitlines() if "ERR" in l and "vtkMiniBayWorldSource (" in l
           and "returned failure" not in l]
    T.check(len(own) == 1, "%s: %d error lines of the source, not one:\n%s" % (what, len(own), err.text))
    T.check("vtkMiniBayWorld (" not in err.text, "%s: the world's own error shown too" % what)
    T.check(named in err.text, "%s: the error does not name %s:\n%s" % (what, named, err.text))
    T.check(bad.GetDataInformation().GetNumberOfCells() == 0, "%s: produced data" % what)
    Delete(bad)

print("TestPluginWorld passed")
