#!/usr/bin/env python3
# Coarse sphere targets of the layout embedding benchmark (issue 7, manifest_coarse.txt):
# icospheres, the icosahedron of icosahedron.off with every triangle split into four, L times,
# and every new vertex projected to the unit sphere: 10 * 4^L + 2 vertices (L = 1, 2, 3:
# 42, 162, 642). On the smallest the branch-and-bound of the sound path model can exhaust its
# tree for an icosahedron layout (no embedding of that model cheaper than its best), which it
# cannot on the CGAL sample spheres.
#
#   make_icospheres.py [--levels 1,2,3] [--output-dir DIR]
#
# Writes DIR/icosphere_VERTICES.off (DIR: coarse/ next to this script), faces oriented outward
# as in icosahedron.off. Deterministic: the same bytes on every run (the committed files are
# its output; rerun and `git diff` to check). Standard library only.
# SPDX-License-Identifier: GPL-3.0-or-later
import argparse
import math
import os

# The 12 vertices and 20 outward faces of icosahedron.off (same order).
A, B = 0.52573111211913359, 0.85065080835203999
BASE_VERTICES = [(-A, B, 0), (A, B, 0), (-A, -B, 0), (A, -B, 0), (0, -A, B), (0, A, B),
                 (0, -A, -B), (0, A, -B), (B, 0, -A), (B, 0, A), (-B, 0, -A), (-B, 0, A)]
BASE_FACES = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
              (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
              (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]


def normalized(p):
    n = math.sqrt(sum(c * c for c in p))
    return tuple(c / n for c in p)


def subdivide(vertices, faces):
    """One 1-to-4 split; the midpoint of each edge is created once and projected to the sphere."""
    vertices = list(vertices)
    midpoint = {}

    def mid(i, j):
        key = (min(i, j), max(i, j))
        if key not in midpoint:
            midpoint[key] = len(vertices)
            vertices.append(normalized(tuple((a + b) / 2 for a, b in zip(vertices[i], vertices[j]))))
        return midpoint[key]

    out = []
    for a, b, c in faces:
        ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
        out += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
    return vertices, out


def icosphere(level):
    vertices, faces = [normalized(p) for p in BASE_VERTICES], list(BASE_FACES)
    for _ in range(level):
        vertices, faces = subdivide(vertices, faces)
    return vertices, faces


def write_off(path, level, vertices, faces):
    with open(path, "w", newline="\n") as f:
        f.write("OFF\n")
        f.write(f"# icosphere level {level}: icosahedron split 1-to-4 {level} times, vertices on the unit sphere,\n")
        f.write("# faces oriented outward (make_icospheres.py)\n")
        f.write(f"{len(vertices)} {len(faces)} 0\n")
        for p in vertices:
            f.write(" ".join(repr(c + 0.0) for c in p) + "\n")
        for t in faces:
            f.write("3 %d %d %d\n" % t)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description="Writes the icospheres of manifest_coarse.txt as OFF files.")
    ap.add_argument("--levels", default="1,2,3", help="comma-separated subdivision levels (default 1,2,3)")
    ap.add_argument("--output-dir", default=os.path.join(here, "coarse"))
    args = ap.parse_args()
    os.makedirs(args.output_dir, exist_ok=True)
    for level in (int(s) for s in args.levels.split(",")):
        vertices, faces = icosphere(level)
        assert len(vertices) == 10 * 4 ** level + 2 and len(faces) == 20 * 4 ** level
        path = os.path.join(args.output_dir, f"icosphere_{len(vertices)}.off")
        write_off(path, level, vertices, faces)
        print(path, len(vertices), "vertices", len(faces), "faces")


if __name__ == "__main__":
    main()
