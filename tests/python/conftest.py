"""Shared fixtures of the Python module's tests (run by ctest: tests/CMakeLists.txt).

The module comes from PYTHONPATH (build/python); the CLI to compare it with from ODOLAB_BINARY.
"""
import json
import os
import pathlib
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def odolab_binary():
    path = os.environ.get("ODOLAB_BINARY", str(REPO / "build" / "odolab"))
    if not os.path.exists(path):
        pytest.fail(f"no odolab binary at {path} (set ODOLAB_BINARY)")
    return path


@pytest.fixture(scope="session")
def cli(odolab_binary):
    """Runs `odolab ARGS...` from the repository; returns the CompletedProcess."""

    def run(*args, check=True):
        result = subprocess.run([odolab_binary, *map(str, args)], cwd=REPO,
                                capture_output=True, text=True)
        if check and result.returncode != 0:
            raise AssertionError(f"odolab {' '.join(map(str, args))} failed "
                                 f"({result.returncode}): {result.stderr}")
        return result

    return run


@pytest.fixture(scope="session")
def cli_json(cli):
    return lambda *args: json.loads(cli(*args).stdout)
