"""Cases: reading, inputs by schema path, refusals, TOML round trip, schema."""

import numpy as np
import pytest

import paraload
from conftest import SAMPLE_DECK, SAMPLE_TOML, SOURCE


def test_deck_and_case_file_read_the_same_inputs():
    deck = paraload.load(SAMPLE_DECK)
    toml = paraload.load(SAMPLE_TOML)
    assert deck.equations == "1973"
    for path in paraload.Case.paths():
        a, b = deck[path], toml[path]
        if isinstance(a, np.ndarray):
            np.testing.assert_array_equal(a, b, err_msg=path)
        elif not path.startswith("titles."):
            assert a == b, path


def test_real_input_has_its_unit_and_tables_are_arrays():
    case = paraload.load(SAMPLE_DECK)
    mass = case["decelerator.mass"]
    assert isinstance(mass, paraload.Quantity) and mass.unit == "kg" and mass > 0
    area = case["decelerator.inflation.area"]
    assert isinstance(area, np.ndarray) and area.ndim == 1 and len(area) > 1
    axial = case["forebody.aero.axial"]
    assert axial.ndim == 2
    assert axial.shape == (len(case["forebody.aero.mach"]), len(case["forebody.aero.alpha"]))
    assert case["initial.pitch"].unit == "rad"


def test_set_by_text_with_unit_and_by_number_in_si():
    case = paraload.load(SAMPLE_DECK)
    case["decelerator.mass"] = "2500 kg"
    assert case["decelerator.mass"] == 2500.0
    case["decelerator.mass"] = "100 slug"
    assert case["decelerator.mass"] == pytest.approx(1459.39, rel=1e-5)
    case["decelerator.mass"] = 1234.5
    assert case["decelerator.mass"] == 1234.5
    case["initial.pitch"] = "-60 deg"
    assert case["initial.pitch"] == pytest.approx(-np.pi / 3, rel=1e-15)
    area = case["decelerator.inflation.area"] * 1.1
    case["decelerator.inflation.area"] = area
    np.testing.assert_array_equal(case["decelerator.inflation.area"], area)
    rows = case["forebody.aero.axial"] * 2
    case["forebody.aero.axial"] = rows
    np.testing.assert_array_equal(case["forebody.aero.axial"], rows)


def test_scale_multiplies_a_table():
    case = paraload.load(SAMPLE_DECK)
    before = case["riser.spring_constant.stiffness"]
    case.scale("riser.spring_constant.stiffness", 1.5)
    np.testing.assert_array_equal(case["riser.spring_constant.stiffness"], before * 1.5)


@pytest.mark.parametrize("path, value, message", [
    ("decelerator.mass", "-3 kg", "decelerator.mass: expected a number > 0, found -3"),
    ("decelerator.mass", "3 m", "decelerator.mass: expected a mass in kg"),
    ("decelerator.mass", 0.0, "decelerator.mass: expected a number > 0, found 0"),
    ("initial.altitude", float("nan"), "initial.altitude"),
])
def test_bad_input_raises_input_error_and_leaves_the_case(path, value, message):
    case = paraload.load(SAMPLE_DECK)
    before = case[path]
    with pytest.raises(paraload.InputError) as e:
        case[path] = value
    assert isinstance(e.value, ValueError)
    assert len(e.value.problems) == 1 and e.value.problems[0].startswith(message)
    assert str(e.value) == e.value.problems[0]
    assert case[path] == before


def test_unknown_path_and_wrong_type():
    case = paraload.load(SAMPLE_DECK)
    with pytest.raises(KeyError, match="no input decelerator.weight"):
        case["decelerator.weight"]
    with pytest.raises(KeyError):
        case["decelerator.weight"] = 1.0
    with pytest.raises(TypeError, match="decelerator.mass"):
        case["decelerator.mass"] = [1.0, 2.0]
    with pytest.raises(TypeError, match="decelerator.inflation.area"):
        case["decelerator.inflation.area"] = [[1.0], [2.0]]


def test_bad_case_file_lists_every_problem_with_its_line():
    text = open(SAMPLE_TOML).read()
    text = text.replace("[decelerator]", "[decelerator]\nweight = 3\ncolour = \"red\"", 1)
    with pytest.raises(paraload.InputError) as e:
        paraload.Case.from_toml(text, "bad.toml")
    assert len(e.value.problems) == 2
    assert all(p.startswith("bad.toml:line ") for p in e.value.problems)
    assert "decelerator.weight" in e.value.problems[0]
    assert "decelerator.colour" in e.value.problems[1]


def test_missing_file_raises_input_error_naming_it(tmp_path):
    with pytest.raises(paraload.InputError, match="nothing_here.toml"):
        paraload.load(str(tmp_path / "nothing_here.toml"))


def test_run_number_out_of_range():
    with pytest.raises(IndexError, match="has 1 run"):
        paraload.load(SAMPLE_DECK, run=2)


def test_toml_round_trip_keeps_inputs_equations_and_switches():
    case = paraload.load(SAMPLE_TOML)
    case["decelerator.mass"] = "2500 kg"
    case.equations = "manual"
    case.set_switch("elastic-suspension", True)
    back = paraload.Case.from_toml(case.to_toml())
    assert back.equations == "manual"
    for path in paraload.Case.paths():
        a, b = case[path], back[path]
        if isinstance(a, np.ndarray):
            np.testing.assert_array_equal(a, b, err_msg=path)
        else:
            assert a == b, path
    assert "elastic_suspension = true" in back.to_toml()


def test_copy_is_independent():
    case = paraload.load(SAMPLE_DECK)
    other = case.copy()
    other["decelerator.mass"] = "1000 kg"
    assert case["decelerator.mass"] != 1000.0


def test_schema_rows():
    rows = paraload.schema()
    paths = [r["path"] for r in rows if r["table"] is None]
    assert paths == paraload.Case.paths()
    mass = next(r for r in rows if r["path"] == "decelerator.mass")
    assert mass["unit"] == "kg" and mass["kind"] == "real" and mass["fortran"]
    assert {r["kind"] for r in rows} >= {"real", "integer", "text", "column", "table"}


def test_integer_and_text_inputs():
    case = paraload.load(SAMPLE_TOML)
    rows = {r["path"]: r for r in paraload.schema()}
    integer = next(p for p, r in rows.items() if r["kind"] == "integer")
    assert isinstance(case[integer], int)
    case["titles.header"] = "A TITLE FROM PYTHON"
    assert case["titles.header"] == "A TITLE FROM PYTHON"
    assert paraload.Case.from_toml(case.to_toml())["titles.header"] == "A TITLE FROM PYTHON"
    assert repr(case["decelerator.mass"]).endswith(" kg")


def test_help_has_docstrings():
    assert "schema" in paraload.__doc__ and "paraload.run" in paraload.__doc__
    for f in (paraload.load, paraload.run, paraload.schema, paraload.Case.to_toml,
              paraload.Case.scale, paraload.Result.plot, paraload.Result.plots,
              paraload.Result.figures):
        assert f.__doc__ and len(f.__doc__) > 20, f


def test_opening_inputs_by_stage_path():
    reefed = str(SOURCE / "examples" / "reefed_main.toml")
    case = paraload.load(reefed)
    path = "decelerator.opening.stages[2].fill_constant"
    assert case[path] == 22.49
    case[path] = 20.0
    case["decelerator.opening.stages[1].drag_area"] = "2100 ft^2"
    assert case["decelerator.opening.stages[2].fill_constant_to"] == "steady"
    back = paraload.Case.from_toml(case.to_toml())
    assert back[path] == 20.0
    assert back["decelerator.opening.stages[1].drag_area"] == pytest.approx(2100 * 0.09290304)
    with pytest.raises(Exception, match="from 1 to 3"):
        case["decelerator.opening.stages[4].fill_constant"] = 1.0
    rows = {r["path"]: r for r in paraload.schema()}
    assert rows["decelerator.opening.stages[k].fill_constant"]["table"] == \
        "decelerator.opening.stages"
