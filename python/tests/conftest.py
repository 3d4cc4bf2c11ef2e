"""Shared fixtures: the source tree, the paraload command, the sample case."""

import os
import pathlib

import pytest

SOURCE = pathlib.Path(os.environ.get("PARALOAD_SOURCE",
                                     pathlib.Path(__file__).resolve().parents[2]))
SAMPLE_DECK = str(SOURCE / "examples" / "sample.deck")
SAMPLE_TOML = str(SOURCE / "examples" / "sample.toml")
SAMPLE_MANUAL = str(SOURCE / "examples" / "sample_manual.toml")
REEFED_MAIN = str(SOURCE / "examples" / "reefed_main.toml")


@pytest.fixture
def command():
    """The paraload command of the same build (ctest sets PARALOAD_COMMAND)."""
    path = os.environ.get("PARALOAD_COMMAND")
    if not path:
        pytest.skip("PARALOAD_COMMAND is not set (ctest sets it)")
    return path


def assert_runs_without_the_gil(call):
    """Runs `call` on another thread while this one keeps running Python.

    With the GIL held through the call, this thread could not run until it
    returned: the test sees no ticks in the middle half of the call's time.
    """
    import threading
    import time

    window = {}

    def worker():
        window["start"] = time.perf_counter()
        call()
        window["end"] = time.perf_counter()

    thread = threading.Thread(target=worker)
    ticks = []
    thread.start()
    while thread.is_alive():
        ticks.append(time.perf_counter())
    thread.join()
    start, end = window["start"], window["end"]
    middle = [t for t in ticks if start + 0.25 * (end - start) < t < end - 0.25 * (end - start)]
    assert end - start > 0.01
    assert len(middle) > 100
