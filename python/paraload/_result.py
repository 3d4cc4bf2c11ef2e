"""paraload.Result: what a run gives back to Python."""

import json


class Result:
    """One run's results.

    ``summary``  the run's summary, as in ``paraload run --summary`` (a dict:
                 ``peak_tension_N``, ``end_reason``, ``events``, ...)
    ``events``   the discontinuities met, in time order (dicts: ``time_s``,
                 ``kind``, ``description``, ``located``)
    ``series``   a dict of NumPy arrays, one per column of ``paraload run
                 --csv`` (all but RUN), keyed by its name without the unit
                 (``T``, ``Z``, ``TENS``, ``GAMDEG``, ``THEDDE``, ...), in the
                 CSV's order and with its values: SI, but degrees where the
                 FORTRAN name says so (``...DEG``, ``...DE``, ``...DDD``) and
                 load factors (``NA``, ...) in g; empty for ``record="summary"``
    ``units``    each series column's unit, as the CSV's header has it
                 (``"N"``, ``"deg/s"``, ``"m/s^2"``; ``""`` for a bare number)
    """

    def __init__(self, raw):
        self._json = raw["summary_json"]
        self.document = json.loads(self._json)
        self.summary = self.document["runs"][0]
        self.events = self.summary["events"]
        self.series = raw["series"]
        self.units = raw["units"]
        self._listing = raw["listing"]
        self._opening = raw["opening"]

    def summary_json(self):
        """The summary JSON document, as ``paraload run --summary`` writes it."""
        return self._json

    def listing(self):
        """The 1973 listing as text (needs ``run(..., listing=True)``)."""
        if self._listing is None:
            raise ValueError("no listing was recorded: run with listing=True")
        return self._listing

    def to_pandas(self):
        """The series as a pandas DataFrame (one column per series column)."""
        import pandas

        self._need_series("to_pandas()")
        return pandas.DataFrame(self.series)

    def figures(self):
        """The names of the figures ``plot()`` draws for this run, those of
        ``paraload run --plots`` (``runN_<name>.png``): ``"figure10"``,
        ``"figure10a"``, ``"tension"``, and ``"opening"`` when the case has
        ``[decelerator.opening]``."""
        from ._plot import figure_names

        return figure_names(self._opening)

    def plot(self, figure="figure10"):
        """One figure of ``paraload run --plots`` with matplotlib; returns the
        matplotlib Figure. The same panels, quantities and axis labels as the
        command's gnuplot figures, against time:

        ``"figure10"``   altitude, dynamic pressure, velocity, riser tension
                         (the users manual's Figure 10)
        ``"figure10a"``  pitch attitude, pitch velocity, flight-path angle,
                         angle of attack (Figure 10a)
        ``"tension"``    the riser tension, its peak over every step marked
        ``"opening"``    drag area and riser tension; only for a case with
                         ``[decelerator.opening]`` (inflation by stages)

        Raises ValueError for another name, for ``"opening"`` without an
        opening model, or without a series (run with ``record="print"``)."""
        from ._plot import plot_figure

        self._need_series("plot()")
        return plot_figure(self, figure)

    def plots(self):
        """Every figure of ``figures()``, as ``paraload run --plots`` draws
        them: a dict of name to matplotlib Figure."""
        self._need_series("plots()")
        return {name: self.plot(name) for name in self.figures()}

    def _need_series(self, what):
        if not self.series:
            raise ValueError(f"{what} needs a series: run with record=\"print\" or \"every_step\"")

    def __repr__(self):
        s = self.summary
        return (f"<paraload.Result run {s['run']}: peak tension {s['peak_tension_N']:.6g} N "
                f"at {s['peak_tension_time_s']:.6g} s, ended by {s['end_reason']}>")
