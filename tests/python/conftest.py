"""Shared by the Python tests: the project root, the wpg command, a scratch directory."""
import os
import subprocess

import pytest

ROOT = os.environ.get("WPG_SOURCE_DIR", os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
WPG = os.environ.get("WPG_CLI", os.path.join(ROOT, "build", "tools", "cli", "wpg"))


@pytest.fixture
def cli(tmp_path):
    """Runs `wpg ARGS...` in tmp_path; returns the completed process (output checked by the test)."""

    def run(*args):
        return subprocess.run([WPG, *map(str, args)], capture_output=True, text=True, cwd=tmp_path)

    return run


def scenario(name):
    return os.path.join(ROOT, "scenarios", name + ".yaml")
