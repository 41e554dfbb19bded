"""vtkMiniBaySceneReader through the plugin: a scene file opens as one
source per object with its representation (minibay.scene.OpenScene), the
animation takes the file's time range, a state file saves and reloads the
pipeline, and bad input gets the command line's one-line errors (file,
line:column or field path) with a failed request and no crash; a scene whose
DEMs are missing opens with the rest and a warning naming the quads."""
import json
import os

from paraview.simple import *  # noqa: F401,F403
from paraview import simple

import minibay_pvtesting as T

args = T.parse_args()
T.dems(args)
T.load_plugin(args, globals())
from minibay.scene import OpenScene  # noqa: E402
from minibay.MiniBayFilters import vtkMiniBayFrame  # noqa: E402,F401  (0.1's module name still works)

here = os.path.dirname(os.path.abspath(T.__file__))
scene_file = os.path.join(here, "..", "Data", "Input", "clouds_single.json")
os.makedirs(args.temp, exist_ok=True)

# The scene: terrain, the sea plane and a cloud, each its own source.
view = CreateRenderView()
view.ViewSize = [320, 180]
opened = OpenScene(scene_file, view=view, demDirectory=args.dem_dir)
ids = sorted(opened.Sources)
T.check(ids == ["clouds", "terrain", "terrain-1"], "objects: %s" % ids)
T.check(opened.Representations["terrain"].Representation == "Stylized Surface",
        "terrain drawn as %s" % opened.Representations["terrain"].Representation)
T.check(opened.Representations["terrain"].ColorArrayName[1] == "TerrainColors",
        "terrain colored by %s" % (opened.Representations["terrain"].ColorArrayName,))
T.check(opened.Representations["clouds"].Representation == "Cloud Volume",
        "clouds drawn as %s" % opened.Representations["clouds"].Representation)
cloud = opened.Sources["clouds"].GetDataInformation()
T.check(cloud.GetDataSetTypeAsString() == "vtkImageData" and cloud.GetNumberOfPoints() > 0,
        "the cloud is %s with %d points" % (cloud.GetDataSetTypeAsString(), cloud.GetNumberOfPoints()))
anim = GetAnimationScene()
T.check((anim.StartTime, anim.EndTime) == (0.0, 20.0),
        "animation range %s..%s, the file says 0..20" % (anim.StartTime, anim.EndTime))
T.check(opened.Light is not None and list(opened.Light.Position) == opened.Description["sun"]["direction"],
        "the view's light is not the scene's sun")
# The whole scene as one multiblock (what File > Open shows).
opened.Scene.UpdatePipeline()
info = opened.Scene.GetDataInformation()
T.check(info.GetNumberOfPoints() > 0 and info.DataInformation.GetNumberOfDataSets() == 3,
        "the scene source holds %d datasets" % info.DataInformation.GetNumberOfDataSets())

# File > Open: the .json extension picks the MiniBay Scene reader, and the
# GUI macro draws the opened scene through OpenScene.
for src in list(GetSources().values()):
    Delete(src)
opened_file = OpenDataFile(scene_file)
T.check(opened_file is not None and opened_file.GetXMLName() == "MiniBaySceneReader",
        "OpenDataFile(%s) gave %s" % (scene_file, opened_file and opened_file.GetXMLName()))
SetActiveSource(opened_file)
SetActiveView(view)
macro = os.path.join(here, "..", "..", "Filters", "Scene", "MiniBayOpenScene.py")
exec(compile(open(macro).read(), macro, "exec"), {})
names = sorted(k[0] for k in GetSources())
T.check(all(i in names for i in ids), "the macro made %s" % names)

# A state file saves and reloads it.
state = os.path.join(args.temp, "plugin_scene.pvsm")
SaveState(state)
for src in list(GetSources().values()):
    Delete(src)
LoadState(state)
names = sorted(k[0] for k in GetSources())
T.check(all(i in names for i in ids), "state file reloads %s" % names)
reloaded = FindSource("clouds")
reloaded.UpdatePipeline()
T.check(reloaded.GetDataInformation().GetNumberOfPoints() == cloud.GetNumberOfPoints(),
        "the reloaded cloud differs")

# Bad input: a syntax error names file and line:column; a bad value names the field.
broken = os.path.join(args.temp, "plugin_scene_broken.json")
with open(broken, "w") as f:
    f.write('{\n  "camera": { "fov": 40,\n}\n')
badvalue = os.path.join(args.temp, "plugin_scene_badvalue.json")
with open(badvalue, "w") as f:
    json.dump({"camera": {"eye": {"lon": -122.44, "lat": 37.72, "alt": 900},
                          "lookAt": {"lon": -122.44, "lat": 37.76, "alt": 0}, "fov": 400}}, f)
for path, expect in ((broken, "plugin_scene_broken.json:3:"), (badvalue, "camera.fov")):
    with T.CapturedStderr(path + ".txt") as err:
        reader = MiniBayScene(FileName=path)
        reader.UpdatePipeline()
    T.check("ERR" in err.text and expect in err.text,
            "%s: expected an error naming %s:\n%s" % (path, expect, err.text))
    T.check(reader.GetDataInformation().GetNumberOfPoints() == 0, "%s: data from a bad scene" % path)
    Delete(reader)
    failed = False
    try:
        OpenScene(path, view=view)
    except RuntimeError:
        failed = True
    T.check(failed, "OpenScene(%s) did not fail" % path)

# Missing DEMs: the rest opens, a warning names the quads.
with open(scene_file) as f:
    doc = json.load(f)
nodem = os.path.join(args.temp, "plugin_scene_nodem.json")
with open(nodem, "w") as f:
    json.dump(doc, f)
with T.CapturedStderr(nodem + ".txt") as err:
    reader = MiniBayScene(FileName=nodem, DEMDirectory=os.path.join(args.temp, "no-dems-here"))
    reader.UpdatePipeline()
T.check("sf_north.dem" in err.text and "sf_south.dem" in err.text,
        "missing DEMs: no warning naming the quads:\n%s" % err.text)
T.check(reader.GetDataInformation().GetNumberOfPoints() > 0, "missing DEMs: nothing opened")

# The session goes on.
sphere = Sphere()
sphere.UpdatePipeline()
T.check(sphere.GetDataInformation().GetNumberOfPoints() > 0, "session broken after bad input")
print("TestPluginScene passed")
os._exit(0)
