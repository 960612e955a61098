#!/usr/bin/env python3
"""Writes the small example meshes of assets/meshes (run from anywhere; deterministic output).

cube.{obj,stl,ply,glb}: the unit cube [0,1]^3, 12 outward-facing triangles, one per format.
tower.obj: a 10 x 10 m square tower 60 m tall with a 10 m pyramid roof, base centred at the origin.
aircraft.obj: the playback's aircraft, nose along +x, length 1 centred at the origin, wings in x-y, fin up.
"""
import json
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))

CUBE_V = [(x, y, z) for z in (0, 1) for y in (0, 1) for x in (0, 1)]
# Quads as corner indices, counter-clockwise seen from outside.
CUBE_Q = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
CUBE_T = [t for a, b, c, d in CUBE_Q for t in ((a, b, c), (a, c, d))]


def tower():
    h, roof, s = 60.0, 10.0, 5.0
    v = [(x, y, z) for z in (0.0, h) for (x, y) in ((-s, -s), (s, -s), (s, s), (-s, s))]
    v.append((0.0, 0.0, h + roof))
    t = [(0, 2, 1), (0, 3, 2)]  # floor, facing down
    for i in range(4):
        j = (i + 1) % 4
        t += [(i, j, 4 + j), (i, 4 + j, 4 + i)]  # walls
        t.append((4 + i, 4 + j, 8))  # roof
    return v, t


def aircraft():
    # A closed diamond-section fuselage, then thin flat wings, tailplane and fin (two-sided triangles).
    v = [(0.5, 0, 0), (-0.5, 0, 0), (0.1, 0.06, 0), (0.1, -0.06, 0), (0.1, 0, 0.06), (0.1, 0, -0.05)]
    t = [(0, 2, 4), (0, 4, 3), (0, 3, 5), (0, 5, 2), (1, 4, 2), (1, 3, 4), (1, 5, 3), (1, 2, 5)]

    def plate(corners):
        i = len(v)
        v.extend(corners)
        t.extend([(i, i + 1, i + 2), (i, i + 2, i + 3)])

    plate([(0.12, 0.0, 0.0), (-0.12, 0.0, 0.0), (-0.2, 0.45, 0.02), (-0.05, 0.45, 0.02)])  # left wing
    plate([(0.12, 0.0, 0.0), (-0.05, -0.45, 0.02), (-0.2, -0.45, 0.02), (-0.12, 0.0, 0.0)])  # right wing
    plate([(-0.35, 0.0, 0.0), (-0.5, 0.0, 0.0), (-0.52, 0.18, 0.0), (-0.42, 0.18, 0.0)])  # tailplane
    plate([(-0.35, 0.0, 0.0), (-0.42, -0.18, 0.0), (-0.52, -0.18, 0.0), (-0.5, 0.0, 0.0)])
    plate([(-0.33, 0.0, 0.02), (-0.5, 0.0, 0.02), (-0.52, 0.0, 0.2), (-0.44, 0.0, 0.2)])  # fin
    return v, t


def normal(v, t):
    a, b, c = (v[i] for i in t)
    u = [b[k] - a[k] for k in range(3)]
    w = [c[k] - a[k] for k in range(3)]
    n = (u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0])
    length = sum(x * x for x in n) ** 0.5
    return tuple(x / length for x in n)


def write_obj(path, v, t, name):
    with open(path, "w") as f:
        f.write(f"# {name}\no {name}\n")
        f.writelines(f"v {x:g} {y:g} {z:g}\n" for x, y, z in v)
        f.writelines(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in t)


def write_stl(path, v, t):
    with open(path, "w") as f:
        f.write("solid cube\n")
        for tri in t:
            f.write("  facet normal {:g} {:g} {:g}\n    outer loop\n".format(*normal(v, tri)))
            f.writelines("      vertex {:g} {:g} {:g}\n".format(*v[i]) for i in tri)
            f.write("    endloop\n  endfacet\n")
        f.write("endsolid cube\n")


def write_ply(path, v, t):
    with open(path, "w") as f:
        f.write(f"ply\nformat ascii 1.0\nelement vertex {len(v)}\nproperty float x\nproperty float y\n"
                f"property float z\nelement face {len(t)}\nproperty list uchar int vertex_indices\nend_header\n")
        f.writelines(f"{x:g} {y:g} {z:g}\n" for x, y, z in v)
        f.writelines(f"3 {a} {b} {c}\n" for a, b, c in t)


def write_glb(path, v, t):
    positions = b"".join(struct.pack("<3f", *p) for p in v)
    indices = b"".join(struct.pack("<3H", *tri) for tri in t)
    indices += b"\0" * (-len(indices) % 4)
    binary = positions + indices
    doc = {
        "asset": {"version": "2.0", "generator": "slalom assets/meshes/make_meshes.py"},
        "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0, "name": "cube"}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "mode": 4}]}],
        "buffers": [{"byteLength": len(binary)}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": len(positions), "target": 34962},
            {"buffer": 0, "byteOffset": len(positions), "byteLength": len(t) * 6, "target": 34963},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": len(v), "type": "VEC3",
             "min": [min(p[k] for p in v) for k in range(3)], "max": [max(p[k] for p in v) for k in range(3)]},
            {"bufferView": 1, "componentType": 5123, "count": len(t) * 3, "type": "SCALAR"},
        ],
    }
    text = json.dumps(doc, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    body = struct.pack("<I4s", len(text), b"JSON") + text + struct.pack("<I4s", len(binary), b"BIN\0") + binary
    with open(path, "wb") as f:
        f.write(struct.pack("<4sII", b"glTF", 2, 12 + len(body)) + body)


if __name__ == "__main__":
    write_obj(os.path.join(HERE, "cube.obj"), CUBE_V, CUBE_T, "cube")
    write_stl(os.path.join(HERE, "cube.stl"), CUBE_V, CUBE_T)
    write_ply(os.path.join(HERE, "cube.ply"), CUBE_V, CUBE_T)
    write_glb(os.path.join(HERE, "cube.glb"), CUBE_V, CUBE_T)
    write_obj(os.path.join(HERE, "tower.obj"), *tower(), "tower")
    write_obj(os.path.join(HERE, "aircraft.obj"), *aircraft(), "aircraft")
