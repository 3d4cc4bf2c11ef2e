"""Runs: the summary against the command's, inputs that change results,
series, listing, failures, and threads."""

import csv
import json
import re
import subprocess
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import paraload
from conftest import (REEFED_MAIN, SAMPLE_DECK, SAMPLE_MANUAL, SAMPLE_TOML,
                      assert_runs_without_the_gil)


def without_wall_time(run):
    return {k: v for k, v in run.items() if k != "wall_time_s"}


@pytest.mark.parametrize("path, options", [
    (SAMPLE_DECK, []),
    (SAMPLE_TOML, []),
    (SAMPLE_MANUAL, ["--integrator", "dopri5", "--rtol", "1e-7"]),
])
def test_summary_equals_the_commands(command, tmp_path, path, options):
    out = tmp_path / "summary.json"
    subprocess.run([command, "run", path, "--summary", str(out), "--quiet", *options],
                   check=True)
    expected = json.loads(out.read_text())
    kwargs = {}
    if options:
        kwargs = {"integrator": options[1], "rtol": float(options[3])}
    result = paraload.run(paraload.load(path), **kwargs)
    # Bit for bit: the JSON numbers read back to the same doubles.
    assert result.summary["peak_tension_N"] == expected["runs"][0]["peak_tension_N"]
    assert without_wall_time(result.summary) == without_wall_time(expected["runs"][0])
    assert {k: v for k, v in result.document.items() if k != "runs"} == \
        {k: v for k, v in expected.items() if k != "runs"}
    assert result.events == expected["runs"][0]["events"] and result.events


def test_a_heavier_decelerator_changes_the_peak_tension():
    case = paraload.load(SAMPLE_DECK)
    base = paraload.run(case).summary["peak_tension_N"]
    case["decelerator.mass"] = case["decelerator.mass"] * 1.5
    heavier = paraload.run(case).summary["peak_tension_N"]
    assert heavier != base
    case.scale("riser.spring_constant.stiffness", 2.0)
    stiffer = paraload.run(case).summary["peak_tension_N"]
    assert stiffer != heavier


def test_overrides_reach_the_run():
    case = paraload.load(SAMPLE_TOML)
    manual = paraload.run(case, equations="manual")
    assert manual.document["equations"] == "manual"
    assert paraload.run(case).document["equations"] == "1973"
    switched = paraload.run(case, switches={"legacy-constants": False})
    assert switched.summary["peak_tension_N"] != paraload.run(case).summary["peak_tension_N"]
    with pytest.raises(ValueError, match="integrator"):
        paraload.run(case, integrator="euler")
    with pytest.raises(ValueError, match="rtol"):
        paraload.run(case, rtol=-1.0)
    with pytest.raises(ValueError, match="record"):
        paraload.run(case, record="all")


def read_csv(path):
    """The CSV's columns as {name: (unit, values)}, each value the double its
    text reads back to (the CSV writes the shortest text that does)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    columns = {}
    for i, heading in enumerate(rows[0]):
        name, _, unit = heading.partition(" [")  # "TENS [N]", "AM"
        columns[name] = (unit.rstrip("]"), np.array([float(r[i]) for r in rows[1:]]))
    return columns


@pytest.mark.parametrize("path", [SAMPLE_DECK, REEFED_MAIN])
def test_print_series_are_the_csvs_columns(command, tmp_path, path):
    out = tmp_path / "run.csv"
    subprocess.run([command, "run", path, "--csv", str(out), "--quiet"], check=True)
    table = read_csv(out)
    result = paraload.run(paraload.load(path), record="print")
    s = result.series
    # Every column but RUN (the run number: summary["run"]), in the CSV's order.
    assert table.pop("RUN")[1].tolist() == [result.summary["run"]] * len(s["T"])
    assert list(s) == list(table) and list(result.units) == list(table)
    assert "GAMDEG" in s and "THE" not in s
    for name, (unit, values) in table.items():
        assert result.units[name] == unit, name
        # Number for number: the CSV's text reads back to these doubles.
        np.testing.assert_array_equal(s[name], values, err_msg=name)
    frame = result.to_pandas()
    assert list(frame.columns) == list(s) and len(frame) == len(s["T"])


def test_series_units_say_degrees_lengths_and_forces():
    result = paraload.run(paraload.load(SAMPLE_DECK), record="print")
    u = result.units
    assert (u["GAMDEG"], u["THEDEG"], u["THEDDE"], u["THEDDD"]) == \
        ("deg", "deg", "deg/s", "deg/s^2")
    assert (u["Z"], u["LT"], u["XDD"]) == ("m", "m", "m/s^2")
    assert (u["TENS"], u["DAMP"], u["QX"]) == ("N", "N", "N")
    assert u["AM"] == "" and u["NA"] == "g"


def test_every_step_series_holds_the_peak():
    result = paraload.run(paraload.load(SAMPLE_DECK), record="every_step")
    tension = result.series["TENS"]
    assert len(tension) == result.summary["observed_states"]
    assert tension.max() == result.summary["peak_tension_N"]
    i = int(tension.argmax())
    assert result.series["T"][i] == result.summary["peak_tension_time_s"]
    assert np.all(np.diff(result.series["T"]) >= 0)


def test_summary_run_keeps_no_series_and_listing_on_request(command, tmp_path):
    result = paraload.run(paraload.load(SAMPLE_DECK))
    assert result.series == {}
    with pytest.raises(ValueError, match="listing=True"):
        result.listing()
    with pytest.raises(ValueError, match="record"):
        result.to_pandas()
    lst = tmp_path / "run.lst"
    subprocess.run([command, "run", SAMPLE_DECK, "--listing", str(lst), "--quiet"], check=True)
    listed = paraload.run(paraload.load(SAMPLE_DECK), listing=True).listing()
    assert listed == lst.read_text()


def test_case_that_does_not_validate_raises_input_error():
    case = paraload.load(SAMPLE_DECK)
    # Each value is plausible alone; the columns of one table differ in length.
    case["decelerator.inflation.area"] = case["decelerator.inflation.area"][:-1]
    with pytest.raises(paraload.InputError) as e:
        paraload.run(case)
    # A deck's case names the deck and the FORTRAN field, as `paraload run` does.
    assert e.value.problems == [SAMPLE_DECK + ":SSPI: expected 7 values (one per TTI point), "
                                "found 6"]


def test_numerical_failure_has_time_and_state():
    text = open(SAMPLE_TOML).read() + "\n[integration]\nmax_evaluations = 400\n"
    case = paraload.Case.from_toml(text, "budget.toml")
    with pytest.raises(paraload.NumericalFailure) as e:
        paraload.run(case)
    f = e.value
    assert isinstance(f, RuntimeError)
    assert f.time > 0 and "400" in f.message
    assert f.state["time"] <= f.time
    assert set(f.state["forebody"]) == {"x", "z", "pitch", "x_rate", "z_rate", "pitch_rate"}
    assert f.state["forebody"]["z"] > 0
    assert f.result.summary["end_reason"] == "numerical_failure"


def sweep_cases(n):
    cases = []
    for i in range(n):
        c = paraload.load(SAMPLE_DECK)
        c.scale("riser.spring_constant.stiffness", 0.6 + 0.2 * i)
        cases.append(c)
    return cases


def test_threads_give_the_serial_results():
    cases = sweep_cases(6)
    serial = [without_wall_time(paraload.run(c, record="print").summary) for c in cases]
    with ThreadPoolExecutor(max_workers=4) as pool:
        results = list(pool.map(lambda c: paraload.run(c, record="print"), cases))
    assert [without_wall_time(r.summary) for r in results] == serial
    assert len({s["peak_tension_N"] for s in serial}) == len(cases)
    again = paraload.run(cases[2], record="print")
    np.testing.assert_array_equal(results[2].series["TENS"], again.series["TENS"])


def test_a_run_releases_the_gil():
    # While another thread is inside a long run, this thread keeps running
    # Python: with the GIL held it could not until the run returned.
    case = paraload.load(SAMPLE_DECK)
    case["run.end_time"] = case["run.end_time"] * 8
    assert_runs_without_the_gil(lambda: paraload.run(case, integrator="rk4", record="every_step"))


def gnuplot_figures(folder):
    """The figures `paraload run --plots` drew into `folder`: for each (by its
    name, runN_<name>.gp) its panels as (CSV column, axis label), read from
    its gnuplot script."""
    figures = {}
    for script in sorted(folder.glob("run1_*.gp")):
        text = script.read_text()
        columns = re.search(r"\(columns: ([^;]*);", text).group(1).split()[1::2]
        labels = re.findall(r"set label 10 '([^']*)' at screen", text)
        drawn = [columns[int(n) - 1] for n in re.findall(r"plot datafile using 1:(\d+)", text)]
        figures[script.stem[len("run1_"):]] = list(zip(drawn, labels))
    return figures


@pytest.mark.parametrize("path", [SAMPLE_DECK, REEFED_MAIN])
def test_plots_are_the_commands_figures(command, tmp_path, path):
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.figure import Figure
    subprocess.run([command, "run", path, "--plots", str(tmp_path), "--quiet"], check=True)
    expected = gnuplot_figures(tmp_path)
    result = paraload.run(paraload.load(path), record="print")
    assert sorted(result.figures()) == sorted(expected)
    assert ("opening" in expected) == (path == REEFED_MAIN)
    figures = result.plots()
    assert list(figures) == result.figures()
    for name, panels in expected.items():
        figure = figures[name]
        assert isinstance(figure, Figure)
        axes = figure.get_axes()
        # One panel per gnuplot panel, top to bottom: its label, its column
        # against time, one curve (and the peak's marker in the tension figure).
        assert [ax.get_ylabel() for ax in axes] == [label for _, label in panels], name
        assert axes[-1].get_xlabel() == "Time [s]"
        for ax, (column, _) in zip(axes, panels):
            lines = ax.get_lines()
            assert len(lines) == (2 if name == "tension" else 1), (name, column)
            np.testing.assert_array_equal(lines[0].get_xdata(), result.series["T"])
            np.testing.assert_array_equal(lines[0].get_ydata(), result.series[column])
        plt.close(figure)


def test_plot_figures_and_their_refusals():
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    result = paraload.run(paraload.load(SAMPLE_DECK), record="print")
    assert result.figures() == ["figure10", "figure10a", "tension"]
    assert [ax.get_ylabel() for ax in result.plot().get_axes()] == \
        ["Altitude [m]", "Dynamic pressure [N/m²]", "Velocity [m/s]", "Riser tension [N]"]
    attitude = result.plot("figure10a").get_axes()
    assert attitude[2].get_ylabel() == "Flight-path angle [deg]"
    np.testing.assert_array_equal(attitude[2].get_lines()[0].get_ydata(), result.series["GAMDEG"])
    tension = result.plot(figure="tension").get_axes()
    assert len(tension) == 1
    marker = tension[0].get_lines()[1]
    assert list(marker.get_xdata()) == [result.summary["peak_tension_time_s"]]
    assert list(marker.get_ydata()) == [result.summary["peak_tension_N"]]
    assert tension[0].get_ylim()[0] == 0
    with pytest.raises(ValueError, match=r"figure 'opening': the case has no "
                                         r"\[decelerator.opening\]"):
        result.plot("opening")
    with pytest.raises(ValueError, match=r"figure 'figure11': expected one of 'figure10'"):
        result.plot("figure11")
    reefed = paraload.run(paraload.load(REEFED_MAIN), record="print")
    opening = reefed.plot("opening").get_axes()
    assert [ax.get_ylabel() for ax in opening] == ["Drag area [m²]", "Riser tension [N]"]
    np.testing.assert_array_equal(opening[0].get_lines()[0].get_ydata(), reefed.series["CAAP"])
    with pytest.raises(ValueError, match="record"):
        paraload.run(paraload.load(SAMPLE_DECK)).plot()
    with pytest.raises(ValueError, match="record"):
        paraload.run(paraload.load(SAMPLE_DECK)).plots()
    plt.close("all")


def test_chosen_times_record_the_first_state_at_or_after_each():
    times = [0.5, 1.0, 2.125, 7.0]
    result = paraload.run(paraload.load(SAMPLE_DECK), times=times)
    t = result.series["T"]
    assert len(t) == len(times)
    assert np.all(t >= np.array(times)) and np.all(t - np.array(times) < 0.05)


def test_chosen_times_are_exact_under_an_adaptive_integrator():
    times = [0.5, 1.0, 2.125, 7.0]
    result = paraload.run(paraload.load(SAMPLE_MANUAL), integrator="dopri5", times=times)
    np.testing.assert_array_equal(result.series["T"], times)
    with pytest.raises(ValueError, match="either record= or times="):
        paraload.run(paraload.load(SAMPLE_DECK), record="print", times=times)
