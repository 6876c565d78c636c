#!/usr/bin/env bash
# Regenerates the OpenMesh-written fixtures in fixtures/io/ (openmesh-*):
# compiles tools/openmesh/gen_fixtures.cpp against Debian's libopenmesh-dev.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
if [ ! -d /usr/include/OpenMesh ]; then
  (apt-get update -qq && apt-get install -y -qq libopenmesh-dev) >&2
fi
mkdir -p "$here/build"
g++ -std=c++20 -O1 -o "$here/build/om_gen_fixtures" "$here/openmesh/gen_fixtures.cpp" -lOpenMeshCore
"$here/build/om_gen_fixtures" "$here/../fixtures/io"
