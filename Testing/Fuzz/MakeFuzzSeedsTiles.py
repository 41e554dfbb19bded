#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Writes the fuzz seeds of Testing/Data/Fuzz/tile/: tiny Mapbox Vector Tiles
(protobuf, encoded here from the specification, none copied from data) with
the structure of OpenMapTiles' `building` layer: polygons with a hole and a
multipolygon, numeric and text attributes, a second layer, a gzip-compressed
copy and an empty tile.

    python3 Testing/Fuzz/MakeFuzzSeedsTiles.py
"""
import gzip
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "Data", "Fuzz", "tile")


def varint(v):
    out = bytearray()
    while True:
        b = v & 0x7F
        v >>= 7
        out.append(b | (0x80 if v else 0))
        if not v:
            return bytes(out)


def field(number, wire, payload):
    key = varint((number << 3) | wire)
    if wire == 0:
        return key + varint(payload)
    if wire == 1:
        return key + payload
    return key + varint(len(payload)) + payload  # wire 2: length-delimited


def packed(number, values):
    return field(number, 2, b"".join(varint(v) for v in values))


def zigzag(v):
    return (v << 1) ^ (v >> 31)


def rings_geometry(rings):
    """MoveTo, LineTo..., ClosePath per ring, cursor carried across rings."""
    cmds, cx, cy = [], 0, 0
    for ring in rings:
        x, y = ring[0]
        cmds += [(1 & 7) | (1 << 3), zigzag(x - cx), zigzag(y - cy)]
        cx, cy = x, y
        cmds.append((2 & 7) | ((len(ring) - 1) << 3))
        for x, y in ring[1:]:
            cmds += [zigzag(x - cx), zigzag(y - cy)]
            cx, cy = x, y
        cmds.append((7 & 7) | (1 << 3))
    return cmds


def value(v):
    if isinstance(v, str):
        return field(1, 2, v.encode())
    if isinstance(v, float):
        return field(3, 1, struct.pack("<d", v))
    return field(5, 0, v)


def layer(name, features, extent=4096):
    keys, values, body = [], [], b""
    for fid, (gtype, geometry, props) in enumerate(features, 1):
        tags = []
        for k, v in props.items():
            if k not in keys:
                keys.append(k)
            if v not in values:
                values.append(v)
            tags += [keys.index(k), values.index(v)]
        feature = field(1, 0, fid) + packed(2, tags) + field(3, 0, gtype) + packed(4, geometry)
        body += field(2, 2, feature)
    body += b"".join(field(3, 2, k.encode()) for k in keys)
    body += b"".join(field(4, 2, value(v)) for v in values)
    # Tile.layers (field 3) holding Layer {version 2, name, features, keys, values, extent}.
    return field(3, 2, field(15, 0, 2) + field(1, 2, name.encode()) + body + field(5, 0, extent))


def square(x, y, s, clockwise=True):
    ring = [(x, y), (x + s, y), (x + s, y + s), (x, y + s)]
    return ring if clockwise else ring[::-1]


POLYGON, LINE = 3, 2
buildings = layer("building", [
    (POLYGON, rings_geometry([square(1000, 1000, 400), square(1100, 1100, 100, False)]),
     {"render_height": 24.5, "render_min_height": 0, "colour": "#d0c0b0"}),
    (POLYGON, rings_geometry([square(2000, 2000, 200), square(2600, 2000, 300)]),
     {"render_height": 9, "render_min_height": 3}),
    (POLYGON, rings_geometry([square(3000, 600, 150)]), {"render_height": "12 m"}),
])
roads = layer("transportation", [
    (LINE, [(1 & 7) | (1 << 3), zigzag(100), zigzag(100), (2 & 7) | (2 << 3), zigzag(500),
            zigzag(0), zigzag(0), zigzag(800)], {"class": "primary"}),
])


def put(name, data):
    os.makedirs(OUT, exist_ok=True)
    with open(os.path.join(OUT, "seed-" + name), "wb") as f:
        f.write(data)


put("buildings.pbf", buildings)
put("two-layers.pbf", roads + buildings)
put("buildings-gzip.pbf", gzip.compress(buildings, mtime=0))
put("empty.pbf", b"")
