"""Runs the manual's sample case and plots it: the figures of `paraload run
--plots` (Figure 10 of the users manual: altitude, dynamic pressure, velocity,
riser tension against time; Figure 10a: the attitudes; the riser tension with
its peak), and prints the flight-path angle at the start and the end from the
series (the CSV's GAMDEG, in degrees).

    PYTHONPATH=build/python python3 examples/python/run_sample.py [OUTPUT_DIR]
"""

import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display needed

import paraload  # noqa: E402

here = pathlib.Path(__file__).resolve().parent
out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
out.mkdir(parents=True, exist_ok=True)

case = paraload.load(str(here.parent / "sample.deck"))
result = paraload.run(case, record="print")
s = result.summary
print(f"peak riser tension {s['peak_tension_N']:.6g} N at {s['peak_tension_time_s']:.4g} s; "
      f"{len(result.events)} events; ended by {s['end_reason']} at {s['end_time_s']:.4g} s")
for e in result.events:
    print(f"  {e['time_s']:8.4f} s  {e['kind']}: {e['description']}")

# The series are the CSV's columns, with its names and units.
gam = result.series["GAMDEG"]
print(f"flight-path angle from {gam[0]:.4g} to {gam[-1]:.4g} {result.units['GAMDEG']}")

for name, figure in result.plots().items():
    png = out / f"sample_{name}.png"
    figure.savefig(png, dpi=100)
    if png.stat().st_size == 0:
        sys.exit(f"{png}: empty image")
    print(f"plot: {png}")
