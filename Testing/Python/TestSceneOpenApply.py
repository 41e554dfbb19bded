"""File > Open + Apply is enough: a scene file opened with OpenDataFile and
shown with Show + Render (what the GUI's Apply does) draws the picture
`minibay render` draws, with no macro to run.

The reader's hint gives its output the MiniBay Scene representation, which
draws each object as the scene says and sets the view's camera, sun and
background. The screenshot is compared with `minibay render --size` of the
same file by the metric of TestSceneSameness.py (minibay_pvtesting.compare_doors):
the limits are the requirements of the feature, given on the command line
(--threshold: VTK's image metric, --max-differing: percent of pixels whose
largest channel difference exceeds 8/255, --max-mean: mean absolute
difference in 1/255). Also checked: the representation type, one
sub-representation per object of the scene description, the sun as the
view's one light (off while the scene is hidden), the scene's camera
after Render, and a state file saved and loaded back drawing the same
picture with one sun. Prints one
OPEN-APPLY line with the figures.
"""
import json
import os
import sys

import minibay_pvtesting as t

extra = sys.argv[1:]


def opt(name, default):
    return extra[extra.index(name) + 1] if name in extra else default


args = t.parse_args()
scene_file = opt("--scene", "")
minibay = opt("--minibay", "")
width, height = [int(v) for v in opt("--size", "480x270").split("x")]
max_differing = float(opt("--max-differing", "1.0"))
max_mean = float(opt("--max-mean", "1.0"))
name = os.path.splitext(os.path.basename(scene_file))[0]
t.dems(args)
os.makedirs(args.temp, exist_ok=True)
cli_png = os.path.join(args.temp, "open_apply_%s_cli.png" % name)
pv_png = os.path.join(args.temp, "open_apply_%s_pvpython.png" % name)

rc, out = t.render_cli(minibay, scene_file, (width, height), cli_png, args.dem_dir)
t.check(rc == 0, "minibay render %s failed: %s" % (scene_file, out))

from paraview import simple  # noqa: E402
t.load_plugin(args, globals())
reader = simple.OpenDataFile(scene_file)
t.check(reader is not None and reader.GetXMLName() == "MiniBaySceneReader",
        "%s: OpenDataFile did not pick the MiniBay Scene reader" % scene_file)
if "--reader-view-size" in extra:
    # Text sizes and the buildings' cull follow the reader's View Size.
    reader.ViewSize = [width, height]
view = simple.GetActiveViewOrCreate("RenderView")
view.ViewSize = [width, height]
display = simple.Show(reader, view)
t.check(display.GetXMLName() == "MiniBaySceneRepresentation",
        "%s: Show gave %s, not the MiniBay Scene representation" % (scene_file, display.GetXMLName()))
simple.Render(view)
simple.SaveScreenshot(pv_png, view, ImageResolution=[width, height], TransparentBackground=0)

desc = json.loads(display.SceneDescription)
# The view holds the scene representation and one sub-representation per object.
objects = view.GetClientSideObject().GetNumberOfRepresentations() - 1
t.check(objects == len(desc["objects"]) and objects > 0,
        "%s: %d sub-representations for %d objects" % (scene_file, objects, len(desc["objects"])))
lights = view.AdditionalLights
t.check(len(lights) == 1 and view.UseLight == 0,
        "%s: the view has %d additional lights (light kit %d), not the sun alone"
        % (scene_file, len(lights), view.UseLight))
sun = desc["sun"]
t.check(all(abs(a - b) < 1e-9 for a, b in zip(lights[0].Position, sun["direction"])),
        "%s: the light is not the scene's sun" % scene_file)
cam = desc["camera"]
for prop, key in (("CameraPosition", "position"), ("CameraFocalPoint", "focalPoint")):
    got = view.GetPropertyValue(prop)
    t.check(all(abs(a - b) < 1e-6 * (1 + abs(b)) for a, b in zip(got, cam[key])),
            "%s: %s %s after Render, the scene's is %s" % (scene_file, prop, list(got), cam[key]))

# The sun shines while the scene is shown: hidden, its light is off.
def sun_on():
    return lights[0].SMProxy.GetProperty("LightSwitch").GetElement(0) == 1


simple.Hide(reader, view)
t.check(not sun_on(), "%s: the sun stays on with the scene hidden" % scene_file)
simple.Show(reader, view)
t.check(sun_on() and len(view.AdditionalLights) == 1,
        "%s: showing the scene again did not bring back its one sun" % scene_file)

passed, differing, mean = t.compare_doors(cli_png, pv_png, args.threshold, args.temp)
print("OPEN-APPLY scene=%s size=%dx%d objects=%d vtk=%s differing=%.3f%% mean=%.3f/255"
      % (os.path.basename(scene_file), width, height, objects, "pass" if passed else "FAIL",
         differing, mean))
t.check(passed, "%s: the image differs from minibay render's beyond VTK's threshold %g"
        % (scene_file, args.threshold))
t.check(differing <= max_differing, "%s: %.3f%% of pixels differ by more than 8/255 (limit %g%%)"
        % (scene_file, differing, max_differing))
t.check(mean <= max_mean, "%s: mean difference %.3f/255 (limit %g)" % (scene_file, mean, max_mean))

# A state file brings the view back as it was: the same picture, one sun.
state = os.path.join(args.temp, "open_apply_%s.pvsm" % name)
simple.SaveState(state)
simple.ResetSession()
t.load_plugin(args, globals())
simple.LoadState(state)
view = simple.GetActiveViewOrCreate("RenderView")
view.ViewSize = [width, height]
source = list(simple.GetSources().values())[0]
t.check(simple.GetDisplayProperties(source, view).GetXMLName() == "MiniBaySceneRepresentation"
        and len(view.AdditionalLights) == 1,
        "%s: the state came back with %d lights" % (scene_file, len(view.AdditionalLights)))
simple.Render(view)
state_png = os.path.join(args.temp, "open_apply_%s_state.png" % name)
simple.SaveScreenshot(state_png, view, ImageResolution=[width, height], TransparentBackground=0)
_, state_differing, state_mean = t.compare_doors(pv_png, state_png, args.threshold, args.temp)
t.check(state_differing == 0.0, "%s: the reloaded state draws %.3f%% of the pixels differently"
        % (scene_file, state_differing))
os._exit(0)
