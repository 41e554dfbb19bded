# SPDX-License-Identifier: BSD-3-Clause
"""The web exporter from pvpython (minibay.MiniBayWeb): a scene without a
world is refused with its one-line message; the downtown scene's root tiles
(MaxZoom 12) export to a tileset that names them. Skips (125) without the
world's data."""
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
