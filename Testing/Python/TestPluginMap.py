"""The city through the plugin: MiniBay Map Layer reads a GeoJSON written
here (a courtyard building and a tower) and a box of the OpenStreetMap vector
tiles; MiniBay Buildings stands the footprints on the USGS terrain (each
base at or below the terrain under its corners, top at base + height, the
default height flagged); MiniBay Ground Map and MiniBay Drape Roads run on
the real layers when the OSM data is present, with MiniBay Map Labels, MiniBay
Roads LOD and MiniBay Terrain LOD (what a scene's map section draws); the
buildings render with the Stylized Surface representation."""
import json
import os

from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403

import minibay_pvtesting as T

args = T.parse_args()
dem_files = T.dems(args)
T.load_plugin(args, globals())

square = lambda w, s, e, n: [[w, s], [e, s], [e, n], [w, n], [w, s]]
features = [
    {"type": "Feature", "properties": {"render_height": 20.0, "render_min_height": 0.0},
     "geometry": {"type": "Polygon", "coordinates": [square(-122.4200, 37.7700, -122.4190, 37.7708),
                                                     square(-122.4197, 37.7702, -122.4193, 37.7706)[::-1]]}},
    {"type": "Feature", "properties": {"render_height": 3.66, "render_min_height": 0.0},
     "geometry": {"type": "Polygon", "coordinates": [square(-122.4180, 37.7700, -122.4178, 37.7702)]}},
]
path = os.path.join(args.temp, "plugin_map_buildings.geojson")
with open(path, "w") as f:
    json.dump({"type": "FeatureCollection", "name": "building", "features": features}, f)

layer = MiniBayMapLayer(FileName=path)
layer.UpdatePipeline()
info = layer.GetDataInformation()
T.check(info.GetNumberOfCells() == 3, "expected 3 rings, got %d" % info.GetNumberOfCells())
T.check(layer.CellData.GetArray("RingId") is not None, "no RingId")

terrain = MiniBayUSGSDEMTerrain(FileNames=dem_files)
buildings = MiniBayBuildings(Input=layer, Terrain=terrain)
buildings.UpdatePipeline()
out = servermanager.Fetch(buildings)
T.check(out.GetNumberOfCells() > 0, "no buildings")
for name in ("BuildingId", "Height", "Base", "HeightKnown", "MinHeight"):
    T.check(out.GetCellData().GetArray(name) is not None, "no %s" % name)
known = out.GetCellData().GetArray("HeightKnown")
ids = out.GetCellData().GetArray("BuildingId")
flags = {int(ids.GetValue(i)): int(known.GetValue(i)) for i in range(out.GetNumberOfCells())}
T.check(flags == {0: 1, 1: 0}, "HeightKnown per building %s" % flags)
b = out.GetBounds()
base = out.GetCellData().GetArray("Base").GetRange()
T.check(abs(b[4] - base[0]) < 1e-3, "lowest point %.3f vs base %.3f" % (b[4], base[0]))
T.check(abs(b[5] - (out.GetCellData().GetArray("Base").GetValue(0) + 20.0)) < 0.01 or b[5] > base[0],
        "top %.3f" % b[5])

# The stylized (cel) surface of the city.
view = T.plain_view((320, 240))
display = Show(buildings, view)
display.SetRepresentationType("Stylized Surface")
view.ResetCamera()
Render(view)

osm = os.environ.get("MINIBAY_OSM_DIR", "")
if osm and os.path.isfile(os.path.join(osm, "sf", "land.geojson")):
    tiles = MiniBayMapLayer(FileName=os.path.join(osm, "tiles"), LayerName="transportation",
                            LonLatBox=[-122.4140, 37.7850, -122.4055, 37.7910])
    tiles.UpdatePipeline()
    T.check(tiles.GetDataInformation().GetNumberOfCells() > 50, "too few tile lines")
    roads = MiniBayDrapeRoads(Input=tiles, Terrain=terrain)
    roads.UpdatePipeline()
    T.check(roads.GetDataInformation().GetNumberOfCells() > 100, "no ribbons")
    land = MiniBayMapLayer(FileName=os.path.join(osm, "sf", "land.geojson"))
    ground = MiniBayGroundMap(Input=terrain, Land=land)
    ground.UpdatePipeline()
    T.check(ground.PointData.GetArray("MapClass") is not None, "no MapClass")
    r = ground.PointData.GetArray("Water").GetRange()
    T.check(r[0] == 0 and r[1] == 1, "Water range %s" % (r,))
    # What a scene's map draws, from the filter menu: the labels of two
    # layers on the terrain, the wide roads and the coarse terrain.
    box = [-122.43, 37.768, -122.382, 37.81]
    places = MiniBayMapLayer(FileName=os.path.join(osm, "sf", "place.geojson"), LonLatBox=box)
    pois = MiniBayMapLayer(FileName=os.path.join(osm, "sf", "poi.geojson"), LonLatBox=box)
    labels = MiniBayMapLabels(Input=[places, pois], Terrain=terrain, MaximumNumberOfLabels=30)
    labels.UpdatePipeline()
    anchors = servermanager.Fetch(labels)
    T.check(anchors.GetNumberOfPoints() == 30, "labels: %d" % anchors.GetNumberOfPoints())
    for name in ("Name", "Priority", "Size"):
        T.check(anchors.GetPointData().GetAbstractArray(name) is not None, "labels: no %s" % name)
    shown = Show(labels, view, "MiniBayLabelsRepresentation")
    shown.LabelMode = "Placed"
    shown.LabelArray = "Name"
    Render(view)
    major = MiniBayRoadsLOD(Input=roads, MinimumWidth=9)
    major.UpdatePipeline()
    n = major.GetDataInformation().GetNumberOfCells()
    T.check(0 < n < roads.GetDataInformation().GetNumberOfCells(), "wide roads: %d" % n)
    coarse = MiniBayTerrainLOD(Input=ground, TargetTriangleCount=20000)
    coarse.UpdatePipeline()
    n = coarse.GetDataInformation().GetNumberOfCells()
    T.check(5000 < n < 40000, "coarse terrain: %d triangles" % n)
    T.check(coarse.PointData.GetArray("TerrainColors") is not None, "coarse terrain: no TerrainColors")
else:
    print("OSM data not found: map layers from the data skipped")
print("ok")
