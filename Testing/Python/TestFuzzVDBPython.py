# SPDX-License-Identifier: BSD-3-Clause
"""Every bad .vdb the fuzzer taught us about, read through the wrapped reader
as a Python user would: each must fail the request with one error line naming
the file and the field at fault, produce no image, and never crash.

Usage: python3 TestFuzzVDBPython.py Testing/Data/Fuzz/vdb
"""
import os
import re
import sys

from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING

from minibay.MiniBayClouds import vtkMiniBayVDBReader

EXPECT = {
    "regression-negative-chunk.vdb":
        r"leaf chunk size: an uncompressed chunk of 1000000 bytes where 256 are due",
    "regression-huge-chunk.vdb":
        r"leaf chunk size: a compressed chunk of 1099511627776 bytes, the file ends at byte \d+ \(truncated\)",
    "regression-grid-count.vdb": r"byte 61: grid count: 2147483647 grids do not fit in the file",
    "regression-huge-string.vdb": r"byte 61: file metadata name: length 4026531840 is over 65536",
    "regression-tile-bool.vdb": r"root tile active flag: a bool that is neither 0 nor 1",
}


def read(path):
    messages = []

    @calldata_type(VTK_STRING)
    def on_error(obj, event, message):
        messages.append(message)

    reader = vtkMiniBayVDBReader()
    reader.SetFileName(path)
    reader.SetGridName("")
    reader.AddObserver("ErrorEvent", on_error)
    reader.GetExecutive().AddObserver("ErrorEvent", on_error)
    ok = reader.GetExecutive().Update()
    return ok, messages, reader.GetOutput()


def main(folder):
    failures = 0
    for name, pattern in sorted(EXPECT.items()):
        path = os.path.join(folder, name)
        ok, messages, image = read(path)
        # VTK prefixes "ERROR: In FILE, line N\nCLASS (ADDRESS): " to the reader's own line.
        first = re.sub(r"^ERROR: In [^\n]*\n[^\n]*?\(0x[0-9a-f]+\): ", "",
                       messages[0]).strip() if messages else ""
        if ok or not first:
            print("FAIL %s: the read succeeded" % name)
            failures += 1
        elif path not in first or not re.search(pattern, first) or "\n" in first:
            print("FAIL %s: expected one line naming the file and /%s/, got: %r" % (name, pattern, first))
            failures += 1
        elif image.GetNumberOfPoints() != 0:
            print("FAIL %s: an image came out of a failed read" % name)
            failures += 1
        else:
            print("ok   %s: %s" % (name, first))
    # The seeds of the same corpus still read.
    for name in sorted(os.listdir(folder)):
        if name.startswith("seed-"):
            ok, messages, image = read(os.path.join(folder, name))
            if not ok or messages or image.GetNumberOfPoints() == 0:
                print("FAIL %s: a good file does not read: %s" % (name, messages))
                failures += 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
