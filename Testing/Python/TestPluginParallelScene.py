"""A scene file in parallel: under `mpiexec -n 2 pvbatch`,
minibay.scene.OpenScene draws the picture one rank draws. Each rank's MiniBay
Scene source hands the cloud field's piece the pipeline asks of it (a source
that cannot give pieces runs on rank 0 only, and the field's other half was
lost). The same script on 1 rank writes the serial image (fixture test
PluginSceneSerial); on 2 ranks it compares its image with it.

    --scene FILE       the scene (.json)
    --serial-dir DIR   where the 1-rank run writes, and the 2-rank run reads,
                       the serial image
"""
import argparse
import os
import shutil
import sys

import numpy as np
from paraview import servermanager
from paraview import simple

import minibay_pvtesting as T

args = T.parse_args()
extra = argparse.ArgumentParser()
extra.add_argument("--scene", required=True)
extra.add_argument("--serial-dir", required=True)
extra = extra.parse_known_args(sys.argv[1:])[0]
name = os.path.splitext(os.path.basename(extra.scene))[0]

ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
T.load_plugin(args, globals())
from minibay.scene import OpenScene  # noqa: E402

size = [480, 270]
view = simple.CreateRenderView()
view.ViewSize = size
opened = OpenScene(extra.scene, view=view, demDirectory=args.dem_dir, size=size)
clouds = [o["id"] for o in opened.Description["objects"] if o["kind"] == "cloud"]
T.check(clouds, "%s: no cloud field" % extra.scene)
for cloud in clouds:
    # The whole field, whatever the rank count (the pieces add up to it).
    info = opened.Sources[cloud].GetDataInformation()
    print("%s: extent %s, %d points" % (cloud, info.GetExtent(), info.GetNumberOfPoints()))
simple.Render(view)
png = os.path.join(args.temp, "TestPluginParallelScene_%s_%dranks.png" % (name, ranks))
simple.SaveScreenshot(png, view, ImageResolution=size, TransparentBackground=0)
pixels = T.png_stats(png)[2].astype(int)
serial_png = os.path.join(extra.serial_dir, "TestPluginParallelScene_%s.png" % name)
if ranks == 1:
    os.makedirs(extra.serial_dir, exist_ok=True)
    shutil.copyfile(png, serial_png)
    print("serial image %s written" % serial_png)
else:
    T.check(os.path.isfile(serial_png), "no serial image %s (run PluginSceneSerial first)" % serial_png)
    serial = T.png_stats(serial_png)[2].astype(int)
    diff = np.abs(pixels - serial).max(axis=2)
    print("%s: %d ranks vs serial: max |diff| %d, mean %.4f, %.4f%% of the pixels off by more than 8"
          % (name, ranks, diff.max(), diff.mean(), 100.0 * (diff > 8).mean()))
    # Measured: 0.056% of the pixels off by more than 8 (max 31), all within
    # the clouds, where the two ranks' pieces are marched and composited
    # apart. With the field drawn from rank 0's piece alone (a cloud and its
    # shadow missing): 2.1% (max 160).
    T.check((diff > 8).mean() < 0.002,
            "%s: the %d-rank image differs from the serial one (%.3f%% of the pixels off by > 8, max %d)"
            % (name, ranks, 100.0 * (diff > 8).mean(), diff.max()))
    print("TestPluginParallelScene passed on %d ranks" % ranks)
