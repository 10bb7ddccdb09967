"""Writes the hostile-input corpus: broken exports, degenerate geometry, lying headers.

usage: generate_hostile.py OUT_DIR
Every file is made here from scratch (nothing third-party); the tests feed each one to
toon-render and to the filters directly: a valid result or a one-line error, never a crash.
"""

import math
import os
import struct
import sys

out = sys.argv[1]
os.makedirs(out, exist_ok=True)


def write(name, data):
    mode = "wb" if isinstance(data, bytes) else "w"
    with open(os.path.join(out, name), mode) as f:
        f.write(data)


def off(vertices, faces, header=None):
    lines = [header or "OFF", "%d %d 0" % (len(vertices), len(faces))]
    lines += [" ".join(repr(float(c)) if isinstance(c, float) else str(c) for c in v) for v in vertices]
    lines += [" ".join(str(i) for i in [len(f)] + list(f)) for f in faces]
    return "\n".join(lines) + "\n"


def grid(n, z=lambda x, y: 0.0):
    vertices = [(float(i) / n, float(j) / n, z(i / n, j / n)) for j in range(n + 1) for i in range(n + 1)]
    faces = []
    for j in range(n):
        for i in range(n):
            a = j * (n + 1) + i
            faces += [(a, a + 1, a + n + 2), (a, a + n + 2, a + n + 1)]
    return vertices, faces


dome = lambda x, y: 0.5 - (x - 0.5) ** 2 - (y - 0.5) ** 2  # noqa: E731
V, F = grid(12, dome)
good_off = off(V, F)

# Empty and truncated files.
for ext in ("off", "ply", "stl", "obj", "vtp", "vtk"):
    write("empty." + ext, "")
write("truncated.off", good_off[: len(good_off) // 2])
ply_header = ("ply\nformat ascii 1.0\nelement vertex %d\nproperty float x\nproperty float y\n"
              "property float z\nelement face %d\nproperty list uchar int vertex_indices\nend_header\n")
ply_body = "".join("%g %g %g\n" % v for v in V) + "".join("3 %d %d %d\n" % f for f in F)
write("truncated-ascii.ply", (ply_header % (len(V), len(F)) + ply_body)[:-400])
binary_header = ply_header.replace("ascii", "binary_little_endian") % (len(V), len(F))
binary = binary_header.encode() + b"".join(struct.pack("<3f", *v) for v in V) + b"".join(
    struct.pack("<B3i", 3, *f) for f in F)
write("truncated-binary.ply", binary[: len(binary) - 300])
stl = b"\0" * 80 + struct.pack("<I", len(F)) + b"".join(
    struct.pack("<12fH", 0, 0, 1, *V[a], *V[b], *V[c], 0) for a, b, c in F)
write("truncated-binary.stl", stl[: len(stl) // 2])
write("truncated-ascii.stl", "solid t\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0\n")

# Bad indices.
write("index-out-of-range.off", off(V, F + [(0, 1, 10 ** 6)]))
write("index-negative.off", off(V, F + [(0, -1, 2)]))
write("index-out-of-range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99\n")

# Non-finite and extreme coordinates.
nan_v = list(V)
nan_v[5] = (float("nan"), 0.0, 0.0)
nan_v[9] = (0.0, float("inf"), 0.0)
write("nan-inf.off", off(nan_v, F).replace("nan", "nan").replace("inf", "inf"))
write("huge-1e30.off", off([tuple(c * 1e30 for c in v) for v in V], F))
write("tiny-1e-30.off", off([tuple(c * 1e-30 for c in v) for v in V], F))
write("overflow-1e400.off", off(V, F).replace(repr(V[7][0]), "1e400", 1))

# Degenerate and messy topology.
write("zero-area.off", off([(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (2.0, 0.0, 0.0), (0.0, 1.0, 0.0)],
                           [(0, 1, 2), (0, 0, 3), (1, 1, 1)]))
write("repeated-vertex.off", off(V, [(a, a, b) for a, b, c in F[:20]] + F))
write("duplicate-vertices.off", off(V + V, F + [(a + len(V), b + len(V), c + len(V)) for a, b, c in F]))
fan = [(0.0, 0.0, 0.0), (0.0, 0.0, 1.0)] + [(math.cos(t), math.sin(t), 0.5) for t in
                                            [k * 2 * math.pi / 5 for k in range(5)]]
write("non-manifold-edge.off", off(fan, [(0, 1, 2 + k) for k in range(5)]))
bowtie = [(0.0, 0.0, 0.0), (1.0, 0.1, 0.0), (1.0, -0.1, 0.0), (-1.0, 0.1, 0.0), (-1.0, -0.1, 0.0)]
write("non-manifold-vertex.off", off(bowtie, [(0, 1, 2), (0, 3, 4)]))
write("isolated-vertices.off", off(V + [(5.0, 5.0, 5.0), (6.0, 6.0, 6.0)], F))
write("mixed-orientation.off", off(V, [f if k % 2 else (f[0], f[2], f[1]) for k, f in enumerate(F)]))
polygon = [(math.cos(2 * math.pi * k / 300), math.sin(2 * math.pi * k / 300), 0.0) for k in range(300)]
write("polygon-300.off", off(polygon, [tuple(range(300))]))

# No faces at all.
write("lines-only.vtk", "# vtk DataFile Version 3.0\nlines\nASCII\nDATASET POLYDATA\n"
      "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nLINES 1 4\n3 0 1 2\n")
write("points-only.vtk", "# vtk DataFile Version 3.0\npoints\nASCII\nDATASET POLYDATA\n"
      "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nVERTICES 1 4\n3 0 1 2\n")
write("points-only.off", off(V, []))

# Headers that lie.
write("billion-vertices.off", "OFF\n1000000000 1000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
write("billion-vertices.ply", (ply_header % (10 ** 9, 10 ** 9)) + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
write("billion-faces.stl", b"\0" * 80 + struct.pack("<I", 10 ** 9) + stl[84:84 + 50 * 4])
write("not-a-mesh.off", "\x00\x01\x02binary garbage\xff\n")
write("wrong-extension.xyz", good_off)
print("wrote the hostile corpus into", out)
