"""The Python side of the module's speed target (docs/python.md): paraload.run()
on the sample case, summary only, N times; prints the median wall time of one
call (the case loaded once, as a script would). run_bench.cpp times the same
run in C++; the target is Python within 5 % of it.

    PYTHONPATH=build/python python3 python/bench/run_bench.py examples/sample.deck [N]
"""

import statistics
import sys
import time

import paraload

path = sys.argv[1]
n = int(sys.argv[2]) if len(sys.argv) > 2 else 50
case = paraload.load(path)
times = []
result = None
for _ in range(n):
    del result  # the last one freed outside the timing
    start = time.perf_counter()
    result = paraload.run(case)
    peak = result.summary["peak_tension_N"]  # a caller reads the summary
    times.append(time.perf_counter() - start)
print(f"Python paraload.run, summary only: median {1e3 * statistics.median(times):.4f} ms "
      f"of {n} (min {1e3 * min(times):.4f} ms); peak {peak!r} N")
