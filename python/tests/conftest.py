"""Shared helpers: the repository's fixtures and, when built, the `chimesh`
binary the Python results are checked against (CHIMESH_BIN, else
target/release or target/debug of the repository)."""

import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
FIXTURES = ROOT / "fixtures"


def fixture(rel):
    return FIXTURES / rel


def _binary():
    given = os.environ.get("CHIMESH_BIN")
    if given:
        return pathlib.Path(given)
    for profile in ("debug", "release"):
        path = ROOT / "target" / profile / "chimesh"
        if path.exists():
            return path
    return None


@pytest.fixture(scope="session")
def cli():
    """Runs the chimesh binary in the repository root; skips without one."""
    binary = _binary()
    if binary is None or not binary.exists():
        pytest.skip("no chimesh binary (cargo build, or set CHIMESH_BIN)")

    def run(*args, check=True):
        done = subprocess.run(
            [str(binary), *map(str, args)], cwd=ROOT, capture_output=True, text=True
        )
        if check and done.returncode != 0:
            raise AssertionError(f"chimesh {args} failed: {done.stderr}")
        return done

    run.json = lambda *args: json.loads(run(*args).stdout)
    return run
