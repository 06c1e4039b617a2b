"""Shared fixtures of the Python module's tests: the CLI binary and the source tree (set by
ctest, tests/python/extra.cmake), and a helper that runs the CLI."""

import os
import subprocess
import sys

import pytest

SOURCE_DIR = os.environ.get(
    "FUZZYFORCE_SOURCE_DIR", os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
)
CLI = os.environ.get("FUZZYFORCE_CLI", os.path.join(SOURCE_DIR, "build", "fuzzyforce"))


def source_path(*parts):
    return os.path.join(SOURCE_DIR, *parts)


def cli(*args, check=True):
    """Run the fuzzyforce CLI; returns the CompletedProcess (text)."""
    p = subprocess.run([CLI, *args], capture_output=True, text=True, cwd=SOURCE_DIR)
    if check and p.returncode != 0:
        raise AssertionError(f"{CLI} {' '.join(args)} failed ({p.returncode}): {p.stderr}")
    return p


@pytest.fixture(scope="session")
def ff():
    import fuzzyforce

    return fuzzyforce
