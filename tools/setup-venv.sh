#!/usr/bin/env bash
# Creates tools/.venv (git-ignored) with pymeshlab, numpy and trimesh (with pillow
# and scipy, which its texture and edge code imports), used by
# tools/gen-fixtures-meshlab.py, tools/crosscheck-io and tools/crosscheck-triangle; meshio and
# numpy-stl too, for tools/gen-fixtures-peers-stl-off.sh and the STL part of tools/bench-io.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
if [ ! -x "$here/.venv/bin/python" ]; then
  python3 -m venv "$here/.venv"
fi
"$here/.venv/bin/pip" install --quiet --disable-pip-version-check pymeshlab numpy trimesh==5.2.0 pillow==13.0.0 scipy==1.17.1 triangle==20250106 meshio==5.3.5 numpy-stl==4.1.1
