# SPDX-License-Identifier: BSD-3-Clause
"""python3-openvdb reads a MiniBay .vdb back equal to what MiniBay's own reader gives.

Usage: python3 TestMiniBayVDBPython.py FILE.vdb
"""
import sys

import numpy as np
import pyopenvdb as vdb
from vtkmodules.util.numpy_support import vtk_to_numpy

from minibay.MiniBayClouds import vtkMiniBayVDBReader


def main(path):
    grid = vdb.read(path, "density")
    assert grid.name == "density", grid.name
    assert grid.gridClass == vdb.GridClass.FOG_VOLUME, grid.gridClass
    assert grid.background == 0.0, grid.background
    meta = grid.metadata
    assert meta["creator"].startswith("MiniBay "), meta["creator"]
    assert len(meta["MiniBayFrameOrigin"]) == 3
    lo, hi = grid.evalActiveVoxelBoundingBox()

    reader = vtkMiniBayVDBReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    ext = image.GetExtent()
    assert (ext[0], ext[2], ext[4]) == tuple(lo), (ext, lo)
    assert (ext[1], ext[3], ext[5]) == tuple(hi), (ext, hi)
    spacing = image.GetSpacing()
    assert abs(grid.transform.voxelSize()[0] - spacing[0]) < 1e-12
    assert tuple(image.GetOrigin()) == tuple(grid.transform.indexToWorld((0, 0, 0)))

    # The whole active box, as numpy, both ways: pyopenvdb indexes [x, y, z].
    shape = tuple(h - l + 1 for l, h in zip(lo, hi))
    dense = np.zeros(shape, dtype=np.float32)
    grid.copyToArray(dense, ijk=lo)
    ours = vtk_to_numpy(image.GetPointData().GetArray("density"))
    ours = ours.reshape(shape[2], shape[1], shape[0]).transpose(2, 1, 0)  # VTK is x fastest
    assert np.array_equal(dense, ours), float(np.abs(dense - ours).max())
    assert 0.0 <= dense.min() and dense.max() <= 1.0 and dense.max() > 0.5
    active = grid.activeVoxelCount()
    assert active == int(np.count_nonzero(dense)), (active, np.count_nonzero(dense))

    # Metadata round trip.
    fd = image.GetFieldData()
    for key in ("MiniBayCloudOctaves", "MiniBayCloudSeed", "MiniBayCloudVoxelSize"):
        assert fd.GetArray(key).GetValue(0) == meta[key], key
    print(f"{path}: {active} active voxels in {shape}, equal in pyopenvdb and vtkMiniBayVDBReader")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
