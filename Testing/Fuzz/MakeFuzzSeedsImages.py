#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Writes the fuzz seeds of Testing/Data/Fuzz/image/: tiny PNG textures
encoded here (gray, RGB, RGBA, palette, 16-bit, interlaced) and, when VTK's
Python is at hand (pvpython), a baseline and a grayscale JPEG from
vtkJPEGWriter; none copied from data.

    python3 Testing/Fuzz/MakeFuzzSeedsImages.py      (PNG seeds)
    pvpython Testing/Fuzz/MakeFuzzSeedsImages.py     (PNG and JPEG seeds)
"""
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "Data", "Fuzz", "image")


def chunk(kind, data):
    body = kind + data
    return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)


def png(width, height, color_type, depth, rows, palette=None, interlace=0):
    out = b"\x89PNG\r\n\x1a\n"
    out += chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, depth, color_type, 0, 0, interlace))
    if palette:
        out += chunk(b"PLTE", palette)
    raw = b"".join(b"\x00" + r for r in rows)  # filter type 0 on every row
    return out + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b"")


def put(name, data):
    os.makedirs(OUT, exist_ok=True)
    with open(os.path.join(OUT, "seed-" + name), "wb") as f:
        f.write(data)


W, H = 4, 3
put("gray.png", png(W, H, 0, 8, [bytes((x * 60 + y * 20) % 256 for x in range(W)) for y in range(H)]))
put("rgb.png", png(W, H, 2, 8, [bytes(v for x in range(W) for v in (x * 60, y * 80, 128)) for y in range(H)]))
put("rgba.png", png(W, H, 6, 8, [bytes(v for x in range(W) for v in (x * 60, y * 80, 128, 200)) for y in range(H)]))
put("palette.png", png(W, H, 3, 8, [bytes((x + y) % 2 for x in range(W)) for y in range(H)],
                       palette=b"\xff\x00\x00\x00\x00\xff"))
put("gray16.png", png(W, H, 0, 16, [b"".join(struct.pack(">H", x * 9000 + y) for x in range(W)) for y in range(H)]))
# Adam7 on a 1x1 image: the first pass holds the one pixel, the others are empty.
put("interlaced.png", png(1, 1, 0, 8, [b"\x80"], interlace=1))

try:
    from vtkmodules.vtkImagingSources import vtkImageCanvasSource2D
    from vtkmodules.vtkIOImage import vtkJPEGWriter
except ImportError:
    vtkJPEGWriter = None
if vtkJPEGWriter:
    for name, comps in (("rgb.jpg", 3), ("gray.jpg", 1)):
        canvas = vtkImageCanvasSource2D()
        canvas.SetScalarTypeToUnsignedChar()
        canvas.SetNumberOfScalarComponents(comps)
        canvas.SetExtent(0, 15, 0, 7, 0, 0)
        canvas.SetDrawColor(*([40] * comps))
        canvas.FillBox(0, 15, 0, 7)
        canvas.SetDrawColor(*([220] * comps))
        canvas.FillBox(4, 11, 2, 5)
        writer = vtkJPEGWriter()
        writer.SetInputConnection(canvas.GetOutputPort())
        writer.WriteToMemoryOn()
        writer.SetQuality(80)
        writer.Write()
        result = writer.GetResult()
        put(name, bytes(result.GetValue(i) for i in range(result.GetNumberOfTuples())))


def regression(name, data):
    os.makedirs(OUT, exist_ok=True)
    with open(os.path.join(OUT, "regression-" + name), "wb") as f:
        f.write(data)


# The textures that crashed inside libpng through vtkPNGReader: headers that
# declare 65535 x 65535 and 2^31-1 x 1 pixels, and a stream corrupt after the
# signature (an IDAT that is not zlib data, a chunk with a wrong CRC).
regression("huge-square.png", png(65535, 65535, 0, 8, [b"\x00"]))
regression("huge-row.png", png(2**31 - 1, 1, 0, 8, [b"\x00"]))
corrupt = bytearray(png(W, H, 0, 8, [bytes(W) for _ in range(H)]))
corrupt[41:49] = b"notzlib!"
regression("corrupt-idat.png", bytes(corrupt))
bad_crc = bytearray(png(W, H, 2, 8, [bytes(3 * W) for _ in range(H)]))
bad_crc[29] ^= 0xFF  # the IHDR chunk's CRC
regression("bad-crc.png", bytes(bad_crc))
regression("truncated.png", png(W, H, 0, 8, [bytes(W) for _ in range(H)])[:40])
