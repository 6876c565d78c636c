#!/usr/bin/env bash
# Regenerates the peer-written STL and OFF fixtures in fixtures/io/peers/: OpenMesh
# (tools/openmesh/gen_stl_off.cpp against Debian's libopenmesh-dev), then pymeshlab,
# trimesh, meshio and numpy-stl (tools/gen-fixtures-peers-stl-off.py, in the venv of
# tools/setup-venv.sh). All of them save the same 12 x 8 torus (96 vertices, 192
# triangles) that OpenMesh wrote to fixtures/io/openmesh-torus-normals-colors-binary.ply,
# and the six-quad cube of openmesh-cube-quads.ply as OFF.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
fixtures="$here/../fixtures/io"
mkdir -p "$fixtures/peers" "$here/build"
if [ ! -d /usr/include/OpenMesh ]; then
  (apt-get update -qq && apt-get install -y -qq libopenmesh-dev) >&2
fi
g++ -std=c++20 -O1 -o "$here/build/om_gen_stl_off" "$here/openmesh/gen_stl_off.cpp" -lOpenMeshCore
"$here/build/om_gen_stl_off" "$fixtures" "$fixtures/peers"
[ -x "$here/.venv/bin/python" ] || "$here/setup-venv.sh"
"$here/.venv/bin/python" "$here/gen-fixtures-peers-stl-off.py" "$fixtures" "$fixtures/peers"
