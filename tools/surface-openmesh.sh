#!/usr/bin/env bash
# Cross-check of `chimesh surface` files with OpenMesh 9 (issue 6).
#
# Writes every kind as PLY and OBJ, reads each back with OpenMesh's
# read_mesh (tools/surface-openmesh/read_counts.cpp) and compares with what
# chimesh wrote. The torus and the cylinder must come back whole (same
# vertices, faces, χ) — otherwise this script exits 1. For the Möbius band,
# Klein bottle and RP² it records how OpenMesh damages them: its add_face
# refuses faces across orientation-reversing seams ("complex edge") and its
# reader re-adds them on duplicated vertices, cutting the surface open.
#
# Usage: tools/surface-openmesh.sh [h]   (default h = 0.125, the 8×8 grid of issue 4)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
h=${1:-0.125}
out="$here/build/surface-openmesh"
mkdir -p "$out"

if [ ! -d /usr/include/OpenMesh ]; then
  echo "installing libopenmesh-dev (OpenMesh 9) for the cross-check" >&2
  (apt-get update -qq && apt-get install -y -qq libopenmesh-dev) >&2
fi
g++ -O2 -o "$out/read_counts" "$here/surface-openmesh/read_counts.cpp" -lOpenMeshCore

cargo build --quiet --manifest-path "$root/Cargo.toml"
chimesh="$root/target/debug/chimesh"

files=()
summary="$out/chimesh.txt"
: > "$summary"
for kind in disk cylinder mobius torus klein rp2 sphere; do
  "$chimesh" surface "$kind" --h "$h" -o "$out/$kind.ply" -o "$out/$kind.obj" > "$out/$kind.txt"
  # "vertices V  edges E  faces F  χ = X  boundary loops B"
  counts=$(grep '^vertices' "$out/$kind.txt")
  echo "$kind $counts" >> "$summary"
  files+=("$out/$kind.ply" "$out/$kind.obj")
done

: > "$out/openmesh.jsonl"
for f in "${files[@]}"; do
  # OpenMesh logs each face its add_face refuses ("complex edge") on stderr.
  "$out/read_counts" "$f" 2> "$f.openmesh-log" >> "$out/openmesh.jsonl" || true
done

python3 - "$summary" "$out/openmesh.jsonl" <<'PY'
import json, os, re, sys
chimesh = {}
for line in open(sys.argv[1]):
    kind = line.split()[0]
    nums = re.findall(r"-?\d+", line.split(None, 1)[1])
    chimesh[kind] = dict(zip(["vertices", "edges", "faces", "euler", "loops"], map(int, nums)))
print(f"{'file':14} {'chimesh V/F/χ':>16} {'OpenMesh V/F/χ':>16} {'refused':>8} {'lost':>5} {'extra vertices':>15}")
failed = False
for line in open(sys.argv[2]):
    r = json.loads(line)
    name = os.path.basename(r["file"])
    kind = name.rsplit(".", 1)[0]
    c = chimesh[kind]
    if "error" in r:
        print(f"{name:14} OpenMesh could not read it: {r['error']}")
        failed = True
        continue
    refused = open(r["file"] + ".openmesh-log").read().count("complex edge")
    lost = c["faces"] - r["faces"]
    extra = r["vertices"] - c["vertices"]
    print(f"{name:14} {c['vertices']:>5}/{c['faces']:>4}/{c['euler']:>3}   {r['vertices']:>5}/{r['faces']:>4}/{r['euler']:>3}   {refused:>8} {lost:>5} {extra:>15}")
    whole = refused == 0 and lost == 0 and extra == 0 and r["euler"] == c["euler"]
    if kind in ("torus", "cylinder") and not whole:
        failed = True
print("refused: faces OpenMesh's add_face refused ('complex edge'); its reader then re-adds them")
print("on duplicated vertices ('extra vertices'), cutting the surface open; lost: faces missing.")
print("(OpenMesh's PLY reader logs no refusals; the duplicated vertices show the same cut.)")
if failed:
    print("FAIL: OpenMesh did not read the torus and cylinder back whole")
    sys.exit(1)
print("ok: torus and cylinder read back whole by OpenMesh")
PY
