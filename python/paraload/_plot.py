"""Result.plot(): the panels of ``paraload run --plots``' Figure 10 with matplotlib."""

import textwrap

# (column, label, unit factor) per panel, as the command's figure10 plot.
_PANELS = [
    ("Z", "altitude [m]", 1.0),
    ("DYPR", "dynamic pressure [N/m²]", 1.0),
    ("V", "velocity [m/s]", 1.0),
    ("TENS", "riser tension [N]", 1.0),
]


def plot_result(result, figure=None):
    import matplotlib.pyplot as plt

    if figure is None:
        figure = plt.figure(figsize=(8, 10))
    axes = figure.subplots(len(_PANELS), 1, sharex=True)
    t = result.series["T"]
    for ax, (name, label, factor) in zip(axes, _PANELS):
        ax.plot(t, result.series[name] * factor)
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    s = result.summary
    axes[-1].plot([s["peak_tension_time_s"]], [s["peak_tension_N"]], "v", color="red",
                  label=f"peak {s['peak_tension_N']:.6g} N at {s['peak_tension_time_s']:.4g} s")
    axes[-1].legend(loc="best")
    axes[-1].set_xlabel("time [s]")
    figure.suptitle(textwrap.fill(f"{s['title']} (run {s['run']})", 70), fontsize=10)
    figure.tight_layout()
    return figure
