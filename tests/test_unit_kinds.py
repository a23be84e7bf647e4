"""The one table of unit kinds (leadscrew.units.KINDS), and case values shown back exactly as
the case file writes them ("100 um" stays "100 um", issue 17)."""

import ast
import contextlib
import io
import json
import math
import subprocess
import sys
import tempfile
import tomllib
from dataclasses import replace
from pathlib import Path

import pytest
from hypothesis import HealthCheck, assume, given, settings, strategies as st

import leadscrew
from leadscrew import schema
from leadscrew.case_writer import case_to_dict, dumps_case
from leadscrew.cases import SCHEMA, example_cases, load_case, loads_case
from leadscrew.errors import InputError
from leadscrew.quantities import DUMP_UNITS, SI_UNITS, UNITS, case_kind, parse_quantity
from leadscrew.units import INCH, KINDS, METRIC, SI, UNIT_SYSTEMS, unit_kind

from conftest import examples

PACKAGE = Path(leadscrew.__file__).parent
#: the module that holds the table; no other may write one of its own
TABLE_MODULE = PACKAGE / "units.py"


# --- the one table ----------------------------------------------------------------------------

def test_every_unit_system_is_a_column_of_the_table():
    for system, column in ((METRIC, "metric"), (INCH, "inch")):
        assert system.kinds() == tuple(KINDS)
        for name, row in KINDS.items():
            assert system.units[name] == getattr(row, column)
    assert SI.kinds() == tuple(KINDS)
    assert all(SI.units[n] == (row.si, 1.0) for n, row in KINDS.items())
    assert list(UNIT_SYSTEMS.values()) == [METRIC, INCH, SI]


def test_the_case_files_units_are_read_from_the_table():
    owners = [row for row in KINDS.values() if row.spellings is not None]
    assert [row.case for row in owners] == list(UNITS)          # one row holds each case kind
    for row in owners:
        assert UNITS[row.case] == row.spellings
        assert [DUMP_UNITS["metric"][row.case], DUMP_UNITS["inch"][row.case]] == \
            list(row.written)
        assert all(u in row.spellings for u in row.written)
        assert row.spellings[SI_UNITS[row.case]] == 1.0
    for row in KINDS.values():
        # a kind that shares a case kind reads the units of the row that holds them
        assert row.case is None or row.case in UNITS, row.name
        assert case_kind(row.name) == row.case
        assert row.least_positive is None or row.least_positive > 0


def test_the_schema_reads_its_kinds_bounds_and_message_units_from_the_table():
    for f in schema.FIELDS:
        if not f.numeric:
            continue
        row = unit_kind(f.kind)                  # every numeric field has a kind of the table
        assert SCHEMA[f.group][f.name] in ("int", "number", "external_force") or \
            SCHEMA[f.group][f.name] == row.case
    assert schema.field_of("profile", "stroke").low == KINDS["length"].least_positive
    assert schema.field_of("requirements", "repeatability").least_positive == \
        KINDS["small_length"].least_positive
    with pytest.raises(InputError, match=r"incline: got nan deg"):
        schema.field_of("axis", "incline").check(math.nan)     # an incline is in degrees
    with pytest.raises(InputError, match=r"kind: got 'colour'"):
        unit_kind("colour")


def _kind_names():
    """Every name a unit kind goes by: the table's and the case files'."""
    return set(KINDS) | set(UNITS)


def _unit_texts():
    """Every unit label and case-file spelling of the table, and the kinds in words."""
    texts = set()
    for row in KINDS.values():
        texts |= {row.si, row.metric[0], row.inch[0], *(row.spellings or ()),
                  *(row.written or ()), row.words}
    return texts - {""}


def _unit_like(node, units, kinds):
    """Whether an expression is what a unit-kind table holds for a kind: a number, a unit's
    label or spelling, another kind's name or a kind in words, or a tuple, list or dict of
    them."""
    if isinstance(node, ast.Constant):
        v = node.value
        return isinstance(v, (int, float)) and not isinstance(v, bool) or \
            isinstance(v, str) and (v in units or v in kinds)
    if isinstance(node, ast.UnaryOp):
        return _unit_like(node.operand, units, kinds)
    if isinstance(node, (ast.Tuple, ast.List)):
        return any(_unit_like(e, units, kinds) for e in node.elts)
    if isinstance(node, ast.Dict):
        return any(_unit_like(k, units, kinds) for k in node.keys if k is not None) or \
            any(_unit_like(v, units, kinds) for v in node.values)
    if isinstance(node, ast.BinOp):                              # 1e-3 * U.inch
        return True
    if isinstance(node, ast.Attribute):                          # U.mm, U.lbf
        return node.attr in _SIZES
    if isinstance(node, ast.Name):
        return node.id in _SIZES
    return False


#: the unit constants of leadscrew.units (their names in an expression mark a unit size)
_SIZES = set(leadscrew.units.__all__) - {"UnitSystem", "SI", "METRIC", "INCH", "unit_system",
                                         "UNIT_SYSTEMS", "UnitKind", "KINDS", "unit_kind"}


def kind_tables(source, kinds=None, units=None):
    """``[(line, kind keys)]``: the dict literals of ``source`` (or ``dict(...)`` calls) that
    describe unit kinds: keys that are kind names with unit-like values (a label, a size,
    another kind's name; a key that maps to itself is a name, not a unit), two of them, or one
    with more than a bare number (``{"dn": ("mm·rpm", 1.0)}``; ``{"mass": 80.0}`` is a
    field's value)."""
    kinds = _kind_names() if kinds is None else kinds
    units = _unit_texts() if units is None else units
    found = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Dict):
            pairs = [(k.value, v) for k, v in zip(node.keys, node.values)
                     if isinstance(k, ast.Constant) and isinstance(k.value, str)]
        elif isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and \
                node.func.id == "dict":
            pairs = [(k.arg, k.value) for k in node.keywords if k.arg]
        else:
            continue
        keyed = [k for k, v in pairs if k in kinds and _unit_like(v, units, kinds)
                 and not (isinstance(v, ast.Constant) and v.value == k)]
        bare = [k for k, v in pairs if k in keyed and isinstance(v, (ast.Constant, ast.UnaryOp))
                and not isinstance(getattr(v, "value", None), str)]
        if len(keyed) >= 2 or len(keyed) > len(bare):
            found.append((node.lineno, sorted(keyed)))
    return found


def test_the_detector_finds_a_table_of_unit_kinds():
    # what the seven old tables looked like; and dicts that only share names with kinds
    assert kind_tables('X = {"length": "m", "small_length": "m", "mass": "kg"}')
    assert kind_tables('X = {"linear_speed": 1e-6, "time": 1e-6}')
    assert kind_tables('X = {"small_length": "length", "speed": "angular_speed"}')
    assert kind_tables('X = {"length": {"m": 1.0}, "mass": {"kg": 1.0}}')
    assert kind_tables('X = {"dn": ("mm·rpm", 1.0)}')
    assert kind_tables('X = {"small_length": "length"}')
    assert kind_tables('X = {"angular_speed": "rotational speed", "hours": "time in hours"}')
    assert kind_tables('X = dict(length=("mm", mm), force=("N", N))')
    assert not kind_tables('X = {"force": "force", "time": "time", "acceleration": "acc"}')
    assert not kind_tables('X = {"force": lambda t: t.forces, "time": lambda t: t.times}')
    assert not kind_tables('X = {"mass": -80.0}')
    assert not kind_tables('X = {"mass": 80.0, "orientation": "vertical-up"}')


def test_no_other_module_describes_unit_kinds():
    """The table of unit kinds is written once, in leadscrew.units: a dict keyed by kind
    names with units, sizes or kinds as values anywhere else is a second copy."""
    found = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        if path == TABLE_MODULE:
            continue
        tables = kind_tables(path.read_text(encoding="utf-8"))
        if tables:
            found[str(path.relative_to(PACKAGE))] = tables
    assert found == {}, ("unit kinds described outside leadscrew/units.py (add a column to "
                         f"KINDS instead): {found}")


# --- values shown back as the case file writes them -------------------------------------------

#: the case-file kinds whose values are shown back as written
_SHOWN_BACK = set(UNITS) | {"external_force", "number"}


def _written_values(path):
    """``{axis: {(table, field): value as the file writes it}}`` of the quantities and plain
    numbers of a case file, read with tomllib alone (a machine's [defaults] filled in)."""
    raw = tomllib.loads(Path(path).read_text(encoding="utf-8"))
    if "axes" in raw:
        axes = {}
        for name, tables in raw["axes"].items():
            merged = {}
            for sec in set(tables) | set(raw.get("defaults", {})):
                merged[sec] = {**raw.get("defaults", {}).get(sec, {}), **tables.get(sec, {})}
            axes[name] = merged
    else:
        axes = {"main": {k: v for k, v in raw.items() if isinstance(v, dict)}}
    return {name: {(sec, key): value for sec, table in tables.items()
                   for key, value in table.items()
                   if SCHEMA.get(sec, {}).get(key) in _SHOWN_BACK}
            for name, tables in axes.items()}


def _axis_inputs(d, case, name):
    """The tables of axis ``name`` in a :func:`case_to_dict` dict, as the JSON report's inputs
    give them."""
    return d["axes"][name] if case.machine else {k: v for k, v in d.items()
                                                 if isinstance(v, dict)}


def _check_as_written(inputs, written, case, name, skip=()):
    """Every value of ``written`` is in ``inputs`` exactly as written, or left out because it
    is the field's default."""
    for (sec, key), text in written.items():
        if sec in skip:
            continue
        if key in inputs.get(sec, {}):
            assert inputs[sec][key] == text, (case.source, name, sec, key)
        else:
            obj = getattr(case.axes[name], sec)
            default = next(f.default for f in obj.__dataclass_fields__.values()
                           if f.name == key)
            assert getattr(obj, key) == default, (case.source, name, sec, key)


@pytest.mark.parametrize("path", example_cases(), ids=lambda p: p.name)
def test_every_value_of_every_example_comes_back_as_written(path):
    case = load_case(path)
    written = _written_values(path)
    d = case_to_dict(case)
    for name in case.axes:
        _check_as_written(_axis_inputs(d, case, name), written[name], case, name)
    # a loaded case is written back into its own text, every line as it was
    assert dumps_case(case) == case.text
    # and written afresh (a change the text cannot take: an axis without its motor), each
    # value still as written
    name, ax = next(iter(case.axes.items()))
    if ax.motor is not None:
        changed = replace(case, axes={**case.axes, name: replace(ax, motor=None)})
        fresh = loads_case(dumps_case(changed))
        assert fresh.axes[name].motor is None
        again = case_to_dict(fresh)
        _check_as_written(_axis_inputs(again, case, name), written[name], case, name,
                          skip=("motor",))


def _cli_json(*args):
    """The JSON report of ``python -m leadscrew report ARGS --format json``, run as a user
    runs it."""
    r = subprocess.run([sys.executable, "-m", "leadscrew", "report", *map(str, args),
                        "--format", "json"], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


@pytest.mark.parametrize("path", example_cases(), ids=lambda p: p.name)
def test_the_json_report_gives_every_input_as_written(path):
    case = load_case(path)
    written = _written_values(path)
    doc = _cli_json(path)
    for name, axis in doc["axes"].items():
        assert axis["inputs"] == json.loads(json.dumps(_axis_inputs(case_to_dict(case), case,
                                                                   name), default=str))
        _check_as_written(axis["inputs"], written[name], case, name)


def test_100_um_comes_back_as_100_um(tmp_path):
    """Issue 17: a case file's "100 um" came back from the JSON report as
    "0.09999999999999999 mm"."""
    path = example_cases()[[p.name for p in example_cases()].index("vertical_axis.toml")]
    assert 'accuracy = "100 um"' in path.read_text()
    case = load_case(path)
    assert case.axis().requirements.accuracy == 100 * 1e-6 != 1e-4     # not a short mm value
    assert case_to_dict(case)["requirements"]["accuracy"] == "100 um"
    assert 'accuracy = "100 um"' in dumps_case(case)
    doc = _cli_json(path, "--units", "inch")
    assert doc["axes"]["main"]["inputs"]["requirements"]["accuracy"] == "100 um"
    assert doc["axes"]["main"]["inputs"]["requirements"]["resolution"] == "1 um"
    # a value built in Python has no spelling of its own: the display unit, exact on reloading
    built = case_to_dict(replace(case, text=None))["requirements"]["accuracy"]
    assert built.endswith(" mm")
    assert parse_quantity(built, "length") == case.axis().requirements.accuracy
    # a changed value is written in the display units again
    ax = case.axis()
    tighter = replace(case, axes={"main": replace(ax, requirements=replace(
        ax.requirements, accuracy=50e-6))})
    assert case_to_dict(tighter)["requirements"]["accuracy"] == "0.05 mm"
    assert 'accuracy = "0.05 mm"' in dumps_case(tighter)
    # the workbook's Inputs sheet shows it in its display unit, µm: 100
    openpyxl = pytest.importorskip("openpyxl")
    from leadscrew.export import export_case
    book = export_case(case, tmp_path / "z.xlsx")
    ws = openpyxl.load_workbook(book, data_only=True)["Inputs"]
    row = next(r for r in range(6, ws.max_row + 1)
               if ws.cell(r, 7).value == "requirements.accuracy")
    assert (ws.cell(row, 3).value, ws.cell(row, 4).value) == (100, "µm")


# --- the property: any accepted spelling comes back as written --------------------------------

#: a case with a screw that every value below can be given to (vertical_axis.toml's axis)
BASE = """name = "round trip"
units = "{units}"

[axis]
mass = "25 kg"
orientation = "{orientation}"
friction = 0.005
guide_resistance = "10 N"

[profile]
stroke = "400 mm"
speed = "0.25 m/s"
acceleration = "2.5 m/s^2"
dwell = "0.5 s"

[installation]
buckling_length = "500 mm"
speed_span = "550 mm"
buckling_supports = "fixed-supported"
speed_supports = "fixed-supported"
bearing_torque = "0.05 N*m"

[motor]
rotor_inertia = "0.37 kg*cm^2"
rated_torque = "1.27 N*m"
peak_torque = "3.8 N*m"
max_speed = "3000 rpm"
counts_per_rev = 131072

[requirements]
life_hours = 20000
accuracy = "100 um"
delta_t = "2 K"

[screw]
designation = "HIWIN R20-10K3-FSCDIN"
length = "600 mm"
preload = "300 N"
"""

#: (table, field, case kind, least and greatest value in the field's unit): one field of each
#: case kind, in a range the axis above sizes with
ROUND_TRIP_FIELDS = [
    ("profile", "stroke", "length", 0.2, 0.45),
    ("requirements", "accuracy", "length", 20e-6, 500e-6),            # a small_length
    ("axis", "mass", "mass", 5.0, 50.0),
    ("axis", "guide_resistance", "force", 1.0, 50.0),
    ("axis", "external_force", "force", -100.0, 100.0),
    ("profile", "dwell", "time", 0.1, 2.0),
    ("requirements", "life_hours", "hours", 1000.0, 50000.0),
    ("profile", "speed", "linear_speed", 0.05, 0.3),
    ("profile", "acceleration", "acceleration", 0.5, 5.0),
    ("motor", "rated_torque", "torque", 0.5, 3.0),
    ("motor", "rotor_inertia", "inertia", 1e-5, 1e-4),
    ("motor", "max_speed", "angular_speed", 200.0, 500.0),
    ("requirements", "allowable_stress", "stress", 50e6, 200e6),
    ("requirements", "delta_t", "temperature_difference", -10.0, 10.0),
    ("installation", "bearing_stiffness", "stiffness", 1e7, 1e9),
    ("axis", "incline", "angle", -80.0, 80.0),
    ("requirements", "servo_bandwidth", "frequency", 10.0, 100.0),
    ("requirements", "load_factor", "number", 1.0, 2.0),
]


def _variants(unit, kind):
    """Spellings of ``unit`` a case file may write for it (µ for u, · for *, ² for ^2, ° for
    deg, a space for *), each one that reads as ``unit``."""
    out = [unit]
    for a, b in (("um", "µm"), ("*", "·"), ("^2", "²"), ("deg", "°"), ("*", " ")):
        if a in unit:
            out.append(unit.replace(a, b))
    if unit == "in" or unit.startswith("in/"):
        out.append(unit.replace("in", "in.", 1))
    one = parse_quantity(f"1 {unit}", kind)
    return [v for v in out if _reads(f"1 {v}", kind) == one]


def _reads(text, kind):
    """The SI value of ``text``, or None where a case file may not write it."""
    try:
        return parse_quantity(text, kind)
    except InputError:
        return None


@st.composite
def written_values(draw):
    """(table, field, the value's text as a case file writes it)."""
    sec, key, kind, low, high = draw(st.sampled_from(ROUND_TRIP_FIELDS))
    if kind == "number":
        unit, size = "", 1.0
    else:
        unit = draw(st.sampled_from(list(UNITS[kind])))
        unit = draw(st.sampled_from(_variants(unit, kind)))
        size = UNITS[kind][parse_unit(unit, kind)]
    x = draw(st.floats(low, high)) / size
    digits = draw(st.integers(1, 12))
    style = draw(st.sampled_from(["g", "e", "f", "trailing zero", "plus"]))
    if style == "e":
        number = f"{x:.{digits - 1}e}"
    elif style == "f":
        number = f"{x:.{digits}f}"
    else:
        number = f"{x:.{digits}g}"
        if style == "trailing zero" and "e" not in number:
            number += ".0" if "." not in number else "0"
        if style == "plus" and not number.startswith("-"):
            number = "+" + number
    if kind == "number":
        return sec, key, float(number)
    if kind == "hours" and draw(st.booleans()):
        return sec, key, float(number)            # a plain number of hours
    sep = draw(st.sampled_from([" ", " ", "", "  "]))
    return sec, key, f"{number}{sep}{unit}"


def parse_unit(unit, kind):
    """The key of UNITS[kind] that the spelling ``unit`` reads as."""
    one = parse_quantity(f"1 {unit}", kind)
    return next(u for u in UNITS[kind] if parse_quantity(f"1 {u}", kind) == one)


def _case_text(sec, key, value, units):
    """BASE with ``sec.key`` set to ``value`` (an inclined axis for an incline)."""
    lines = BASE.format(units=units, orientation="inclined" if key == "incline" else
                        "vertical-up").splitlines()
    line = f"{key} = {json.dumps(value, ensure_ascii=False)}"
    header = lines.index(f"[{sec}]")
    end = next((i for i in range(header + 1, len(lines)) if lines[i].startswith("[")),
               len(lines))
    at = next((i for i in range(header + 1, end) if lines[i].split("=")[0].strip() == key),
              None)
    if at is None:
        lines.insert(header + 1, line)
    else:
        lines[at] = line
    return "\n".join(lines) + "\n"


def _report_inputs(text):
    """The inputs of the JSON report of a case file holding ``text`` (run in this process)."""
    from leadscrew.__main__ import main
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "case.toml"
        path.write_text(text, encoding="utf-8")
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            status = main(["report", str(path), "--format", "json"])
    assert status == 0
    return json.loads(out.getvalue())["axes"]["main"]["inputs"]


@settings(max_examples=examples(100), deadline=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
@given(written_values(), st.sampled_from(["metric", "inch"]))
def test_a_value_in_any_spelling_comes_back_as_written(value, units):
    sec, key, text = value
    case_file = _case_text(sec, key, text, units)
    try:
        case = loads_case(case_file, "round-trip.toml")
    except InputError:
        assume(False)                   # out of the field's bounds after rounding
    obj = getattr(case.axis(), sec)
    default = obj.__dataclass_fields__[key].default
    assume(getattr(obj, key) != default)                # a default is not written out
    line = f"{key} = {json.dumps(text, ensure_ascii=False)}"
    # through the case writer: the loaded case's own text, and a case written afresh
    assert line in dumps_case(case).splitlines()
    assert case_to_dict(case)[sec][key] == text
    ax = case.axis()
    fresh = replace(case, axes={"main": replace(ax, screw=None) if sec == "motor"
                                else replace(ax, motor=None)})
    fresh_text = dumps_case(fresh)
    assert line in fresh_text.splitlines()
    assert getattr(getattr(loads_case(fresh_text).axis(), sec), key) == getattr(obj, key)
    # through the JSON report
    assert _report_inputs(case_file)[sec][key] == text
