"""Run by the paraview GUI (paraview --script=...): File > Open + Apply of a
scene file, as the GUI does them, draws minibay render's picture.

Open: OpenDataFile, the reader factory's choice for the file (as File >
Open's pqLoadDataReaction). Apply: what pqApplyBehavior does for a new
source: the controller's ShowInPreferredView in the active view, a camera
reset (the view's only data), the animation scene moved to the data's time
steps, a view update and a render. The screenshot at 480x270 is compared
with `minibay render --size 480x270` of the same file by the metric of
TestSceneSameness.py within the feature's limits: VTK's image metric 0.15,
at most 1 % of pixels off by more than 8/255, mean difference at most
1/255. Writes one marker line to the terminal; the calling test fails on
any error in ParaView's output or when the marker says FAILED or is
missing."""
import os
import traceback


def _say(line):
    os.write(1, (line + "\n").encode())


try:
    import minibay_pvtesting as t
    from paraview.simple import *  # noqa: F401,F403
    from paraview import simple, servermanager

    env = os.environ
    scene_file = env["MINIBAY_SCENE"]
    temp = env["MINIBAY_TEST_TEMP_DIR"]
    dem_dir = env.get("MINIBAY_DEM_DIR", "")
    size = (480, 270)
    threshold, max_differing, max_mean = 0.15, 1.0, 1.0
    os.makedirs(temp, exist_ok=True)
    cli_png = os.path.join(temp, "open_apply_gui_cli.png")
    gui_png = os.path.join(temp, "open_apply_gui_paraview.png")
    rc, out = t.render_cli(env["MINIBAY_COMMAND"], scene_file, size, cli_png, dem_dir)
    if rc != 0:
        raise RuntimeError("minibay render failed: " + out)

    LoadPlugin(env["MINIBAY_PLUGIN"], remote=False, ns=globals())
    # File > Open.
    reader = simple.OpenDataFile(scene_file)
    if reader is None or reader.GetXMLName() != "MiniBaySceneReader":
        raise RuntimeError("File > Open did not pick the MiniBay Scene reader")
    # Apply.
    view = simple.GetActiveViewOrCreate("RenderView")
    controller = servermanager.vtkSMParaViewPipelineControllerWithRendering()
    shown = controller.ShowInPreferredView(reader.SMProxy, 0, view.SMProxy)
    if shown is None or shown != view.SMProxy:
        raise RuntimeError("Apply did not show the scene in the active render view")
    view.ResetCamera()
    scene = controller.GetAnimationScene(reader.SMProxy.GetSession())
    servermanager.vtkSMAnimationSceneProxy.UpdateAnimationUsingDataTimeSteps(scene)
    view.SMProxy.Update()
    view.SMProxy.StillRender()
    display = simple.GetDisplayProperties(reader, view)
    if display.GetXMLName() != "MiniBaySceneRepresentation":
        raise RuntimeError("Apply gave %s, not the MiniBay Scene representation" % display.GetXMLName())
    simple.SaveScreenshot(gui_png, view, ImageResolution=list(size), TransparentBackground=0)
    passed, differing, mean = t.compare_doors(cli_png, gui_png, threshold, temp)
    _say("OPEN-APPLY-GUI scene=%s time=%g vtk=%s differing=%.3f%% mean=%.3f/255"
         % (os.path.basename(scene_file), view.ViewTime, "pass" if passed else "FAIL",
            differing, mean))
    if not passed or differing > max_differing or mean > max_mean:
        raise RuntimeError("the GUI's picture differs from minibay render's beyond the limits "
                           "(VTK %g, %g %% of pixels, mean %g/255)" % (threshold, max_differing, max_mean))
    _say("MINIBAY-GUI-OK")
    code = 0
except Exception:  # report anything, then quit: a GUI left open would hang the test
    _say("MINIBAY-GUI-FAILED: " + traceback.format_exc().replace("\n", " | "))
    code = 1
os._exit(code)
