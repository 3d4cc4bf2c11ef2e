"""A dispersion study of the sample case's [dispersions] table, run on
threads (a Dask cluster: pass client=), its worst cases printed, its
report written, and the worst case rerun on its own.

    PYTHONPATH=build/python python3 examples/python/dispersion_study.py [OUTPUT_DIR] [CASES]
"""

import pathlib
import sys
import warnings

import numpy as np

import paraload

here = pathlib.Path(__file__).resolve().parent
out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
cases = int(sys.argv[2]) if len(sys.argv) > 2 else 100
out.mkdir(parents=True, exist_ok=True)

db = out / "dispersion_study.db"
db.unlink(missing_ok=True)  # a database of the same study would be completed, not rerun
study = paraload.disperse(str(here.parent / "sample_dispersion.toml"), cases, threads=2, db=db)
table = study.cases
ok = table[table["status"] == "ok"]
print(f"{study}: {len(ok)} ok")

tension = ok["peak_tension_N"]
print(f"peak riser tension: median {np.median(tension):.0f} N, "
      f"99th percentile {np.percentile(tension, 99):.0f} N, max {tension.max():.0f} N")
worst = ok[np.argsort(tension)[::-1][:3]]
for row in worst:
    draws = ", ".join(f"{path} {row[path]:.4g}" for path in study.inputs)
    print(f"  case {row['case_index']}: {row['peak_tension_N']:.0f} N ({draws})")

with warnings.catch_warnings():
    warnings.simplefilter("ignore")  # a small study: too few cases for the 99.865th percentile
    files = study.report(out / "dispersion_report")
print(f"report: {out / 'dispersion_report' / 'report.html'} ({len(files)} files)")

# The worst case on its own: the same peak, bit for bit.
case = study.rerun(int(worst[0]["case_index"]))
again = paraload.run(case).summary["peak_tension_N"]
assert again == worst[0]["peak_tension_N"], (again, worst[0]["peak_tension_N"])
(out / "worst_case.toml").write_text(case.to_toml())
print(f"worst case rerun: {again:.0f} N, written to {out / 'worst_case.toml'}")
