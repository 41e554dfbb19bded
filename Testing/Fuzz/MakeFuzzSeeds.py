#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Writes the fuzz seeds of Testing/Data/Fuzz/<target>/seed-*: tiny files with
the structure of the real inputs (USGS DEM Record A/B layout of the San
Francisco quads, glTF 2.0 / .glb like Data/models, OpenVDB fog volumes like
vtkMiniBayVDBWriter's, scene files like Data/scenes), none copied from data.

    /usr/bin/python3 Testing/Fuzz/MakeFuzzSeeds.py   # needs pyopenvdb, numpy (Debian)
"""
import base64
import json
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "Data", "Fuzz")


def put(target, name, data):
    d = os.path.join(OUT, target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "seed-" + name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


# --- USGS DEM (fixed 1024-byte blocks) -------------------------------------
def dfmt(v, width=24):
    s = "%.15E" % v
    return s.replace("E", "D").rjust(width)


def field(buf, off, text):
    buf[off:off + len(text)] = text.encode()


def dem(name, profiles=3, posts=4, feet=False, datum="1", void=False, dx=30.0, x0=544020.0,
        y0=4178010.0):
    a = bytearray(b" " * 1024)
    field(a, 0, name.ljust(40)[:40])
    field(a, 144, "%6d" % 1)       # level
    field(a, 150, "%6d" % 2)       # elevation pattern
    field(a, 156, "%6d" % 1)       # UTM
    field(a, 162, "%6d" % 10)      # zone
    field(a, 528, "%6d" % 2)       # planimetric: meters
    field(a, 534, "%6d" % (1 if feet else 2))
    field(a, 540, "%6d" % 4)
    corners = [(x0, y0), (x0, y0 + dx * posts), (x0 + dx * profiles, y0 + dx * posts),
               (x0 + dx * profiles, y0)]
    for k, (x, y) in enumerate(corners):
        field(a, 546 + 48 * k, dfmt(x))
        field(a, 570 + 48 * k, dfmt(y))
    field(a, 738, dfmt(0.0))
    field(a, 762, dfmt(300.0))
    field(a, 786, dfmt(0.0))
    field(a, 810, "%6d" % 0)
    field(a, 816, "%12.6E%12.6E%12.6E" % (dx, dx, 1.0))
    field(a, 852, "%6d%6d" % (1, profiles))
    field(a, 890, datum.rjust(2))
    out = bytes(a)
    for p in range(profiles):
        b = bytearray(b" " * 1024)
        head = "%6d%6d%6d%6d" % (1, p + 1, posts, 1)
        head += dfmt(x0 + dx * p) + dfmt(y0) + dfmt(0.0) + dfmt(0.0) + dfmt(300.0)
        field(b, 0, head)
        off, left = 144, 146
        blocks = [b]
        for k in range(posts):
            if left == 0:
                b = bytearray(b" " * 1024)
                blocks.append(b)
                off, left = 0, 170
            v = -32767 if (void and k == 1 and p == 1) else 10 * p + k
            field(b, off, "%6d" % v)
            off += 6
            left -= 1
        out += b"".join(bytes(x) for x in blocks)
    return out


put("dem", "north-meters.dem", dem("SAN FRANCISCO NORTH, CA-24000"))
put("dem", "south-feet.dem", dem("SAN FRANCISCO SOUTH, CA", feet=True, datum=""))
put("dem", "voids.dem", dem("VOIDS", profiles=4, posts=5, void=True))
put("dem", "two-blocks.dem", dem("LONG PROFILE", profiles=2, posts=160))
put("dem", "wgs84.dem", dem("WGS84", datum="3"))

# --- glTF 2.0 ---------------------------------------------------------------
def triangle_buffer():
    pos = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
    nrm = struct.pack("<9f", 0, 0, 1, 0, 0, 1, 0, 0, 1)
    col = struct.pack("<12f", 1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1)
    idx = struct.pack("<3H", 0, 1, 2) + b"\0\0"
    return pos + nrm + col + idx


def gltf_doc(uri=None, length=None):
    buf = triangle_buffer()
    b = {"byteLength": len(buf)}
    if uri is not None:
        b["uri"] = uri
    return {
        "asset": {"version": "2.0", "generator": "MiniBay fuzz seeds"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"children": [1], "translation": [0, 1, 0]},
                  {"mesh": 0, "rotation": [0, 0, 0, 1], "scale": [2, 2, 2]}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "COLOR_0": 2},
                                    "indices": 3, "material": 0, "mode": 4}]}],
        "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.8, 0.8, 1],
                                                "metallicFactor": 0.5,
                                                "roughnessFactor": 0.5}}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC4"},
            {"bufferView": 3, "componentType": 5123, "count": 3, "type": "SCALAR"}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 36, "target": 34962},
            {"buffer": 0, "byteOffset": 36, "byteLength": 36, "target": 34962},
            {"buffer": 0, "byteOffset": 72, "byteLength": 48, "target": 34962},
            {"buffer": 0, "byteOffset": 120, "byteLength": 6, "target": 34963}],
        "buffers": [b],
    }


buf = triangle_buffer()
embedded = gltf_doc("data:application/octet-stream;base64," + base64.b64encode(buf).decode())
put("gltf", "triangle.gltf", json.dumps(embedded, indent=1))
simple = json.loads(json.dumps(embedded))
simple["nodes"] = [{"mesh": 0, "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}]
simple["scenes"] = [{"nodes": [0]}]
del simple["meshes"][0]["primitives"][0]["indices"]
put("gltf", "no-indices.gltf", json.dumps(simple))


def glb(doc, binary):
    j = json.dumps(doc, separators=(",", ":")).encode()
    j += b" " * ((4 - len(j) % 4) % 4)
    binary += b"\0" * ((4 - len(binary) % 4) % 4)
    body = struct.pack("<II", len(j), 0x4E4F534A) + j + struct.pack("<II", len(binary), 0x004E4942) + binary
    return struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body


put("gltf", "triangle.glb", glb(gltf_doc(), buf))

# --- OpenVDB ----------------------------------------------------------------
try:
    import numpy as np
    import pyopenvdb as vdb

    def fog(name="density", n=4, half=False, rotate=False):
        g = vdb.FloatGrid(0.0)
        a = np.linspace(0.0, 1.0, n * n * n, dtype=np.float32).reshape(n, n, n)
        g.copyFromArray(a)
        g.name = name
        g.gridClass = vdb.GridClass.FOG_VOLUME
        if rotate:
            m = [[0, 25, 0, 0], [-25, 0, 0, 0], [0, 0, 25, 0], [100, 200, 300, 1]]
            g.transform = vdb.createLinearTransform(m)
        else:
            g.transform = vdb.createLinearTransform(voxelSize=25.0)
        g["MiniBayFrameOrigin"] = (-122.4375, 37.75, 0.0)
        g["cloud_radius"] = 400.0
        g["creator"] = "MiniBay fuzz seeds"
        if half:
            g.saveFloatAsHalf = True
        return g

    d = os.path.join(OUT, "vdb")
    os.makedirs(d, exist_ok=True)
    vdb.write(os.path.join(d, "seed-fog.vdb"), grids=[fog()])
    vdb.write(os.path.join(d, "seed-half.vdb"), grids=[fog(half=True)])
    vdb.write(os.path.join(d, "seed-rotated.vdb"), grids=[fog(rotate=True, n=3)])
    v = vdb.Vec3SGrid()
    v.name = "velocity"
    vdb.write(os.path.join(d, "seed-two-grids.vdb"), grids=[v, fog(n=2)], metadata={"file": "meta"})
except ImportError as e:
    print("skipping .vdb seeds:", e)

# --- scene files -------------------------------------------------------------
scenes = {
    "small.json": {
        "origin": {"lon": -122.4375, "lat": 37.75, "alt": 0},
        "camera": {"eye": {"lon": -122.39, "lat": 37.715, "alt": 2600},
                   "lookAt": {"lon": -122.47, "lat": 37.805}, "fov": 40},
        "sun": {"azimuth": 225, "elevation": 35, "color": [1, 0.97, 0.9], "intensity": 1,
                "ambient": 0.25},
        "background": {"top": [0.38, 0.6, 0.86], "bottom": [0.85, 0.9, 0.95]},
        "time": {"start": 0, "end": 10},
        "terrain": {"files": ["sf_north.dem"]},
    },
}
for name, doc in scenes.items():
    put("scene", name, json.dumps(doc, indent=1))

# The project's own scene files and scene test inputs are seeds too.
import glob
import shutil

root = os.path.join(HERE, "..", "..")
for f in sorted(glob.glob(os.path.join(root, "Data", "scenes", "*.json")) +
                glob.glob(os.path.join(root, "Testing", "Data", "Input", "**", "*.json"), recursive=True)):
    shutil.copyfile(f, os.path.join(OUT, "scene", "seed-" + os.path.basename(f)))


# --- regression inputs: each a class of bad input that once crashed or ran away
def regression(target, name, data):
    d = os.path.join(OUT, target)
    with open(os.path.join(d, "regression-" + name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def patch_dem(data, offset, text):
    b = bytearray(data)
    b[offset:offset + len(text)] = text.encode()
    return bytes(b)


base = dem("REGRESSION", profiles=2, posts=4)
# Profiles far apart: the mosaic would span 29,667 x 193,735 posts (23 GB) for 8 posts.
far = patch_dem(base, 2048 + 24, dfmt(990000.0) + dfmt(9990000.0))
regression("dem", "scattered-profiles.dem", far)
# A first-post easting of 1e300: the post index overflowed a 64-bit integer.
regression("dem", "easting-overflow.dem", patch_dem(base, 1024 + 24, dfmt(1e300)))
# A post spacing of 1e-300 m: coordinate / spacing was infinite.
regression("dem", "tiny-spacing.dem", patch_dem(base, 816, "%12.6E%12.6E" % (1e-300, 1e-300)))
# 100,000 elevations declared in a 3 KB file.
regression("dem", "huge-profile.dem", patch_dem(base, 1024 + 12, "%6d" % 100000))
# A Record A corner 1e18 m west of the UTM zone.
regression("dem", "corner-overflow.dem", patch_dem(base, 546, dfmt(-1e18)))


def gltf_variant(mutate, glb_binary=None):
    doc = json.loads(json.dumps(embedded))
    mutate(doc)
    return json.dumps(doc)


regression("gltf", "accessor-past-view.gltf",
           gltf_variant(lambda d: d["accessors"][0].update(count=1000000)))
regression("gltf", "accessor-offset-past-view.gltf",
           gltf_variant(lambda d: d["accessors"][1].update(byteOffset=2147483644)))
regression("gltf", "no-buffer-views.gltf", gltf_variant(lambda d: d.pop("bufferViews")))
regression("gltf", "missing-component-type.gltf",
           gltf_variant(lambda d: d["accessors"][0].pop("componentType")))
def no_target(d):
    d["accessors"].append({"bufferView": 0, "componentType": 5126, "count": 3, "type": "SCALAR",
                           "min": [0], "max": [1]})
    d["animations"] = [{"channels": [{"sampler": 0}],
                        "samplers": [{"input": 4, "output": 0}]}]


regression("gltf", "channel-without-target.gltf", gltf_variant(no_target))
regression("gltf", "buffer-not-object.gltf", gltf_variant(lambda d: d.update(buffers=[5])))
regression("gltf", "node-cycle.gltf", gltf_variant(lambda d: d["nodes"][1].update(children=[0])))
regression("gltf", "deep-extensions.gltf",
           gltf_variant(lambda d: d.update(extensions={"EXT_deep": "@@"})).replace(
               '"@@"', "[" * 20000 + "]" * 20000))
bad_index = triangle_buffer()[:120] + struct.pack("<3H", 0, 1, 7) + b"\0\0"
regression("gltf", "index-past-vertices.gltf", gltf_variant(lambda d: d["buffers"][0].update(
    uri="data:application/octet-stream;base64," + base64.b64encode(bad_index).decode())))
no_bin = glb(gltf_doc(), b"")
no_bin = no_bin[:no_bin.rfind(struct.pack("<II", 0, 0x004E4942))]
no_bin = struct.pack("<III", 0x46546C67, 2, len(no_bin)) + no_bin[12:]
regression("gltf", "glb-without-bin.glb", no_bin)

try:
    full = vdb.FloatGrid(0.0)
    full.name = "density"
    full.copyFromArray(np.full((4, 4, 4), 0.5, dtype=np.float32))
    path = os.path.join(OUT, "vdb", "tmp-full.vdb")
    vdb.write(path, grids=[full])
    fogseed = open(path, "rb").read()
    os.remove(path)
    # The leaf's value mask (4x4x4 active voxels of an 8^3 leaf) is stored in
    # the topology and again before the leaf's values: after the second come
    # the mask-compression code and the chunk size.
    mask = bytearray(64)
    for x in range(4):
        for y in range(4):
            mask[x * 8 + y] = 0x0F
    at = fogseed.rfind(bytes(mask))
    assert at > 0, "leaf mask not found"
    at += 64 + 1
    bad = bytearray(fogseed)
    bad[at:at + 8] = struct.pack("<q", -1000000)  # read into a 2 KB leaf buffer
    regression("vdb", "negative-chunk.vdb", bytes(bad))
    bad = bytearray(fogseed)
    bad[at:at + 8] = struct.pack("<q", 1 << 40)  # a 1 TB compressed chunk
    regression("vdb", "huge-chunk.vdb", bytes(bad))
    bad = bytearray(fogseed)
    bad[57 + 4:57 + 8] = struct.pack("<i", 0x7FFFFFFF)  # grid count after empty file metadata
    regression("vdb", "grid-count.vdb", bytes(bad))
    two = open(os.path.join(OUT, "vdb", "seed-two-grids.vdb"), "rb").read()
    bad = bytearray(two)
    bad[61:65] = struct.pack("<I", 0xF0000000)  # a 4 GB metadata name
    regression("vdb", "huge-string.vdb", bytes(bad))

    tile = vdb.FloatGrid(0.0)
    tile.name = "density"
    tile.fill((0, 0, 0), (4095, 4095, 4095), 0.5)
    tile.prune()
    path = os.path.join(OUT, "vdb", "tmp-tile.vdb")
    vdb.write(path, grids=[tile])
    data = open(path, "rb").read()
    os.remove(path)
    key = struct.pack("<iiif", 0, 0, 0, 0.5) + b"\x01"
    at = data.find(key)
    if at >= 0:
        bad = bytearray(data)
        bad[at + 16] = 2  # a root tile's "active" bool
        regression("vdb", "tile-bool.vdb", bytes(bad))
    else:
        print("tile-bool.vdb: no root tile found")
except NameError as e:
    print("skipping .vdb regressions:", e)
