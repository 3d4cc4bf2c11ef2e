#!/usr/bin/env python3
"""The parallel efficiency of paraload disperse from 1 to 2 MPI ranks.

Issue 14's target is >= 90 % (docs/dispersion.md, "On MPI ranks"). Runs the
same study of N cases under `mpirun -n 1` and `mpirun -n 2`, R times each,
and takes the best wall time of each: efficiency = T1 / (2 T2), the whole
command timed, mpirun's start included. Also prints mpirun's start alone (a
two-case study) and the efficiency net of it, and the CPU seconds of mpirun
and the ranks (work the second rank adds shows there even on a loaded
machine, where wall times do not). Wall times mean something on idle cores
only. Checks that the two cases tables are identical,
doubles bit for bit. Needs a build with -DPARALOAD_MPI=ON.

    bench/mpi_scaling.py [--paraload build/paraload] [-n 2000] [-r 3]
"""
import argparse
import os
import resource
import sqlite3
import struct
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXAMPLE = os.path.join(ROOT, "examples", "sample_dispersion.toml")


def cases_table(path):
    """Every value with its type, each double as its 64 bits."""
    with sqlite3.connect(path) as db:
        return [tuple((type(v).__name__, struct.pack("<d", v) if isinstance(v, float) else v)
                      for v in row)
                for row in db.execute("SELECT * FROM cases ORDER BY case_index")]


def timed_study(paraload, ranks, cases, output):
    """(wall seconds, CPU seconds of every rank) of one study."""
    for suffix in ("", "-wal", "-shm"):
        if os.path.exists(output + suffix):
            os.remove(output + suffix)
    command = ["mpirun", "--oversubscribe"]
    if os.geteuid() == 0:
        command.append("--allow-run-as-root")
    command += ["-n", str(ranks), paraload, "disperse", EXAMPLE, "-n", str(cases), "-q",
                "-o", output]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    subprocess.run(command, check=True)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def best(paraload, ranks, cases, output, repeats):
    runs = [timed_study(paraload, ranks, cases, output) for _ in range(repeats)]
    return min(runs)  # the least disturbed run, by wall time


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--paraload", default=os.path.join(ROOT, "build", "paraload"))
    parser.add_argument("-n", "--cases", type=int, default=2000)
    parser.add_argument("-r", "--repeats", type=int, default=3)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        one, two = os.path.join(folder, "one.db"), os.path.join(folder, "two.db")
        start1, start_cpu1 = best(args.paraload, 1, 2, one, args.repeats)
        start2, start_cpu2 = best(args.paraload, 2, 2, two, args.repeats)
        wall1, cpu1 = best(args.paraload, 1, args.cases, one, args.repeats)
        wall2, cpu2 = best(args.paraload, 2, args.cases, two, args.repeats)
        if cases_table(one) != cases_table(two):
            sys.exit("mpi_scaling: the 1-rank and 2-rank cases tables differ")
    n = args.cases
    print(f"mpi_scaling: {n} cases of examples/sample_dispersion.toml, best of {args.repeats}")
    print(f"mpi_scaling: 1 rank  {wall1:6.2f} s wall ({n / wall1:.0f} cases/s), {cpu1:.2f} s CPU")
    print(f"mpi_scaling: 2 ranks {wall2:6.2f} s wall ({n / wall2:.0f} cases/s), {cpu2:.2f} s CPU")
    print(f"mpi_scaling: efficiency {100 * wall1 / (2 * wall2):.1f} %")
    print(f"mpi_scaling: mpirun's start (a 2-case study) {start1:.2f} s on 1 rank, "
          f"{start2:.2f} s on 2; net of it {100 * (wall1 - start1) / (2 * (wall2 - start2)):.1f} %")
    print(f"mpi_scaling: CPU of 2 ranks / 1 rank {cpu2 / cpu1:.3f}, net of the start's CPU "
          f"({start_cpu1:.2f} s, {start_cpu2:.2f} s) {(cpu2 - start_cpu2) / (cpu1 - start_cpu1):.3f}")
    print("mpi_scaling: cases tables identical")
    load = " ".join(open("/proc/loadavg").read().split()[:3])
    print(f"mpi_scaling: load average {load} on {os.cpu_count()} cores")


if __name__ == "__main__":
    main()
