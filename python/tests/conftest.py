"""Shared fixtures: the source tree, the paraload command, the sample case."""

import os
import pathlib

import pytest

SOURCE = pathlib.Path(os.environ.get("PARALOAD_SOURCE",
                                     pathlib.Path(__file__).resolve().parents[2]))
SAMPLE_DECK = str(SOURCE / "examples" / "sample.deck")
SAMPLE_TOML = str(SOURCE / "examples" / "sample.toml")
SAMPLE_MANUAL = str(SOURCE / "examples" / "sample_manual.toml")


@pytest.fixture
def command():
    """The paraload command of the same build (ctest sets PARALOAD_COMMAND)."""
    path = os.environ.get("PARALOAD_COMMAND")
    if not path:
        pytest.skip("PARALOAD_COMMAND is not set (ctest sets it)")
    return path
