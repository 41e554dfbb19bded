"""The MiniBay Scene representation proxy's view settings
(vtkSMMiniBaySceneRepresentationProxy): all or nothing, parsed once.

A scene file's description is built by the reader from a scene it has
checked, so an unusable camera, sun or background cannot come from a file:
this test gives the proxy its description directly (its SceneDescription
property; without an input the proxy copies none over it) and adds it to a
render view, the path Show takes, which applies the settings to the view.

- A good description sets the view: its camera, the gradient background,
  the sun as the one light, no light kit, no orientation axes.
- A description with one unusable field (a fine camera but a sun intensity
  that is text, a sun direction of two numbers, a camera view up of zeros,
  a missing background) leaves every one of those view properties as it
  was, adds no light, and reports one error naming the field.
- Through the reader (Testing/Data/Input/scenes/small.json with one object,
  ObjectName, when the DEMs are there): renders and pushes after the first
  parse no description again, and Reset Camera returns to the scene's camera.
"""
import copy
import json
import os
import re

from paraview import servermanager as sm
from paraview import simple
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow

import minibay_pvtesting as t

args = t.parse_args()
t.load_plugin(args, globals())
source_dir = os.environ.get("MINIBAY_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))

GOOD = {
    "camera": {"position": [100.0, -2000.0, 800.0], "focalPoint": [0.0, 500.0, 0.0],
               "viewUp": [0.0, 0.0, 1.0], "viewAngle": 40.0, "parallel": False,
               "parallelScale": 1.0},
    "sun": {"direction": [0.3, -0.4, 0.866], "color": [1.0, 0.95, 0.9], "intensity": 1.2},
    "background": {"top": [0.2, 0.3, 0.8], "bottom": [0.9, 0.8, 0.7]},
    "objects": [], "decorations": [],
}
# The view properties the proxy sets; each must keep its value when the description is bad.
WATCHED = ("CameraPosition", "CameraFocalPoint", "CameraViewUp", "CameraViewAngle",
           "CameraParallelProjection", "Background", "Background2", "BackgroundColorMode",
           "UseColorPaletteForBackground", "UseLight", "KeyLightIntensity",
           "OrientationAxesVisibility", "DepthPeeling")



def snapshot(view):
    values = {name: view.GetPropertyValue(name) for name in WATCHED}
    values = {k: (list(v) if hasattr(v, "__len__") else v) for k, v in values.items()}
    values["lights"] = len(view.AdditionalLights)
    return values


def show_description(description):
    """A fresh view, its properties before, the proxy with `description` added, after."""
    view = simple.CreateRenderView()
    view.ViewSize = [160, 120]
    before = snapshot(view)
    rep = sm.rendering.MiniBaySceneRepresentation()
    rep.SceneDescription = json.dumps(description)
    # pvpython's own prints go through the output window too: capture only while adding.
    errors = vtkStringOutputWindow()
    console = vtkOutputWindow.GetInstance()  # the Python reference keeps it
    vtkOutputWindow.SetInstance(errors)
    try:
        view.Representations.append(rep)
    finally:
        vtkOutputWindow.SetInstance(console)
    return view, rep, before, snapshot(view), errors.GetOutput()


def close(view, rep):
    view.Representations.remove(rep)
    simple.Delete(view)


def near(a, b):
    """Equal to 1e-9 relative: the description's numbers, copied."""
    return len(a) == len(b) and all(abs(x - y) <= 1e-9 * (1 + abs(y)) for x, y in zip(a, b))


# A good description sets the view.
view, rep, before, after, log = show_description(GOOD)
t.check("ERR" not in log and "rror" not in log, "a good description reported: %s" % log.strip())
t.check(near(after["CameraPosition"], GOOD["camera"]["position"]) and
        near(after["CameraFocalPoint"], GOOD["camera"]["focalPoint"]),
        "a good description did not set the camera: %s" % after["CameraPosition"])
t.check(near(after["Background"], GOOD["background"]["bottom"]) and
        near(after["Background2"], GOOD["background"]["top"]),
        "a good description did not set the background: %s %s" % (after["Background"], after["Background2"]))
t.check(after["lights"] == 1 and after["UseLight"] == 0 and after["OrientationAxesVisibility"] == 0,
        "a good description: %d lights, light kit %d, axes %d"
        % (after["lights"], after["UseLight"], after["OrientationAxesVisibility"]))
t.check(near(list(view.AdditionalLights[0].Position), GOOD["sun"]["direction"]),
        "the light is not the description's sun")
close(view, rep)


def bad(path, value):
    """GOOD with the field at `path` (keys) replaced by value, or removed when None."""
    d = copy.deepcopy(GOOD)
    node = d
    for key in path[:-1]:
        node = node[key]
    if value is None:
        del node[path[-1]]
    else:
        node[path[-1]] = value
    return d


cases = [
    ("sun.intensity", bad(("sun", "intensity"), "bright")),
    ("sun.direction", bad(("sun", "direction"), [0.0, 1.0])),
    ("camera.viewUp", bad(("camera", "viewUp"), [0.0, 0.0, 0.0])),
    ("background", bad(("background",), None)),
]
for field, description in cases:
    view, rep, before, after, log = show_description(description)
    changed = [k for k in before if before[k] != after[k]]
    t.check(not changed, "a bad %s changed the view's %s" % (field, ", ".join(changed)))
    reports = [line for line in log.splitlines() if "MiniBay Scene:" in line]
    t.check(len(reports) == 1 and field in reports[0],
            "a bad %s: %d reports naming it (%s)" % (field, len(reports), log.strip()))
    close(view, rep)
print("bad descriptions leave the view as it was")


def parsed(rep):
    m = re.search(r"Descriptions parsed[^:]*: (\d+)", str(rep.SMProxy))
    t.check(m is not None, "the proxy prints no count of parsed descriptions")
    return int(m.group(1))


# Through the reader: one object of a scene; pushes and renders do not parse again.
if args.dem_dir and os.path.isfile(os.path.join(args.dem_dir, "sf_north.dem")):
    scene_file = os.path.join(source_dir, "Testing", "Data", "Input", "scenes", "small.json")
    reader = simple.OpenDataFile(scene_file)
    t.check(reader is not None and reader.GetXMLName() == "MiniBaySceneReader",
            "%s: OpenDataFile did not pick the MiniBay Scene reader" % scene_file)
    reader.DEMDirectory = args.dem_dir
    reader.ObjectName = "terrain"
    view = simple.CreateRenderView()
    view.ViewSize = [160, 120]
    display = simple.Show(reader, view)
    t.check(display.GetXMLName() == "MiniBaySceneRepresentation",
            "Show gave %s, not the MiniBay Scene representation" % display.GetXMLName())
    simple.Render(view)
    desc = json.loads(display.SceneDescription)
    t.check([o["id"] for o in desc["objects"]] == ["terrain"], "ObjectName did not keep the terrain alone")
    first = parsed(display)
    print("descriptions parsed after the first render: %d" % first)
    for _ in range(3):
        display.Visibility = 1
        display.UpdateVTKObjects()
        simple.Render(view)
    t.check(parsed(display) == first, "pushes and renders parsed the description %d more times"
            % (parsed(display) - first))
    # Reset Camera returns to the scene's camera (the settings kept from the first parse).
    view.CameraPosition = [0.0, 0.0, 50000.0]
    simple.ResetCamera(view)
    simple.Render(view)
    t.check(near(list(view.CameraPosition), desc["camera"]["position"]),
            "Reset Camera went to %s, not the scene's camera" % list(view.CameraPosition))
    t.check(parsed(display) == first, "Reset Camera parsed the description again")
else:
    print("the reader part skipped: USGS DEMs not found in '%s'" % args.dem_dir)
print("TestSceneRepresentationProxy passed")
