#!/usr/bin/env bash
# Half-edge core speed: chimesh bulk build and add_face loop vs OpenMesh's
# add_face loop on a 2-million-triangle torus grid (n = 1000), medians of 5.
# Usage: tools/bench-core.sh [n] [runs]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
n=${1:-1000}
runs=${2:-5}
out="$here/build"
mkdir -p "$out"

cargo build --release --quiet --manifest-path "$here/bench-core/Cargo.toml" --target-dir "$out/bench-core"
chimesh_lines=$("$out/bench-core/release/bench-core" "$n" "$runs")
echo "$chimesh_lines"

if [ ! -d /usr/include/OpenMesh ]; then
  echo "installing libopenmesh-dev (OpenMesh 9) for the peer measurement" >&2
  (apt-get update -qq && apt-get install -y -qq libopenmesh-dev) >&2
fi
g++ -O2 -DNDEBUG -o "$out/openmesh_add_face" "$here/bench-core/openmesh_add_face.cpp" -lOpenMeshCore
om_line=$("$out/openmesh_add_face" "$n" "$runs")
echo "$om_line"

python3 - "$chimesh_lines" "$om_line" <<'PY'
import json, sys
rows = [json.loads(l) for l in sys.argv[1].splitlines() + [sys.argv[2]]]
om = next(r for r in rows if r["tool"] == "openmesh")
print(f"\n{'tool':10} {'operation':15} {'faces/s (wall)':>15} {'faces/CPU-s':>14} {'vs OpenMesh (CPU)':>18}")
for r in rows:
    print(f"{r['tool']:10} {r['op']:15} {r['faces_per_s']:15,.0f} {r['faces_per_cpu_s']:14,.0f} {r['faces_per_cpu_s'] / om['faces_per_cpu_s']:17.2f}x")
print("\nCPU seconds are the thread's own (CLOCK_THREAD_CPUTIME_ID): robust to other load on the machine.")
PY
