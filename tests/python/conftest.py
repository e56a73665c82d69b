"""Shared by the pytest files: the program (its JSON and run folders are the reference the
bindings must equal), run from the CTest environment (JETDDP_CLI, PYTHONPATH)."""
import json
import os
import subprocess

import pytest


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("JETDDP_CLI")
    assert path and os.path.isfile(path), "JETDDP_CLI must name the built jetddp program"
    return path


@pytest.fixture(scope="session")
def program_json(cli):
    """The summary `jetddp solve ARGS --json` prints."""

    def run(*args):
        done = subprocess.run([cli, "solve", *args, "--json"], capture_output=True, text=True)
        assert done.returncode in (0, 3), done.stderr
        return json.loads(done.stdout)

    return run


@pytest.fixture(scope="session")
def program_error(cli):
    """The one line `jetddp solve ARGS` prints on bad usage (exit code 2)."""

    def run(*args):
        done = subprocess.run([cli, "solve", *args], capture_output=True, text=True)
        assert done.returncode == 2, done.stdout
        return done.stderr.strip()

    return run
