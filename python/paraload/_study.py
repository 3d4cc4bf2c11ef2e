"""paraload.disperse and its Study: a dispersion study run as `paraload
disperse` runs it (the same database, bit for bit), on threads or in batches
on a Dask cluster's workers; its cases as a NumPy structured array, its
report and a case rerun."""

import contextlib
import math
import os
import sqlite3
import tempfile

import numpy as np

from . import _paraload

__all__ = ["Study", "disperse"]


def _case_source(case):
    """(the case file's bytes, its name for messages) of a path or a text."""
    if isinstance(case, _paraload.Case):
        raise TypeError("disperse: a Case holds no [dispersions] table: give the case file's "
                        "path or its text")
    if isinstance(case, bytes):
        return case, "<string>"
    if isinstance(case, os.PathLike) or (isinstance(case, str) and "\n" not in case):
        path = os.fspath(case)
        if not os.path.isfile(path):
            raise FileNotFoundError(f"disperse: {path}: no such file (expected a case file "
                                    f"with a [dispersions] table)")
        return _paraload._read_case_file(path), path
    if isinstance(case, str):
        return case.encode(), "<string>"
    raise TypeError(f"disperse: expected a case file's path or text, found {type(case).__name__}")


def _run_batch(text, file, n, seed, sampling, indices):
    """On a worker: the rows of cases ``indices`` (the worker imports paraload)."""
    setup = _paraload._StudySetup(text, file, n, seed, sampling)
    return setup.rows(list(indices))


def _run_on_client(setup, text, file, n, seed, sampling, db, client, batch_size):
    from distributed import as_completed

    missing = setup.missing(db)
    if not missing:
        return 0
    if batch_size is None:
        workers = max(1, len(client.scheduler_info().get("workers", {})))
        batch_size = max(1, math.ceil(len(missing) / (4 * workers)))
    batches = [missing[k:k + batch_size] for k in range(0, len(missing), batch_size)]
    futures = [client.submit(_run_batch, text, file, n, seed, sampling, batch, pure=False)
               for batch in batches]
    # Each batch's rows committed as it arrives: a study stopped midway keeps
    # them, and a re-run (on threads or a cluster) runs only the rest.
    for _, rows in as_completed(futures, with_results=True):
        setup.store(db, rows)
    return len(missing)


def disperse(case, n, seed=None, threads=None, sampling=None, db=None, client=None,
             batch_size=None):
    """Runs a dispersion study of ``case`` (a case file's path, or its text,
    with a [dispersions] table) over ``n`` cases, as ``paraload disperse case
    -n n`` does, into the SQLite database ``db`` (a new temporary file when
    None), and returns its Study. The database is the command's bit for bit.

    ``seed`` and ``sampling`` ("mc" or "lhs") override the table's, as
    ``--seed`` and ``--sampling`` do. ``threads`` (default 1) runs cases on
    so many threads, with the GIL released. A ``db`` holding the same study
    is completed (only its missing cases are run); one holding another study
    raises StudyError naming the difference.

    ``client`` (a dask.distributed.Client): the missing cases are split into
    batches of ``batch_size`` case indices (default: four batches a worker),
    each run on a worker (which imports paraload), and the rows written here
    as they come back; the database is the threaded one, bit for bit.

    Raises InputError for a case file that is refused, ValueError for a bad
    ``n`` or ``sampling``."""
    if isinstance(n, bool) or not isinstance(n, int) or n < 1:
        raise ValueError(f"n: expected a positive number of cases, found {n!r}")
    if threads is not None and (isinstance(threads, bool) or not isinstance(threads, int)
                                or not 1 <= threads <= 1024):
        raise ValueError(f"threads: expected 1 to 1024, found {threads!r}")
    if sampling not in (None, "mc", "lhs"):
        raise ValueError(f"sampling: expected \"mc\" or \"lhs\", found {sampling!r}")
    if seed is not None and (isinstance(seed, bool) or not isinstance(seed, int)
                             or not 0 <= seed < 2**64):
        raise ValueError(f"seed: expected an integer 0 to 2^64 - 1, found {seed!r}")
    if client is not None and threads is not None:
        raise ValueError("give either threads= or client=, not both")
    text, file = _case_source(case)
    setup = _paraload._StudySetup(text, file, n, seed, sampling or "")
    if db is None:
        db = os.path.join(tempfile.mkdtemp(prefix="paraload_study_"), "study.db")
    db = os.fspath(db)
    if client is None:
        setup.run(db, threads or 1)
    else:
        _run_on_client(setup, text, file, n, seed, sampling or "", db, client, batch_size)
    return Study(db)


class Study:
    """A study database (written by paraload.disperse or paraload disperse)."""

    def __init__(self, db):
        self.db = os.fspath(db)
        self.info = _paraload._study_info(self.db)
        self.info["case_text"] = self.info["case_text"].decode(errors="replace")

    def __repr__(self):
        return (f"<paraload.Study {self.db}: {len(self)} of {self.info['case_count']} cases, "
                f"{len(self.info['inputs'])} inputs, seed {self.info['seed']}>")

    def __len__(self):
        with contextlib.closing(sqlite3.connect(f"file:{self.db}?mode=ro", uri=True)) as db:
            return db.execute("SELECT COUNT(*) FROM cases").fetchone()[0]

    @property
    def inputs(self):
        """The drawn inputs' schema paths (the cases' input fields)."""
        return list(self.info["inputs"])

    @property
    def outputs(self):
        """The outputs' names (the summary's; the cases' output fields)."""
        return list(self.info["outputs"])

    @property
    def cases(self):
        """Every case row, by case index, as a NumPy structured array: case_index
        (int64), status and message (str), then a float64 field per input (its
        schema path) and per output (NaN where the study has none)."""
        with contextlib.closing(sqlite3.connect(f"file:{self.db}?mode=ro", uri=True)) as db:
            columns = [c[1] for c in db.execute("PRAGMA table_info(cases)")]
            rows = db.execute("SELECT * FROM cases ORDER BY case_index").fetchall()
        texts = {"status", "message"}
        width = {c: max([1] + [len(r[k] or "") for r in rows])
                 for k, c in enumerate(columns) if c in texts}
        dtype = [(c, "i8") if c == "case_index" else (c, f"U{width[c]}") if c in texts
                 else (c, "f8") for c in columns]
        nan = float("nan")
        return np.array([tuple(nan if v is None and c not in texts else (v or "") if c in texts
                               else v for c, v in zip(columns, r)) for r in rows], dtype=dtype)

    def to_pandas(self):
        """The cases as a pandas DataFrame indexed by case_index (pandas needed)."""
        import pandas as pd

        return pd.DataFrame(self.cases).set_index("case_index")

    def report(self, dir):
        """Writes the study's report into the folder ``dir`` as ``paraload report
        db -o dir`` does (report.json, report.html, figures/; gnuplot needed)
        and returns the paths written. Warns (UserWarning) as the command does
        when the study has too few cases for the stated percentile's bound."""
        out = _paraload._report(self.db, os.fspath(dir))
        if not out["enough"]:
            import warnings

            warnings.warn(f"the {out['percentile'] * 100:g}th percentile's bound at "
                          f"{out['confidence'] * 100:g} % confidence needs "
                          f"{out['cases_needed']} cases; the study has "
                          f"{out['cases_available']}", stacklevel=2)
        return out["files"]

    def rerun(self, i):
        """Case ``i`` of the study as a Case (the file ``paraload rerun`` writes):
        ``paraload.run`` of it reproduces the study's outputs for it, bit for
        bit. The Case's ``toml`` attribute holds the case file's text."""
        toml, draws_match = _paraload._rerun(self.db, int(i))
        if not draws_match:
            import warnings

            warnings.warn(f"this paraload draws other values for case {i} than the study "
                          f"stored (another version?); the case has the stored ones",
                          stacklevel=2)
        return _paraload.Case.from_toml(toml, f"{self.db} case {i}")
