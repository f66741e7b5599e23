"""Shared by the interlock pytest suites: the repository, and the CLI to
compare with (INTERLOCK_CLI, set by CTest; else build/apps/interlock)."""

import json
import os
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]

# Dask's worker processes find the package the same way as this one.
os.environ["PYTHONPATH"] = os.pathsep.join(p for p in sys.path if p)


def cli_path() -> pathlib.Path:
    return pathlib.Path(os.environ.get("INTERLOCK_CLI", ROOT / "build" / "apps" / "interlock"))


def cli_json(*arguments) -> dict:
    """`interlock ARGUMENTS --json`, parsed."""
    done = subprocess.run([str(cli_path()), *map(str, arguments), "--json"], capture_output=True, text=True,
                          check=True, cwd=ROOT)
    return json.loads(done.stdout)


@pytest.fixture
def root() -> pathlib.Path:
    return ROOT
