"""The cloud source under MPI (mpiexec -n 2 pvbatch): each rank bakes its own
piece of the UPDATE_EXTENT; gathered on rank 0, the pieces equal the serial
bake bit for bit, cover it (neighbouring pieces share one face of points,
as VTK's extent split does), and a .vdb written from the composed
grid reads back equal to one written from the serial grid. Prints the bake
time of the slowest rank against the serial bake (no timing assertion)."""
import os
import sys
import time

import numpy as np
from mpi4py import MPI
from vtkmodules.util.numpy_support import vtk_to_numpy, numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkImageData

from minibay.MiniBayClouds import vtkMiniBayCloudSource, vtkMiniBayVDBWriter, vtkMiniBayVDBReader

comm = MPI.COMM_WORLD
rank, size = comm.Get_rank(), comm.Get_size()


def make_source():
    s = vtkMiniBayCloudSource()
    s.SetCenter(-122.44, 37.765, 1500.0)
    s.SetRadius(900.0)
    s.SetVoxelSize(15.0)
    s.SetSeed(11)
    s.SetTime(3.0)
    return s


# Each rank bakes its piece.
src = make_source()
comm.Barrier()
t0 = time.perf_counter()
src.UpdatePiece(rank, size, 0)
piece_seconds = time.perf_counter() - t0
img = src.GetOutput()
extent = list(img.GetExtent())
values = vtk_to_numpy(img.GetPointData().GetArray("density")).copy()
pieces = comm.gather((extent, values, piece_seconds), root=0)

status = 0
if rank == 0:
    serial = make_source()
    t0 = time.perf_counter()
    serial.Update()
    serial_seconds = time.perf_counter() - t0
    whole = serial.GetOutput()
    wext = whole.GetExtent()
    nx, ny, nz = wext[1] - wext[0] + 1, wext[3] - wext[2] + 1, wext[5] - wext[4] + 1
    ref = vtk_to_numpy(whole.GetPointData().GetArray("density")).reshape(nz, ny, nx)
    composed = np.zeros_like(ref)
    covered = np.zeros(ref.shape, dtype=np.int32)
    for ext, vals, _ in pieces:
        px, py, pz = ext[1] - ext[0] + 1, ext[3] - ext[2] + 1, ext[5] - ext[4] + 1
        sl = (slice(ext[4] - wext[4], ext[4] - wext[4] + pz), slice(ext[2] - wext[2], ext[2] - wext[2] + py),
              slice(ext[0] - wext[0], ext[0] - wext[0] + px))
        block = vals.reshape(pz, py, px)
        if not np.array_equal(block, ref[sl]):
            print("piece", ext, "differs from the serial bake")
            status = 1
        composed[sl] = block
        covered[sl] += 1
    print("whole extent", list(wext), "pieces", [p[0] for p in pieces])
    # VTK splits point extents along cell boundaries: neighbouring pieces
    # share one layer of points (checked equal above), nothing else overlaps.
    shared = int((covered > 1).sum())
    print("points baked by two ranks (shared piece faces):", shared)
    if covered.min() < 1 or covered.max() > 2 or shared > (size - 1) * max(nx * ny, ny * nz, nx * nz):
        print("pieces do not cover the whole extent once (plus shared faces):", covered.min(), covered.max())
        status = 1
    if not np.array_equal(composed, ref) or float(ref.max()) <= 0.0:
        print("composed grid differs from the serial grid (or is empty)")
        status = 1
    slowest = max(p[2] for p in pieces)
    print("bake: serial %.3f s, %d ranks (slowest piece) %.3f s, ratio %.2f"
          % (serial_seconds, size, slowest, serial_seconds / slowest))

    # .vdb from the composed grid equals the .vdb from the serial grid.
    tmp = os.environ.get("MINIBAY_TEST_TEMP_DIR", "/tmp")
    parallel_img = vtkImageData()
    parallel_img.CopyStructure(whole)
    arr = numpy_to_vtk(composed.ravel(), deep=1)
    arr.SetName("density")
    parallel_img.GetPointData().SetScalars(arr)
    parallel_img.GetFieldData().ShallowCopy(whole.GetFieldData())
    paths = {}
    for name, data in (("serial", whole), ("parallel", parallel_img)):
        w = vtkMiniBayVDBWriter()
        w.SetInputData(data)
        paths[name] = os.path.join(tmp, "mpi_%s.vdb" % name)
        w.SetFileName(paths[name])
        if not w.Write():
            print("writing", paths[name], "failed")
            status = 1
    readback = {}
    for name, path in paths.items():
        r = vtkMiniBayVDBReader()
        r.SetFileName(path)
        r.Update()
        out = r.GetOutput()
        readback[name] = (out.GetBounds(), vtk_to_numpy(out.GetPointData().GetArray("density")).copy())
    if readback["serial"][0] != readback["parallel"][0] or not np.array_equal(
            readback["serial"][1], readback["parallel"][1]):
        print("the .vdb written from the parallel bake differs from the serial one")
        status = 1
    print("OK" if status == 0 else "FAILED")
status = comm.bcast(status, root=0)
if status:
    sys.exit(status)
# Success ends normally, so that pvbatch finalizes MPI on every rank.
