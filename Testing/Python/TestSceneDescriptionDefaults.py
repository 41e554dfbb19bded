"""minibay.scene takes every display value from the reader's scene
description, with no defaults of its own (a fallback of its own once set the
haze height falloff to 2000 where the reader's haze says 5e-4 per metre).

Two checks, plain Python (no ParaView): scene.py looks nothing up with a
default (no dict .get()), and its proxy setters, driven with a description
of the reader's keys, copy each value as given and fail on a missing one
instead of guessing.

    TestSceneDescriptionDefaults.py <path to Filters/Scene/scene.py>
"""
import ast
import copy
import importlib.util
import sys

path = sys.argv[1]
failures = []

# 1. No lookup with a default.
tree = ast.parse(open(path).read(), path)
for node in ast.walk(tree):
    if isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) and node.func.attr == "get":
        failures.append("%s:%d: .get() lookup (a default of its own)" % (path, node.lineno))

spec = importlib.util.spec_from_file_location("minibay_scene", path)
scene = importlib.util.module_from_spec(spec)
spec.loader.exec_module(scene)


class Proxy(object):
    """Records what is set on it, as a representation proxy would hold it."""

    def SetRepresentationType(self, kind):
        self.Representation = kind


class Simple(object):
    def ColorBy(self, rep, array):
        rep.ColorBy = array


HAZE = {"enabled": True, "density": 3e-5, "color": [0.7, 0.8, 0.9], "heightFalloff": 5e-4}
SURFACE = {
    "id": "terrain", "kind": "surface", "visible": True, "coloring": None,
    "style": {"name": "cel", "celThresholds": [0.8, 0.5, 0.2], "celFactors": [1, 0.8, 0.6, 0.4],
              "edgeThreshold": 0.3, "edgeWidth": 1.5, "edgeColor": [0, 0, 0],
              "outlineRange": [0.1, 0.2], "outlineColor": [0.1, 0.1, 0.1], "pixelSize": 4},
    "property": {"color": [0.5, 0.6, 0.7], "ambientColor": [0.2, 0.3, 0.4],
                 "specularColor": [1, 1, 0.9], "ambient": 0.15, "diffuse": 0.85, "specular": 0.05,
                 "specularPower": 12.0, "opacity": 0.9, "lighting": True,
                 "representation": "surface", "lineWidth": 2.0, "pointSize": 3.0,
                 "renderLinesAsTubes": False, "interpolation": "flat", "backfaceCulling": False,
                 "coincidentOffset": [0.0, 0.0]},
}

rep = Proxy()
scene._surface(Simple(), rep, copy.deepcopy(SURFACE), dict(HAZE))
expected = {"StyleHazeHeightFalloff": 5e-4, "StyleHazeDensity": 3e-5, "StyleHazeColor": [0.7, 0.8, 0.9],
            "DiffuseColor": [0.5, 0.6, 0.7], "AmbientColor": [0.2, 0.3, 0.4], "Ambient": 0.15,
            "Diffuse": 0.85, "Specular": 0.05, "SpecularPower": 12.0, "Opacity": 0.9,
            "LineWidth": 2.0, "PointSize": 3.0, "Interpolation": "Flat", "SurfaceStyle": "Cel"}
for name, value in expected.items():
    if getattr(rep, name, None) != value:
        failures.append("%s: %r, the description says %r" % (name, getattr(rep, name, None), value))

# A value the description lacks is an error, never a value of scene.py's own.
for where, key in [("haze", "heightFalloff"), ("haze", "density"), ("property", "ambient"),
                   ("property", "specularColor"), ("object", "coloring")]:
    obj, haze = copy.deepcopy(SURFACE), dict(HAZE)
    target = {"haze": haze, "property": obj["property"], "object": obj}[where]
    del target[key]
    try:
        scene._surface(Simple(), Proxy(), obj, haze)
        failures.append("a description without %s.%s was drawn with a default" % (where, key))
    except KeyError:
        pass

for f in failures:
    print("FAILED: " + f, file=sys.stderr)
if failures:
    sys.exit(1)
print("TestSceneDescriptionDefaults passed")
