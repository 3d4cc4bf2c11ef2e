"""paraload for Python: read decks and case files, set inputs by their schema
path, run cases and look at the results. The physics is the C++ library's;
docs/python.md describes the module.

    import paraload
    case = paraload.load("examples/sample.deck")
    case["decelerator.mass"] = "2500 kg"
    result = paraload.run(case, record="print")
    result.summary["peak_tension_N"], result.series["TENS"]
    study = paraload.disperse("examples/sample_dispersion.toml", 100, threads=2)
    study.cases["peak_tension_N"], study.report("report")
"""

from . import _paraload
from ._errors import InputError, NumericalFailure
from ._paraload import Case, StudyError, load, load_all, schema
from ._result import Result
from ._study import Study, disperse

__all__ = ["Case", "InputError", "NumericalFailure", "Quantity", "Result", "Study", "StudyError",
           "disperse", "load", "load_all", "run", "schema"]


class Quantity(float):
    """A real input's value in SI, with its unit (``q.unit``); a float otherwise."""

    def __new__(cls, value, unit):
        q = super().__new__(cls, value)
        q.unit = unit
        return q

    def __repr__(self):
        return f"{float(self)!r} {self.unit}" if self.unit else repr(float(self))


def _getitem(self, path):
    """The input at ``path`` (``paraload.schema()``): a Quantity for a real input
    (SI, radians for angles), an int, a str, or a NumPy array for a table."""
    value = self._get(path)
    if isinstance(value, float):
        return Quantity(value, Case.unit(path))
    return value


def _setitem(self, path, value):
    """Sets the input at ``path``: ``"2500 kg"`` (a text with its unit), a number
    in SI, a sequence for a table's column, rows for a coefficient table.
    Raises InputError with the case file's message when refused."""
    self._set(path, value)


def _repr(self):
    return f"<paraload.Case {self['titles.header']!r} from {self.file or 'Python'}, " \
           f"{self.equations} equations>"


Case.__getitem__ = _getitem
Case.__setitem__ = _setitem
Case.__repr__ = _repr

_RECORDS = ("summary", "print", "every_step")


def run(case, equations=None, integrator=None, rtol=None, atol=None, max_step=None,
        switches=None, record="summary", times=None, listing=False):
    """Runs ``case`` and returns its Result.

    ``equations`` ("1973" or "manual"), ``integrator`` ("rk4", "dopri5",
    "ros34pw2"), ``rtol``, ``atol``, ``max_step`` [s] and ``switches`` (a dict
    of switch name to bool) override the case's, as the command line's
    options do. ``record`` chooses the series: "summary" (none: the fastest),
    "print" (every printed row, as the CSV), "every_step" (every accepted
    state); ``times`` (a sorted list [s]) records the state at each time (on
    the dense output under dopri5 and ros34pw2; under rk4 the first step at
    or after it). ``listing=True`` keeps the 1973 listing (``Result.listing()``).

    The GIL is released while the case runs: threads run cases in parallel.
    Raises InputError for a case that does not validate and NumericalFailure
    when the run fails numerically."""
    if record not in _RECORDS:
        raise ValueError(f"record: expected one of {', '.join(map(repr, _RECORDS))}, "
                         f"found {record!r}")
    if times is not None:
        if record != "summary":
            raise ValueError("give either record= or times=, not both")
        record = "times"
    raw = _paraload._run(case, equations, integrator, rtol, atol, max_step,
                         list((switches or {}).items()), record, list(times or []), listing)
    result = Result(raw)
    failure = raw["failure"]
    if failure is not None:
        raise NumericalFailure(failure["message"], failure["time"], failure["state"], result)
    return result
