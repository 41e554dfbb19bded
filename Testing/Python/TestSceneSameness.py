"""One scene, two doors: `minibay render` and pvpython through the plugin
(minibay.scene.OpenScene) draw the same picture of a scene file.

Renders the scene with the command line and with pvpython at the same size
and time, then compares the two images with VTK's regression metric
(vtkTesting, threshold --threshold) and with a per-pixel statistic: the
fraction of pixels whose largest channel difference exceeds 8/255 must stay
below --max-differing (percent), and the mean absolute difference over all
channels below --max-mean (in 1/255). Prints one SAMENESS line with the
figures. Labels are drawn by both (the same vtkMiniBayLabels); with
--no-labels both doors draw a copy of the scene with its labels off, to
compare the rest of the picture alone.
"""
import os
import sys

import minibay_pvtesting as t

extra = [a for a in sys.argv[1:]]


def opt(name, default):
    if name in extra:
        return extra[extra.index(name) + 1]
    return default


args = t.parse_args()
scene_file = opt("--scene", "")
minibay = opt("--minibay", "")
width, height = [int(v) for v in opt("--size", "480x270").split("x")]
max_differing = float(opt("--max-differing", "1.0"))
max_mean = float(opt("--max-mean", "1.0"))
name = os.path.splitext(os.path.basename(scene_file))[0]
t.dems(args)
os.makedirs(args.temp, exist_ok=True)
if "--no-labels" in extra:
    scene_file = t.scene_without_labels(scene_file, os.path.join(args.temp, "scenes-no-labels"))
    name += "-no-labels"
cli_png = os.path.join(args.temp, "sameness_%s_cli.png" % name)
pv_png = os.path.join(args.temp, "sameness_%s_pvpython.png" % name)

# The command line's picture.
rc, out = t.render_cli(minibay, scene_file, (width, height), cli_png, args.dem_dir)
t.check(rc == 0, "minibay render %s failed: %s" % (scene_file, out))

# The same scene through the plugin.
from paraview import simple  # noqa: E402
t.load_plugin(args, globals())
from minibay.scene import OpenScene  # noqa: E402
view = simple.CreateRenderView()
view.ViewSize = [width, height]
opened = OpenScene(scene_file, view=view, demDirectory=args.dem_dir)
t.check(len(opened.Sources) > 0, "%s: OpenScene made no objects" % scene_file)
label_ids = [o["id"] for o in opened.Description["objects"] if o["kind"] == "labels"]
t.check(all(opened.Representations[i].GetXMLName() == "MiniBayLabelsRepresentation" for i in label_ids),
        "%s: labels not shown as MiniBay Labels" % scene_file)
simple.Render(view)
simple.SaveScreenshot(pv_png, view, ImageResolution=[width, height], TransparentBackground=0)

passed, differing, mean = t.compare_doors(cli_png, pv_png, args.threshold, args.temp)
labels = " (no labels)" if "--no-labels" in extra else ""
print("SAMENESS scene=%s%s size=%dx%d objects=%d vtk=%s differing=%.3f%% mean=%.3f/255"
      % (os.path.basename(scene_file), labels, width, height, len(opened.Sources),
         "pass" if passed else "FAIL", differing, mean))
t.check(passed, "%s: pvpython's image differs from minibay render's beyond VTK's threshold %g"
        % (scene_file, args.threshold))
t.check(differing <= max_differing, "%s: %.3f%% of pixels differ by more than 8/255 (limit %g%%)"
        % (scene_file, differing, max_differing))
t.check(mean <= max_mean, "%s: mean difference %.3f/255 (limit %g)" % (scene_file, mean, max_mean))
os._exit(0)
