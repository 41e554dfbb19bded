"""Cloud Volume in parallel: under `mpiexec -n 2 pvbatch` the cloud source bakes
one piece per rank (checked by Process Id Scalars), each rank ray-marches its
own piece (with ghost layers for the shadows) and IceT composites the pieces
in visibility order. The 2-rank images, for both lighting modes and a sun
whose shadows cross the pieces' boundary, must match the serial images: the
same script on 1 rank writes them (fixture test PluginCloudsSerial), and both
runs are compared with the same baselines.

    --serial-dir DIR   where the 1-rank run writes, and the 2-rank run reads,
                       the serial images
"""
import argparse
import os
import shutil
import sys

import numpy as np
from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403

import minibay_pvtesting as T

args = T.parse_args()
extra = argparse.ArgumentParser()
extra.add_argument("--serial-dir", required=True)
serial_dir = extra.parse_known_args(sys.argv[1:])[0].serial_dir

ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
T.load_plugin(args, globals())

cloud = MiniBayCloud(Center=[-122.44, 37.765, 1200.0], Radius=600.0, VoxelSize=20.0, Seed=5)
if ranks > 1:
    ids = ProcessIdScalars(Input=cloud)
    ids.UpdatePipeline()
    lo, hi = ids.PointData["ProcessId"].GetRange()
    T.check((lo, hi) == (0.0, ranks - 1.0),
            "the cloud is not baked in %d pieces: ProcessId %g..%g" % (ranks, lo, hi))

view = T.plain_view([320, 240], background=[0.35, 0.5, 0.75])
# Low, from the side: the shadows run across the grid, and across the plane
# between the ranks' pieces whichever axis the pipeline splits.
sun = T.add_sun(view, [-1.0, -0.7, 0.6], 1.0)
d = T.show_cloud_volume(cloud, view)
Render(view)
bounds = cloud.GetDataInformation().GetBounds()
c = [(bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2, (bounds[4] + bounds[5]) / 2]
view.CameraFocalPoint = c
view.CameraPosition = [c[0] + 1300.0, c[1] - 1750.0, c[2] + 600.0]
view.CameraViewUp = [0.0, 0.0, 1.0]
view.CameraViewAngle = 35.0

# Three lightings; under the bright sun many pixels are over-bright (radiance
# above 1): the representation clips each sample to white on every rank
# count, since IceT's 8-bit blending would wrap around on them.
cases = [("Density Drop", 0.4, "DensityDrop"), ("Physically Based", 0.4, "PhysicallyBased"),
         ("Physically Based", 1.2, "PhysicallyBasedBright")]
for mode, intensity, label in cases:
    d.CloudLightingMode = mode
    sun.Intensity = intensity
    Render(view)
    name = "TestPluginParallelClouds_" + label
    png = os.path.join(args.temp, "%s_%dranks.png" % (name, ranks))
    SaveScreenshot(png, view, ImageResolution=[320, 240])
    pixels = T.png_stats(png)[2].astype(int)
    sky = (np.abs(pixels - [89, 128, 191]).sum(axis=2) > 12).mean()
    serial_png = os.path.join(serial_dir, name + ".png")
    if ranks == 1:
        os.makedirs(serial_dir, exist_ok=True)
        shutil.copyfile(png, serial_png)
    T.check(sky > 0.05, "%s: no cloud drawn (%.3f of the pixels)" % (label, sky))
    T.check(T.compare_png(args, png, name), "%s: the %d-rank image differs from the baseline" % (label, ranks))
    if ranks == 1:
        continue
    T.check(os.path.isfile(serial_png), "no serial image %s (run PluginCloudsSerial first)" % serial_png)
    serial = T.png_stats(serial_png)[2].astype(int)
    diff = np.abs(pixels - serial).max(axis=2)
    print("%s: %d ranks vs serial: max |diff| %d, mean %.4f, %.4f%% of the pixels off by more than 2"
          % (label, ranks, diff.max(), diff.mean(), 100.0 * (diff > 2).mean()))
    # Measured here: max 2, no pixel off by more than 2. With the shadows cut
    # at the pieces' shared face (no ghost layers): max 42, 6.4% of the
    # pixels; with over-bright colors left to wrap in IceT: black patches.
    T.check(diff.max() <= 8 and (diff > 2).mean() < 0.005,
            "%s: the %d-rank image differs from the serial one (max %d, %.3f%% off by > 2)"
            % (label, ranks, diff.max(), 100.0 * (diff > 2).mean()))
    dark = (pixels.sum(axis=2) < 120).mean()
    T.check(dark == 0.0, "%s: %.3f%% of the pixels are dark (wrapped colors)" % (label, 100.0 * dark))
# File > Save Data (.vdb) from the same pipeline: the file written on 2 ranks
# reads back equal to the one written serially (values, extent, transform).
vdb = os.path.join(serial_dir if ranks == 1 else args.temp, "TestPluginParallelClouds_%d.vdb" % ranks)
if os.path.exists(vdb):
    os.remove(vdb)
SaveData(vdb, proxy=cloud)
T.check(os.path.isfile(vdb), "no .vdb written on %d rank(s)" % ranks)
if ranks > 1:
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from minibay.MiniBayClouds import vtkMiniBayVDBReader

    def read(path):
        r = vtkMiniBayVDBReader()
        r.SetFileName(path)
        r.Update()
        img = r.GetOutput()
        return img, vtk_to_numpy(img.GetPointData().GetArray("density"))

    serial_vdb = os.path.join(serial_dir, "TestPluginParallelClouds_1.vdb")
    T.check(os.path.isfile(serial_vdb), "no serial .vdb %s" % serial_vdb)
    a, va = read(serial_vdb)
    b, vb = read(vdb)
    T.check(a.GetExtent() == b.GetExtent() and a.GetOrigin() == b.GetOrigin()
            and a.GetSpacing() == b.GetSpacing(),
            "the 2-rank .vdb has another grid: %s %s vs %s %s"
            % (b.GetExtent(), b.GetOrigin(), a.GetExtent(), a.GetOrigin()))
    T.check(np.array_equal(va, vb), "the 2-rank .vdb differs from the serial one (max %g)"
            % np.abs(va - vb).max())
    print(".vdb from %d ranks equals the serial one (%d voxels)" % (ranks, va.size))
    # Each rank wrote only its piece (rank 0's writer saw less than the
    # whole grid), so the equality above is the gathering's doing.
    writer = CreateWriter(os.path.join(args.temp, "TestPluginParallelClouds_again.vdb"), cloud)
    writer.UpdatePipeline()
    piece = writer.GetClientSideObject().GetInput()
    whole = tuple(cloud.GetDataInformation().GetExtent())
    npiece = piece.GetNumberOfPoints()
    nwhole = (whole[1] - whole[0] + 1) * (whole[3] - whole[2] + 1) * (whole[5] - whole[4] + 1)
    T.check(0 < npiece < nwhole, "rank 0's writer got %d of %d points: not a piece" % (npiece, nwhole))
    print("rank 0's writer input: extent %s, %d of the whole grid's %d points"
          % (piece.GetExtent(), npiece, nwhole))
print("TestPluginParallelClouds passed on %d rank(s)" % ranks)
