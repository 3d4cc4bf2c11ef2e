"""paraload.disperse against `paraload disperse`: the same database, bit for
bit, on threads and on a Dask LocalCluster; Study.cases, report and rerun."""

import faulthandler
import json
import sqlite3
import struct
import subprocess

import numpy as np
import pytest

import paraload
from conftest import SOURCE, assert_runs_without_the_gil

EXAMPLE = str(SOURCE / "examples" / "sample_dispersion.toml")


def table(db, name):
    """Every column of every row with its SQLite type, in case order."""
    with sqlite3.connect(db) as c:
        columns = [r[1] for r in c.execute(f"PRAGMA table_info({name})")]
        select = ", ".join(f'"{k}", typeof("{k}")' for k in columns)
        order = " ORDER BY case_index" if name == "cases" else ""
        return columns, c.execute(f"SELECT {select} FROM {name}{order}").fetchall()


def same_bits(a, b):
    return struct.pack("<d", a) == struct.pack("<d", b)


def assert_same_study(a, b, cases):
    columns_a, rows_a = table(a, "cases")
    columns_b, rows_b = table(b, "cases")
    assert columns_a == columns_b
    assert len(rows_a) == cases
    for row_a, row_b in zip(rows_a, rows_b):
        assert len(row_a) == len(row_b)
        for x, y in zip(row_a, row_b):
            # Floats by their bits (== would take -0.0 for 0.0).
            assert type(x) is type(y) and (same_bits(x, y) if isinstance(x, float) else x == y), \
                (row_a[0], x, y)
    assert table(a, "study") == table(b, "study")


def test_disperse_writes_the_commands_database(command, tmp_path):
    by_command, by_python = str(tmp_path / "command.db"), str(tmp_path / "python.db")
    subprocess.run([command, "disperse", EXAMPLE, "-n", "40", "--threads", "2", "-q",
                    "-o", by_command], check=True)
    study = paraload.disperse(EXAMPLE, 40, threads=2, db=by_python)
    assert study.db == by_python and len(study) == 40
    assert_same_study(by_command, by_python, 40)
    # The rows are real runs: the draws and the peaks differ between cases.
    cases = study.cases
    assert (cases["status"] == "ok").all()
    assert len(set(cases["peak_tension_N"])) == 40


def test_seed_sampling_and_text_as_the_commands_options(command, tmp_path):
    by_command, by_python = str(tmp_path / "command.db"), str(tmp_path / "python.db")
    subprocess.run([command, "disperse", EXAMPLE, "-n", "16", "--seed", "7", "--sampling", "lhs",
                    "-q", "-o", by_command], check=True)
    with open(EXAMPLE, encoding="utf-8") as f:
        text = f.read()
    study = paraload.disperse(text, 16, seed=7, sampling="lhs", db=by_python)
    assert study.info["seed"] == 7 and study.info["sampling"] == "lhs"
    assert_same_study(by_command, by_python, 16)
    # Latin hypercube: one draw in each of the 16 strata of each input's uniform
    # is not visible here, but another seed is another study.
    other = paraload.disperse(text, 16, seed=8, sampling="lhs")
    assert not np.array_equal(other.cases[study.inputs[0]], study.cases[study.inputs[0]])


def test_a_study_releases_the_gil(tmp_path):
    # While another thread runs a study, this thread keeps running Python:
    # with the GIL held it could not until the study returned.
    assert_runs_without_the_gil(lambda: paraload.disperse(EXAMPLE, 30, db=tmp_path / "s.db"))


def test_cases_array_and_pandas_hold_the_database(tmp_path):
    study = paraload.disperse(EXAMPLE, 12, db=tmp_path / "s.db")
    cases = study.cases
    assert cases.dtype.names[:3] == ("case_index", "status", "message")
    assert list(cases.dtype.names[3:]) == study.inputs + study.outputs
    assert list(cases["case_index"]) == list(range(12))
    with sqlite3.connect(study.db) as c:
        tension = [r[0] for r in c.execute("SELECT peak_tension_N FROM cases ORDER BY case_index")]
    assert all(same_bits(a, b) for a, b in zip(cases["peak_tension_N"], tension))
    pd = pytest.importorskip("pandas")
    frame = study.to_pandas()
    assert isinstance(frame, pd.DataFrame) and len(frame) == 12
    assert frame.loc[5, "peak_tension_N"] == cases["peak_tension_N"][5]


def test_a_second_call_completes_the_study_and_another_is_refused(tmp_path):
    db = str(tmp_path / "s.db")
    whole = paraload.disperse(EXAMPLE, 10, db=tmp_path / "whole.db")
    paraload.disperse(EXAMPLE, 10, db=db)
    with sqlite3.connect(db) as c:
        c.execute("DELETE FROM cases WHERE case_index IN (2, 7)")
    assert len(paraload.Study(db)) == 8
    paraload.disperse(EXAMPLE, 10, db=db)
    assert_same_study(whole.db, db, 10)
    with pytest.raises(paraload.StudyError, match="seed"):
        paraload.disperse(EXAMPLE, 10, seed=99, db=db)


def test_bad_arguments_are_refused_with_their_name(tmp_path):
    with pytest.raises(ValueError, match="n: expected a positive"):
        paraload.disperse(EXAMPLE, 0)
    with pytest.raises(ValueError, match="sampling"):
        paraload.disperse(EXAMPLE, 4, sampling="sobol")
    with pytest.raises(FileNotFoundError, match="no_such.toml"):
        paraload.disperse(str(tmp_path / "no_such.toml"), 4)
    with pytest.raises(paraload.InputError, match="dispers"):
        paraload.disperse(str(SOURCE / "examples" / "sample.toml"), 4)
    with pytest.raises(TypeError, match="dispersions"):
        paraload.disperse(paraload.load(EXAMPLE), 4)


def test_rerun_reproduces_the_stored_outputs_bit_for_bit(tmp_path):
    study = paraload.disperse(EXAMPLE, 8, db=tmp_path / "s.db")
    cases = study.cases
    for i in (0, 5):
        case = study.rerun(i)
        summary = paraload.run(case).summary
        compared = 0
        for name in study.outputs:
            if isinstance(summary.get(name), float):
                assert same_bits(summary[name], cases[name][i]), (i, name)
                compared += 1
        assert compared >= 5 and "peak_tension_N" in summary
    with pytest.raises(IndexError, match="0 to 7"):
        study.rerun(8)


def test_report_is_the_commands(command, tmp_path):
    study = paraload.disperse(EXAMPLE, 30, threads=2, db=tmp_path / "s.db")
    with pytest.warns(UserWarning, match="needs"):
        files = study.report(tmp_path / "python_report")
    assert str(tmp_path / "python_report" / "report.html") in files
    subprocess.run([command, "report", study.db, "-q", "-o", str(tmp_path / "command_report")],
                   check=True)
    mine = json.loads((tmp_path / "python_report" / "report.json").read_text())
    theirs = json.loads((tmp_path / "command_report" / "report.json").read_text())
    assert mine == theirs and mine["outputs"]


def test_dask_workers_write_the_threaded_database(tmp_path):
    distributed = pytest.importorskip("distributed")
    threaded = paraload.disperse(EXAMPLE, 40, threads=2, db=tmp_path / "threads.db")
    # A cluster that hangs ends the test run with the stacks, not the CI's time.
    faulthandler.dump_traceback_later(300, exit=True)
    try:
        with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                      dashboard_address=None, silence_logs=40) as cluster, \
                distributed.Client(cluster, timeout="60s") as client:
            study = paraload.disperse(EXAMPLE, 40, client=client, batch_size=8,
                                      db=tmp_path / "dask.db")
            assert len(client.scheduler_info()["workers"]) == 2
            # The batches ran in the worker processes, which imported paraload for them.
            imported = client.run(lambda: "paraload._paraload" in __import__("sys").modules)
            assert len(imported) == 2 and any(imported.values())
            assert_same_study(threaded.db, study.db, 40)
            # An interrupted study is completed on the cluster too.
            with sqlite3.connect(study.db) as c:
                c.execute("DELETE FROM cases WHERE case_index IN (0, 17, 39)")
            paraload.disperse(EXAMPLE, 40, client=client, db=study.db)
    finally:
        faulthandler.cancel_dump_traceback_later()
    assert_same_study(threaded.db, study.db, 40)
