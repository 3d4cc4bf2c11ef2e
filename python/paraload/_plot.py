"""Result.plot(): the figures of ``paraload run --plots`` with matplotlib.

The figures, their panels and axis labels are the command's own
(``plot_figures()`` in io/output/plots.hpp, through ``_paraload``): Figure 10,
Figure 10a, the tension with its peak and, for a case with inflation by
stages, the opening. Only the drawing is here."""

import textwrap

from . import _paraload

# The figures when the case has an opening model (each dict: name, subtitle,
# panels [(CSV column, axis label)], mark_peak, height_share).
_FIGURES = {f["name"]: f for f in _paraload._plot_figures(True)}
_LINE = "#1f4e9c"
_PEAK = "#c00000"


def figure_names(opening):
    """The figures the command draws for a case with (or without) an opening model."""
    return [f["name"] for f in _paraload._plot_figures(opening)]


def _figure(result, name):
    if name in figure_names(result._opening):
        return _FIGURES[name]
    available = ", ".join(repr(n) for n in figure_names(result._opening))
    if name in _FIGURES:
        raise ValueError(f"figure {name!r}: the case has no [decelerator.opening] (inflation by "
                         f"stages), so there is no opening to draw; its figures are {available}")
    raise ValueError(f"figure {name!r}: expected one of {available}")


def _peak(result):
    """The peak tension and its time: the run's over every step, as the
    command marks it, else the largest in the series."""
    s = result.summary
    if s.get("peak_tension_N") is not None and s.get("peak_tension_time_s") is not None:
        return s["peak_tension_N"], s["peak_tension_time_s"], " (over every step)"
    tension = result.series["TENS"]
    i = int(tension.argmax())
    return float(tension[i]), float(result.series["T"][i]), ""


def plot_figure(result, name):
    import matplotlib.pyplot as plt

    f = _figure(result, name)
    panels = f["panels"]
    s = result.summary
    t = result.series["T"]
    figure = plt.figure(figsize=(10, 12 * f["height_share"]))
    axes = figure.subplots(len(panels), 1, sharex=True, squeeze=False)[:, 0]
    if f["mark_peak"]:
        peak, peak_t, over = _peak(result)
    for ax, (column, label) in zip(axes, panels):
        ax.plot(t, result.series[column], color=_LINE, linewidth=1.5)
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
        ax.ticklabel_format(axis="y", style="plain", useOffset=False)  # as gnuplot's "%.10g"
        if column == "TENS":
            ax.set_ylim(bottom=0)  # a tension is never negative
        if f["mark_peak"]:
            ax.plot([peak_t], [peak], "o", color=_PEAK, markersize=8)
            ax.annotate(f"peak {peak:.0f} N at T = {peak_t:.3f} s{over}", (peak_t, peak),
                        xytext=(8, 8), textcoords="offset points", color=_PEAK,
                        ha="right" if peak_t > 0.5 * (t.min() + t.max()) else "left")
            ax.margins(y=0.12)
    if len(t):
        axes[-1].set_xlim(t.min(), t.max())
    axes[-1].set_xlabel("Time [s]")
    title = s.get("title") or ""
    figure.suptitle(textwrap.fill(title, 90) + ("\n" if title else "")
                    + f"run {s['run']}: {f['subtitle']}", fontsize=11)
    figure.tight_layout()
    return figure
