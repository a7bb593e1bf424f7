"""Shared fixtures of the pytest suite of `import slidelab` (run by ctest: python/CMakeLists.txt)."""
import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
BINARY = os.environ.get("SLIDELAB_BINARY", str(ROOT / "build" / "slidelab"))


@pytest.fixture(autouse=True)
def at_root(monkeypatch):
    """Every test runs from the repository's root, as the README's commands do."""
    monkeypatch.chdir(ROOT)


def cli(*args, check_code=None):
    """Runs the slidelab command; returns (exit code, stdout, stderr)."""
    done = subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True, cwd=ROOT)
    if check_code is not None:
        assert done.returncode == check_code, done.stderr
    return done.returncode, done.stdout, done.stderr


def json_without_wall_times(path):
    """A JSON file with every wall_time_s removed: the only values that differ between two identical runs."""
    def strip(value):
        if isinstance(value, dict):
            return {k: strip(v) for k, v in value.items() if k != "wall_time_s"}
        if isinstance(value, list):
            return [strip(v) for v in value]
        return value
    with open(path, encoding="utf-8") as file:
        return strip(json.load(file))


def shipped_scenarios():
    return sorted(str(p.relative_to(ROOT)) for p in (ROOT / "scenarios").rglob("*.yaml"))
