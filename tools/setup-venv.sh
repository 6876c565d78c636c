#!/usr/bin/env bash
# Creates tools/.venv (git-ignored) with pymeshlab and numpy, used by
# tools/gen-fixtures-meshlab.py and tools/crosscheck-io.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
if [ ! -x "$here/.venv/bin/python" ]; then
  python3 -m venv "$here/.venv"
fi
"$here/.venv/bin/pip" install --quiet --disable-pip-version-check pymeshlab numpy
