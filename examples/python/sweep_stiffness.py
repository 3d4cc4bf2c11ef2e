"""A parameter sweep: the riser's stiffness (its whole spring-constant table
scaled) against the peak riser tension of the sample case, run on threads
(each run releases the GIL), plotted to a PNG.

    PYTHONPATH=build/python python3 examples/python/sweep_stiffness.py [OUTPUT_DIR]
"""

import pathlib
import sys
from concurrent.futures import ThreadPoolExecutor

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import paraload  # noqa: E402

here = pathlib.Path(__file__).resolve().parent
out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
out.mkdir(parents=True, exist_ok=True)

base = paraload.load(str(here.parent / "sample.deck"))
factors = np.linspace(0.5, 2.0, 13)


def peak(factor):
    case = base.copy()
    case.scale("riser.spring_constant.stiffness", factor)
    s = paraload.run(case).summary
    return s["peak_tension_N"], s["peak_tension_time_s"]


with ThreadPoolExecutor(max_workers=2) as pool:
    peaks = np.array(list(pool.map(peak, factors)))

print("stiffness factor   peak tension [N]   at [s]")
for f, (p, t) in zip(factors, peaks):
    print(f"{f:16.3f}   {p:16.6g}   {t:6.4g}")
# In the sample the opening's drag sets the peak, so the riser's stiffness
# moves it by a few tenths of a percent only; each factor still gives its own.
if len(set(peaks[:, 0])) != len(factors) or not np.all(np.isfinite(peaks)):
    sys.exit("the sweep did not give one finite peak per stiffness")

figure, ax = plt.subplots(figsize=(7, 4.5))
ax.plot(factors, peaks[:, 0] / 1e6, "o-")
ax.set_xlabel("riser stiffness (factor on the sample's KKS table)")
ax.set_ylabel("peak riser tension [MN]")
ax.set_title("Sample case: riser stiffness sweep")
ax.grid(True, alpha=0.3)
png = out / "stiffness_sweep.png"
figure.savefig(png, dpi=100)
print(f"plot: {png}")
