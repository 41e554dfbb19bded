"""Shared helpers for MiniBay's pvpython / pvbatch tests.

Every test script takes the same options (see parse_args) from
Testing/Cxx/Plugin.cmake. Image comparisons go through vtkTesting, the same
metric and threshold as the C++ regression tests; a missing baseline writes
the image to the temporary folder and fails.
"""
import argparse
import os
import sys


def parse_args(argv=None):
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--plugin", required=True, help="MiniBay.so")
    parser.add_argument("--baseline-dir", default="", help="folder of baseline PNGs")
    parser.add_argument("--temp", default=os.environ.get("MINIBAY_TEST_TEMP_DIR", "."),
                        help="scratch folder")
    parser.add_argument("--dem-dir", default=os.environ.get("MINIBAY_DEM_DIR", ""),
                        help="folder of the USGS DEMs")
    parser.add_argument("--pvpython", default="", help="pvpython, for child processes")
    parser.add_argument("--threshold", type=float, default=0.15)
    args, _ = parser.parse_known_args(argv if argv is not None else sys.argv[1:])
    return args


def check(condition, message):
    """Fails the test with a one-line message."""
    if not condition:
        print("FAILED: " + message, file=sys.stderr)
        sys.exit(1)


def dems(args, names=("sf_north.dem", "sf_south.dem")):
    """The DEM paths, or exits with ctest's skip code when they are absent."""
    paths = [os.path.join(args.dem_dir, n) for n in names]
    if not args.dem_dir or not all(os.path.isfile(p) for p in paths):
        print("SKIP: USGS DEMs not found in '%s'" % args.dem_dir)
        sys.exit(125)
    return paths


def load_plugin(args, ns):
    """Loads the plugin on the client and, when connected, on the server; the
    proxy constructors go into ns (the caller's globals())."""
    from paraview import simple
    from paraview import servermanager
    simple.LoadPlugin(args.plugin, remote=False, ns=ns)
    if servermanager.ActiveConnection and servermanager.ActiveConnection.IsRemote():
        simple.LoadPlugin(args.plugin, remote=True, ns=ns)


def plain_view(size, background=(0.55, 0.7, 0.9)):
    """A render view of the given size, one background color, no axes."""
    from paraview import simple
    view = simple.CreateRenderView()
    view.ViewSize = list(size)
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = list(background)
    return view


def add_sun(view, position, intensity):
    """Replaces the view's light kit by one directional scene light (the sun)
    shining from `position` toward the origin."""
    from paraview import simple
    view.UseLight = 0
    sun = simple.AddLight(view=view)
    sun.Coords = "Scene"
    sun.Type = "Directional"
    sun.Position = list(position)
    sun.FocalPoint = [0.0, 0.0, 0.0]
    sun.Intensity = intensity
    return sun


def show_elevation(terrain, view):
    """The terrain colored by Elevation (Viridis over 0..300 m), no scalar bar."""
    from paraview import simple
    display = simple.Show(terrain, view)
    simple.ColorBy(display, ("POINTS", "Elevation"))
    lut = simple.GetColorTransferFunction("Elevation")
    lut.ApplyPreset("Viridis (matplotlib)", True)
    lut.RescaleTransferFunction(0.0, 300.0)
    display.SetScalarBarVisibility(view, False)
    return display


def show_cloud_volume(source, view):
    """The source's density as Cloud Volume, without dithering (repeatable images)."""
    from paraview import simple
    display = simple.Show(source, view)
    display.SetRepresentationType("Cloud Volume")
    simple.ColorBy(display, ("POINTS", "density"))
    display.SetScalarBarVisibility(view, False)
    display.CloudDithering = 0
    return display


def terrain_view(terrain, line=None, size=(400, 300)):
    """The terrain colored by Elevation (and an optional red line) in a fixed
    camera: the scene of TestPluginTerrain.png, serial or parallel."""
    from paraview import simple
    view = plain_view(size)
    show_elevation(terrain, view)
    if line is not None:
        line_display = simple.Show(line, view)
        line_display.DiffuseColor = [1.0, 0.1, 0.1]
        line_display.AmbientColor = [1.0, 0.1, 0.1]
        line_display.LineWidth = 4.0
    # The two San Francisco quads: x -5.6..5.4 km, y -13.9..13.9 km.
    cx, cy = -92.3, 2.0
    view.CameraFocalPoint = [cx, cy, 0.0]
    view.CameraPosition = [cx + 17000.0, cy - 9000.0, 11000.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraViewAngle = 30.0
    simple.Render(view)
    return view


# The cloud of terrain_clouds_view: MiniBayCloud(**CLOUD_OVER_SF).
CLOUD_OVER_SF = dict(Center=[-122.445, 37.755, 900.0], Radius=700.0, VoxelSize=25.0, Seed=3)


def terrain_clouds_view(terrain, cloud, size=(400, 300)):
    """The terrain colored by Elevation under a cloud (MiniBayCloud of
    CLOUD_OVER_SF) drawn as Cloud Volume, a directional sun (dim enough that
    no cloud sample is over-bright) and a fixed camera: the scene of
    TestPluginTerrainClouds.png, serial or parallel."""
    from paraview import simple
    view = plain_view(size)
    add_sun(view, [-1.0, -0.5, 0.8], 0.5)
    show_elevation(terrain, view).Ambient = 0.35
    show_cloud_volume(cloud, view)
    simple.Render(view)
    view.CameraFocalPoint = [-660.0, 560.0, 500.0]
    view.CameraPosition = [2800.0, -4000.0, 2600.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraViewAngle = 30.0
    simple.Render(view)
    return view


def compare_png(args, png, name, threshold=None):
    """Compares png with <baseline-dir>/<name>.png; returns True when it passes."""
    from vtkmodules.vtkTestingRendering import vtkTesting
    testing = vtkTesting()
    for a in ("-T", args.temp, "-V", os.path.join(args.baseline_dir, name + ".png")):
        testing.AddArgument(os.path.abspath(a) if a.endswith(".png") or a == args.temp else a)
    result = testing.RegressionTest(png, args.threshold if threshold is None else threshold)
    return result == vtkTesting.PASSED


def png_stats(png):
    """(width, height, per-channel mean, fraction of non-background pixels)."""
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    reader = vtkPNGReader()
    reader.SetFileName(png)
    reader.Update()
    img = reader.GetOutput()
    w, h, _ = img.GetDimensions()
    arr = vtk_to_numpy(img.GetPointData().GetScalars()).reshape(h, w, -1)[:, :, :3]
    return w, h, arr


class CapturedStderr:
    """Captures what C++ writes to file descriptor 2 (vtkErrorMacro in pvpython)."""

    def __init__(self, path):
        self.path = path
        self.text = ""

    def __enter__(self):
        sys.stderr.flush()
        self._saved = os.dup(2)
        self._file = open(self.path, "w+")
        os.dup2(self._file.fileno(), 2)
        return self

    def __exit__(self, *exc):
        sys.stderr.flush()
        os.dup2(self._saved, 2)
        os.close(self._saved)
        self._file.seek(0)
        self.text = self._file.read()
        self._file.close()
        sys.stderr.write(self.text)
        return False


def render_cli(minibay, scene_file, size, png, dem_dir):
    """`minibay render scene_file --size WxH -o png`; returns (exit code, output)."""
    import subprocess
    env = dict(os.environ, MINIBAY_DEM_DIR=dem_dir)
    run = subprocess.run([minibay, "render", scene_file, "--size", "%dx%d" % tuple(size),
                          "-o", png], env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    return run.returncode, run.stdout.decode(errors="replace")


def compare_doors(reference_png, png, threshold, temp):
    """Compares two renders of one scene: (VTK's regression test passed, percent
    of pixels whose largest channel difference exceeds 8/255, mean absolute
    difference over all channels in 1/255)."""
    import numpy
    from vtkmodules.vtkTestingRendering import vtkTesting
    w1, h1, a = png_stats(reference_png)
    w2, h2, b = png_stats(png)
    if (w1, h1) != (w2, h2):
        return False, 100.0, 255.0
    diff = numpy.abs(a.astype(numpy.int32) - b.astype(numpy.int32))
    differing = 100.0 * float(numpy.mean(diff.max(axis=2) > 8))
    mean = float(numpy.mean(diff))
    testing = vtkTesting()
    # vtkTesting writes its copies under -T by the baseline's name: keep them apart.
    out = os.path.join(temp, "compare-" + os.path.splitext(os.path.basename(png))[0])
    os.makedirs(out, exist_ok=True)
    for arg in ("-T", out, "-V", reference_png):
        testing.AddArgument(arg)
    passed = testing.RegressionTest(png, threshold) == vtkTesting.PASSED
    return passed, differing, mean


def scene_without_labels(scene_file, out_dir):
    """A copy of a scene file with its labels off (map.labels, transit
    stations' labels); relative file names are made absolute so the copy
    reads the same data. Returns the copy's path."""
    import json
    with open(scene_file) as f:
        doc = json.load(f)
    base = os.path.dirname(os.path.abspath(scene_file))

    def absolute(node):
        if isinstance(node, dict):
            for key, value in node.items():
                if key in ("file", "feed", "dir") and isinstance(value, str) \
                        and not os.path.isabs(value) and os.path.exists(os.path.join(base, value)):
                    node[key] = os.path.normpath(os.path.join(base, value))
                else:
                    absolute(value)
        elif isinstance(node, list):
            for value in node:
                absolute(value)

    absolute(doc)
    if isinstance(doc.get("map"), dict):
        doc["map"]["labels"] = False
    stations = doc.get("transit", {}).get("stations") if isinstance(doc.get("transit"), dict) else None
    if isinstance(stations, dict):
        stations["labels"] = False
    os.makedirs(out_dir, exist_ok=True)
    copy = os.path.join(out_dir, os.path.basename(scene_file))
    with open(copy, "w") as f:
        json.dump(doc, f, indent=1)
    return copy
