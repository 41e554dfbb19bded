"""Run by the paraview GUI (paraview --script=...): opens a scene file with
minibay.scene.OpenScene in the GUI's own view, saves a screenshot and
compares it with `minibay render` of the same scene at the same size (VTK's
regression metric and the per-pixel statistic of TestSceneSameness.py),
then quits. It writes one marker line to the terminal; the calling test
fails on any error in ParaView's output or when the marker says FAILED or
is missing."""
import os
import sys
import traceback


def _say(line):
    os.write(1, (line + "\n").encode())


try:
    import minibay_pvtesting as t
    from paraview.simple import *  # noqa: F401,F403
    from paraview import simple

    env = os.environ
    scene_file = env["MINIBAY_SCENE"]
    temp = env["MINIBAY_TEST_TEMP_DIR"]
    dem_dir = env.get("MINIBAY_DEM_DIR", "")
    size = (480, 270)
    os.makedirs(temp, exist_ok=True)
    cli_png = os.path.join(temp, "sameness_gui_cli.png")
    gui_png = os.path.join(temp, "sameness_gui_paraview.png")
    rc, out = t.render_cli(env["MINIBAY_COMMAND"], scene_file, size, cli_png, dem_dir)
    if rc != 0:
        raise RuntimeError("minibay render failed: " + out)

    LoadPlugin(env["MINIBAY_PLUGIN"], remote=False, ns=globals())
    from minibay.scene import OpenScene
    view = simple.GetActiveViewOrCreate("RenderView")
    opened = OpenScene(scene_file, view=view, demDirectory=dem_dir, size=size)
    simple.Render(view)
    simple.SaveScreenshot(gui_png, view, ImageResolution=list(size), TransparentBackground=0)
    passed, differing, mean = t.compare_doors(cli_png, gui_png, 0.15, temp)
    _say("SAMENESS-GUI scene=%s objects=%d vtk=%s differing=%.3f%% mean=%.3f/255"
         % (os.path.basename(scene_file), len(opened.Sources), "pass" if passed else "FAIL",
            differing, mean))
    limit = float(env.get("MINIBAY_MAX_DIFFERING", "1.0"))
    if not passed or differing > limit:
        raise RuntimeError("the GUI's picture differs from minibay render's")
    _say("MINIBAY-GUI-OK")
    code = 0
except Exception:  # report anything, then quit: a GUI left open would hang the test
    _say("MINIBAY-GUI-FAILED: " + traceback.format_exc().replace("\n", " | "))
    code = 1
os._exit(code)
