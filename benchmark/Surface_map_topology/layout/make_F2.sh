#!/bin/sh
# Regenerates benchmark family F2 of the layout embedding benchmark (issue 7; thesis 4.5.1 layouts,
# 4.5.2 perturbation): for five genus-0 animals and k = 8, 16, 24, a layout by constrained
# decimation keeping k geodesic farthest-point landmarks (sampling seed 0), embedded back into the
# same mesh after moving each landmark by a random walk of walked length 0.1 x bounding-box
# diagonal (walk seeds 1 and 2): 5 x 3 x 2 = 30 instances.
#
#   benchmark/Surface_map_topology/layout/make_F2.sh BUILD_DIR
#
# BUILD_DIR holds the generate_layout tool and CGAL's sample meshes (cgal_data/data/meshes).
# Writes into F2/ next to this script:
#   NAME_kK.off, NAME_kK.landmarks          the layout (vertex i at landmark i) and its landmarks
#   NAME_kK_wS.landmarks                     the walked landmarks (embed_layout --landmarks)
#   NAME_kK_wS.off                           the same layout with vertex i at walked landmark i,
#                                            in coordinates normalized to the target's bounding
#                                            box, so that the manifest's 'extremal' landmark spec
#                                            (positions scaled back to the box, nearest vertex)
#                                            selects exactly the walked landmarks (checked below)
# and prints the manifest lines (appended by hand to manifest.txt).
set -eu
[ $# -eq 1 ] || { echo "usage: $0 BUILD_DIR" >&2; exit 1; }
build=$1
tool=$build/examples/Surface_map_topology/generate_layout
meshes=$build/cgal_data/data/meshes
here=$(cd "$(dirname "$0")" && pwd)
out=$here/F2
mkdir -p "$out"
for animal in cow triceratops bull bear armadillo; do
  for k in 8 16 24; do
    base=$out/${animal}_k$k
    for s in 1 2; do
      "$tool" --mesh "$meshes/$animal.off" --samples $k --seed 0 --output "$base.off" \
        --output-landmarks "$base.landmarks" --walk-length 0.1 --walk-seed $s \
        --output-walked-landmarks "${base}_w$s.landmarks" --quiet
      python3 - "$meshes/$animal.off" "$base.off" "${base}_w$s.landmarks" "${base}_w$s.off" <<'EOF'
import sys
def off(path):
    t = [w for line in open(path) for w in line.split('#')[0].split()]
    assert t[0] == 'OFF'
    nv, nf = int(t[1]), int(t[2])
    v = [tuple(float(x) for x in t[4 + 3 * i:7 + 3 * i]) for i in range(nv)]
    f, i = [], 4 + 3 * nv
    for _ in range(nf):
        n = int(t[i]); f.append(t[i + 1:i + 1 + n]); i += 1 + n
    return v, f
target, _ = off(sys.argv[1])
_, faces = off(sys.argv[2])
walked = [int(l) for l in open(sys.argv[3]) if l.strip()]
lo = [min(p[c] for p in target) for c in range(3)]
hi = [max(p[c] for p in target) for c in range(3)]
ctr = [0.5 * (lo[c] + hi[c]) for c in range(3)]
norm = [[(target[w][c] - ctr[c]) / (hi[c] - lo[c]) for c in range(3)] for w in walked]
# The benchmark's 'extremal' spec: q = center + p * extent, then the nearest target vertex.
for w, p in zip(walked, norm):
    q = [ctr[c] + p[c] * (hi[c] - lo[c]) for c in range(3)]
    best = min(range(len(target)), key=lambda i: (sum((target[i][c] - q[c]) ** 2 for c in range(3)), i))
    assert best == w, (sys.argv[4], w, best)
with open(sys.argv[4], 'w') as o:
    o.write('OFF\n%d %d 0\n' % (len(norm), len(faces)))
    for p in norm: o.write('%r %r %r\n' % tuple(p))
    for f in faces: o.write('%d %s\n' % (len(f), ' '.join(f)))
EOF
      printf 'F2_%s_k%s_w%s\tF2_k%s\tcgal:%s\tF2/%s_k%s_w%s.off\textremal\n' $animal $k $s $k $animal $animal $k $s
    done
  done
done
