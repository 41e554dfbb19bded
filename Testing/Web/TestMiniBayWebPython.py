# SPDX-License-Identifier: BSD-3-Clause
"""The web exporter from pvpython (minibay.MiniBayWeb): a scene without a
world is refused with its one-line message; the downtown scene's root tiles
(MaxZoom 12) export to a tileset that names them; MaxZoom 11 is refused; a
second export (one root's box) replaces the first whole. Skips (125)
without the world's data."""
import json
import os
import shutil
import sys

from minibay.MiniBayWeb import vtkMiniBayWebExporter
from vtkmodules.vtkCommonCore import vtkObject

vtkObject.GlobalWarningDisplayOff()
source = os.environ["MINIBAY_SOURCE_DIR"]
out = os.path.join(os.environ.get("MINIBAY_TEST_TEMP_DIR", "/tmp"), "web", "python")
shutil.rmtree(out, ignore_errors=True)

e = vtkMiniBayWebExporter()
e.SetSceneFile(os.path.join(source, "Testing/Web/noworld.json"))
e.SetOutputDirectory(out)
if e.Write() or "no world section" not in e.GetErrorMessage() or os.path.exists(out):
    sys.exit("a scene without a world was not refused: " + e.GetErrorMessage())

data = [os.path.join(os.environ.get("MINIBAY_SRTM_DIR", ""), "N37W123.hgt"),
        os.path.join(os.environ.get("MINIBAY_DEM_DIR", ""), "sf_north.dem")]
if not all(os.path.isfile(f) for f in data):
    print("world data not found (MINIBAY_SRTM_DIR, MINIBAY_DEM_DIR); skipping")
    sys.exit(125)
e.SetSceneFile(os.path.join(source, "Testing/Web/downtown.json"))
e.SetMaxZoom(12)
if not e.Write():
    sys.exit("export failed: " + e.GetErrorMessage())
with open(os.path.join(out, "tileset.json")) as f:
    tileset = json.load(f)
uris = [c["content"]["uri"] for c in tileset["root"]["children"]]
print(e.GetNumberOfTiles(), "tiles:", uris, "%.1f MiB" % (e.GetNumberOfBytes() / 2**20))
if e.GetNumberOfTiles() != len(uris) or not all(u.startswith("tiles/12/") for u in uris):
    sys.exit("expected only the z12 roots, got %s" % uris)
if not all(os.path.isfile(os.path.join(out, u)) for u in uris):
    sys.exit("a tile's content is missing")

# Coarser than the roots: refused, naming MaxZoom; the first export stays.
e.SetMaxZoom(11)
if e.Write() or "MaxZoom: 11 is coarser than the world's root tiles (zoom 12)" not in e.GetErrorMessage():
    sys.exit("MaxZoom 11 was not refused: " + e.GetErrorMessage())
if not os.path.isfile(os.path.join(out, uris[0])):
    sys.exit("a refused export touched the earlier one")
# A second export (one root's box) replaces the first whole, leaving no
# temporary or old folder beside it.
e.SetMaxZoom(12)
e.SetLonLatBox(-122.42, 37.80, -122.41, 37.81)
if not e.Write():
    sys.exit("second export failed: " + e.GetErrorMessage())
parent = os.path.dirname(out)
left = [n for n in os.listdir(parent) if n.startswith(".python")]
with open(os.path.join(out, "tileset.json")) as f:
    second = [c["content"]["uri"] for c in json.load(f)["root"]["children"]]
stale = [u for u in uris if u not in second and os.path.exists(os.path.join(out, u))]
if left or len(second) != 1 or stale:
    sys.exit("the second export did not replace the first: left %s, roots %s, stale %s" % (left, second, stale))
print("replaced by", second)
